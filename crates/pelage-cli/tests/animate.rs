//! `pelage animate` end to end: frames written, deterministic, moving when the scenario moves,
//! settled when it does not.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::*;

const SMALL: [&str; 8] = ["--width", "64", "--height", "48", "--layers", "4", "--msaa", "1"];

fn animate(dir: &Path, out: &str, extra: &[&str]) -> Vec<Vec<u8>> {
    let mut args = vec!["animate", "--frames", "6", "--fps", "10", "--output-dir", out];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    ok(pelage(&args, dir));
    let mut names: Vec<_> = std::fs::read_dir(dir.join(out))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.starts_with("frame_"))
        .collect();
    names.sort();
    assert_eq!(names, (0..6).map(|i| format!("frame_{i:05}.png")).collect::<Vec<_>>());
    names.iter().map(|n| image::open(dir.join(out).join(n)).unwrap().to_rgba8().into_raw()).collect()
}

#[test]
fn a_moving_scenario_is_deterministic_and_moves() {
    let dir = scratch("moving");
    let first = animate(&dir, "a", &["--spin", "120", "--wind", "30,0,0"]);
    let again = animate(&dir, "b", &["--spin", "120", "--wind", "30,0,0"]);
    assert_eq!(first, again, "the same inputs must give identical frames");
    for pair in first.windows(2) {
        assert!(
            mean_difference(&pair[0], &pair[1]) > 0.5,
            "consecutive frames of a spinning object must differ"
        );
    }
}

#[test]
fn a_static_scenario_settles() {
    let dir = scratch("static");
    let frames = animate(&dir, "still", &["--static"]);
    for pair in frames.windows(2) {
        assert!(mean_difference(&pair[0], &pair[1]) < 0.05, "a settled static scene must hold still");
    }
}

#[test]
fn the_demo_plays_when_the_preset_has_no_scenario() {
    let dir = scratch("demo");
    let result = pelage(
        &[
            "animate",
            "--frames",
            "2",
            "--output-dir",
            "d",
            "--width",
            "32",
            "--height",
            "24",
            "--layers",
            "2",
        ],
        &dir,
    );
    assert!(result.status.success());
    assert!(String::from_utf8_lossy(&result.stderr).contains("built-in demo"));
    assert!(String::from_utf8_lossy(&result.stdout).contains("wrote 2 frames"));
}

#[test]
fn animate_refuses_bad_input_with_one_line() {
    let dir = scratch("bad");
    std::fs::write(dir.join("afile"), b"x").unwrap();
    let no_ffmpeg = Command::new(env!("CARGO_BIN_EXE_pelage"))
        .args(["animate", "--frames", "2", "--video", "out.mp4"])
        .current_dir(&dir)
        .env("PATH", "/nonexistent")
        .output()
        .unwrap();
    let cases: Vec<(Output, &str)> = vec![
        (no_ffmpeg, "ffmpeg is not on PATH"),
        (pelage(&["animate", "--frames", "0"], &dir), "--frames 0 is out of range"),
        (pelage(&["animate", "--fps", "0"], &dir), "--fps 0 is out of range"),
        (pelage(&["animate", "--output-dir", "afile"], &dir), "not a folder"),
    ];
    for (out, expected) in cases {
        assert_refused(&out, expected, expected);
    }
    assert!(!dir.join("frames").exists(), "nothing is written before the input is checked");
}

#[test]
fn video_is_encoded_when_ffmpeg_is_there_and_refused_clearly_when_not() {
    let dir = scratch("video");
    let mut args = vec!["animate", "--frames", "4", "--output-dir", "v", "--video", "out.mp4"];
    args.extend_from_slice(&SMALL);
    let out = pelage(&args, &dir);
    let on_path = std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())
        .any(|d| d.join("ffmpeg").is_file());
    if on_path {
        ok(out);
        let size = std::fs::metadata(dir.join("out.mp4")).expect("the video is written").len();
        assert!(size > 100, "a real video, {size} bytes");
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains("partial"))
            .collect();
        assert!(leftovers.is_empty(), "the temporary video is renamed into place");
    } else {
        assert_refused(&out, "ffmpeg is not on PATH", "--video without ffmpeg");
    }
}

#[test]
fn a_folder_with_earlier_frames_is_refused_unless_overwritten() {
    let dir = scratch("stale");
    std::fs::create_dir(dir.join("out")).unwrap();
    for i in [0, 7, 29] {
        std::fs::write(dir.join(format!("out/frame_{i:05}.png")), b"old").unwrap();
    }
    std::fs::write(dir.join("out/notes.txt"), b"mine").unwrap();
    let mut args = vec!["animate", "--frames", "6", "--fps", "10", "--output-dir", "out"];
    args.extend_from_slice(&SMALL);
    let refused = pelage(&args, &dir);
    assert_refused(&refused, "holds 3 frames of an earlier run; pass --overwrite", "stale frames");
    // --overwrite: exactly the new run's frames, the user's other files untouched.
    assert_eq!(animate(&dir, "out", &["--overwrite"]).len(), 6);
    let mut left: Vec<_> =
        std::fs::read_dir(dir.join("out")).unwrap().map(|e| e.unwrap().file_name()).collect();
    left.sort();
    assert_eq!(left.len(), 7, "six new frames and notes.txt: {left:?}");
    assert_eq!(std::fs::read(dir.join("out/notes.txt")).unwrap(), b"mine");
}

#[test]
fn an_interrupted_run_leaves_no_temporary_files() {
    let dir = scratch("interrupted");
    let mut args = vec!["animate", "--frames", "400", "--fps", "30", "--output-dir", "out"];
    args.extend_from_slice(&SMALL);
    let mut child = Command::new(env!("CARGO_BIN_EXE_pelage")).args(&args).current_dir(&dir).spawn().unwrap();
    let started = std::time::Instant::now();
    while !dir.join("out/frame_00003.png").exists() && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    // SAFETY: kill(2) on our own child.
    unsafe { libc_kill(child.id() as i32, 2) };
    let status = child.wait().unwrap();
    assert!(!status.success(), "the run was interrupted");
    let left: Vec<_> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporaries left behind: {left:?}");
}

extern "C" {
    #[link_name = "kill"]
    fn libc_kill(pid: i32, signal: i32) -> i32;
}
