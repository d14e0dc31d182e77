//! Small renders on the shared headless context (lavapipe in CI), compared to golden images, each
//! also checked for a property the picture must have.

mod common;

use common::*;

#[test]
fn fur_reaches_beyond_the_skin() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_default");
    let furry = render(ctx, &config);
    assert_matches_golden("torus_default", &furry);
    let mut bare = config.clone();
    bare.fur.length = Some(0.0);
    let skin = render(ctx, &bare);
    let (with, without) = (coverage(&furry, &config), coverage(&skin, &bare));
    assert!(without > 0.1, "the skin alone must cover part of the frame ({without})");
    assert!(with > without * 1.05, "fur must reach past the skin: coverage {with} vs {without}");
}

#[test]
fn longer_fur_and_more_layers_change_the_picture() {
    let Some(ctx) = gpu() else { return };
    let base = scene_config("torus_default");
    let long = scene_config("torus_long_dense");
    let length = |c: &pelage::Config| c.fur.length.unwrap_or(pelage::core::settings::config::DEFAULT_LENGTH);
    assert!(length(&long) > length(&base) && long.fur.layers > base.fur.layers);
    let long_image = render(ctx, &long);
    assert_matches_golden("torus_long_dense", &long_image);
    let base_image = render(ctx, &base);
    assert!(coverage(&long_image, &long) > coverage(&base_image, &base) * 1.03, "longer fur must cover more");
    let mut more_layers = base.clone();
    more_layers.fur.layers = base.fur.layers * 2;
    let layered = render(ctx, &more_layers);
    assert!(mean_difference(&layered, &base_image) > 0.5, "doubling the layers must change the picture");
}

#[test]
fn light_direction_moves_the_highlight() {
    let Some(ctx) = gpu() else { return };
    let left = scene_config("torus_light_left");
    let left_image = render(ctx, &left);
    assert_matches_golden("torus_light_left", &left_image);
    // The highlight lies on the reflection cone (tests/highlight.rs holds it to the formula): on
    // this torus, on the far side from the light. It must move when the light does. Measured on
    // the paper's method: self-shadowing (beyond the paper) darkens that far side, as the light must pass
    // through the torus, and fins make the silhouette's rim (strands across the view, lit on their
    // cone too) the brightest part of the picture whichever side the light is on.
    let unshadowed = left.clone().paper_method();
    let mut right = unshadowed.clone();
    right.shading.light_direction[0] = -left.shading.light_direction[0];
    let right_image = render(ctx, &right);
    let (lx, _) = highlight_centroid(&render(ctx, &unshadowed), 0.02);
    let (rx, _) = highlight_centroid(&right_image, 0.02);
    assert!(
        lx - rx > 0.1 * left_image.width as f64,
        "highlight centroid: light left {lx:.1}, light right {rx:.1}"
    );
}

#[test]
fn same_inputs_give_the_same_image() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_default");
    assert_eq!(render(ctx, &config).rgba, render(ctx, &config).rgba);
}

/// Sum of absolute differences between horizontal neighbours: how much fine detail (or aliasing).
fn high_frequency(image: &pelage::RenderedImage) -> f64 {
    image
        .rgba
        .chunks(4)
        .zip(image.rgba.chunks(4).skip(1))
        .map(|(a, b)| (0..3).map(|c| (a[c] as f64 - b[c] as f64).abs()).sum::<f64>())
        .sum()
}

#[test]
fn mipmaps_calm_distant_fur() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_far_mipmapped");
    let mipmapped = render(ctx, &config);
    assert_matches_golden("torus_far_mipmapped", &mipmapped);
    let mut crisp = config.clone();
    crisp.fur.mipmaps = false;
    let aliased = render(ctx, &crisp);
    let (smooth, noisy) = (high_frequency(&mipmapped), high_frequency(&aliased));
    assert!(smooth < noisy * 0.9, "mipmapped detail {smooth:.0} should be well below level-0 {noisy:.0}");
}
