//! The classes of hostile input, one test each, through the real binary: sizes believed
//! before they were checked, special files and links, messages of more than one line, and
//! outputs half written. Each input here panicked, aborted, hung, read outside its folder or
//! printed several lines before.

mod common;

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::*;

const SMALL: [&str; 6] = ["--width", "16", "--height", "16", "--layers", "1"];

fn render(dir: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["render", "-o", "out.png"];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    pelage(&args, dir)
}

/// The run, killed after `limit`: a hang fails the test instead of stalling the suite.
fn bounded(args: &[&str], dir: &Path, limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pelage"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > limit {
            child.kill().unwrap();
            panic!("{args:?} still ran after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn sizes_from_the_input_are_checked_before_anything_is_allocated() {
    let dir = scratch("bounded-sizes");
    // ~1000 characters overflowed the text picture's u32 size; one character underflowed it.
    let long = "A".repeat(1000);
    assert_refused(&render(&dir, &["--wetness-text", &long]), "at most 64 fit", "1000 characters");
    ok(render(&dir, &["--wetness-text", "I"]));
    // A 16384² colour texture asked 3.3 GB before; its header alone says so.
    std::fs::write(dir.join("huge.png"), pelage_core::input::picture::png_without_pixels(16384, 16384))
        .unwrap();
    let start = Instant::now();
    assert_refused(&render(&dir, &["--color-texture", "huge.png"]), "16384×16384", "a 16384² texture");
    assert!(start.elapsed() < Duration::from_secs(20), "refused from the header, not decoded");
    // A sparse accessor without a view and 2·10⁹ elements made the glTF crate zero-fill 24 GB.
    std::fs::write(
        dir.join("sparse.gltf"),
        r#"{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"componentType":5126,"count":2000000000,"type":"VEC3","max":[1,1,0],"min":[0,0,0],
"sparse":{"count":1,"indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":0}}}],
"bufferViews":[{"buffer":0,"byteLength":16}],
"buffers":[{"byteLength":16,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAA=="}]}"#,
    )
    .unwrap();
    let mut args = vec!["render", "sparse.gltf", "-o", "out.png"];
    args.extend_from_slice(&SMALL);
    assert_refused(&bounded(&args, &dir, Duration::from_secs(30)), "sparse.gltf", "a 2·10⁹-element accessor");
}

fn ok_picture(path: &Path) -> bool {
    image::open(path).is_ok()
}

#[cfg(unix)]
#[test]
fn presets_are_regular_files_within_their_cap_and_links_are_followed_before_the_folder_rule() {
    let dir = scratch("bounded-files");
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.toml")).unwrap();
    let fifo = std::ffi::CString::new(dir.join("fifo.toml").to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(fifo.as_ptr(), 0o600) }, 0);
    let big = std::fs::File::create(dir.join("big.toml")).unwrap();
    big.set_len(17 << 20).unwrap();
    let limit = Duration::from_secs(30);
    for (preset, expected) in [
        ("zero.toml", "not a regular file"),
        ("fifo.toml", "not a regular file"),
        ("big.toml", "17.0 MiB is more than a preset may hold (16.0 MiB)"),
    ] {
        let out = bounded(&["render", "--preset", preset, "-o", "out.png"], &dir, limit);
        assert_refused(&out, expected, preset);
    }
    // A glTF buffer and a preset's colour texture that are links out of their folders.
    std::fs::create_dir_all(dir.join("model")).unwrap();
    std::os::unix::fs::symlink("/etc/passwd", dir.join("model/link.bin")).unwrap();
    std::fs::write(
        dir.join("model/tri.gltf"),
        r#"{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"link.bin"}]}"#,
    )
    .unwrap();
    let mut args = vec!["render", "model/tri.gltf", "-o", "out.png"];
    args.extend_from_slice(&SMALL);
    assert_refused(&pelage(&args, &dir), "'link.bin' is a link to /etc/passwd, outside", "link.bin");
    std::os::unix::fs::symlink("/etc/passwd", dir.join("model/coat.png")).unwrap();
    std::fs::write(dir.join("model/coat.toml"), "[fur]\ncolor_texture = \"coat.png\"\n").unwrap();
    let out = render(&dir, &["--preset", "model/coat.toml"]);
    assert_refused(&out, "is a link to /etc/passwd, outside the preset's folder", "coat.png");
    assert!(!dir.join("out.png").exists(), "nothing rendered from a refused input");
}

