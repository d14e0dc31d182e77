//! Wet fur: the paper's Figure 1 states, Figure 9's clump shapes and Figure 12c's writing in water,
//! on the torus and on Spot; golden images plus the property each picture must have.

mod common;

use common::metrics::b16;
use common::*;
use pelage::RenderedImage;

fn dry(config: &pelage::Config) -> pelage::Config {
    let mut c = config.clone();
    c.wetness = Default::default();
    c
}

/// How many pixels of each column changed (by more than 12/255) between two renders.
fn changed_per_column(a: &RenderedImage, b: &RenderedImage) -> Vec<usize> {
    let w = a.width as usize;
    (0..w)
        .map(|x| {
            (0..a.height as usize)
                .filter(|&y| {
                    let i = (y * w + x) * 4;
                    (0..3).any(|c| (a.rgba[i + c] as i32 - b.rgba[i + c] as i32).abs() > 12)
                })
                .count()
        })
        .collect()
}

/// Runs of columns whose change (smoothed over 9 columns) exceeds half the largest: one per
/// letter when the letters show.
fn peaks(profile: &[usize]) -> usize {
    let smooth: Vec<usize> = (0..profile.len())
        .map(|x| profile[x.saturating_sub(4)..(x + 5).min(profile.len())].iter().sum::<usize>())
        .collect();
    let half = smooth.iter().max().copied().unwrap_or(0) / 2;
    let high: Vec<bool> = smooth.iter().map(|&n| n > half).collect();
    high.windows(2).filter(|p| p[1] && !p[0]).count() + usize::from(high[0])
}

#[test]
fn showers_leave_clumps_with_less_fur_between_them() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_rain_clumps");
    assert_matches_golden("torus_rain_clumps", &render(ctx, &config));
    let wet = mean_brightness(&render(ctx, &fur_only(&config)));
    let dry = mean_brightness(&render(ctx, &fur_only(&dry(&config))));
    assert!(
        wet < dry * 0.97,
        "clumping must open gaps in the fur: fur brightness wet {wet:.2} vs dry {dry:.2}"
    );
}

/// b16 between clump shapes w = 0 and w = 1 of `config` soaked, and the floor: b16 between
/// w = 1 and w = 1 with every strand moved (tiling + 0.02). `draw` renders a configuration.
fn clump_shape_effect(
    config: &pelage::Config,
    draw: impl Fn(&pelage::Config) -> RenderedImage,
) -> (f64, f64) {
    let mut bent = config.clone();
    (bent.wetness.initial_soak, bent.wetness.clump_shape) = (1.0, 1.0);
    let mut lean = bent.clone();
    lean.wetness.clump_shape = 0.0;
    let mut moved = bent.clone();
    moved.fur.tiling += 0.02;
    let bent_image = draw(&bent);
    (b16(&draw(&lean), &bent_image), b16(&draw(&moved), &bent_image))
}

#[test]
fn clump_shape_w_changes_the_clumps() {
    let Some(ctx) = gpu() else { return };
    let straight_in = scene_config("torus_rain_clumps_w0");
    assert_matches_golden("torus_rain_clumps_w0", &render(ctx, &straight_in));
    // Figure 9's close-up, at test size: measured 7.5 against a floor of 1.4 (at 800×600 the
    // default view gives 9×: tests/visibility.rs).
    let mut close = pelage::Config::load(&preset_path("figures/fig09c-bend")).unwrap();
    (close.output.width, close.output.height) = (256, 192);
    let (difference, floor) = clump_shape_effect(&close, |c| render(ctx, c));
    eprintln!("torus w = 0 vs w = 1: b16 {difference:.2} (floor {floor:.2})");
    assert!(
        difference > 2.0 * floor,
        "w = 0 and w = 1 must look different (b16 {difference:.2}, floor {floor:.2})"
    );
}

#[test]
fn soaked_curly_fur_renders_like_soaked_straight_fur() {
    let Some(ctx) = gpu() else { return };
    let curly = scene_config("torus_soaked_curly");
    let soaked = render(ctx, &curly);
    assert_matches_golden("torus_soaked_curly", &soaked);
    let mut straight = curly.clone();
    (straight.fur.curl_radius, straight.fur.curl_frequency) = (0.0, 0.0);
    assert_eq!(mean_difference(&soaked, &render(ctx, &straight)), 0.0, "ρ = 1 must remove the curl");
    let dry_curly = render(ctx, &dry(&curly));
    assert!(mean_difference(&soaked, &dry_curly) > 1.0, "soaking must change curly fur");
}

#[test]
fn water_writes_cgi10_into_the_fur() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_cgi10");
    let written = render(ctx, &config);
    assert_matches_golden("torus_cgi10", &written);
    let profile = changed_per_column(&written, &render(ctx, &dry(&config)));
    let letters = peaks(&profile);
    assert!(
        (4..=7).contains(&letters),
        "the five letters must show as separate wet columns, found {letters}: {profile:?}"
    );
}

#[test]
fn spot_gets_wet_too() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("spot_rain_clumps");
    let spot = shared_model("spot_cc1.obj").expect("shipped in assets/models");
    assert_matches_golden("spot_rain_clumps", &render_mesh(ctx, &config, &spot));
    let wet = mean_brightness(&render_mesh(ctx, &fur_only(&config), &spot));
    let dry = mean_brightness(&render_mesh(ctx, &fur_only(&dry(&config)), &spot));
    assert!(wet < dry * 0.98, "fur brightness wet {wet:.2} vs dry {dry:.2}");
}

#[test]
fn clump_shape_w_changes_spots_clumps_too() {
    let Some(ctx) = gpu() else { return };
    let spot = shared_model("spot_cc1.obj").expect("shipped in assets/models");
    let straight_in = render_mesh(ctx, &scene_config("spot_rain_clumps_w0"), &spot);
    assert_matches_golden("spot_rain_clumps_w0", &straight_in);
    // Soaked; at 256×192 Spot's fine fur puts the floor high: measured 5.0 against 2.0.
    let (difference, floor) =
        clump_shape_effect(&scene_config("spot_rain_clumps"), |c| render_mesh(ctx, c, &spot));
    eprintln!("Spot w = 0 vs w = 1: b16 {difference:.2} (floor {floor:.2})");
    assert!(
        difference > 1.3 * floor,
        "w = 0 and w = 1 must look different on Spot (b16 {difference:.2}, floor {floor:.2})"
    );
}
