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
        ("zero.gltf", &[], "not a regular file"),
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
