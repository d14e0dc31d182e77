//! The fur's own parameterization (`unwrap.fur_uvs`): a file's UVs that stretch do not stretch its
//! strands. The test sheet is the paper's furry square whose right half has its UVs squashed 4×
//! along V, cut from the left half by a UV seam, as an artist's map packs a part it cares little
//! about; seen from above with only the fur lit.

mod common;

use common::*;
use pelage::core::input::mesh::{write_obj, FurUvs, RawMesh};
use pelage::glam::{Vec2, Vec3};
use pelage::{Config, FurAssets, Mesh, RenderedImage};

/// The 2 × 2 sheet of `n` × `n` quads facing +Y, u = x, v = −z; right of x = 0 its own UV corners,
/// with v squashed 4×.
fn squashed_sheet(n: u32) -> RawMesh {
    let mut raw = RawMesh::default();
    let uv = |x: f32, z: f32, squashed: bool| {
        let t = Vec2::new((x + 1.0) / 2.0, (1.0 - z) / 2.0);
        if squashed {
            Vec2::new(t.x, t.y / 4.0 + 0.6)
        } else {
            t
        }
    };
    let at = |i: u32| i as f32 / n as f32 * 2.0 - 1.0;
    for j in 0..=n {
        for i in 0..=n {
            raw.positions.push(Vec3::new(at(i), 0.0, at(j)));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let corners = [(i, j), (i + 1, j + 1), (i + 1, j), (i, j), (i, j + 1), (i + 1, j + 1)];
            let squashed = i >= n / 2;
            for (ci, cj) in corners {
                raw.position_indices.push(cj * (n + 1) + ci);
                raw.uvs.push(uv(at(ci), at(cj), squashed));
                raw.uv_indices.push(raw.uvs.len() as u32 - 1);
            }
        }
    }
    raw
}

/// The sheet loaded as a file is, with the fur on `fur_uvs`, rendered from above.
fn render_sheet(fur_uvs: FurUvs, name: &str) -> RenderedImage {
    let ctx = gpu().expect("checked by the caller");
    let mut config = fur_only(&Config::default());
    (config.output.width, config.output.height) = (256, 256);
    // One tile across the sheet: strands about 2.5 pixels wide, 10 long where squashed. Short fur
    // from far off, so perspective leans the strands little.
    config.fur.length = Some(0.03);
    config.fur.tiling = 1.0;
    config.fur.layers = 12;
    config.dynamics.enabled = false;
    (config.camera.pitch, config.camera.yaw, config.camera.distance) = (89.0, Some(0.0), Some(8.0));
    config.camera.fov = 20.0;
    config.unwrap.fur_uvs = fur_uvs;
    let obj = write_obj(&squashed_sheet(16), "the squashed sheet");
    let mesh = Mesh::from_bytes("sheet.obj", obj.as_bytes(), &config.unwrap, &|_| {}).unwrap();
    let assets = FurAssets::prepare(mesh, &config).unwrap();
    let image = pelage::render_image(ctx, &assets, &config).unwrap();
    write_picture("pelage-fur-uvs", name, &image);
    image
}

/// Luminance, and its fine detail: what a 7 × 7 box blur takes away.
fn fine_detail(image: &RenderedImage) -> (usize, usize, Vec<f64>) {
    let (w, h) = (image.width as usize, image.height as usize);
    let l: Vec<f64> = image
        .rgba
        .chunks(4)
        .map(|p| 0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64)
        .collect();
    let mut detail = vec![0.0; w * h];
    for y in 3..h - 3 {
        for x in 3..w - 3 {
            let mut sum = 0.0;
            for dy in 0..7 {
                sum += l[(y + dy - 3) * w + x - 3..(y + dy - 3) * w + x + 4].iter().sum::<f64>();
            }
            detail[y * w + x] = l[y * w + x] - sum / 49.0;
        }
    }
    (w, h, detail)
}