#[test]
fn every_refusal_is_one_line() {
    let dir = scratch("bounded-lines");
    for (args, expected) in [
        (&["render", "--time", "-inf"][..], "--time -inf is out of range"),
        (&["animate", "--frames", "-3--1"][..], "-3--1"),
        (&["animate", "--loops", "-1"][..], "-1"),
        (&["render", "--layers", "-4"][..], "-4"),
        // An argument with a newline and a bidirectional override, echoed escaped (the argv fuzzer).
        (&["render", "--set", "fur.le\nerror: forged\u{202e}"][..], r"fur.le\nerror: forged\u{202e}"),
    ] {
        assert_refused(&pelage(args, &dir), expected, &format!("{args:?}"));
    }
    // A JPEG whose decoder error spans lines.
    std::fs::write(dir.join("broken.jpg"), [0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0xFF, 0xFF]).unwrap();
    assert_refused(&render(&dir, &["--color-texture", "broken.jpg"]), "broken.jpg", "a broken JPEG");
}

#[test]
fn names_from_a_file_are_printed_escaped() {
    let Some(skin) = shared_model("gltf/simple_skin.gltf") else { return };
    let source = std::fs::read_to_string(skin).unwrap();
    let named = source.replacen(
        "\"animations\" : [ {",
        "\"animations\" : [ { \"name\" : \"walk\\nerror: forged\\u202e\\u0000\",",
        1,
    );
    assert_ne!(named, source, "the clip got its name");
    let dir = scratch("bounded-names");
    std::fs::write(dir.join("skin.gltf"), named).unwrap();
    let out = ok(pelage(&["info", "skin.gltf"], &dir));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains(r#""walk\nerror: forged\u{202e}\0""#), "{stdout}");
    let out = pelage(&["animate", "skin.gltf", "--clip", "run", "--frames", "1"], &dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains('\u{202e}') && !stderr.contains('\0'), "{stderr:?}");
    assert_refused(&out, r"walk\nerror: forged", "an unknown clip among hostile names");
}

/// A full disk, made with RLIMIT_FSIZE: a file may grow to 1.5 KB, so the 16×16 picture (about
/// 600 bytes) fits and the 16-bit wetness mask (about 3 KB) does not.
#[cfg(unix)]
#[test]
fn a_full_disk_replaces_no_output() {
    use std::os::unix::process::CommandExt;
    let dir = scratch("bounded-disk");
    std::fs::write(dir.join("out.png"), b"the user's picture").unwrap();
    let mut args = vec!["render", "-o", "out.png", "--mask-out", "mask.png"];
    args.extend_from_slice(&SMALL);
    let mut command = Command::new(env!("CARGO_BIN_EXE_pelage"));
    command.args(&args).current_dir(&dir);
    // SAFETY: signal(2) and setrlimit(2) only, between fork and exec.
    unsafe {
        command.pre_exec(|| {
            // A write past the limit fails with EFBIG instead of killing the process.
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let limit = libc::rlimit { rlim_cur: 1500, rlim_max: 1500 };
            match libc::setrlimit(libc::RLIMIT_FSIZE, &limit) {
                0 => Ok(()),
                _ => Err(std::io::Error::last_os_error()),
            }
        });
    }
    let out = command.output().unwrap();
    assert_refused(&out, "mask.png: cannot write", "the mask on a full disk");
    assert_eq!(std::fs::read(dir.join("out.png")).unwrap(), b"the user's picture", "out.png replaced");
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left.len(), 1, "no temporary and no mask left: {left:?}");
    // With room, both are written.
    ok(pelage(&args, &dir));
    assert!(std::fs::metadata(dir.join("mask.png")).unwrap().len() > 1500, "the mask would not fit");
    assert!(ok_picture(&dir.join("out.png")) && ok_picture(&dir.join("mask.png")));
}

/// The argv fuzzer's seeds and crashers (`fuzz/seeds/cli_argv`, `fuzz/regressions/cli_argv`),
/// replayed through the same checks: accepted, or refused in one line.
#[test]
fn the_argv_fuzzers_inputs_are_accepted_or_refused_in_one_line() {
    let fuzz = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    let mut count = 0;
    for folder in ["seeds", "regressions"] {
        let Ok(entries) = std::fs::read_dir(fuzz.join(folder).join("cli_argv")) else { continue };
        for entry in entries {
            let data = std::fs::read(entry.unwrap().path()).unwrap();
            let Some(argv) = pelage_cli::argv_from_fuzz_bytes(&data) else { continue };
            if let Err(message) = pelage_cli::check_command_line(&argv) {
                assert!(!message.trim().is_empty() && !message.contains('\n'), "{argv:?}: {message:?}");
            }
            count += 1;
        }
    }
    assert!(count >= 3, "only {count} inputs");
}
