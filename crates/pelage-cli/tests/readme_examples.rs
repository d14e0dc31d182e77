#![cfg(feature = "plot")]
//! Every `pelage` command in the README's `sh` blocks runs, as written, from a clone with nothing
//! beside it (`PELAGE_MODELS` unset, no `../shared`), at a small size: the sizes and frame counts
//! below are put in after the command's name. Lines run in README order in one folder, so
//! `pelage compare pelage.png ref.png` reads what the lines before it wrote. Skipped, each said:
//! a command that names the shared meshes (`../shared/`, which must say so), the viewer (a window:
//! `tests/view.rs` drives it under Xvfb), the benchmarks (minutes: `tests/bench.rs` runs a tiny
//! one) and `--video` without ffmpeg on PATH. A command that sends the reader to the shared folder
//! for a mesh that ships in `assets/models/` fails. Your own pictures that an example names
//! (`letters.png`, `bald.png`) are made here first, as a grey ramp.

mod common;

use std::path::Path;
use std::process::Command;

use common::*;

/// The `pelage …` lines of the README's `sh` blocks, comments and continuations joined.
fn readme_commands(readme: &str) -> Vec<String> {
    let (mut commands, mut inside, mut pending) = (Vec::new(), false, String::new());
    for line in readme.lines() {
        if line.starts_with("```") {
            inside = line == "```sh";
            continue;
        }
        if !inside {
            continue;
        }
        let code = line.split(" # ").next().unwrap().trim_end();
        let (code, continued) = match code.strip_suffix('\\') {
            Some(code) => (code.trim_end(), true),
            None => (code, false),
        };
        if pending.is_empty() && !code.starts_with("pelage ") {
            continue;
        }
        pending.push_str(code);
        pending.push(' ');
        if !continued {
            commands.push(pending.split_whitespace().collect::<Vec<_>>().join(" "));
            pending.clear();
        }
    }
    commands
}

/// Why a command is not run here, if it is not.
fn skipped(command: &str, words: &[&str], has_ffmpeg: bool) -> Option<&'static str> {
    match words.get(1).copied() {
        _ if command.contains("../shared/") => Some("it reads the shared meshes, and says so"),
        Some("view") => Some("a window: tests/view.rs drives the viewer under Xvfb"),
        Some("bench") => Some("minutes long: tests/bench.rs runs a tiny benchmark"),
        _ if command.contains("--video") && !has_ffmpeg => Some("--video needs ffmpeg on PATH"),
        _ => None,
    }
}

/// The flags that make `words`' command small, put in after its name.
fn small(words: &[&str]) -> Vec<&'static str> {
    let size = ["--width", "48", "--height", "36", "--layers", "4"];
    let help = words.contains(&"--help") || words.contains(&"--print-config");
    match words.get(1).copied() {
        _ if help => vec![],
        Some("render") if words.contains(&"--reference") => {
            [&size[..], &["--reference-layers", "16"]].concat()
        }
        Some("render") => size.to_vec(),
        Some("animate") if words.contains(&"--frames") => size.to_vec(),
        Some("animate") => [&size[..], &["--frames", "0-1"]].concat(),
        Some("figures") => vec!["--width", "40", "--height", "30", "--only", "7"],
        _ => vec![],
    }
}

/// A picture of the user's own that an example names (after a flag reading one), made here.
fn make_inputs(words: &[&str], dir: &Path) {
    for pair in words.windows(2) {
        let reads = pair[0] == "--wetness-image" || pair[0].starts_with("--groom-");
        let path = dir.join(pair[1]);
        if reads && !path.exists() {
            let ramp = image::GrayImage::from_fn(32, 32, |x, _| image::Luma([(x * 8) as u8]));
            ramp.save(&path).unwrap();
        }
    }
}

#[test]
fn every_readme_example_runs_from_a_clone_alone() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let commands = readme_commands(&readme);
    assert!(commands.len() >= 30, "found only {} README commands: {commands:#?}", commands.len());
    // Two levels down, so that a preset's ../../../shared climbs to a folder that has none.
    let clone = scratch("readme").join("a/clone");
    copy_tree(&root.join("presets"), &clone.join("presets"));
    copy_tree(&root.join("assets"), &clone.join("assets"));
    let binary = Path::new(env!("CARGO_BIN_EXE_pelage"));
    let path = std::env::join_paths(
        std::iter::once(binary.parent().unwrap().to_path_buf())
            .chain(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())),
    )
    .unwrap();
    let has_ffmpeg = Command::new("ffmpeg").arg("-version").output().is_ok_and(|o| o.status.success());
    let (mut ran, mut failed) = (0, Vec::new());
    for command in &commands {
        let words: Vec<&str> = command.split(' ').collect();
        let shipped: Vec<&str> = words
            .iter()
            .filter_map(|w| w.split("../shared/models/").nth(1))
            .filter(|name| clone.join("assets/models").join(name).is_file())
            .collect();
        if !shipped.is_empty() {
            failed.push(format!(
                "{command}\n  names ../shared/models/ for {shipped:?}, which ship in assets/models/"
            ));
        }
        if let Some(why) = skipped(command, &words, has_ffmpeg) {
            eprintln!("skipped ({why}): {command}");
            continue;
        }
        make_inputs(&words, &clone);
        let line = [&words[..2], &small(&words)[..], &words[2..]].concat().join(" ");
        let out = Command::new("sh")
            .args(["-c", &line])
            .current_dir(&clone)
            .env("PATH", &path)
            .env_remove("PELAGE_MODELS")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        if !out.status.success() || stderr.contains("panicked") {
            failed.push(format!("{line}\n  {}", stderr.trim_end().replace('\n', "\n  ")));
        }
        ran += 1;
    }
    eprintln!("ran {ran} of {} README commands", commands.len());
    assert!(failed.is_empty(), "README examples that fail from a clone alone:\n{}", failed.join("\n"));
    assert!(ran >= 25, "only {ran} README commands ran");
}

#[test]
fn the_readme_parser_reads_continued_lines_and_drops_comments() {
    let text = "```sh\npelage render a.obj \\\n    --length 0.06 -o b.png   # a comment\ncargo x\n```\n\
                pelage outside\n```text\npelage template\n```\n";
    assert_eq!(readme_commands(text), ["pelage render a.obj --length 0.06 -o b.png"]);
}
