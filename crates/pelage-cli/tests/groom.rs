//! Style maps from the command line and presets (not in the paper): a preset's `[groom]` maps, relative
//! to it, change the picture and `--groom-*` flags do the same; bad maps are one line and exit 2;
//! an oversized map is resampled and said.

mod common;

use std::path::Path;

use common::*;

/// An 8-bit grey PNG of `width` × `height`, `value(x)` per column.
fn grey_png(path: &Path, width: u32, height: u32, value: impl Fn(u32) -> u8) {
    let pixels: Vec<u8> = (0..height).flat_map(|_| (0..width).map(&value)).collect();
    image::GrayImage::from_raw(width, height, pixels).unwrap().save(path).unwrap();
}

const SMALL: [&str; 6] = ["--width", "96", "--height", "72", "--layers", "6"];

#[test]
fn a_presets_groom_and_the_flags_change_the_picture_alike() {
    let dir = scratch("groom-preset");
    std::fs::create_dir_all(dir.join("maps")).unwrap();
    grey_png(&dir.join("maps/length.png"), 32, 32, |x| if x < 16 { 0 } else { 255 });
    std::fs::write(dir.join("groomed.toml"), "[groom]\nlength = \"maps/length.png\"\n").unwrap();
    let render = |extra: &[&str], out: &str| {
        let mut args = vec!["render", "-o", out];
        args.extend_from_slice(&SMALL);
        args.extend_from_slice(extra);
        ok(pelage(&args, &dir));
        pixels(&dir.join(out))
    };
    let plain = render(&[], "plain.png");
    let preset = render(&["--preset", "groomed.toml"], "preset.png");
    let flag = render(&["--groom-length", "maps/length.png"], "flag.png");
    let shaved = mean_difference(&plain, &preset);
    eprintln!("half-shaved torus against the full one: {shaved:.2} levels");
    assert!(shaved > 3.0, "the length map did not show ({shaved:.2} levels)");
    assert_eq!(preset, flag, "the preset's map and the flag's are the same groom");
}

#[test]
fn bad_maps_are_one_line_and_exit_2() {
    let dir = scratch("groom-bad");
    std::fs::write(dir.join("text.png"), "not an image").unwrap();
    let tip16: Vec<u16> = vec![40000; 2 * 2 * 3];
    image::ImageBuffer::<image::Rgb<u16>, _>::from_raw(2, 2, tip16)
        .unwrap()
        .save(dir.join("tip16.png"))
        .unwrap();
    let run = |args: &[&str]| {
        let mut all = vec!["render", "-o", "x.png"];
        all.extend_from_slice(&SMALL);
        all.extend_from_slice(args);
        pelage(&all, &dir)
    };
    assert_refused(
        &run(&["--groom-density", "missing.png"]),
        "missing.png: no such file (groom.density map)",
        "a missing map",
    );
    assert_refused(
        &run(&["--groom-curl", "text.png"]),
        "text.png: groom.curl map: cannot read the style map: The image format could not be determined",
        "a non-image",
    );
    assert_refused(&run(&["--groom-tip-color", "tip16.png"]), "save it as 8-bit", "a 16-bit tip colour");
    assert_refused(&run(&["--tip-blend", "2"]), "tip-blend", "a tip blend out of range");
    assert!(!dir.join("x.png").exists(), "nothing is written for a refused groom");
}

#[test]
fn an_oversized_map_is_resampled_and_said() {
    let dir = scratch("groom-big");
    grey_png(&dir.join("wide.png"), 4100, 2, |x| (x % 256) as u8);
    grey_png(&dir.join("small.png"), 8, 8, |_| 200);
    let mut args =
        vec!["render", "-o", "x.png", "--groom-length", "wide.png", "--groom-density", "small.png"];
    args.extend_from_slice(&SMALL);
    let out = ok(pelage(&args, &dir));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("wide.png: 4100×2 is over 4096 a side; resampled to 4096×2"), "{stderr}");
    assert!(stderr.contains("small.png: 8×8 resampled to 4096×2"), "{stderr}");
}
