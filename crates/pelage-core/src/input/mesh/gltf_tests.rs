use base64::Engine as _;

use crate::input::mesh::{MaterialTexture, Mesh};

fn b64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// A unit quad with UVs, drawn by two nodes (one moved 5 along x), with a 2×2 PNG base colour.
fn quad_gltf(buffer_uri: Option<&str>, index_count: u32, image: &[u8]) -> String {
    let mut data = Vec::new();
    for p in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]] {
        p.iter().for_each(|c| data.extend(c.to_le_bytes()));
    }
    for t in [[0.0f32, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]] {
        t.iter().for_each(|c| data.extend(c.to_le_bytes()));
    }
    for i in [0u16, 1, 2, 0, 2, 3] {
        data.extend(i.to_le_bytes());
    }
    let uri =
        buffer_uri.map_or(format!("data:application/octet-stream;base64,{}", b64(&data)), str::to_string);
    format!(
        r#"{{
  "asset": {{"version": "2.0"}},
  "scene": 0,
  "scenes": [{{"nodes": [0, 1]}}],
  "nodes": [{{"mesh": 0}}, {{"mesh": 0, "translation": [5, 0, 0]}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 1}}, "indices": 2, "material": 0}}]}}],
  "materials": [{{"pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0}}}}}}],
  "textures": [{{"source": 0}}],
  "images": [{{"uri": "data:image/png;base64,{image}"}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}},
    {{"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"}},
    {{"bufferView": 2, "componentType": 5123, "count": {index_count}, "type": "SCALAR"}}
  ],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": 48}},
    {{"buffer": 0, "byteOffset": 48, "byteLength": 32}},
    {{"buffer": 0, "byteOffset": 80, "byteLength": 12}}
  ],
  "buffers": [{{"byteLength": 92, "uri": "{uri}"}}]
}}"#,
        image = b64(image),
    )
}

fn png_2x2() -> Vec<u8> {
    let mut out = Vec::new();
    let pixels = [255u8, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut out),
        &pixels,
        2,
        2,
        image::ExtendedColorType::Rgba8,
    )
    .unwrap();
    out
}

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("pelage-gltf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn two_nodes_with_transforms_and_a_texture() {
    let path = write("quad.gltf", &quad_gltf(None, 6, &png_2x2()));
    let mesh = Mesh::load(&path).unwrap();
    assert_eq!(mesh.triangle_count(), 4, "one quad per node");
    let b = mesh.bounds();
    assert_eq!((b.min.x, b.max.x), (0.0, 6.0), "the second node is moved 5 along x");
    let Some(MaterialTexture::Image(texture)) = &mesh.material_texture else {
        panic!("no base colour texture")
    };
    assert_eq!((texture.width, texture.height), (2, 2));
    assert_eq!(&texture.rgba[..4], &[255, 0, 0, 255]);
    assert!(mesh.uvs.iter().any(|uv| *uv == glam::Vec2::new(1.0, 0.0)), "glTF UVs are texture rows already");
}

#[test]
fn broken_gltf_files_are_clear_errors() {
    let cases = [
        ("missing.gltf", quad_gltf(Some("missing.bin"), 6, &png_2x2()), "missing.bin"),
        ("range.gltf", quad_gltf(None, 60, &png_2x2()), "reads past buffer view"),
        ("notimage.gltf", quad_gltf(None, 6, b"this is no png"), "cannot read the texture image 0"),
        ("garbage.gltf", "{ not json".to_string(), "glTF"),
    ];
    for (name, text, expected) in cases {
        let message = Mesh::load(&write(name, &text)).unwrap_err().to_string();
        assert!(message.contains(name) && message.contains(expected), "{name}: {message}");
    }
}

#[test]
fn a_primitive_without_uvs_is_unwrapped_on_load() {
    let text = quad_gltf(None, 6, &png_2x2()).replace(r#", "TEXCOORD_0": 1"#, "");
    let mesh = Mesh::load(&write("bare.gltf", &text)).unwrap();
    let report = mesh.unwrap_report.expect("unwrapped");
    assert_eq!(mesh.triangle_count(), 4);
    assert_eq!(report.overlapping_texels, 0);
    assert!(mesh.uvs.iter().all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y)));
    assert!(mesh.material_texture.is_none(), "a texture cannot be placed without the file's UVs");
    assert!(mesh.notes.iter().any(|n| n.contains("no UVs")), "{:?}", mesh.notes);
}

