//! Layer LOD (beyond the paper): the layer count follows the fur's size on screen, and changes without a pop.

mod common;

use common::*;

/// The default torus, 32 layers, framed at `distance`.
fn at(distance: f32, lod: bool) -> pelage::Config {
    let mut config = scene_config("torus_default");
    config.fur.layers = 32;
    config.camera.distance = Some(distance);
    config.lod.enabled = lod;
    config
}

/// The fur's projected length the LOD measures for `config`, in pixels.
fn fur_pixels(ctx: &pelage::GpuContext, config: &pelage::Config) -> f32 {
    let assets =
        pelage::FurAssets::prepare(pelage::core::input::mesh::torus(&config.torus).unwrap(), config).unwrap();
    let camera = pelage::OffscreenRenderer::new(ctx, &assets, config).unwrap().camera;
    let per_pixel = pelage::Config {
        lod: pelage::core::drawing::lod::LodConfig {
            min_layers: 1,
            pixels_per_layer: 1.0,
            ..config.lod.clone()
        },
        ..config.clone()
    };
    let view = camera.frame_view(config.output.height);
    let pixels =
        pelage::core::shader_interface::lod_layers(&assets, &per_pixel, &view, pelage::glam::Mat4::IDENTITY);
    assert!(pixels < config.fur.layers as f32, "the fur must be fewer pixels tall than layers: {pixels}");
    pixels
}

#[test]
fn zooming_out_draws_fewer_layers_and_adds_no_change_of_its_own() {
    let Some(ctx) = gpu() else { return };
    let mut counts = Vec::new();
    let mut last: Option<(pelage::RenderedImage, pelage::RenderedImage)> = None;
    for i in 0..8 {
        let d = 4.6 * 1.15f32.powi(i);
        let (on, off) = (render(ctx, &at(d, true)), render(ctx, &at(d, false)));
        assert_eq!(off.timings.layers, 32, "LOD off draws every layer");
        counts.push(on.timings.layers);
        if let Some((prev_on, prev_off)) = &last {
            // From one frame to the next the picture changes as much with the LOD as without it
            // (measured: within 0.1 of 1.9 to 12.0 levels): dropping layers adds no jump.
            let (step_on, step_off) = (mean_difference(&on, prev_on), mean_difference(&off, prev_off));
            eprintln!("distance {d:.2}: {} layers, step {step_on:.3} / {step_off:.3}", on.timings.layers);
            assert!(
                (step_on - step_off).abs() <= 0.05 * step_off + 0.1,
                "distance {d:.2}: frame step {step_on:.3} with the LOD, {step_off:.3} without"
            );
        }
        last = Some((on, off));
    }
    assert!(counts.windows(2).all(|w| w[1] <= w[0]), "zooming out never adds layers: {counts:?}");
    assert!(counts[0] >= 24 && *counts.last().unwrap() <= 12, "the count follows the size: {counts:?}");
}

#[test]
fn a_layer_fades_in_rather_than_pops() {
    let Some(ctx) = gpu() else { return };
    // A fixed camera and n set through the pixels per layer: n = 12 (12 layers drawn), just past 12
    // (13 drawn, the new innermost at the weight n − 12) and 13 (13 at full weight).
    let config = at(6.0, true);
    let pixels = fur_pixels(ctx, &config);
    let with_n = |n: f32| {
        let mut c = config.clone();
        c.lod.pixels_per_layer = pixels / n;
        render(ctx, &c)
    };
    let twelve = with_n(12.0);
    let (near, nearer, thirteen) = (with_n(12.02), with_n(12.002), with_n(13.0));
    let drawn = [&twelve, &near, &nearer, &thirteen].map(|i| i.timings.layers);
    assert_eq!(drawn, [12, 13, 13, 13]);
    let step = mean_difference(&twelve, &thirteen);
    let (creep, creep_nearer) = (mean_difference(&twelve, &near), mean_difference(&twelve, &nearer));
    // Measured before the samples within a slab: 1.78 levels for a layer, 0.15 at n = 12.02 and
    // 0.02 at 12.002; with them a layer is 0.71 (the samples fill the slab a layer leaves), 0.21 at
    // 12.02 and 0.07 at 12.002 — what is left is each pixel's whole number of samples, which the
    // slab's depth 1/n moves. A pop would not shrink with the distance to the whole count, nor
    // stay under a tenth of a level.
    eprintln!("a layer: {step:.3}; n = 12.02: {creep:.3}; n = 12.002: {creep_nearer:.3}");
    assert!(step > 0.5, "a whole layer more must show: {step:.3}");
    assert!(creep < step * 0.4, "just past a whole count: {creep:.3} vs {step:.3} for a layer");
    assert!(
        creep_nearer < creep * 0.5 && creep_nearer < 0.1,
        "the change must shrink with the distance to the whole count: {creep_nearer:.3} at 12.002, {creep:.3} at 12.02"
    );
}