/// How the fine detail over columns `xs` and rows `ys` is drawn out: √(Σgx² / Σgy²) of its
/// gradient, 1 for round strand ends seen from above, above 1 for streaks along the rows' axis
/// (image y), below for streaks across.
fn elongation(
    detail: &(usize, usize, Vec<f64>),
    xs: std::ops::Range<usize>,
    ys: std::ops::Range<usize>,
) -> f64 {
    let (w, _, d) = detail;
    let (mut xx, mut yy) = (0.0, 0.0);
    for y in ys {
        for x in xs.clone() {
            xx += ((d[y * w + x + 1] - d[y * w + x - 1]) * 0.5).powi(2);
            yy += ((d[(y + 1) * w + x] - d[(y - 1) * w + x]) * 0.5).powi(2);
        }
    }
    (xx / yy).sqrt()
}

/// Mean squared fine detail over columns `xs`, rows `ys`.
fn energy(detail: &(usize, usize, Vec<f64>), xs: std::ops::Range<usize>, ys: std::ops::Range<usize>) -> f64 {
    let (w, _, d) = detail;
    let count = (xs.len() * ys.len()) as f64;
    ys.flat_map(|y| xs.clone().map(move |x| d[y * w + x].powi(2))).sum::<f64>() / count
}

/// (How much more one half's strands are drawn out than the other's, either way; the seam's
/// fine-detail energy over its neighbours'.) The sheet spans about columns 37..219 and rows
/// 37..219; the seam is at column 128.
fn streaks_and_seam(image: &RenderedImage) -> (f64, f64) {
    let detail = fine_detail(image);
    let rows = 48..208;
    let ratio = elongation(&detail, 140..208, rows.clone()) / elongation(&detail, 48..116, rows.clone());
    let seam = energy(&detail, 126..131, rows.clone());
    let beside = (energy(&detail, 112..117, rows.clone()) + energy(&detail, 140..145, rows)) * 0.5;
    (ratio.max(1.0 / ratio), seam / beside)
}

#[test]
fn squashed_uvs_do_not_stretch_the_strands_nor_draw_their_seam() {
    if gpu().is_none() {
        return;
    }
    let file = streaks_and_seam(&render_sheet(FurUvs::File, "file"));
    let mut own_image = render_sheet(FurUvs::Auto, "auto");
    let own = streaks_and_seam(&own_image);
    eprintln!(
        "on the file's UVs: streaks {:.2}x, seam {:.2}x; on the fur's own: {:.2}x, {:.2}x",
        file.0, file.1, own.0, own.1
    );
    // The measures see the faults: on the file's UVs the squashed half's strands are drawn out
    // across the even half's, and a line of strand-bright pixels down the seam is a seam.
    assert!(file.0 > 1.25, "the test sheet shows no streaks to mend: {file:?}");
    for y in 0..own_image.height as usize {
        for x in 127..129 {
            let p = (y * own_image.width as usize + x) * 4;
            own_image.rgba[p..p + 3].iter_mut().for_each(|c| *c = c.saturating_add(90));
        }
    }
    let lined = streaks_and_seam(&own_image).1;
    assert!(lined > 1.5, "a drawn seam line measures only {lined:.2}x");
    assert!(own.0 < 1.25, "one half's strands are drawn out {:.2}x the other's", own.0);
    assert!(own.1 < 1.5, "the seam's fine detail is {:.2}x its neighbours'", own.1);
}

/// How much the fine detail over `xs` × `ys` runs in horizontal streaks: √(Σgy² / Σgx²), the
/// inverse of `elongation` (wood grain along a body seen from the side is above 1).
fn grain(image: &RenderedImage, xs: std::ops::Range<usize>, ys: std::ops::Range<usize>) -> f64 {
    1.0 / elongation(&fine_detail(image), xs, ys)
}

/// Wuson walking, seen from the side as `pelage render … --clip Wuson_Walk --time 1 --yaw 90
/// --pitch 5` shows it, with the fur on `fur_uvs`.
fn render_wuson(fur_uvs: FurUvs, name: &str) -> RenderedImage {
    let ctx = gpu().expect("checked by the caller");
    let mut config = Config::default();
    (config.output.width, config.output.height) = (800, 600);
    config.animation.clip = Some("Wuson_Walk".into());
    (config.camera.yaw, config.camera.pitch) = (Some(90.0), 5.0);
    config.unwrap.fur_uvs = fur_uvs;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models/wuson_skinned.glb");
    let mesh = Mesh::load_with(&path, &config.unwrap, Default::default(), &|_| {}).unwrap();
    let assets = FurAssets::prepare(mesh, &config).unwrap();
    let mut simulation = pelage::core::fur::dynamics::FurSimulation::new(&assets, &config).unwrap();
    let image =
        pelage::render_still_at(ctx, &assets, &config, &mut simulation, 1.0, pelage::StillFrames::One)
            .unwrap();
    write_picture("pelage-fur-uvs", name, &image);
    image
}

