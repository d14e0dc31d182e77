//! Curls (the paper's Figure 7) and fur bent by gravity and wind, on the torus: golden images plus
//! the property each picture must have.

mod common;

use common::metrics::b16;
use common::*;

#[test]
fn figure_7_curls_differ_from_straight_fur() {
    let Some(ctx) = gpu() else { return };
    let straight_config = preset_config("fig7-straight");
    let straight = render(ctx, &straight_config);
    assert_matches_golden("fig7-straight", &straight);
    for name in ["fig7-wavy", "fig7-large-curls", "fig7-small-curls"] {
        let config = preset_config(name);
        let curled = render(ctx, &config);
        assert_matches_golden(name, &curled);
        // b16 (8-px box at this size) against straight fur at the same layer count.
        let difference = b16(&curled, &straight);
        eprintln!("{name}: b16 {difference:.2} vs straight");
        assert!(difference > 3.0, "{name} looks like straight fur (b16 {difference:.2})");
    }
}

#[test]
fn wet_curly_fur_renders_like_wet_straight_fur() {
    let Some(ctx) = gpu() else { return };
    let mut curly = preset_config("fig7-large-curls");
    let mut straight = preset_config("fig7-straight");
    curly.wetness.global = 1.0;
    straight.wetness.global = 1.0;
    let (wet_curly, wet_straight) = (render(ctx, &curly), render(ctx, &straight));
    assert_eq!(
        mean_difference(&wet_curly, &wet_straight),
        0.0,
        "soaked fur must lose its curl (α = (1 − ρ)Kα·h)"
    );
    curly.wetness.global = 0.0;
    let dry = b16(&render(ctx, &curly), &wet_straight);
    assert!(dry > 3.0, "dry curls must show against soaked straight fur (b16 {dry:.2})");
}

#[test]
fn gravity_moves_the_fur_toward_its_side() {
    let Some(ctx) = gpu() else { return };
    let left_config = scene_config("torus_gravity_left");
    let pulled_left = render(ctx, &left_config);
    assert_matches_golden("torus_gravity_left", &pulled_left);
    let mut right_config = left_config.clone();
    right_config.dynamics.gravity[0] = -left_config.dynamics.gravity[0];
    let pulled_right = render(ctx, &right_config);
    let (ll, lr) = half_coverage(&pulled_left, &left_config);
    let (rl, rr) = half_coverage(&pulled_right, &right_config);
    assert!(ll > rl && lr < rr, "gravity to the left: halves {ll:.4}/{lr:.4}; to the right: {rl:.4}/{rr:.4}");
    assert!(
        (ll - lr) - (rl - rr) > 0.004,
        "the bend must shift coverage clearly ({ll:.4}/{lr:.4} vs {rl:.4}/{rr:.4})"
    );
}

#[test]
fn wind_blows_the_fur_downwind() {
    let Some(ctx) = gpu() else { return };
    let config = scene_config("torus_wind_right");
    let blown = render(ctx, &config);
    assert_matches_golden("torus_wind_right", &blown);
    let mut calm = config.clone();
    calm.dynamics.wind.strength = 0.0;
    let still = render(ctx, &calm);
    let (bl, br) = half_coverage(&blown, &config);
    let (cl, cr) = half_coverage(&still, &calm);
    assert!(br - bl > cr - cl + 0.004, "wind to the right: halves {bl:.4}/{br:.4}; calm: {cl:.4}/{cr:.4}");
}