/// Each crash class fuzzing found in the glTF crates (panics, aborts, stack overflows) is now an
/// error that names the problem.
#[test]
fn hostile_gltf_files_are_errors_not_crashes() {
    let base = quad_gltf(None, 6, &png_2x2());
    let deep_chain = {
        let n = 20_000;
        let chain: Vec<String> = (1..n).map(|i| format!("{{\"children\": [{}]}}", i + 1)).collect();
        format!("{{\"mesh\": 0, \"children\": [1]}}, {}, {{}}", chain[..n - 2].join(", "))
    };
    let cases: Vec<(&str, String, &str)> = vec![
        ("attr.gltf", base.replace("\"POSITION\": 0", "\"POSITION\": 99"), "POSITION refers to accessor 99"),
        (
            "signed.gltf",
            base.replace("\"componentType\": 5123", "\"componentType\": 5122"),
            "not allowed for indices",
        ),
        (
            "uv32.gltf",
            base.replace(
                "\"componentType\": 5126, \"count\": 4, \"type\": \"VEC2\"",
                "\"componentType\": 5125, \"count\": 4, \"type\": \"VEC2\"",
            ),
            "not allowed for TEXCOORD",
        ),
        (
            "uv8.gltf",
            base.replace(
                "\"componentType\": 5126, \"count\": 4, \"type\": \"VEC2\"",
                "\"componentType\": 5120, \"count\": 4, \"type\": \"VEC2\"",
            ),
            "not allowed for TEXCOORD",
        ),
        (
            "stride.gltf",
            base.replace(
                "\"byteOffset\": 0, \"byteLength\": 48}",
                "\"byteOffset\": 0, \"byteLength\": 48, \"byteStride\": 4}",
            ),
            "byteStride 4",
        ),
        (
            "count0.gltf",
            base.replace("\"count\": 4, \"type\": \"VEC3\"", "\"count\": 0, \"type\": \"VEC3\""),
            "count is 0",
        ),
        (
            "self.gltf",
            base.replace(
                "[{\"mesh\": 0}, {\"mesh\": 0, \"translation\": [5, 0, 0]}]",
                "[{\"mesh\": 0, \"children\": [0]}, {\"mesh\": 0}]",
            ),
            "its own child",
        ),
        (
            "cycle.gltf",
            base.replace(
                "[{\"mesh\": 0}, {\"mesh\": 0, \"translation\": [5, 0, 0]}]",
                "[{\"mesh\": 0, \"children\": [1]}, {\"children\": [0]}]",
            ),
            "a cycle",
        ),
        (
            "deep.gltf",
            base.replace("\"scenes\": [{\"nodes\": [0, 1]}]", "\"scenes\": [{\"nodes\": [0]}]").replace(
                "[{\"mesh\": 0}, {\"mesh\": 0, \"translation\": [5, 0, 0]}]",
                &format!("[{deep_chain}]"),
            ),
            "deeper than 4096",
        ),
    ];
    for (name, text, expected) in cases {
        assert_ne!(text, base, "{name}: the case must change the file");
        let message = Mesh::load(&write(name, &text)).unwrap_err().to_string();
        assert!(message.contains(name) && message.contains(expected), "{name}: {message}");
    }
}

/// The checks above refuse nothing the shared, valid glTF assets use (morph target deltas, skins).
#[test]
fn the_shared_gltf_assets_still_load() {
    crate::needs_shared_models!("gltf/AnimatedMorphCube.gltf", "gltf/simple_skin.gltf", "wuson_skinned.glb");
    for name in ["gltf/AnimatedMorphCube.gltf", "gltf/simple_skin.gltf", "wuson_skinned.glb"] {
        let mesh =
            Mesh::load(&crate::input::test_models::shared(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(mesh.triangle_count() > 0, "{name}");
    }
}

#[test]
fn an_accessor_asking_for_gigabytes_is_refused_before_it_is_read() {
    // A sparse POSITION accessor without a buffer view, two thousand million elements: the glTF
    // crate would zero-fill 24 GB for it (a 2 KB file asked it to).
    let quad = quad_gltf(None, 6, &png_2x2());
    let huge = quad.replacen(
        r#"{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}"#,
        r#"{"componentType": 5126, "count": 2000000000, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0],
            "sparse": {"count": 1, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 0}}}"#,
        1,
    );
    assert_ne!(huge, quad, "the accessor was replaced");
    let start = std::time::Instant::now();
    let message = Mesh::load(&write("sparse-huge.gltf", &huge)).unwrap_err().to_string();
    assert!(message.contains("count 2000000000 is more than an accessor may hold"), "{message}");
    assert!(start.elapsed().as_secs_f32() < 1.0, "refused at once");
}

#[test]
fn counts_past_a_budget_are_refused_from_the_json() {
    let quad = quad_gltf(None, 6, &png_2x2());
    let primitive = r#""indices": 2, "material": 0}"#;
    // 300 morph targets on the quad: more than a mesh may hold.
    let targets = vec![r#"{"POSITION": 0}"#; 300].join(",");
    let morphing =
        quad.replacen(primitive, &format!(r#""indices": 2, "material": 0, "targets": [{targets}]}}"#), 1);
    assert_ne!(morphing, quad);
    let message = Mesh::load(&write("many-targets.gltf", &morphing)).unwrap_err().to_string();
    assert!(message.contains("more than 256 morph targets in one mesh (at least 300)"), "{message}");
    // 70 000 joints, every one node 0.
    let joints = vec!["0"; 70_000].join(",");
    let skinned = quad.replacen(
        r#""nodes": [{"mesh": 0}"#,
        &format!(r#""skins": [{{"joints": [{joints}]}}], "nodes": [{{"mesh": 0}}"#),
        1,
    );
    assert_ne!(skinned, quad);
    let message = Mesh::load(&write("many-joints.gltf", &skinned)).unwrap_err().to_string();
    assert!(message.contains("more than 65536 joints (at least 70000)"), "{message}");
}
