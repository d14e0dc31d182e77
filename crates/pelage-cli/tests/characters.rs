//! Animated characters end to end: `pelage info` on a rig, clips played by `animate` and posed by
//! `render --time`, frame ranges that match the full run byte for byte, and broken rigs refused.

mod common;

use std::path::{Path, PathBuf};

use common::*;

const SMALL: [&str; 8] = ["--width", "64", "--height", "48", "--layers", "4", "--msaa", "1"];

fn frame_bytes(folder: &Path) -> Vec<(String, Vec<u8>)> {
    let mut frames: Vec<(String, Vec<u8>)> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap()))
        .collect();
    frames.sort();
    frames
}

fn wuson() -> Option<String> {
    shared_model("wuson_skinned.glb").map(|p| p.display().to_string())
}

#[test]
fn info_lists_the_rig_and_its_clips() {
    let dir = scratch("info-rig");
    let Some(wuson) = wuson() else { return };
    let out = ok(pelage(&["info", &wuson], &dir));
    let text = String::from_utf8_lossy(&out.stdout);
    for expected in [
        "triangles: 3732",
        "UVs: from the file",
        "joints: 37",
        "\"Wuson_Walk\": 3.6",
        "\"Wuson_Run\": 0.9",
        "\"Wuson_Bind\"",
    ] {
        assert!(text.contains(expected), "{text} should say {expected:?}");
    }
    let Some(cube) = shared_model("gltf/AnimatedMorphCube.gltf") else { return };
    let cube = cube.display().to_string();
    let text = String::from_utf8_lossy(&ok(pelage(&["info", &cube], &dir)).stdout).into_owned();
    assert!(text.contains("morph targets: 2") && text.contains("skins: none"), "{text}");
    let torus = String::from_utf8_lossy(
        &ok(pelage(&["info", &shared_model("torus_uv.obj").unwrap().display().to_string()], &dir)).stdout,
    )
    .into_owned();
    assert!(torus.contains("clips: none"), "{torus}");
}

#[test]
fn an_unknown_clip_lists_the_clips_there_are() {
    let dir = scratch("unknown-clip");
    let Some(wuson) = wuson() else { return };
    let out = pelage(&["render", &wuson, "--clip", "Wuson_Fly"], &dir);
    assert_refused(
        &out,
        "no clip named \"Wuson_Fly\"; the file has Wuson_Run (0.97 s), Wuson_Walk (3.60 s), Wuson_Bind",
        "an unknown clip",
    );
    assert!(!dir.join("pelage.png").exists());
    let out = pelage(&["render", "--clip", "Walk"], &dir);
    assert_refused(&out, "the mesh has no animations", "a clip on the torus");
}

/// Runs `animate` on Wuson's run cycle into `out`, with `extra` flags.
fn run_cycle(dir: &Path, out: &str, extra: &[&str]) -> PathBuf {
    let wuson = wuson().expect("the test checked for Wuson");
    let mut args = vec!["animate", wuson.as_str(), "--clip", "Wuson_Run", "--fps", "15", "--output-dir", out];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    ok(pelage(&args, dir));
    dir.join(out)
}

