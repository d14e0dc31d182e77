//! Fins (off by default, `FinConfig`): on the torus seen edge-on, fins fill the silhouette band and
//! take away the stripes of shells each drawn at its own height (the paper's); where the surface
//! faces the camera they draw nothing.

mod common;

use common::*;
use pelage::{Config, RenderedImage};

/// The torus from the side (pitch 0): its top is a long silhouette, the shells edge-on there.
fn edge_on(fins: bool) -> Config {
    let mut config = scene_config("torus_default");
    (config.output.width, config.output.height) = (320, 240);
    config.fur.length = Some(0.3);
    config.camera.pitch = 0.0;
    config.camera.distance = Some(4.0);
    config.dynamics.enabled = false;
    config.shadows.enabled = false;
    // The paper's shells, each at its height alone: the sampler's own samples through a slab
    // would take most of the stripes away by themselves.
    config.lod.enabled = false;
    config.fins.enabled = fins;
    config
}

fn is_background(image: &RenderedImage, config: &Config, x: u32, y: u32) -> bool {
    let bg = config.shading.background.map(|c| (c * 255.0).round() as i32);
    let p = &image.rgba[((y * image.width + x) * 4) as usize..][..3];
    (0..3).all(|c| (p[c] as i32 - bg[c]).abs() <= 6)
}

/// For each of the middle columns, the first row (from the top) the bare skin covers.
fn skin_tops(ctx: &pelage::GpuContext, config: &Config) -> Vec<(u32, u32)> {
    let mut bare = config.clone();
    bare.fur.length = Some(0.0);
    let skin = render(ctx, &bare);
    let (w, h) = (skin.width, skin.height);
    (w * 3 / 8..w * 5 / 8)
        .map(|x| {
            (
                x,
                (0..h)
                    .find(|&y| !is_background(&skin, &bare, x, y))
                    .expect("the skin shows in every middle column"),
            )
        })
        .collect()
}

/// The band above the skin's top, `rows` tall, as luminance profiles (one per column).
fn band_profiles(image: &RenderedImage, tops: &[(u32, u32)], rows: u32) -> Vec<Vec<f64>> {
    tops.iter()
        .map(|&(x, top)| {
            (top.saturating_sub(rows)..top)
                .map(|y| {
                    let p = &image.rgba[((y * image.width + x) * 4) as usize..][..3];
                    0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64
                })
                .collect()
        })
        .collect()
}

/// The profiles' modulation at `period` rows: the amplitude of that frequency over the mean
/// brightness, averaged over the columns (how striped the band is, whatever its brightness).
fn stripe_share(profiles: &[Vec<f64>], period: f64) -> f64 {
    let mut sum = 0.0;
    for p in profiles {
        let mean = p.iter().sum::<f64>() / p.len() as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (i, v) in p.iter().enumerate() {
            let phase = std::f64::consts::TAU * i as f64 / period;
            re += (v - mean) * phase.cos();
            im += (v - mean) * phase.sin();
        }
        sum += 2.0 * (re * re + im * im).sqrt() / p.len() as f64 / mean.max(1.0);
    }
    sum / profiles.len() as f64
}

#[test]
fn fins_fill_the_silhouette_and_take_away_its_stripes() {
    let Some(ctx) = gpu() else { return };
    let (with, without) = (edge_on(true), edge_on(false));
    let tops = skin_tops(ctx, &without);
    let (on, off) = (render(ctx, &with), render(ctx, &without));
    // The fur above the skin: as tall as the fur reaches in the fins-off picture.
    let reach = tops
        .iter()
        .map(|&(x, top)| top - (0..top).find(|&y| !is_background(&off, &without, x, y)).unwrap_or(top))
        .max()
        .unwrap();
    assert!(reach >= 12, "the fur must stand {reach} ≥ 12 px above the skin");
    let covered = |image: &RenderedImage, config: &Config| {
        let band: Vec<bool> = tops
            .iter()
            .flat_map(|&(x, top)| (top - reach..top).map(move |y| (x, y)))
            .map(|(x, y)| !is_background(image, config, x, y))
            .collect();
        band.iter().filter(|&&c| c).count() as f64 / band.len() as f64
    };
    let (coverage_on, coverage_off) = (covered(&on, &with), covered(&off, &without));
    let period = reach as f64 / with.fur.layers as f64;
    let (stripes_on, stripes_off) = (
        stripe_share(&band_profiles(&on, &tops, reach), period),
        stripe_share(&band_profiles(&off, &tops, reach), period),
    );
    eprintln!(
        "band: coverage {coverage_on:.3} vs {coverage_off:.3}, stripes {stripes_on:.4} vs {stripes_off:.4}"
    );
    // Measured (one sample per pixel): coverage 0.897 against 0.582; the layer spacing's
    // modulation (6 px) 4.1 % of the band's brightness against 7.3 %.
    assert!(
        coverage_on > coverage_off + 0.05,
        "fins must fill the band: {coverage_on:.3} vs {coverage_off:.3}"
    );
    assert!(
        stripes_on < 0.7 * stripes_off,
        "fins must take the stripes away: {stripes_on:.4} vs {stripes_off:.4}"
    );
}

#[test]
fn no_fin_where_the_surface_faces_the_camera() {
    let Some(ctx) = gpu() else { return };
    // From above, the top of the tube faces the camera: |n·v| ≈ 1 there, far above the band.
    let mut config = scene_config("torus_default");
    config.camera.pitch = 89.0;
    config.dynamics.enabled = false;
    config.fins.enabled = true;
    let on = render(ctx, &config);
    config.fins.enabled = false;
    let off = render(ctx, &config);
    let assets =
        pelage::FurAssets::prepare(pelage::core::input::mesh::torus(&config.torus).unwrap(), &config)
            .unwrap();
    let camera = pelage::OffscreenRenderer::new(ctx, &assets, &config).unwrap().camera;
    let (w, h) = (on.width as f32, on.height as f32);
    let mut differences = Vec::new();
    for i in 0..48 {
        let a = i as f32 / 48.0 * std::f32::consts::TAU;
        let top = pelage::glam::Vec3::new(
            a.cos() * config.torus.major_radius,
            config.torus.minor_radius,
            a.sin() * config.torus.major_radius,
        );
        let p = camera.view_projection().project_point3(top);
        let (x, y) = (((p.x + 1.0) * 0.5 * w) as u32, ((1.0 - p.y) * 0.5 * h) as u32);
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let at = (((y + dy) * on.width + x + dx) * 4) as usize;
            differences.extend((0..3).map(|c| (on.rgba[at + c] as f64 - off.rgba[at + c] as f64).abs()));
        }
    }
    let mean = differences.iter().sum::<f64>() / differences.len() as f64;
    assert!(mean < 0.5, "fins changed the fur facing the camera by {mean:.2} levels");
    assert!(
        mean_difference(&on, &off) > 0.05,
        "yet they draw at the silhouettes: {:.3}",
        mean_difference(&on, &off)
    );
}
