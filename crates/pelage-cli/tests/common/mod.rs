//! Shared by the end-to-end tests: run the real binary, scratch folders, picture comparison.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn pelage(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pelage")).args(args).current_dir(dir).output().expect("the binary runs")
}

/// Copies the folder `from` to `to`, recursively.
pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

/// A fresh, empty folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pelage-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The run succeeded (else its stderr is the failure message).
pub fn ok(out: Output) -> Output {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    out
}

/// Exit code 2 and one error line on stderr that mentions `expected`, never a panic (notes of
/// what loading worked around may come before it).
pub fn assert_refused(out: &Output, expected: &str, what: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{what} should exit 2; stderr: {stderr}");
    assert!(stderr.contains(expected), "{what}: {stderr:?} should mention {expected:?}");
    assert!(!stderr.contains("panicked"), "{what} panicked: {stderr}");
    let said = stderr.trim_end().lines().filter(|l| !l.starts_with("note: ")).count();
    assert_eq!(said, 1, "{what}: one line expected, got {stderr:?}");
}

pub fn pixels(path: &Path) -> Vec<u8> {
    image::open(path).unwrap().to_rgba8().into_raw()
}

pub fn mean_difference(a: &[u8], b: &[u8]) -> f64 {
    a.iter().zip(b).map(|(&x, &y)| (x as i32 - y as i32).abs() as f64).sum::<f64>() / a.len() as f64
}

/// A test mesh: shipped in `assets/models/`, or among the shared ones (`PELAGE_MODELS`); None,
/// having said so, when it is in neither (the test then skips).
pub fn shared_model(name: &str) -> Option<PathBuf> {
    pelage_core::input::test_models::find(name)
}
