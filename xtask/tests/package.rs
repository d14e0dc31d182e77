//! The library crates and the command-line tool package for crates.io (`cargo package`, without
//! the verify build: that rebuilds every crate from its archive, a cold build's time on two cores;
//! packaging alone takes a few seconds). pelage-bevy packages too: it reads no file outside
//! itself (the fur is drawn by `pelage`'s renderer, whose WGSL is inside `pelage`).

use std::path::Path;
use std::process::Command;

const CRATES: [&str; 6] =
    ["pelage-core", "pelage-compare", "pelage", "pelage-viewer", "pelage-cli", "pelage-bevy"];

#[test]
fn the_crates_package() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let target = std::env::temp_dir().join(format!("pelage-package-{}", std::process::id()));
    let mut command = Command::new(env!("CARGO"));
    command.current_dir(&root).env("CARGO_TARGET_DIR", &target);
    command.args(["package", "--no-verify", "--allow-dirty", "--offline", "--locked"]);
    for name in CRATES {
        command.args(["-p", name]);
    }
    let out = command.output().expect("run cargo package");
    assert!(out.status.success(), "cargo package failed:\n{}", String::from_utf8_lossy(&out.stderr));
    for name in CRATES {
        let archive = target.join("package").join(format!("{name}-{}.crate", env!("CARGO_PKG_VERSION")));
        let bytes = std::fs::metadata(&archive).map_or(0, |m| m.len());
        assert!(bytes > 1000, "{} is missing or empty", archive.display());
        assert!(bytes < 10 << 20, "{name}: {bytes} bytes, over crates.io's 10 MB");
    }
    let _ = std::fs::remove_dir_all(&target);
}
