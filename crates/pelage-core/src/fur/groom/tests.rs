use glam::{Vec2, Vec3};

use super::*;
use crate::fur::dynamics::{DynamicsConfig, Forcing, StrandSystem};
use crate::input::color_texture::ColorTexture;
use crate::input::mesh::{Mesh, RawMesh};

/// A 2 × 2 sheet on y = 0 facing +y, `n` × `n` quads, u = (x + 1)/2 and v = (z + 1)/2: its
/// tangent runs along +x.
pub(crate) fn sheet(n: u32) -> Mesh {
    let mut raw = RawMesh::default();
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            raw.positions.push(Vec3::new(2.0 * u - 1.0, 0.0, 2.0 * v - 1.0));
            raw.uvs.push(Vec2::new(u, v));
        }
    }
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            for corner in [at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)]
            {
                raw.position_indices.push(corner);
            }
        }
    }
    raw.uv_indices = raw.position_indices.clone();
    Mesh::from_raw(raw).unwrap()
}

fn png(width: u32, height: u32, colour: image::ExtendedColorType, samples: &[u8]) -> Vec<u8> {
    use image::ImageEncoder as _;
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out).write_image(samples, width, height, colour).unwrap();
    out
}

fn groom_with(kind: MapKind, map: StyleMap) -> Groom {
    let mut groom = Groom::default();
    groom.replace(kind, Some(map));
    groom
}

#[test]
fn no_maps_and_neutral_maps_change_nothing() {
    let mesh = sheet(4);
    let empty = Groom::default();
    assert!(empty.vertex_values(&mesh).iter().all(|v| *v == [1.0, 0.0, 0.0, 1.0]));
    assert!(empty.face_leans(&mesh).is_empty() && empty.fragment_texels().is_none());
    // A white length map and an upright comb are exactly neutral, not nearly.
    let mut groom = groom_with(MapKind::Length, StyleMap::neutral(MapKind::Length, 7, 5));
    groom.replace(MapKind::Direction, Some(StyleMap::neutral(MapKind::Direction, 3, 3)));
    assert_eq!(groom.vertex_values(&mesh), empty.vertex_values(&mesh));
    assert!(groom.face_leans(&mesh).iter().all(|&l| l == Vec2::ZERO));
    let (w, h, texels) = groom.fragment_texels().unwrap();
    assert_eq!((w, h), (7, 5));
    assert!(texels.iter().all(|t| *t == [1.0; 4]));
}

#[test]
fn maps_decode_in_their_units_and_round_trip() {
    // 8-bit direction: 128 is no comb exactly, 255 and 0 the extremes.
    let bytes = png(3, 1, image::ExtendedColorType::Rgb8, &[128, 128, 0, 255, 0, 0, 0, 255, 0]);
    let map = StyleMap::decode(MapKind::Direction, &bytes).unwrap();
    assert_eq!(map.values, vec![0.0, 0.0, 1.0, -1.0, -1.0, 1.0]);
    // 16-bit grey keeps its precision, and what `encode` writes reads back within 1/65535.
    let sixteen: Vec<u8> = [0u16, 1, 40000, 65535].iter().flat_map(|v| v.to_ne_bytes()).collect();
    let length =
        StyleMap::decode(MapKind::Length, &png(4, 1, image::ExtendedColorType::L16, &sixteen)).unwrap();
    assert_eq!(length.values[1], 1.0 / 65535.0);
    for (kind, map) in [(MapKind::Length, length), (MapKind::Direction, map)] {
        let back = StyleMap::decode(kind, &map.encode(kind).unwrap()).unwrap();
        let worst = back.values.iter().zip(&map.values).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max);
        assert!(worst <= 1.0 / 65535.0, "{kind:?} drifted by {worst}");
    }
}