#[test]
fn a_clip_moves_the_character_deterministically_and_a_range_matches_the_full_run() {
    if wuson().is_none() {
        return;
    }
    let dir = scratch("run-cycle");
    let full = frame_bytes(&run_cycle(&dir, "full", &["--frames", "6"]));
    assert_eq!(full.len(), 6);
    let again = frame_bytes(&run_cycle(&dir, "again", &["--frames", "6"]));
    assert_eq!(full, again, "two runs of one clip give identical frame files");
    let pictures: Vec<Vec<u8>> =
        (0..6).map(|i| pixels(&dir.join(format!("full/frame_{i:05}.png")))).collect();
    for pair in pictures.windows(2) {
        assert!(mean_difference(&pair[0], &pair[1]) > 0.2, "consecutive frames of a run cycle differ");
    }
    // Frames 3-5 on their own: the same bytes as frames 3-5 of the full run, and nothing else.
    let chunk = frame_bytes(&run_cycle(&dir, "chunk", &["--frames", "3-5"]));
    assert_eq!(chunk, full[3..].to_vec(), "a frame range renders exactly the full run's frames");
    // A restarted task keeps what is there and fills the gap.
    std::fs::remove_file(dir.join("chunk/frame_00004.png")).unwrap();
    let before = std::fs::metadata(dir.join("chunk/frame_00003.png")).unwrap().modified().unwrap();
    let out = run_cycle(&dir, "chunk", &["--frames", "3-5", "--skip-existing"]);
    assert_eq!(frame_bytes(&out), full[3..].to_vec());
    assert_eq!(std::fs::metadata(dir.join("chunk/frame_00003.png")).unwrap().modified().unwrap(), before);
    // Without either flag, the range's frames in the way are refused, others are not.
    let mut args = vec!["animate", "--frames", "3-5", "--output-dir", "chunk"];
    args.extend_from_slice(&SMALL);
    assert_refused(
        &pelage(&args, &dir),
        "holds 3 frames of an earlier run in that range",
        "frames in the way",
    );
}

#[test]
fn render_time_poses_the_clip_with_the_fur_settled_into_it() {
    let dir = scratch("render-time");
    let Some(wuson) = wuson() else { return };
    let mut args = vec!["render", wuson.as_str(), "--clip", "Wuson_Walk", "--yaw", "90"];
    args.extend_from_slice(&SMALL);
    let render = |time: &str, out: &str| {
        let mut a = args.clone();
        a.extend_from_slice(&["--time", time, "--output", out]);
        ok(pelage(&a, &dir));
        pixels(&dir.join(out))
    };
    let (start, later) = (render("0", "a.png"), render("1.2", "b.png"));
    assert!(mean_difference(&start, &later) > 0.5, "the walk moves the legs between 0 and 1.2 s");
    let out = pelage(&["render", &wuson, "--time", "-1"], &dir);
    assert_refused(&out, "--time -1 is out of range", "a negative time");
}

#[test]
fn the_bind_clip_renders_like_the_static_load() {
    let dir = scratch("bind-pose");
    let Some(wuson) = wuson() else { return };
    let render = |extra: &[&str], out: &str| {
        let mut a = vec!["render", wuson.as_str(), "--output", out];
        a.extend_from_slice(&SMALL);
        a.extend_from_slice(extra);
        ok(pelage(&a, &dir));
        pixels(&dir.join(out))
    };
    let still = render(&[], "still.png");
    let bind = render(&["--clip", "Wuson_Bind"], "bind.png");
    let run = render(&["--clip", "Wuson_Run", "--time", "0.3"], "run.png");
    let covered = still.chunks(4).filter(|p| p[..3] != still[..3]).count();
    assert!(covered > 64 * 48 / 10, "Wuson covers the picture ({covered} pixels)");
    assert!(mean_difference(&still, &bind) < 0.2, "{}", mean_difference(&still, &bind));
    assert!(mean_difference(&still, &run) > 10.0 * mean_difference(&still, &bind).max(0.05));
}

#[test]
fn a_broken_rig_is_refused_with_one_line() {
    let dir = scratch("broken-rig");
    let Some(skin) = shared_model("gltf/simple_skin.gltf") else { return };
    let text = std::fs::read_to_string(skin).unwrap();
    let cases = [
        ("\"joints\" : [ 1, 2 ]", "\"joints\" : [ 1, 7 ]", "skin 0 lists joint node 7"),
        ("\"node\" : 2,", "\"node\" : 9,", "targets node 9"),
        ("\"count\" : 12,", "\"count\" : 10,", "has 10 key times but 12 output values"),
    ];
    for (i, (from, to, expected)) in cases.iter().enumerate() {
        let path = dir.join(format!("broken{i}.gltf"));
        std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
        let out = pelage(&["info", &path.display().to_string()], &dir);
        assert_refused(&out, expected, &format!("broken rig {i}"));
    }
}