#[test]
fn wuson_on_its_own_uvs_shows_no_wood_grain() {
    if gpu().is_none() {
        return;
    }
    // The flank, seen face on (at 400×300 the strands are too fine to tell: 1.22 against 0.95).
    // The default torus' front measures 0.90.
    let (xs, ys) = (260..560, 150..290);
    let file = grain(&render_wuson(FurUvs::File, "wuson-file"), xs.clone(), ys.clone());
    let own = grain(&render_wuson(FurUvs::Auto, "wuson-auto"), xs, ys);
    eprintln!("Wuson's flank: grain {file:.2} on the file's UVs, {own:.2} on the fur's own");
    assert!(file > 1.2, "the file's UVs show no grain to mend: {file:.2}");
    assert!(own < 1.1, "Wuson's flank runs in streaks: grain {own:.2}");
}

#[test]
fn style_maps_on_the_fur_s_own_uvs_say_so() {
    let obj = write_obj(&squashed_sheet(4), "the squashed sheet");
    let mut config = Config::default();
    config.fur.texture.size = 16;
    *config.groom.path_mut(pelage::core::fur::groom::MapKind::Length) = Some("length.png".into());
    let mut note = |fur_uvs| {
        config.unwrap.fur_uvs = fur_uvs;
        let mesh = Mesh::from_bytes("sheet.obj", obj.as_bytes(), &config.unwrap, &|_| {}).unwrap();
        assert_eq!(mesh.own_fur_uvs, fur_uvs == FurUvs::Auto);
        let notes = mesh.notes.join("\n");
        let mut plain = config.clone();
        plain.groom = Default::default();
        let assets = FurAssets::prepare(mesh, &plain).unwrap();
        (notes, assets.style_map_note(&config))
    };
    let (loaded, maps) = note(FurUvs::Auto);
    assert!(
        loaded.contains("the fur grows on Pelage's own UVs") && loaded.contains("unwrap.fur_uvs = \"file\""),
        "{loaded}"
    );
    assert!(maps.is_some_and(|m| m.contains("--fur-uvs file")));
    let (loaded, maps) = note(FurUvs::File);
    assert!(!loaded.contains("own UVs") && maps.is_none(), "{loaded}");
}

/// Per triangle of `mesh`, its chart, numbered from 0: triangles that share a vertex (a position
/// with one fur UV and one colour UV) are one chart, so the file's own UV seams cut charts too.
fn charts(mesh: &Mesh) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..mesh.positions.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for t in mesh.indices.chunks_exact(3) {
        for &v in &t[1..] {
            let (a, b) = (root(&mut parent, t[0] as usize), root(&mut parent, v as usize));
            parent[a] = b;
        }
    }
    let roots: Vec<usize> = mesh.indices.chunks_exact(3).map(|t| root(&mut parent, t[0] as usize)).collect();
    let mut rank = std::collections::HashMap::new();
    roots
        .iter()
        .map(|r| {
            let next = rank.len();
            *rank.entry(*r).or_insert(next)
        })
        .collect()
}

