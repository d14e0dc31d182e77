//! The embedding example (`examples/embed.rs`: your device, queue, target and encoder) runs
//! headless to the end. `cargo test` builds the examples beside the tests; run alone
//! (`--test example`) it finds none and says so.

use std::process::Command;

#[test]
fn the_embedding_example_renders_into_its_own_target() {
    let exe = std::env::current_exe().unwrap();
    let examples = exe.parent().and_then(|deps| deps.parent()).unwrap().join("examples");
    let example = examples.join(format!("embed{}", std::env::consts::EXE_SUFFIX));
    if !example.exists() {
        eprintln!("skipping: {} is not built (cargo test builds it with the workspace)", example.display());
        return;
    }
    let out = Command::new(&example).env("NODEVICE_SELECT", "1").output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}: {}", example.display(), String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("rendered 9360 triangles × 16 layers into your 320×240 target"), "{stdout}");
}
