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
