//! The paper's effects must be *visible*, not merely present. Each test renders the
//! default torus (default camera, 800×600, 16 layers) and measures on the CPU how far
//! an effect moves the picture, against the floor of merely moving every strand (`tiling` 5 →
//! 5.02). The first readings of docs/METHOD.md (Kα in fur lengths, step 1 on the undisplaced lookup) fail
//! these thresholds; the tests check that too, so they cannot pass on an invisible effect.
//!
//! The thresholds are the paper's look: fins, self-shadowing and the LOD (beyond the paper) are off here
//! (`Config::paper_method`). Self-shadowing gives dry fur strand-scale shade of its own and fins add strand detail
//! at the silhouette, which raises the dry picture's contrast and the noise floor the ratios are
//! taken against; where that matters the tests also check the effect with them on, in absolute
//! terms.

mod common;

use common::metrics::{b16, clump_contrast, fringe_background_share, local_contrast, skin_share};
use common::*;
use pelage::core::fur::shells::CurlUnits;
use pelage::core::fur::wetness::ClumpTest;
use pelage::{Config, RenderedImage};

/// A shipped preset with the paper's look (no fins, no self-shadowing) and the sampler as it ships:
/// Figure 7's presets ask no shell count of their own, and 16 shells each at its own height draw
/// the small curls as noise (b16 3.6 against straight fur, under the threshold).
fn preset(name: &str) -> Config {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets").join(format!("{name}.toml"));
    let config = Config::load(&path).unwrap_or_else(|e| panic!("{e}"));
    Config {
        fins: Default::default(),
        shadows: pelage::core::drawing::shadow::ShadowConfig { enabled: false, ..config.shadows.clone() },
        ..config
    }
}

/// b16 between `config` and the same with every strand moved (tiling 5.02): the noise floor.
fn floor(ctx: &pelage::GpuContext, config: &Config, image: &RenderedImage) -> f64 {
    let mut moved = config.clone();
    moved.fur.tiling = 5.02;
    b16(image, &render(ctx, &moved))
}

#[test]
fn figure_7_styles_differ_visibly_from_straight_fur_and_from_each_other() {
    let Some(ctx) = gpu() else { return };
    let straight_config = preset("fig7-straight");
    let straight = render(ctx, &straight_config);
    let noise = floor(ctx, &straight_config, &straight);
    let styles: Vec<(&str, RenderedImage)> = ["wavy", "large-curls", "small-curls"]
        .map(|s| (s, render(ctx, &preset(&format!("fig7-{s}")))))
        .into();
    for (name, image) in &styles {
        let d = b16(image, &straight);
        eprintln!("fig7 {name} vs straight: b16 {d:.2} (floor {noise:.2})");
        assert!(d >= 4.0 && d >= 5.0 * noise, "{name}: b16 {d:.2} vs straight, floor {noise:.2}");
    }
    for (i, (a, image_a)) in styles.iter().enumerate() {
        for (b, image_b) in &styles[i + 1..] {
            let d = b16(image_a, image_b);
            eprintln!("fig7 {a} vs {b}: b16 {d:.2}");
            assert!(d >= 4.0, "{a} vs {b}: b16 {d:.2}");
        }
    }
    // The first reading (Kα in fur lengths) renders the curls like straight fur.
    let mut first = preset("fig7-wavy");
    first.fur.curl_units = CurlUnits::FurLength;
    let d = b16(&render(ctx, &first), &straight);
    assert!(d < 4.0, "Kα in fur lengths was measured invisible (b16 2.2); now {d:.2}");
    // With fins and shadows on the smallest curls still show (measured b16 7.6 against straight).
    let with = |c: Config| Config { fins: Default::default(), shadows: Default::default(), ..c };
    let small = render(ctx, &with(preset("fig7-small-curls")));
    let d = b16(&small, &render(ctx, &with(straight_config.clone())));
    assert!(d >= 4.0, "small curls with fins and shadows: b16 {d:.2} vs straight");
}

/// Dry, soaked, and skin alone (no strands: the fur texture empty) renders of one configuration.
fn soaked_set(ctx: &pelage::GpuContext, config: &Config) -> [RenderedImage; 3] {
    let mut soaked = config.clone();
    soaked.wetness.initial_soak = 1.0;
    let mut skin = config.clone();
    skin.fur.texture.density = 0;
    [render(ctx, config), render(ctx, &soaked), render(ctx, &skin)]
}

