#![cfg(feature = "plot")]
//! A clone with nothing beside it: the repository's presets and shipped meshes copied
//! to a folder with no `../shared` near it, `PELAGE_MODELS` unset. The README's main job (`pelage
//! render`: the furry default torus) and `pelage figures` run there; the figures whose meshes
//! cannot be shipped (Stanford's bunny) are skipped, named, and every other figure is written.

mod common;

use std::path::Path;
use std::process::Command;

use common::*;

#[test]
fn a_clone_alone_renders_the_default_and_the_figures_it_can() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    // Two levels down, so that the presets' ../../../shared climbs to a folder that has none.
    let clone = scratch("standalone").join("a/clone");
    copy_tree(&root.join("presets"), &clone.join("presets"));
    copy_tree(&root.join("assets"), &clone.join("assets"));
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_pelage"))
            .args(args)
            .current_dir(&clone)
            .env_remove("PELAGE_MODELS")
            .output()
            .unwrap()
    };
    ok(run(&["render", "--width", "64", "--height", "48"]));
    assert!(image::open(clone.join("pelage.png")).is_ok(), "the default torus");
    let out = ok(run(&["figures", "--width", "40", "--height", "30", "--output-dir", "figures"]));
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(stderr.contains("skipped, stanford_bunny.obj is not shipped"), "{stderr}");
    for (sheet, mesh) in [("fig03", "Spot"), ("fig10", "the teddy bear"), ("fig12", "the cat")] {
        assert!(clone.join(format!("figures/{sheet}.png")).is_file(), "{sheet} reads the shipped {mesh}");
    }
    let sheets = std::fs::read_dir(clone.join("figures"))
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "png"));
    assert!(sheets.count() >= 8, "{stdout}");
}
