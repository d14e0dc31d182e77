//! Front to back with early rejection in pictures: the same picture as back to front on
//! the torus, Spot and a wet, curly, clumped torus, within the golden tolerance, with fewer shell
//! fragments shaded; opaque fur never lets the background through; a threshold set too low is
//! caught by the same comparison; `auto` picks one order per adapter, always the same.

mod common;

use common::*;
use pelage::core::drawing::shell_order::ShellOrder;
use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::input::mesh::torus;
use pelage::{Config, FurAssets, GpuContext, Mesh, OffscreenRenderer, RenderedImage};

/// One still frame of `mesh` and the fragments its shells shaded, where the device counts them.
fn render_counted(ctx: &GpuContext, mesh: Mesh, config: &Config) -> (RenderedImage, Option<u64>) {
    let assets = FurAssets::prepare(mesh, config).unwrap();
    let mut offscreen = OffscreenRenderer::new(ctx, &assets, config).unwrap();
    offscreen.count_shell_fragments(ctx);
    let mut simulation = FurSimulation::new(&assets, config).unwrap();
    simulation.settle(config);
    let frame = offscreen.draw(ctx, &assets, config, &mut simulation).unwrap();
    let image = RenderedImage {
        width: config.output.width,
        height: config.output.height,
        rgba: offscreen.read(ctx).unwrap(),
        sample_count: 1,
        timings: Default::default(),
    };
    (image, frame.shell_fragments)
}

fn ordered(config: &Config, order: ShellOrder) -> Config {
    let mut c = config.clone();
    c.output.shell_order = order;
    c
}

/// Renders `config` both ways and holds front to back to back to front: the golden tolerance, the
/// fur's coverage within 0.1 % of the frame, and at least `min_saved` of the shells' fragments
/// not shaded (where counted). Returns the share saved.
fn assert_same_picture(name: &str, config: &Config, mesh: impl Fn() -> Mesh, min_saved: f64) -> Option<f64> {
    let ctx = gpu()?;
    let (back, back_fragments) = render_counted(ctx, mesh(), &ordered(config, ShellOrder::BackToFront));
    let (front, front_fragments) = render_counted(ctx, mesh(), &ordered(config, ShellOrder::FrontToBack));
    let (fraction, mean) = golden_difference(&front, &back);
    eprintln!("{name}: {:.3} % of pixels beyond {LEVEL_TOLERANCE}/255, mean {mean:.3}/255", 100.0 * fraction);
    assert!(
        within_golden_tolerance(fraction, mean),
        "{name}: front to back differs from back to front: {:.3} % of pixels beyond {LEVEL_TOLERANCE}/255 (mean {mean:.2}/255)",
        100.0 * fraction
    );
    let (cover_back, cover_front) = (coverage(&back, config), coverage(&front, config));
    assert!(
        (cover_back - cover_front).abs() <= 0.001,
        "{name}: fur coverage {cover_front:.5} front to back, {cover_back:.5} back to front"
    );
    let (Some(back), Some(front)) = (back_fragments, front_fragments) else {
        eprintln!("{name}: this device counts no fragments; the saving is not checked");
        return None;
    };
    let saved = 1.0 - front as f64 / back as f64;
    eprintln!(
        "{name}: {back} shell fragments back to front, {front} front to back ({:.1} % saved)",
        100.0 * saved
    );
    assert!(
        saved >= min_saved,
        "{name}: front to back saved {:.1} % of the fragments, not {:.0} %",
        100.0 * saved,
        100.0 * min_saved
    );
    Some(saved)
}

/// 64 layers, every one drawn (no LOD), at a small size. The default coat seldom turns opaque
/// (its layers stack to the opacity of the fur's own 16, `shells::VOLUME_LAYERS`): the pictures
/// are compared on it, the savings on a plush coat, which does.
fn dense(mut config: Config) -> Config {
    config.fur.layers = 64;
    config.lod.enabled = false;
    (config.output.width, config.output.height) = (192, 144);
    config.camera.distance = Some(4.6);
    config
}

