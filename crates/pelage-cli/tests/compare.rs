//! `pelage render --reference` and `pelage compare`: a picture judged against the same fur
//! sampled finely, from the command line, as the README shows it.

mod common;

use common::*;

/// The number after `label` in `pelage compare`'s output.
fn figure(stdout: &str, label: &str) -> f64 {
    let line =
        stdout.lines().find(|l| l.starts_with(label)).unwrap_or_else(|| panic!("no {label} in {stdout}"));
    line[label.len()..].split_whitespace().next().unwrap().parse().unwrap()
}

#[test]
fn a_picture_is_judged_against_its_reference() {
    let dir = scratch("compare");
    let size = ["--width", "160", "--height", "120", "--soak", "1"];
    let run = |extra: &[&str]| ok(pelage(&[&["render"][..], &size, extra].concat(), &dir));
    run(&["-o", "sampled.png"]);
    run(&["--lod", "off", "-o", "sixteen.png"]);
    let out = run(&["--reference", "--reference-layers", "256", "-o", "reference.png"]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("the reference: 160×120, 256 shells, 2× supersampled"), "{said}");
    let judge = |test: &str| {
        let out = ok(pelage(&["compare", test, "reference.png"], &dir));
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        (figure(&text, "FLIP"), figure(&text, "structure"))
    };
    let (sampled, sixteen) = (judge("sampled.png"), judge("sixteen.png"));
    eprintln!("against the reference: sampled {sampled:?}, 16 shells {sixteen:?}");
    assert!(sampled.0 < sixteen.0, "the sampler is closer than 16 shells: {sampled:?} vs {sixteen:?}");
    assert_eq!(judge("reference.png"), (0.0, 1.0), "the reference against itself");
    // The heat map: as big as the pictures, dark where they agree.
    ok(pelage(&["compare", "sixteen.png", "reference.png", "--heatmap", "where.png"], &dir));
    let map = image::open(dir.join("where.png")).unwrap().to_rgb8();
    assert_eq!(map.dimensions(), (160, 120));
    let corner = map.get_pixel(2, 2).0;
    assert!(corner.iter().all(|&c| c < 40), "the background agrees: {corner:?}");
}

#[test]
fn pictures_that_cannot_be_compared_are_refused_in_one_line() {
    let dir = scratch("compare-bad");
    ok(pelage(&["render", "--width", "64", "--height", "48", "-o", "small.png"], &dir));
    ok(pelage(&["render", "--width", "80", "--height", "48", "-o", "wide.png"], &dir));
    assert_refused(
        &pelage(&["compare", "small.png", "wide.png"], &dir),
        "differ in size: 64×48 against 80×48",
        "sizes",
    );
    assert_refused(
        &pelage(&["compare", "small.png", "missing.png"], &dir),
        "missing.png: cannot read",
        "a missing file",
    );
    std::fs::write(dir.join("text.png"), "not a picture").unwrap();
    assert_refused(
        &pelage(&["compare", "text.png", "small.png"], &dir),
        "text.png: cannot decode",
        "not a picture",
    );
    assert_refused(
        &pelage(&["compare", "small.png", "small.png", "--heatmap", "map.jpg"], &dir),
        "must be a .png file",
        "a heat map that is not a PNG",
    );
    let big = pelage(&["render", "--width", "8000", "--height", "48", "--reference", "-o", "r.png"], &dir);
    assert_refused(&big, "lower output.width/height to 4096", "a reference past the largest picture");
}
