//! Self-shadowing (beyond the paper) in pictures: a rim light darkens the fur facing the camera, a ridge of
//! long fur casts its shadow away from a low light, and a sheet lit at a slant shows no acne;
//! the shells' two ways of reading the map (per fragment, per vertex) agree.

mod common;

use std::path::PathBuf;

use common::*;
use pelage::core::drawing::shadow::ShadowReceivers;
use pelage::core::fur::groom::{MapKind, StyleMap};
use pelage::{Config, RenderedImage};

/// The furry square from above (u = x), still fur, lit from `light`.
fn sheet(light: [f32; 3]) -> Config {
    let mut config = Config::default();
    (config.output.width, config.output.height) = (160, 160);
    config.fur.length = Some(0.2);
    config.fur.tiling = 3.0;
    config.fur.layers = 16;
    config.dynamics.enabled = false;
    config.shading.specular_strength = 0.0;
    config.shading.background = [0.0; 3];
    config.shading.light_direction = light;
    config.camera.pitch = 89.0;
    config.camera.yaw = Some(0.0);
    config.camera.distance = Some(3.4);
    config.fur.color_texture = Some(plain_coat());
    config
}

/// A one-colour coat (the procedural one's patches would hide the shading).
fn plain_coat() -> PathBuf {
    let path = std::env::temp_dir().join(format!("pelage-shadow-coat-{}.png", std::process::id()));
    if !path.exists() {
        let rgba: Vec<u8> = (0..16 * 16).flat_map(|_| [196, 160, 112, 255]).collect();
        pelage::core::output::write_png(&path, 16, 16, &rgba).unwrap();
    }
    path
}

/// Mean brightness of each column (x) over the middle rows.
fn column_means(image: &RenderedImage) -> Vec<f64> {
    let (w, h) = (image.width as usize, image.height as usize);
    (0..w)
        .map(|x| {
            let rows = h / 4..3 * h / 4;
            let n = rows.len() as f64;
            rows.map(|y| image.rgba[(y * w + x) * 4..][..3].iter().map(|&c| c as f64).sum::<f64>() / 3.0)
                .sum::<f64>()
                / n
        })
        .collect()
}

fn band(means: &[f64], range: std::ops::Range<f32>) -> f64 {
    let n = means.len() as f32;
    let (a, b) = ((range.start * n) as usize, (range.end * n) as usize);
    means[a..b].iter().sum::<f64>() / (b - a) as f64
}

/// Per column and per row (of the middle half), the mean of `shadowed` ÷ `lit`: the shadow's
/// own factor, without the fur's detail.
fn shadow_profiles(shadowed: &RenderedImage, lit: &RenderedImage) -> (Vec<f64>, Vec<f64>) {
    let (w, h) = (shadowed.width as usize, shadowed.height as usize);
    let grey = |image: &RenderedImage, x: usize, y: usize| {
        image.rgba[(y * w + x) * 4..][..3].iter().map(|&c| c as f64).sum::<f64>() / 3.0
    };
    let ratio = |x, y| grey(shadowed, x, y) / grey(lit, x, y).max(1.0);
    let (xs, ys) = (w / 4..3 * w / 4, h / 4..3 * h / 4);
    let columns =
        xs.clone().map(|x| ys.clone().map(|y| ratio(x, y)).sum::<f64>() / ys.len() as f64).collect();
    let rows = ys.clone().map(|y| xs.clone().map(|x| ratio(x, y)).sum::<f64>() / xs.len() as f64).collect();
    (columns, rows)
}

fn std_dev(values: &[f64]) -> f64 {
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / values.len() as f64).sqrt()
}

