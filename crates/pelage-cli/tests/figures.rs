#![cfg(feature = "plot")]
//! `pelage figures`: every figure's panels, contact sheets and index.md, and each panel's command
//! in index.md renders the same picture on its own.

mod common;

use common::*;

#[test]
fn figures_render_panels_sheets_and_an_index_whose_commands_reproduce_them() {
    let dir = scratch("figures");
    let out = ok(pelage(
        &["figures", "--only", "7,8,12", "--width", "96", "--height", "72", "--output-dir", "out"],
        &dir,
    ));
    assert!(String::from_utf8_lossy(&out.stdout).contains("wrote 3 figures (11 panels)"));
    let out_dir = dir.join("out");
    for (sheet, panels) in [("fig07", 4), ("fig08", 3), ("fig12", 4)] {
        let image = image::open(out_dir.join(format!("{sheet}.png"))).unwrap();
        assert!(
            image.width() >= panels * 96 && image.height() > 72 + 40,
            "{sheet}: {}×{}",
            image.width(),
            image.height()
        );
        assert_eq!(
            std::fs::read_dir(out_dir.join(sheet)).unwrap().count(),
            panels as usize,
            "{sheet}'s panels"
        );
    }
    let index = std::fs::read_to_string(out_dir.join("index.md")).unwrap();
    let commands: Vec<&str> =
        index.lines().filter_map(|l| l.split_once(": `")).map(|(_, c)| c.trim_end_matches('`')).collect();
    assert_eq!(commands.len(), 11, "one command per panel:\n{index}");
    assert!(index.contains("--mask-view") && index.contains("(b) wavy"), "{index}");
    // The wavy panel again, by its own command, into another folder: the same pixels.
    let wavy = commands.iter().find(|c| c.contains("fig07b-wavy")).unwrap();
    let own = wavy.replace("out/fig07", "again");
    std::fs::create_dir_all(dir.join("again")).unwrap();
    let args: Vec<&str> = own.split_whitespace().skip(1).collect();
    ok(pelage(&args, &dir));
    assert_eq!(pixels(&dir.join("again/fig07b-wavy.png")), pixels(&out_dir.join("fig07/fig07b-wavy.png")));
    // The CGI10 mask panel shows five separate wet letters: blue columns with gaps.
    let mask = image::open(out_dir.join("fig12/fig12c-cgi10-mask.png")).unwrap().to_rgba8();
    let wet_columns: Vec<bool> =
        (0..mask.width()).map(|x| (0..mask.height()).any(|y| mask.get_pixel(x, y)[2] > 128)).collect();
    let letters = wet_columns.windows(2).filter(|w| w[1] && !w[0]).count();
    assert_eq!(letters, 5, "CGI10 in the mask");
}

#[test]
fn unknown_figures_are_refused_with_the_list() {
    let dir = scratch("figures-bad");
    assert_refused(
        &pelage(&["figures", "--only", "5"], &dir),
        "there are 1, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13",
        "--only 5",
    );
    std::fs::write(
        dir.join("index.toml"),
        "[[figure]]\nid = \"1\"\ncaption = \"x\"\npanels = [{ label = \"a\" }]\n",
    )
    .unwrap();
    assert_refused(
        &pelage(&["figures", "--index", "index.toml"], &dir),
        "exactly one of preset and mask_of",
        "a panel without a preset",
    );
    std::fs::write(
        dir.join("index.toml"),
        "[[figure]]\nid = \"1\"\ncaption = \"x\"\npanels = [{ label = \"a\", preset = \"nope.toml\" }]\n",
    )
    .unwrap();
    assert_refused(&pelage(&["figures", "--index", "index.toml"], &dir), "nope.toml", "a missing preset");
    assert!(!dir.join("figures").exists(), "nothing is written before every preset is checked");
}

/// A panel whose mesh the repository cannot ship is skipped, named, and the rest render; with
/// `--models` naming a folder that has the mesh, it renders too.
#[test]
fn a_panel_without_its_mesh_is_skipped_and_models_brings_it() {
    let dir = scratch("figures-models");
    std::fs::create_dir_all(dir.join("p")).unwrap();
    std::fs::create_dir_all(dir.join("models")).unwrap();
    std::fs::write(
        dir.join("p/index.toml"),
        "[[figure]]\nid = \"1\"\ncaption = \"Models\"\n[[figure.panels]]\nlabel = \"(a) bunny\"\npreset = \"bunny.toml\"\n[[figure.panels]]\nlabel = \"(b) torus\"\npreset = \"torus.toml\"\n",
    )
    .unwrap();
    std::fs::write(dir.join("p/bunny.toml"), "mesh = \"gone/bunny.obj\"\n[fur]\nlayers = 2\n").unwrap();
    std::fs::write(dir.join("p/torus.toml"), "[fur]\nlayers = 2\n").unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["figures", "--index", "p/index.toml", "--width", "48", "--height", "36"];
        args.extend_from_slice(extra);
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_pelage"))
            .args(&args)
            .current_dir(&dir)
            .env_remove("PELAGE_MODELS")
            .output()
            .unwrap();
        ok(out)
    };
    let out = run(&["--output-dir", "without"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("figure 1 (a) bunny: skipped, bunny.obj is not shipped"), "{stderr}");
    assert!(String::from_utf8_lossy(&out.stdout)
        .contains("wrote 1 figures (1 panels; 1 skipped for their meshes)"));
    assert_eq!(std::fs::read_dir(dir.join("without/fig01")).unwrap().count(), 1);
    std::fs::copy(shared_model("torus_uv.obj").unwrap(), dir.join("models/bunny.obj")).unwrap();
    let out = run(&["--output-dir", "with", "--models", "models"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("wrote 1 figures (2 panels)"));
    assert_eq!(std::fs::read_dir(dir.join("with/fig01")).unwrap().count(), 2);
}

#[test]
fn the_characters_sheet_shows_each_dry_after_rain_and_soaked() {
    let dir = scratch("figures-characters");
    let args = ["figures", "--only", "characters", "--width", "80", "--height", "60", "--output-dir", "out"];
    let out = ok(pelage(&args, &dir));
    assert!(String::from_utf8_lossy(&out.stdout).contains("wrote 1 figures (12 panels)"));
    let sheet = image::open(dir.join("out/characters.png")).unwrap();
    // Three to a row (dry, after rain, soaked), a row per character.
    assert!(sheet.width() >= 3 * 80 && sheet.width() < 4 * 80, "{}×{}", sheet.width(), sheet.height());
    assert!(sheet.height() >= 4 * 60, "{}×{}", sheet.width(), sheet.height());
    // Water shows on every character: soaked fur is darker than dry (the background is the same).
    let mean = |name: &str| {
        let image = image::open(dir.join(format!("out/characters/{name}.png"))).unwrap().to_rgb8();
        image.pixels().map(|p| p.0.iter().map(|&c| c as f64).sum::<f64>()).sum::<f64>() / image.len() as f64
    };
    for character in ["wuson", "spot", "cat", "teddy"] {
        let (dry, rain, soaked) = (
            mean(&format!("{character}-dry")),
            mean(&format!("{character}-rain")),
            mean(&format!("{character}-soaked")),
        );
        assert!(
            soaked < dry && rain != dry,
            "{character}: dry {dry:.1}, after rain {rain:.1}, soaked {soaked:.1}"
        );
    }
}
