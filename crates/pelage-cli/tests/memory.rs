//! A render the process has not the memory for is refused in one line before anything is
//! allocated, with no panic and no partial picture; one that fits still renders under the same
//! limit. The limit is an address-space limit (`ulimit -v`, RLIMIT_AS) set in a child shell, as a
//! user or a batch system sets it.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::*;

/// 4 GB of address space: what the issue that asked for this was run under.
const LIMIT_KIB: u64 = 4_000_000;

/// `pelage ARGS` run under `ulimit -v LIMIT_KIB`.
fn pelage_limited(args: &[&str], dir: &Path) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {LIMIT_KIB} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_pelage"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("sh runs")
}

#[test]
fn a_torus_past_the_address_space_limit_is_refused_in_one_line_and_a_small_one_renders() {
    let dir = scratch("memory");
    let small = ["--width", "32", "--height", "24", "--layers", "4"];

    let mut big = vec!["render", "-o", "big.png", "--set", "torus.major_segments=2000"];
    big.extend(["--set", "torus.minor_segments=2000"]);
    big.extend(small);
    let out = pelage_limited(&big, &dir);
    assert_refused(&out, "lower torus.major_segments/minor_segments", "a 2000×2000 torus under 4 GB");
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("ulimit -v"), "the refusal names the limit: {said}");
    assert!(!dir.join("big.png").exists(), "a refused render leaves no picture");

    let mut fits = vec!["render", "-o", "small.png"];
    fits.extend(small);
    ok(pelage_limited(&fits, &dir));
    let picture = image::open(dir.join("small.png")).unwrap().to_rgba8();
    assert_eq!(picture.dimensions(), (32, 24));
    assert!(picture.pixels().any(|p| p.0[..3] != picture.get_pixel(0, 0).0[..3]), "the torus is drawn");
}