/// A length map over u: long fur (1) in a ridge u ∈ [0.45, 0.55], short (0.3) elsewhere.
fn ridge(test: &str) -> PathBuf {
    let mut map = StyleMap::neutral(MapKind::Length, 64, 4);
    for y in 0..4 {
        for x in 0..64 {
            let u = (x as f32 + 0.5) / 64.0;
            map.texel_mut(x, y)[0] = if (0.45..0.55).contains(&u) { 1.0 } else { 0.3 };
        }
    }
    let folder = std::env::temp_dir().join(format!("pelage-shadow-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join("length.png");
    map.save(MapKind::Length, &path).unwrap();
    path
}

#[test]
fn a_rim_light_darkens_the_fur_facing_the_camera() {
    let Some(ctx) = gpu() else { return };
    let mut config = scene_config("torus_default");
    config.shading.specular_strength = 0.0;
    let back = config.camera.back();
    let mut brightness = |light: pelage::glam::Vec3, shadows: Option<ShadowReceivers>| {
        config.shading.light_direction = light.to_array();
        config.shadows.enabled = shadows.is_some();
        config.shadows.receivers = shadows.unwrap_or_default();
        mean_brightness(&render(ctx, &config))
    };
    let rim = -back + pelage::glam::Vec3::Y * 0.3;
    let (front_off, behind_off) = (brightness(back, None), brightness(rim, None));
    // Kajiya-Kay's sin(T, L) is the same for a light in front and behind: unshadowed, the two
    // pictures are as bright (measured 51.5 and 50.4). Shadowed, the light must pass through the
    // torus to reach the fur the camera sees (measured 48.2 and 34.9 per fragment, the same to
    // 0.1 per vertex).
    assert!(
        (front_off - behind_off).abs() < 0.05 * front_off,
        "unshadowed: {front_off:.2} vs {behind_off:.2}"
    );
    let mut fronts = Vec::new();
    for receivers in [ShadowReceivers::Fragment, ShadowReceivers::Vertex] {
        let (front, behind) = (brightness(back, Some(receivers)), brightness(rim, Some(receivers)));
        eprintln!("rim, {receivers:?}: front {front:.2}, behind {behind:.2}; unshadowed {front_off:.2}, {behind_off:.2}");
        assert!(behind < 0.8 * front, "{receivers:?}: rim light {behind:.2} vs front light {front:.2}");
        fronts.push(front);
    }
    // Read per vertex, the shadow is the per-fragment one smoothed over each triangle: the
    // picture's brightness stays within 3 %.
    assert!(
        (fronts[0] - fronts[1]).abs() < 0.03 * fronts[0],
        "fragment {:.2} vs vertex {:.2}",
        fronts[0],
        fronts[1]
    );
}

#[test]
fn auto_reads_the_map_where_the_adapter_reads_it_cheaply() {
    let Some(ctx) = gpu() else { return };
    let mut config = scene_config("torus_default");
    let mut picture = |receivers| {
        config.shadows.receivers = receivers;
        render(ctx, &config).rgba
    };
    let (auto, vertex, fragment) = (
        picture(ShadowReceivers::Auto),
        picture(ShadowReceivers::Vertex),
        picture(ShadowReceivers::Fragment),
    );
    let cpu = pelage::context::is_cpu_rasterizer(&ctx.device);
    assert!(auto == if cpu { vertex.clone() } else { fragment.clone() }, "auto on a CPU adapter: {cpu}");
    // The two ways draw the same shadow, one of them smoothed: different pictures, close ones
    // (measured on lavapipe: a mean difference of 0.605 levels a channel, alpha included).
    let difference = vertex.iter().zip(&fragment).map(|(&a, &b)| (a as f64 - b as f64).abs()).sum::<f64>()
        / vertex.len() as f64;
    eprintln!("receivers: vertex against fragment, mean difference {difference:.3} levels");
    assert!(difference > 0.02, "per vertex draws what per fragment does, exactly: {difference:.3}");
    assert!(difference < 3.0, "per vertex is not the per-fragment shadow smoothed: {difference:.3}");
}

#[test]
fn a_ridge_casts_its_shadow_away_from_a_low_light() {
    if gpu().is_none() {
        return;
    }
    let length = ridge("ridge");
    // The ridge is 0.8 R taller than the fur around it; a light 19° above the sheet throws its
    // shadow about 0.3 of the square's width. Each side's shading as a share of the unshadowed.
    // Read per fragment: the ridge is narrower than one of the square's quads, finer than a
    // shadow read at the vertices can draw.
    let sides = |toward_x: f32| {
        let mut config = sheet([toward_x, 0.35, 0.0]);
        config.shadows.receivers = ShadowReceivers::Fragment;
        config.groom.length = Some(length.clone());
        let on = column_means(&render_square(&config, "pelage-shadow-images", &format!("ridge_{toward_x}")));
        config.shadows.enabled = false;
        let off = column_means(&render_square(&config, "pelage-shadow-images", "ridge_off"));
        let share = |r: std::ops::Range<f32>| band(&on, r.clone()) / band(&off, r);
        (share(0.3..0.43), share(0.57..0.7))
    };
    // Light towards +x: the shadow falls on −x, the left (measured 0.82 against 0.87).
    let (left, right) = sides(1.0);
    eprintln!("ridge, light from the right: left {left:.3}, right {right:.3}");
    assert!(left < right - 0.03, "light from the right: left {left:.3}, right {right:.3}");
    let (left, right) = sides(-1.0);
    assert!(right < left - 0.03, "light from the left: left {left:.3}, right {right:.3}");
}

#[test]
fn a_sheet_lit_at_a_slant_shows_no_acne() {
    if gpu().is_none() {
        return;
    }
    for receivers in [ShadowReceivers::Fragment, ShadowReceivers::Vertex] {
        let mut lit_at_45 = sheet([1.0, 1.0, 0.0]);
        lit_at_45.shadows.receivers = receivers;
        no_acne(&lit_at_45, &format!("{receivers:?}"));
    }
}

fn no_acne(lit_at_45: &Config, name: &str) {
    let lit = render_square(lit_at_45, "pelage-shadow-images", &format!("acne_shadowed_{name}"));
    let mut off = lit_at_45.clone();
    off.shadows.enabled = false;
    let unshadowed = render_square(&off, "pelage-shadow-images", "acne_off");
    // Acne is the shadow factor flipping between texels of the map: bands across rows or columns.
    // Measured (the larger of the rows' and the columns' σ of the factor's means), per fragment
    // then per vertex: 0.0111 and 0.0099 at the defaults (256² map, one filtered tap; no banding
    // to the eye), 0.0225 and 0.0206 with no bias and a 64-texel map — the blotches of acne one
    // sees. The bound sits between (it was 0.012 when the defaults measured 0.0065, with four
    // taps on a 512² map).
    let banding = |image: &RenderedImage| {
        let (columns, rows) = shadow_profiles(image, &unshadowed);
        std_dev(&columns).max(std_dev(&rows))
    };
    let clean = banding(&lit);
    eprintln!("acne, {name}: defaults σ {clean:.4}");
    assert!(clean < 0.015, "{name}: the default shadow bands the sheet: σ {clean:.4}");
    let mut hard = lit_at_45.clone();
    (hard.shadows.bias, hard.shadows.resolution) = (0.0, 64);
    let acne = banding(&render_square(&hard, "pelage-shadow-images", &format!("acne_hard_{name}")));
    eprintln!("acne, {name}: no bias, 64² σ {acne:.4}");
    assert!(acne > 0.015, "{name}: the measure must see acne where there is some: σ {acne:.4}");
}