#[test]
fn the_torus_front_to_back_is_the_torus_back_to_front() {
    let config = dense(Config::default());
    let torus = || torus(&config.torus).unwrap();
    assert_same_picture("torus", &config, torus, 0.0);
    assert_same_picture("plush torus", &plush(config.clone()), torus, 0.1);
}

#[test]
fn spot_front_to_back_is_spot_back_to_front() {
    let config = plush(dense(scene_config("spot_rain_clumps")));
    let spot = || Mesh::load(&shared_model("spot_cc1.obj").expect("shipped in assets/models")).unwrap();
    assert_same_picture("Spot", &config, spot, 0.1);
}

#[test]
fn wet_curly_clumped_fur_front_to_back_is_the_same_fur() {
    let mut config = plush(dense(scene_config("torus_rain_clumps")));
    (config.fur.curl_radius, config.fur.curl_frequency) = (0.039, 2.3);
    let torus = || torus(&config.torus).unwrap();
    assert_same_picture("wet curly torus", &config, torus, 0.1);
}

#[test]
fn a_threshold_too_low_shows_and_the_comparison_catches_it() {
    let Some(ctx) = gpu() else { return };
    let config = dense(Config::default());
    let image = |c: &Config| render_counted(ctx, torus(&c.torus).unwrap(), c);
    let (back, _) = image(&ordered(&config, ShellOrder::BackToFront));
    let mut low = ordered(&config, ShellOrder::FrontToBack);
    low.output.opaque_alpha = 0.5;
    let (cut, _) = image(&low);
    let (fraction, mean) = golden_difference(&cut, &back);
    eprintln!(
        "opaque_alpha 0.5: {:.2} % of pixels beyond {LEVEL_TOLERANCE}/255, mean {mean:.2}/255",
        100.0 * fraction
    );
    assert!(!within_golden_tolerance(fraction, mean), "stopping at half coverage must change the picture");
}

/// A plush coat: thick strands, nearly all full length, so the fur turns opaque well before the
/// skin.
fn plush(mut config: Config) -> Config {
    config.fur.texture.root_radius = 3.0;
    config.fur.texture.taper = 0.2;
    config.fur.texture.length_min = 0.9;
    config
}

#[test]
fn auto_draws_front_to_back_where_the_fur_turns_opaque_and_always_the_same() {
    let Some(ctx) = gpu() else { return };
    let mut config = dense(Config::default());
    (config.output.width, config.output.height) = (128, 96);
    for (name, config, expected) in
        [("the default torus", config.clone(), false), ("a plush coat", plush(config), true)]
    {
        let assets = FurAssets::prepare(torus(&config.torus).unwrap(), &config).unwrap();
        let mut first = None;
        for _ in 0..2 {
            let mut offscreen = OffscreenRenderer::new(ctx, &assets, &config).unwrap();
            let mut simulation = FurSimulation::new(&assets, &config).unwrap();
            offscreen.draw(ctx, &assets, &config, &mut simulation).unwrap();
            let saving = offscreen.predicted_saving(&config).unwrap();
            eprintln!("{name}: predicted saving {:.1} %", 100.0 * saving);
            assert_eq!(
                offscreen.draws_front_to_back(&config),
                expected,
                "{name}: predicted saving {saving:.3}"
            );
            assert_eq!(*first.get_or_insert(saving), saving, "{name}: one prediction");
        }
        let picked = if expected { ShellOrder::FrontToBack } else { ShellOrder::BackToFront };
        let auto = render(ctx, &config);
        assert_eq!(
            auto.rgba,
            render(ctx, &ordered(&config, picked)).rgba,
            "{name}: auto draws exactly what it picks"
        );
        let mut four = config.clone();
        four.output.msaa = 4;
        if pelage::context::supports_msaa4(&ctx.adapter, pelage::OUTPUT_FORMAT) {
            let mut offscreen = OffscreenRenderer::new(ctx, &assets, &four).unwrap();
            let mut simulation = FurSimulation::new(&assets, &four).unwrap();
            offscreen.draw(ctx, &assets, &four, &mut simulation).unwrap();
            assert!(
                !offscreen.draws_front_to_back(&four),
                "{name}: auto with four samples draws back to front"
            );
        }
    }
}