#[test]
fn bad_maps_are_refused_with_the_reason() {
    let not_image = StyleMap::decode(MapKind::Length, b"not a png").unwrap_err();
    assert!(not_image.contains("cannot read the style map"), "{not_image}");
    // A 1.5 MB 16-bit map of 16384 × 16000 once asked for 2 GB: refused from its header now.
    let huge = StyleMap::decode(MapKind::Length, &crate::input::picture::png_without_pixels(16384, 16000))
        .unwrap_err();
    assert!(huge.contains("16384×16000, more than a picture may be"), "{huge}");
    let sixteen: Vec<u8> = [1u16; 6].iter().flat_map(|v| v.to_ne_bytes()).collect();
    let tip = StyleMap::decode(MapKind::TipColor, &png(2, 1, image::ExtendedColorType::Rgb16, &sixteen));
    assert!(tip.unwrap_err().contains("8-bit"), "a 16-bit tip colour is refused");
    let missing =
        Groom::load(&GroomConfig { curl: Some("/nonexistent/curl.png".into()), ..Default::default() })
            .unwrap_err()
            .to_string();
    assert!(missing.contains("/nonexistent/curl.png") && missing.contains("no such file"), "{missing}");
}

#[test]
fn fragment_maps_of_other_sizes_are_resampled_and_said() {
    let folder = std::env::temp_dir().join(format!("pelage-groom-sizes-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let (length, density) = (folder.join("length.png"), folder.join("density.png"));
    std::fs::write(&length, png(8, 8, image::ExtendedColorType::L8, &[255; 64])).unwrap();
    std::fs::write(&density, png(2, 2, image::ExtendedColorType::L8, &[0, 255, 255, 0])).unwrap();
    let config = GroomConfig { length: Some(length), density: Some(density), ..Default::default() };
    let groom = Groom::load(&config).unwrap();
    std::fs::remove_dir_all(&folder).unwrap();
    let map = groom.map(MapKind::Density).unwrap();
    assert_eq!((map.width, map.height), (8, 8));
    assert!(
        groom.notes.iter().any(|n| n.contains("density.png") && n.contains("2×2 resampled to 8×8")),
        "{:?}",
        groom.notes
    );
    // Bilinear between texel centres (wrapping): near the dark texel dark, near the light one light.
    assert!(map.texel(2, 2)[0] < 0.3 && map.texel(5, 2)[0] > 0.7, "{:?}", map.values);
}

#[test]
fn a_comb_along_u_leans_the_rest_direction_and_the_strands_along_u() {
    let mesh = sheet(6);
    let mut comb = StyleMap::neutral(MapKind::Direction, 4, 4);
    comb.values.chunks_exact_mut(2).for_each(|c| c[0] = 0.7);
    let groom = groom_with(MapKind::Direction, comb);
    let values = groom.vertex_values(&mesh);
    assert!(values.iter().all(|v| (v[1] - 0.7).abs() < 1e-6 && v[2] == 0.0));
    let leans = groom.face_leans(&mesh);
    let config = DynamicsConfig::default();
    let mut strands = StrandSystem::combed(&mesh, 0.2, Vec3::ZERO, &config.wind, &leans);
    let forcing = Forcing { uniform: Vec3::new(0.0, -30.0, 0.0), ..Forcing::NONE };
    for _ in 0..120 {
        strands.step(&config, 1.0 / 60.0, &forcing);
    }
    for i in 0..strands.len() {
        let (n, d) = (strands.normal(i), strands.direction(i));
        assert!((d.length() - 1.0).abs() < 1e-5 && d.x > 0.65 && d.dot(n) > 0.2, "rest direction {d}");
        let tip = d + strands.offset(i);
        assert!(tip.length() <= 1.0 + 1e-5, "strand {i} stretched to {}", tip.length());
        assert!(tip.dot(n) >= -1e-6, "strand {i} went into the skin");
        assert!(tip.x > 0.5, "strand {i} no longer leans along +u: {tip}");
    }
}

fn painter_on(mesh: &Mesh) -> (Painter, Groom, ColorTexture) {
    let color = ColorTexture::procedural(32, 1);
    (Painter::new(mesh, &color), Groom::default(), color)
}

#[test]
fn a_stroke_paints_near_the_surface_point_and_undo_restores_the_bytes() {
    let mesh = sheet(8);
    let (mut painter, mut groom, mut color) = painter_on(&mesh);
    let brush =
        Brush { kind: BrushKind::Shave, radius: 0.2, strength: 1.0, falloff: 0.0, ..Default::default() };
    // Bounding radius √2: the brush reaches 0.28 from (0.5, 0, 0.5), i.e. uv (0.75, 0.75).
    let changed = painter.dab(&mesh, &mut groom, &mut color, &brush, Vec3::new(0.5, 0.0, 0.5));
    assert!(changed.map(MapKind::Length) && !changed.color);
    assert!(!changed.any(&[MapKind::Density, MapKind::Direction, MapKind::Curl]), "only the length map");
    painter.end(&mut groom, &mut color);
    let length = groom.map(MapKind::Length).unwrap();
    assert_eq!(groom.sample(MapKind::Length, Vec2::new(0.75, 0.75))[0], 0.0, "shaved under the brush");
    assert_eq!(groom.sample(MapKind::Length, Vec2::new(0.25, 0.25))[0], 1.0, "untouched elsewhere");
    let painted = length.clone();
    // A second stroke tints; undo takes it back, then the shave, which removes the map it made.
    let tint = Brush { kind: BrushKind::Tint, color: [0.0, 0.0, 1.0], ..brush.clone() };
    let before = color.clone();
    let tinted = painter.dab(&mesh, &mut groom, &mut color, &tint, Vec3::new(-0.5, 0.0, -0.5));
    assert!(tinted.color && !tinted.any(&MapKind::ALL), "a tint changes the colour texture only");
    painter.end(&mut groom, &mut color);
    assert_ne!(color, before);
    assert!(painter.undo(&mut groom, &mut color));
    assert_eq!(color, before, "undo returns the colour texture to its bytes");
    assert!(painter.undo(&mut groom, &mut color));
    assert!(groom.map(MapKind::Length).is_none(), "undo removes the map the stroke created");
    assert!(!painter.undo(&mut groom, &mut color));
    assert!(painter.redo(&mut groom, &mut color));
    assert_eq!(groom.map(MapKind::Length), Some(&painted), "redo paints it again");
}

#[test]
fn combing_follows_the_stroke_and_mirror_repeats_it() {
    let mesh = sheet(8);
    let (mut painter, mut groom, mut color) = painter_on(&mesh);
    let brush = Brush {
        kind: BrushKind::Comb,
        strength: 1.0,
        falloff: 0.0,
        value: 0.8,
        mirror: Mirror::X,
        ..Default::default()
    };
    for k in 0..5 {
        painter.dab(&mesh, &mut groom, &mut color, &brush, Vec3::new(0.3 + 0.05 * k as f32, 0.0, 0.0));
    }
    painter.end(&mut groom, &mut color);
    let lean = groom.lean(Vec2::new(0.75, 0.5));
    assert!((lean - Vec2::new(0.8, 0.0)).length() < 0.02, "combed along +x: {lean}");
    // The mirrored stroke runs along −x on the other side.
    let mirrored = groom.lean(Vec2::new(0.25, 0.5));
    assert!((mirrored - Vec2::new(-0.8, 0.0)).length() < 0.02, "mirrored: {mirrored}");
    assert_eq!(groom.lean(Vec2::new(0.5, 0.05)), Vec2::ZERO, "untouched far from the stroke");
    assert_eq!(painter.undo_depth(), 1);
}

#[test]
fn undo_keeps_at_most_its_depth_of_strokes() {
    let mesh = sheet(2);
    let (mut painter, mut groom, mut color) = painter_on(&mesh);
    let brush = Brush { kind: BrushKind::Curl, value: 0.0, radius: 0.05, ..Default::default() };
    for k in 0..UNDO_DEPTH + 5 {
        let x = -0.9 + 1.8 * (k as f32 / (UNDO_DEPTH + 5) as f32);
        painter.dab(&mesh, &mut groom, &mut color, &brush, Vec3::new(x, 0.0, 0.0));
        painter.end(&mut groom, &mut color);
    }
    assert_eq!(painter.undo_depth(), UNDO_DEPTH);
    while painter.undo(&mut groom, &mut color) {}
    assert!(groom.map(MapKind::Curl).is_some(), "the oldest strokes are beyond undo");
}
