//! `pelage unwrap` end to end: the written OBJ has UVs and the same triangles, nothing the user
//! owns is overwritten, and the largest scan unwraps within 2 GiB.

mod common;

use std::path::Path;

use common::*;

/// The `v`, `vt` and `f` line counts of an OBJ file, and whether every face corner has a UV.
fn obj_counts(path: &Path) -> (usize, usize, usize, bool) {
    let text = std::fs::read_to_string(path).unwrap();
    let count = |tag: &str| text.lines().filter(|l| l.starts_with(tag)).count();
    let faces_have_uvs = text
        .lines()
        .filter(|l| l.starts_with("f "))
        .all(|l| l.split_whitespace().skip(1).all(|c| c.split('/').nth(1).is_some_and(|t| !t.is_empty())));
    (count("v "), count("vt "), count("f "), faces_have_uvs)
}

#[test]
fn unwrap_writes_an_obj_with_uvs_and_the_same_triangles() {
    let dir = scratch("unwrap");
    let Some(input) = shared_model("cat_lowres.obj") else { return };
    let out = ok(pelage(
        &["unwrap", input.to_str().unwrap(), "--output", "cat_uv.obj", "--layout", "layout.png"],
        &dir,
    ));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("15894 triangles") && stdout.contains("charts"), "{stdout}");
    assert!(stdout.contains(" 0 overlapping texels"), "{stdout}");
    let (v, vt, f, all_uv) = obj_counts(&dir.join("cat_uv.obj"));
    assert_eq!((v, f), (7949, 15894), "vertices and triangles as in the input");
    assert!(vt >= v && all_uv, "every corner has a UV ({vt} vt lines)");
    // The layout picture shows charts and no overlaps (red).
    let layout = image::open(dir.join("layout.png")).unwrap().to_rgba8();
    let chart = layout.pixels().filter(|p| p.0 == [40, 110, 230, 255]).count();
    let red = layout.pixels().filter(|p| p.0 == [255, 40, 40, 255]).count();
    assert!(chart > layout.len() / 4 / 4 && red == 0, "{chart} chart texels, {red} overlapping");

    // Loading the written file needs no unwrap, and says nothing about one.
    let render = ok(pelage(
        &["render", "cat_uv.obj", "-o", "cat.png", "--width", "64", "--height", "64", "--layers", "4"],
        &dir,
    ));
    assert!(!String::from_utf8_lossy(&render.stderr).contains("unwrapped"));
}

#[test]
fn unwrap_never_overwrites_without_being_told() {
    let dir = scratch("unwrap-refuse");
    let input = dir.join("toy.obj");
    let Some(toy) = shared_model("stuffedtoy.obj") else { return };
    std::fs::copy(toy, &input).unwrap();
    std::fs::write(dir.join("mine.obj"), "my own file").unwrap();
    assert_refused(
        &pelage(&["unwrap", "toy.obj", "-o", "toy.obj", "--force"], &dir),
        "input mesh",
        "the input",
    );
    assert_refused(&pelage(&["unwrap", "toy.obj", "-o", "mine.obj"], &dir), "--force", "an existing file");
    assert_eq!(std::fs::read_to_string(dir.join("mine.obj")).unwrap(), "my own file");
    assert_refused(&pelage(&["unwrap", "toy.obj", "-o", "toy.png"], &dir), ".obj", "another format");
    assert_refused(
        &pelage(&["unwrap", "toy.obj", "-o", "no/such/x.obj"], &dir),
        "does not exist",
        "no folder",
    );
    assert_refused(&pelage(&["unwrap", "gone.obj", "-o", "x.obj"], &dir), "gone.obj", "a missing mesh");
    assert_refused(
        &pelage(&["unwrap", "toy.obj", "-o", "x.obj", "--padding", "500"], &dir),
        "unwrap.padding",
        "a bad padding",
    );
    ok(pelage(&["unwrap", "toy.obj", "-o", "mine.obj", "--force"], &dir));
    assert_eq!(obj_counts(&dir.join("mine.obj")).2, 13334);
    // Only the input, the output and nothing half-written.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
}

#[test]
fn the_largest_scan_unwraps_within_two_gibibytes() {
    // 365,118 triangles in 109 components with holes, non-manifold edges and zero-area faces.
    let dir = scratch("unwrap-dragon");
    let Some(input) = shared_model("dragon_365k.obj.gz") else { return };
    let out = ok(pelage(&["unwrap", input.to_str().unwrap(), "-o", "dragon.obj"], &dir));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let peak: u64 = stdout
        .lines()
        .find_map(|l| l.strip_prefix("peak memory "))
        .and_then(|l| l.split_whitespace().next()?.parse().ok())
        .unwrap_or_else(|| panic!("no peak memory line in {stdout}"));
    assert!(peak < 2048, "peak memory {peak} MiB");
    assert!(stdout.contains("365118 triangles") && stdout.contains(" 0 overlapping texels"), "{stdout}");
}

#[test]
fn meshes_with_nothing_to_chart_are_refused() {
    let dir = scratch("unwrap-nothing");
    let files: [(&str, &str, &str); 3] = [
        ("collinear.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "every triangle is degenerate"),
        ("faceless.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no triangles"),
        ("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1e30 0 0\nf 1 2 3\nf 1 2 4\n", "nothing to unwrap"),
    ];
    for (name, text, expected) in files {
        std::fs::write(dir.join(name), text).unwrap();
        let out = pelage(&["unwrap", name, "-o", "out.obj", "--force"], &dir);
        assert_refused(&out, expected, name);
        assert!(!dir.join("out.obj").exists(), "{name}: no output written");
    }
}
