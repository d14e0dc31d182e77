//! Models and paths written to harm: files outside the model's folder, devices, endless inflation.
//! Each is refused with one line and exit 2, quickly.

mod common;

use std::time::{Duration, Instant};

use common::*;

const TRIANGLE_GLTF_HEAD: &str = r#"{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}],
"bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":""#;

fn gltf_with_buffer(uri: &str) -> String {
    format!("{TRIANGLE_GLTF_HEAD}{uri}\"}}]}}")
}

fn render(dir: &std::path::Path, mesh: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["render", mesh, "-o", "out.png", "--width", "16", "--height", "16", "--layers", "1"];
    args.extend_from_slice(extra);
    pelage(&args, dir)
}

#[test]
fn models_cannot_reach_outside_their_folder() {
    let dir = scratch("hostile-paths");
    for (name, uri) in [
        ("abs.gltf", "/etc/passwd"),
        ("climb.gltf", "../../../../etc/passwd"),
        ("scheme.gltf", "file:///etc/passwd"),
    ] {
        std::fs::write(dir.join(name), gltf_with_buffer(uri)).unwrap();
        assert_refused(&render(&dir, name, &[]), "outside the model's folder", name);
    }
    assert!(!dir.join("out.png").exists(), "no picture from refused models");
    // An OBJ's material library outside its folder: the procedural coat, and a note that says why.
    std::fs::write(
        dir.join("m.obj"),
        "mtllib ../../../../etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n",
    )
    .unwrap();
    let out = ok(render(&dir, "m.obj", &[]));
    assert!(String::from_utf8_lossy(&out.stderr).contains("outside the model's folder"));
    // Who means it can allow it: a model whose buffer sits one folder up renders.
    std::fs::create_dir_all(dir.join("model")).unwrap();
    let triangle: Vec<u8> =
        [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0].iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(dir.join("triangle.bin"), triangle).unwrap();
    std::fs::write(dir.join("model/up.gltf"), gltf_with_buffer("../triangle.bin")).unwrap();
    assert_refused(
        &render(&dir, "model/up.gltf", &[]),
        "'../triangle.bin' lies outside",
        "a buffer one folder up",
    );
    ok(render(&dir, "model/up.gltf", &["--allow-outside-paths"]));
    assert!(dir.join("out.png").exists(), "allowed, the model renders");
}