/// Skin "seen" counts mesh pixels that match the skin-only render within 3 levels. Dry fur
/// already matches it where strands point at the light (Kajiya-Kay's diffuse term ‖T × L‖ goes
/// dark there, as dark as the skin): about 12 % of the mesh on this torus. What clumping uncovers
/// is the increase over that, so the threshold (8 % of the mesh) is on the difference. Defaults,
/// wet look included (it darkens the fur, never the skin).
#[test]
fn soaked_fur_parts_into_clumps_with_skin_between_them() {
    let Some(ctx) = gpu() else { return };
    let config = Config::default().paper_method();
    let [dry, soaked, skin] = soaked_set(ctx, &config);
    let (seen, dry_seen) = (skin_share(&soaked, &skin), skin_share(&dry, &skin));
    let fringe = fringe_background_share(&soaked, &dry, &skin);
    let contrast = clump_contrast(&soaked, &dry);
    eprintln!("soaked: skin {seen:.3} (dry {dry_seen:.3}), fringe background {fringe:.3}, clump contrast {contrast:.3}");
    assert!(seen - dry_seen >= 0.08, "skin through soaked fur: {seen:.3}, dry {dry_seen:.3}");
    assert!(fringe >= 0.30, "background through the soaked fringe: {fringe:.3}");
    assert!(contrast >= 1.2, "clump-scale contrast wet/dry: {contrast:.3}");
    // Sampled finely, the soaked coat shows no more skin than the dry one from this camera: the
    // fur's continuum (`pelage render --reference`, 512 shells) sees 0.125 of the skin soaked and
    // 0.136 dry, the default sampler 0.158 and 0.122 — the skin the paper's 16 layers show between
    // the clumps here (above) is where their samples miss the strands. `sampling.rs` holds the
    // defaults to the continuum and the clumps' visibility close up, where they part.
    // The first reading (step 1 on the undisplaced lookup) uncovered nothing.
    let mut first = config.clone();
    first.wetness.clump_test = ClumpTest::Undisplaced;
    let [_, first_soaked, _] = soaked_set(ctx, &first);
    let first_seen = skin_share(&first_soaked, &skin);
    assert!(
        first_seen - dry_seen < 0.03,
        "the undisplaced test uncovered {first_seen:.3} vs dry {dry_seen:.3}"
    );
}

/// The wet look (on by default): soaked fur is darker than the same fur in the paper's plain colour.
#[test]
fn wet_fur_looks_darker() {
    let Some(ctx) = gpu() else { return };
    let mut wet = fur_only(&Config::default().paper_method());
    wet.wetness.initial_soak = 1.0;
    let mut plain = wet.clone();
    plain.wetness.wet_look = false;
    let (dark, bright) = (mean_brightness(&render(ctx, &wet)), mean_brightness(&render(ctx, &plain)));
    eprintln!("soaked fur brightness: wet look {dark:.2}, plain {bright:.2}");
    assert!(dark < 0.85 * bright, "wet look {dark:.2} vs plain {bright:.2}");
}

#[test]
fn figure_9_clump_shape_changes_the_picture() {
    let Some(ctx) = gpu() else { return };
    let mut bent = Config::default().paper_method();
    bent.wetness.initial_soak = 1.0;
    bent.wetness.clump_shape = 1.0;
    let mut straight = bent.clone();
    straight.wetness.clump_shape = 0.0;
    let bent_image = render(ctx, &bent);
    let noise = floor(ctx, &bent, &bent_image);
    let d = b16(&render(ctx, &straight), &bent_image);
    eprintln!("fig9 w=0 vs w=1: b16 {d:.2} (floor {noise:.2})");
    assert!(d >= 3.0 * noise, "w = 0 vs w = 1: b16 {d:.2}, floor {noise:.2}");
}

#[test]
fn a_five_second_shower_raises_local_contrast() {
    let Some(ctx) = gpu() else { return };
    // The bound is the paper's look, unshadowed: self-shadowing (beyond the paper) gives dry fur
    // strand-scale shade of its own (local contrast 10.97 → 12.8 at 800×600), which lowers this
    // ratio to ×1.06 while the wet picture's contrast stays (13.37 → 13.52). So the bound is held
    // without shadows, and with them the shower must lose none of its absolute contrast.
    let dry_config = Config::default().paper_method();
    let mut rain = dry_config.clone();
    rain.wetness.initial_rain = 5.0;
    let unshadowed = render(ctx, &rain);
    let ratio = local_contrast(&unshadowed, &render(ctx, &dry_config));
    eprintln!("rain 5 s: local contrast ×{ratio:.3}");
    assert!(ratio >= 1.15, "5 s of rain: local contrast ×{ratio:.3}");
    rain.shadows.enabled = true;
    let shadowed = local_contrast(&render(ctx, &rain), &unshadowed);
    eprintln!("rain 5 s with fins and shadows: local contrast ×{shadowed:.3} of the unshadowed");
    assert!(shadowed >= 0.97, "self-shadowing must not hide the clumps: local contrast ×{shadowed:.3}");
}