#[test]
fn pelage_s_chart_borders_draw_no_line() {
    let Some(ctx) = gpu() else { return };
    let mut config = Config::default();
    // Wuson's 130 charts, from its default camera; without shadows, whose vertex-rate lookups
    // draw triangle edges of their own.
    (config.output.width, config.output.height, config.shadows.enabled) = (400, 300, false);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models/wuson_skinned.glb");
    let mesh = Mesh::load_with(&path, &config.unwrap, Default::default(), &|_| {}).unwrap();
    let chart = charts(&mesh);
    let count = chart.iter().collect::<std::collections::HashSet<_>>().len();
    assert!(count > 1, "the unwrap made one chart");
    let mut assets = FurAssets::prepare(mesh, &config).unwrap();
    let image = pelage::render_image(ctx, &assets, &config).unwrap();
    write_picture("pelage-fur-uvs", "wuson-charts", &image);
    // The same view with every chart its own hue (no coat, no highlight): where the hue changes
    // between neighbouring pixels, a chart border.
    let hues = [[255, 40, 40], [40, 255, 40], [40, 40, 255], [255, 255, 40], [40, 255, 255], [255, 40, 255]];
    let size = 512u32;
    let mut rgba = vec![0u8; (size * size * 4) as usize];
    for (t, tri) in assets.mesh.indices.chunks_exact(3).enumerate() {
        let uv = [0, 1, 2].map(|k| assets.mesh.uvs[tri[k] as usize]);
        let hue = hues[chart[t] % hues.len()];
        pelage::core::input::raster::for_each_texel(uv, size, |x, y| {
            let i = ((y * size + x) * 4) as usize;
            rgba[i..i + 4].copy_from_slice(&[hue[0], hue[1], hue[2], 255]);
        });
    }
    assets.color_texture =
        pelage::core::input::color_texture::ColorTexture { width: size, height: size, rgba };
    let mut flat = config.clone();
    flat.shading.specular_strength = 0.0;
    let ids = pelage::render_image(ctx, &assets, &flat).unwrap();
    write_picture("pelage-fur-uvs", "wuson-chart-ids", &ids);
    let (w, h) = (image.width as usize, image.height as usize);
    let strongest = |p: usize| {
        let c = &ids.rgba[p * 4..p * 4 + 3];
        (0..3).max_by_key(|&k| c[k]).unwrap() + 3 * usize::from(c[0].min(c[1]).min(c[2]) > 120)
    };
    let lit = |p: usize| ids.rgba[p * 4..p * 4 + 3].iter().map(|&c| c as u32).sum::<u32>() > 120;
    let border: Vec<bool> = (0..w * h)
        .map(|p| {
            let (x, y) = (p % w, p / w);
            x + 1 < w
                && y + 1 < h
                && lit(p)
                && lit(p + 1)
                && lit(p + w)
                && (strongest(p) != strongest(p + 1) || strongest(p) != strongest(p + w))
        })
        .collect();
    // Near a border: within 6 pixels of one but not on it.
    let near: Vec<bool> = (0..w * h)
        .map(|p| {
            let (x, y) = (p % w, p / w);
            !border[p]
                && lit(p)
                && (y.saturating_sub(6)..(y + 7).min(h))
                    .any(|yy| (x.saturating_sub(6)..(x + 7).min(w)).any(|xx| border[yy * w + xx]))
        })
        .collect();
    let energy_where = |image: &RenderedImage, mask: &[bool]| {
        let detail = fine_detail(image);
        let (sum, n) = mask
            .iter()
            .enumerate()
            .filter(|(p, &m)| m && p % w >= 3 && p % w + 3 < w && p / w >= 3 && p / w + 3 < h)
            .fold((0.0, 0usize), |(s, n), (p, _)| (s + detail.2[p].powi(2), n + 1));
        (sum / n.max(1) as f64, n)
    };
    let ((on, on_n), (beside, beside_n)) = (energy_where(&image, &border), energy_where(&image, &near));
    eprintln!(
        "{count} charts: fine detail on their borders {:.2}x beside them ({on_n} and {beside_n} pixels)",
        on / beside
    );
    assert!(on_n > 200, "too few border pixels to judge: {on_n}");
    assert!(
        on / beside < 1.5,
        "Pelage's chart borders draw a line: {:.2}x the detail beside them",
        on / beside
    );
    // The measure sees a line: the border pixels a little brighter measure above 1.5.
    let mut lined = image;
    for (p, _) in border.iter().enumerate().filter(|(_, &b)| b) {
        lined.rgba[p * 4..p * 4 + 3].iter_mut().for_each(|c| *c = c.saturating_add(40));
    }
    let (drawn, _) = energy_where(&lined, &border);
    assert!(drawn / beside > 1.5, "a drawn line measures only {:.2}x", drawn / beside);
}