#[test]
fn devices_and_folders_are_refused_fast() {
    let dir = scratch("hostile-devices");
    std::fs::write(dir.join("zero.gltf"), gltf_with_buffer("zero")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.obj")).unwrap();
    std::fs::create_dir(dir.join("folder.png")).unwrap();
    let cases: [(&str, &[&str], &str); 3] = [
        ("zero.gltf", &[], "'zero' is a link to /dev/zero, outside the model's folder /"),
        ("zero.obj", &[], "not a regular file"),
        ("zero.gltf", &["--allow-outside-paths"], "not a regular file"),
    ];
    for (mesh, extra, expected) in cases {
        let start = Instant::now();
        assert_refused(&render(&dir, mesh, extra), expected, mesh);
        assert!(start.elapsed() < Duration::from_secs(20), "{mesh} took {:?}", start.elapsed());
    }
    let out = pelage(
        &["render", "--color-texture", "folder.png", "-o", "out.png", "--width", "16", "--height", "16"],
        &dir,
    );
    assert_refused(&out, "not a regular file", "a folder as the colour texture");
    let out = pelage(
        &["render", "--wetness-image", "missing.png", "-o", "out.png", "--width", "16", "--height", "16"],
        &dir,
    );
    assert_refused(&out, "no such file (wetness image)", "a missing wetness image");
}

#[test]
fn presets_cannot_reach_outside_their_folder() {
    let dir = scratch("hostile-presets");
    std::fs::create_dir_all(dir.join("p")).unwrap();
    std::fs::write(dir.join("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n")
        .unwrap();
    for (name, line) in [
        ("abs.toml", "[fur]\ncolor_texture = \"/etc/passwd\"\n"),
        ("climb.toml", "mesh = \"../tri.obj\"\n"),
        ("image.toml", "[wetness]\nimage = \"../../../../etc/shadow\"\n"),
    ] {
        std::fs::write(dir.join("p").join(name), line).unwrap();
        let preset = format!("p/{name}");
        let out = pelage(
            &["render", "--preset", &preset, "-o", "out.png", "--width", "16", "--height", "16"],
            &dir,
        );
        assert_refused(&out, "outside the preset's folder", name);
    }
    assert!(!dir.join("out.png").exists(), "no picture from refused presets");
    // Allowed on purpose: the mesh one folder up renders.
    let out = pelage(
        &[
            "--allow-outside-paths",
            "render",
            "--preset",
            "p/climb.toml",
            "-o",
            "out.png",
            "--width",
            "16",
            "--height",
            "16",
            "--layers",
            "1",
        ],
        &dir,
    );
    ok(out);
    assert!(dir.join("out.png").is_file());
}

/// A UV sphere of radius `scale` as OBJ text, with or without UVs.
fn sphere_obj(scale: f64, uvs: bool) -> String {
    let (around, down) = (24, 12);
    let mut text = String::new();
    for i in 0..=down {
        let theta = std::f64::consts::PI * i as f64 / down as f64;
        for j in 0..=around {
            let phi = std::f64::consts::TAU * j as f64 / around as f64;
            let (x, y, z) = (theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            text += &format!("v {:e} {:e} {:e}\n", x * scale, y * scale, z * scale);
            if uvs {
                text += &format!("vt {} {}\n", j as f64 / around as f64, i as f64 / down as f64);
            }
        }
    }
    let corner = |k: usize| if uvs { format!("{k}/{k}") } else { k.to_string() };
    for i in 1..down - 1 {
        for j in 0..around {
            let a = i * (around + 1) + j + 1;
            let (b, c, d) = (a + 1, a + around + 1, a + around + 2);
            text += &format!(
                "f {} {} {}\nf {} {} {}\n",
                corner(a),
                corner(c),
                corner(b),
                corner(b),
                corner(c),
                corner(d)
            );
        }
    }
    text
}

#[test]
fn meshes_at_extreme_scales_render_like_the_unit_mesh() {
    // Positions are centred and scaled on load, so a file in huge or tiny units gives the picture
    // its unit-sized twin gives, not one flat colour.
    let dir = scratch("hostile-scales");
    let size = ["--width", "64", "--height", "48", "--layers", "4", "--msaa", "1"];
    let mut pictures = Vec::new();
    for (name, scale) in [("unit.obj", 1.0), ("huge.obj", 1e19), ("tiny.obj", 1e-10)] {
        std::fs::write(dir.join(name), sphere_obj(scale, true)).unwrap();
        let out = pelage(&[&["render", name, "-o", &format!("{name}.png")][..], &size].concat(), &dir);
        let stderr = String::from_utf8_lossy(&ok(out).stderr).to_string();
        assert_eq!(stderr.contains("scaled by 2^"), scale != 1.0, "{name}: {stderr}");
        pictures.push(pixels(&dir.join(format!("{name}.png"))));
    }
    let colours =
        |p: &[u8]| p.chunks(4).map(|c| [c[0], c[1], c[2]]).collect::<std::collections::HashSet<_>>().len();
    for (picture, name) in pictures[1..].iter().zip(["huge", "tiny"]) {
        let difference = mean_difference(&pictures[0], picture);
        eprintln!("{name}: {} colours, {difference:.4} levels from the unit sphere", colours(picture));
        assert!(
            colours(picture) > 200 && difference < 1.0,
            "{name}: {} colours, {difference:.3} levels off",
            colours(picture)
        );
    }
    // The unwrap works at R ≈ 1 too, and the saved copy keeps the file's units.
    std::fs::write(dir.join("tiny-bare.obj"), sphere_obj(1e-10, false)).unwrap();
    ok(pelage(&["unwrap", "tiny-bare.obj", "-o", "tiny-uv.obj"], &dir));
    let saved = std::fs::read_to_string(dir.join("tiny-uv.obj")).unwrap();
    let first: f64 =
        saved.lines().find_map(|l| l.strip_prefix("v ")).unwrap().split(' ').nth(1).unwrap().parse().unwrap();
    assert!(first.abs() > 0.5e-10 && first.abs() < 2e-10, "the saved copy moved to {first}");
    assert!(saved.lines().filter(|l| l.starts_with("vt ")).count() > 100);
}
