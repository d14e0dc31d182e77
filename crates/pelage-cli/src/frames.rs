//! Which frames `pelage animate` writes, and what it does with the frames already in the folder.
//! A range renders exactly the frames a full run renders at those numbers: the simulation always
//! replays from frame 0 at fixed steps, drawing only the frames asked for, so a render-farm manager
//! can split one sequence into chunks across machines.

use std::path::{Path, PathBuf};

/// `--frames`: how many frames ("120"), or an inclusive range of frame numbers ("120-179").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameSpec {
    Count(u32),
    Range(u32, u32),
}

/// The most frames one run renders.
pub const MAX_FRAMES: u32 = 100_000;

pub fn parse_frames(text: &str) -> Result<FrameSpec, String> {
    let number = |t: &str| {
        t.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{text}` is not a frame count (120) or a range of frame numbers (120-179)"))
    };
    let spec = match text.split_once('-') {
        Some((a, b)) => {
            let (first, last) = (number(a)?, number(b)?);
            if first > last {
                return Err(format!("`{text}`: the range's first frame comes after its last"));
            }
            FrameSpec::Range(first, last)
        }
        None => FrameSpec::Count(number(text)?),
    };
    let last = match spec {
        FrameSpec::Count(0) => {
            return Err("--frames 0 is out of range (a run renders at least 1 frame)".into())
        }
        FrameSpec::Count(n) => n - 1,
        FrameSpec::Range(_, last) => last,
    };
    if last >= MAX_FRAMES {
        return Err(format!("`{text}` reaches past frame {} (at most {MAX_FRAMES} frames)", MAX_FRAMES - 1));
    }
    Ok(spec)
}

/// The frame numbers to write, given the run's natural length (used when no range is given).
pub fn frame_numbers(spec: Option<FrameSpec>, natural: u32) -> std::ops::RangeInclusive<u32> {
    match spec {
        Some(FrameSpec::Range(first, last)) => first..=last,
        Some(FrameSpec::Count(n)) => 0..=n - 1,
        None => 0..=natural.clamp(1, MAX_FRAMES) - 1,
    }
}

/// A frame's file: zero-padded to five digits, so the names sort in order.
pub fn frame_path(folder: &Path, frame: u32) -> PathBuf {
    folder.join(format!("frame_{frame:05}.png"))
}

/// The `frame_NNNNN.png` files in `folder` (none when it does not exist), with their numbers.
pub fn existing_frames(folder: &Path) -> Vec<(u32, PathBuf)> {
    let Ok(entries) = std::fs::read_dir(folder) else { return Vec::new() };
    let mut frames: Vec<(u32, PathBuf)> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|p| {
            let name = p.file_name()?.to_str()?;
            let digits = name.strip_prefix("frame_")?.strip_suffix(".png")?;
            let numbered = digits.len() == 5 && digits.bytes().all(|b| b.is_ascii_digit());
            Some((digits.parse().ok().filter(|_| numbered)?, p.clone()))
        })
        .collect();
    frames.sort();
    frames
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_ranges_parse_and_bad_ones_say_why() {
        assert_eq!(parse_frames("120"), Ok(FrameSpec::Count(120)));
        assert_eq!(parse_frames("120-179"), Ok(FrameSpec::Range(120, 179)));
        assert_eq!(parse_frames("7-7"), Ok(FrameSpec::Range(7, 7)));
        assert!(parse_frames("9-3").unwrap_err().contains("first frame comes after its last"));
        assert!(parse_frames("0").unwrap_err().contains("--frames 0 is out of range"));
        assert!(parse_frames("a-b").unwrap_err().contains("not a frame count"));
        assert!(parse_frames("5-100000").unwrap_err().contains("reaches past frame 99999"));
        assert_eq!(frame_numbers(Some(FrameSpec::Range(3, 5)), 99), 3..=5);
        assert_eq!(frame_numbers(Some(FrameSpec::Count(4)), 99), 0..=3);
        assert_eq!(frame_numbers(None, 12), 0..=11);
    }

    #[test]
    fn only_frame_files_are_counted() {
        let dir = std::env::temp_dir().join(format!("pelage-frames-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for name in ["frame_00003.png", "frame_00001.png", "frame_1.png", "notes.txt", "frame_0000a.png"] {
            std::fs::write(dir.join(name), b"x").unwrap();
        }
        let numbers: Vec<u32> = existing_frames(&dir).into_iter().map(|(n, _)| n).collect();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(numbers, [1, 3]);
    }
}
