//! Water from the command line: rain, soaking, mask export/import/view, and the wet scenario's
//! dry → wet → dry sequence.

mod common;

use std::path::Path;

use common::*;

const SMALL: [&str; 6] = ["--width", "96", "--height", "72", "--layers", "6"];

#[test]
fn a_mask_exported_after_rain_imports_to_the_same_picture() {
    let dir = scratch("mask");
    let mut args = vec![
        "render",
        "--rain-seconds",
        "1",
        "-o",
        "rain.png",
        "--mask-out",
        "mask.png",
        "--mask-view",
        "view.png",
    ];
    args.extend(SMALL);
    ok(pelage(&args, &dir));
    let mask = image::open(dir.join("mask.png")).unwrap();
    assert_eq!(mask.color(), image::ColorType::Rgba16, "the mask is 16-bit RGBA");
    assert_eq!((mask.width(), mask.height()), (256, 256));
    assert!(mask.to_rgba16().pixels().any(|p| p.0[3] > 0), "rain must wet some texels");
    let view = image::open(dir.join("view.png")).unwrap().to_rgba8();
    assert!(view.pixels().any(|p| p.0[2] > 150 && p.0[0] < 60), "wet texels show blue");
    assert!(view.pixels().any(|p| p.0 == [0, 0, 0, 255]), "dry texels show black");

    let mut args = vec!["render", "--mask-in", "mask.png", "-o", "again.png"];
    args.extend(SMALL);
    ok(pelage(&args, &dir));
    let mut args = vec!["render", "-o", "dry.png"];
    args.extend(SMALL);
    ok(pelage(&args, &dir));
    let (rain, again, dry) =
        (pixels(&dir.join("rain.png")), pixels(&dir.join("again.png")), pixels(&dir.join("dry.png")));
    assert!(mean_difference(&rain, &again) < 0.05, "the imported mask must give the same picture");
    assert!(mean_difference(&rain, &dry) > 0.5, "rain must change the picture");
}

#[test]
fn the_wet_scenario_gets_wet_and_dries_back() {
    let dir = scratch("sequence");
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/scenario-wet.toml");
    let mut args = vec![
        "animate",
        "--preset",
        preset.to_str().unwrap(),
        "--frames",
        "13",
        "--fps",
        "2",
        "--output-dir",
        "f",
    ];
    args.extend(SMALL);
    ok(pelage(&args, &dir));
    let frame = |i: usize| pixels(&dir.join(format!("f/frame_{i:05}.png")));
    assert!(!dir.join("f/frame_00013.png").exists(), "13 frames, no more");
    let (dry, soaked, dried) = (frame(0), frame(5), frame(12));
    assert!(mean_difference(&dry, &soaked) > 1.0, "at 2.5 s the fur is wet and clumped");
    assert!(mean_difference(&dry, &dried) < 0.1, "by 6 s it has dried back to the first frame's look");
}

#[test]
fn bad_water_input_is_one_line() {
    let dir = scratch("bad");
    std::fs::write(dir.join("notimage.png"), b"nope").unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["render", "--wetness-image", "missing.png"], "missing.png"),
        (&["render", "--wetness-image", "notimage.png"], "notimage.png"),
        (&["render", "--soak", "2"], "--soak 2 is out of range"),
        (&["render", "--mask-in", "notimage.png"], "notimage.png: cannot read the wetness mask"),
    ];
    for (args, expected) in cases {
        assert_refused(&pelage(args, &dir), expected, &format!("{args:?}"));
    }
}
