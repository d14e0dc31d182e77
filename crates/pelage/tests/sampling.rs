//! The fur's height sampled as the screen needs: against the fur's own continuum —
//! the same fur sampled finely (`pelage render --reference`) — the default sampler does at least
//! as well as 64 shells each drawn at its own height, where 16 such shells do not; the reference
//! converges; and the sampler is deterministic and does not pop as the camera moves in.
//! Thresholds against references, not goldens: they hold on any adapter.

mod common;

use common::*;
use pelage::{Config, RenderedImage};

const SIZE: (u32, u32) = (200, 150);

/// The default torus at the test's size, soaked or dry, from the default camera or close up.
fn scene(soak: f32, close_up: bool) -> Config {
    let mut c = Config::default();
    (c.output.width, c.output.height) = SIZE;
    c.wetness.initial_soak = soak;
    if close_up {
        (c.camera.pitch, c.camera.yaw, c.camera.distance) = (0.0, Some(0.0), Some(3.0));
    }
    c
}

/// `layers` shells, each at its own height: the paper's sampling (no LOD, no samples in a slab).
fn fixed(config: &Config, layers: u32) -> Config {
    let mut c = config.clone();
    (c.fur.layers, c.lod.enabled) = (layers, false);
    c
}

#[test]
fn the_reference_converges() {
    let Some(ctx) = gpu() else { return };
    let config = scene(0.0, false);
    let (coarse, fine) = (reference(ctx, &config, 256), reference(ctx, &config, 512));
    // Measured: 0.009.
    let change = flip(&coarse, &fine);
    eprintln!("reference, 256 → 512 shells: FLIP {change:.4}");
    assert!(
        change < pelage::core::drawing::reference::CONVERGED_FLIP,
        "doubling the shells changed FLIP by {change:.4}"
    );
}

/// FLIP and structure of `test` against `truth`.
fn judged(test: &RenderedImage, truth: &RenderedImage) -> (f64, f64) {
    (flip(test, truth), structure(test, truth))
}

#[test]
fn the_default_sampler_holds_up_to_64_shells_where_16_do_not() {
    let Some(ctx) = gpu() else { return };
    for (name, config) in
        [("dry", scene(0.0, false)), ("soaked", scene(1.0, false)), ("soaked, close up", scene(1.0, true))]
    {
        let truth = reference(ctx, &config, 512);
        let (default, sixteen, sixty_four) =
            (render(ctx, &config), render(ctx, &fixed(&config, 16)), render(ctx, &fixed(&config, 64)));
        write_picture("sampling", &format!("{name}-default"), &default);
        write_picture("sampling", &format!("{name}-reference"), &truth);
        let [d, s16, s64] = [&default, &sixteen, &sixty_four].map(|i| judged(i, &truth));
        eprintln!("{name}: FLIP / structure: default {d:.3?}, 16 shells {s16:.3?}, 64 shells {s64:.3?}");
        // Measured (lavapipe): dry 0.031 / 1.04 against 0.035 for 64; soaked 0.036 / 0.93
        // against 0.041 / 0.91; close up 0.061 / 0.97 against 0.063 / 0.90.
        assert!(d.0 <= s64.0, "{name}: default FLIP {:.4} above 64 shells' {:.4}", d.0, s64.0);
        assert!(d.1 >= 0.9, "{name}: the default keeps {:.3} of the fur-scale structure", d.1);
        // The targets have teeth: 16 shells at their own heights miss them.
        assert!(s16.0 > s64.0, "{name}: 16 shells reach FLIP {:.4}, 64 {:.4}", s16.0, s64.0);
        if name == "dry" {
            // The torus' hole, where fins drew wedges: the default as close as 64 shells there.
            let hole = |i: &RenderedImage| crop(i, (70, 55), (60, 40));
            let (d, s64) = (flip(&hole(&default), &hole(&truth)), flip(&hole(&sixty_four), &hole(&truth)));
            eprintln!("the hole: default FLIP {d:.3}, 64 shells {s64:.3}");
            assert!(d <= s64, "the hole: default {d:.4}, 64 shells {s64:.4}");
        }
    }
}

/// The `size` pixels of `image` from `origin`.
fn crop(image: &RenderedImage, (x0, y0): (u32, u32), (w, h): (u32, u32)) -> RenderedImage {
    let rgba = (y0..y0 + h)
        .flat_map(|y| image.rgba[((y * image.width + x0) * 4) as usize..][..(w * 4) as usize].to_vec())
        .collect();
    RenderedImage { width: w, height: h, rgba, sample_count: image.sample_count, timings: image.timings }
}

#[test]
fn the_sampler_is_deterministic_and_does_not_pop_as_the_camera_moves_in() {
    let Some(ctx) = gpu() else { return };
    let at = |distance: f32| Config {
        camera: pelage::core::CameraConfig { distance: Some(distance), ..Default::default() },
        ..scene(1.0, false)
    };
    let first = render(ctx, &at(6.0));
    assert_eq!(first.rgba, render(ctx, &at(6.0)).rgba, "the same frame twice");
    // A layer more or less, the way a shell count changes it: the step a pop would make.
    let step = mean_difference(&render(ctx, &fixed(&at(6.0), 15)), &render(ctx, &fixed(&at(6.0), 16)));
    // Moving in by 1 % a frame, the picture changes with the camera; what the sampler adds on top
    // (its shells and each pixel's samples follow the distance) is measured against the same
    // motion drawn with 16 fixed shells.
    let (mut last, mut last_fixed) = (first, render(ctx, &fixed(&at(6.0), 16)));
    for i in 1..6 {
        let config = at(6.0 * 0.99f32.powi(i));
        let (frame, frame_fixed) = (render(ctx, &config), render(ctx, &fixed(&config, 16)));
        let (moved, camera) = (mean_difference(&frame, &last), mean_difference(&frame_fixed, &last_fixed));
        eprintln!("dolly frame {i}: {moved:.3} levels, the camera alone {camera:.3} (a layer: {step:.3}), {} shells", frame.timings.layers);
        assert!(
            moved - camera < 0.25 * step,
            "frame {i} moved {moved:.3} levels against the camera's {camera:.3}; a layer's step is {step:.3}"
        );
        (last, last_fixed) = (frame, frame_fixed);
    }
}
