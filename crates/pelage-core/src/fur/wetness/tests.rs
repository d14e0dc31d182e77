use glam::Vec2;

use super::*;
use crate::input::mesh::{torus, TorusParams};

fn open_mask(size: u32) -> WetnessMask {
    WetnessMask::new(size, vec![true; (size * size) as usize])
}

fn drop(u: f32, v: f32, radius: f32, wetness: f32) -> Droplet {
    Droplet { center: Vec2::new(u, v), radius, wetness }
}

#[test]
fn a_first_droplet_starts_a_clump_on_dry_texels_only_within_its_radius() {
    let mut mask = open_mask(32);
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.6));
    let inside = mask.at(Vec2::new(0.52, 0.47));
    assert_eq!(inside, [0.5, 0.5, 0.1, 0.6]);
    assert_eq!(mask.at(Vec2::new(0.5, 0.65)), [0.0; 4], "texels outside r stay untouched");
    assert_eq!(mask.take_dirty(), Some(Rect { x0: 12, y0: 12, x1: 20, y1: 20 }));
    assert_eq!(mask.take_dirty(), None);
}

#[test]
fn a_region_holds_the_rectangle_s_texels_row_by_row() {
    let mut mask = open_mask(32);
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.6));
    let rect = mask.take_dirty().unwrap();
    let region = mask.region(rect);
    assert_eq!(region.len(), ((rect.x1 - rect.x0) * (rect.y1 - rect.y0)) as usize);
    for (i, texel) in region.iter().enumerate() {
        let (x, y) = (rect.x0 + i as u32 % (rect.x1 - rect.x0), rect.y0 + i as u32 / (rect.x1 - rect.x0));
        assert_eq!(*texel, mask.texel(x, y), "texel ({x}, {y})");
    }
    assert!(region.iter().any(|t| t[3] > 0.0) && region.iter().any(|t| t[3] == 0.0));
    assert_eq!(mask.region(mask.whole()), mask.texels());
}

#[test]
fn overlapping_droplets_merge_with_weight_rho_drop_over_rho_total() {
    let mut mask = open_mask(32);
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.3));
    mask.blend_droplet(drop(0.55, 0.5, 0.2, 0.2));
    let [cu, cv, r, rho] = mask.at(Vec2::new(0.52, 0.5));
    let a = 0.2 / 0.5;
    assert!((cu - (0.5 * (1.0 - a) + 0.55 * a)).abs() < 1e-6 && (cv - 0.5).abs() < 1e-6);
    assert!((r - (0.1 * (1.0 - a) + 0.2 * a)).abs() < 1e-6);
    assert!((rho - 0.5).abs() < 1e-6);
    // Texels only the second droplet reaches start their own clump there.
    assert_eq!(mask.at(Vec2::new(0.7, 0.5)), [0.55, 0.5, 0.2, 0.2]);
}

#[test]
fn wetness_clamps_at_one_and_negative_droplets_dry_exactly() {
    let mut mask = open_mask(32);
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.8));
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.8));
    assert_eq!(mask.at(Vec2::new(0.5, 0.5))[3], 1.0);
    mask.blend_droplet(drop(0.5, 0.5, 0.1, -0.4));
    assert!((mask.at(Vec2::new(0.5, 0.5))[3] - 0.6).abs() < 1e-6);
    mask.blend_droplet(drop(0.5, 0.5, 0.3, -5.0));
    assert!(mask.texels().iter().all(|t| *t == [0.0; 4]), "fully dried texels are exactly dry");
    mask.blend_droplet(drop(0.2, 0.2, 0.1, -0.5));
    assert!(mask.texels().iter().all(|t| *t == [0.0; 4]), "drying dry fur leaves it dry");
}

#[test]
fn texels_outside_every_chart_never_get_wet() {
    // Two charts on the left and right thirds of the UV square; the middle belongs to none.
    let uvs =
        [(0.0, 0.0), (0.33, 0.0), (0.33, 1.0), (0.0, 1.0), (0.67, 0.0), (1.0, 0.0), (1.0, 1.0), (0.67, 1.0)]
            .map(|(u, v)| Vec2::new(u, v));
    let indices = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7];
    let charts = rasterize_charts(&uvs, &indices, 64);
    let mut mask = WetnessMask::new(64, charts);
    mask.blend_droplet(drop(0.5, 0.5, 0.45, 1.0));
    assert_eq!(mask.at(Vec2::new(0.5, 0.5))[3], 0.0);
    assert_eq!(mask.at(Vec2::new(0.2, 0.5))[3], 1.0);
    assert_eq!(mask.at(Vec2::new(0.8, 0.5))[3], 1.0);
    // The chart mask is grown by one texel only.
    assert_eq!(mask.at(Vec2::new(0.36, 0.5))[3], 0.0);
}

#[test]
fn evaporation_dries_in_the_expected_time() {
    let mut mask = open_mask(16);
    mask.blend_droplet(drop(0.5, 0.5, 0.2, 0.5));
    for _ in 0..9 {
        mask.evaporate(0.05, 1.0);
    }
    assert!(mask.wet_fraction() > 0.0, "0.5 at 0.05/s must last 10 s");
    mask.evaporate(0.05, 1.0 + 1e-4);
    assert_eq!(mask.wet_fraction(), 0.0);
    assert!(mask.texels().iter().all(|t| *t == [0.0; 4]));
}

#[test]
fn rain_falls_at_its_rate_deterministically_and_only_on_charts() {
    let mesh = torus(&TorusParams { major_segments: 24, minor_segments: 12, ..Default::default() }).unwrap();
    let sampler = SurfaceSampler::new(&mesh);
    let ranges = DropRanges { radius: [0.1, 0.2], wetness: [0.5, 0.5] };
    let run = || {
        let mut mask = open_mask(64);
        let mut rain = Rain::new(3);
        let count: usize = (0..10).map(|_| rain.fall(&mut mask, &sampler, 25.0, 0.1, ranges)).sum();
        (count, mask)
    };
    let (count, mask) = run();
    assert_eq!(count, 25);
    assert!(mask.wet_fraction() > 0.01);
    assert_eq!(mask, run().1);
}

#[test]
fn a_painted_image_shows_its_shape() {
    // A white square on the left half of a black image.
    let (w, h) = (32u32, 32u32);
    let grey: Vec<u8> =
        (0..w * h).map(|i| if (i % w) < 12 && (i / w) > 8 && (i / w) < 24 { 255 } else { 0 }).collect();
    let mut mask = open_mask(64);
    paint_image(&mut mask, &grey, w, h, 0.03, 1.0, 1);
    assert!(mask.at(Vec2::new(0.2, 0.5))[3] > 0.0);
    assert_eq!(mask.at(Vec2::new(0.8, 0.5))[3], 0.0);
    assert_eq!(mask.at(Vec2::new(0.2, 0.1))[3], 0.0);
}

#[test]
fn the_mask_round_trips_through_a_16_bit_png() {
    let mut mask = open_mask(32);
    mask.blend_droplet(drop(0.3, 0.6, 0.15, 0.7));
    let path = std::env::temp_dir().join(format!("pelage-mask-{}.png", std::process::id()));
    write_mask_png(&mask, &path).unwrap();
    let mut back = open_mask(32);
    load_mask_png(&mut back, &path).unwrap();
    for (a, b) in mask.texels().iter().zip(back.texels()) {
        assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-4));
    }
    let mut wrong = open_mask(16);
    assert!(load_mask_png(&mut wrong, &path).unwrap_err().contains("mask_size"));
    std::fs::remove_file(&path).unwrap();
    let picture = mask_visualization(&mask);
    assert_eq!(&picture[..4], &[0, 0, 0, 255], "dry is black");
}

#[test]
fn a_splash_wets_the_mask_where_the_ray_hits() {
    use crate::fur::assets::FurAssets;
    use crate::settings::config::Config;
    use glam::Vec3;
    let mut config = Config::default();
    config.fur.texture.size = 16;
    let assets = FurAssets::prepare(torus(&TorusParams::default()).unwrap(), &config).unwrap();
    let mut weather = Weather::new(&assets, &config).unwrap();
    // Straight down onto the top of the tube at ring angle 0: U = 0, V = 1/4.
    let uv = weather.splash(&assets.mesh, Vec3::new(1.0, 5.0, 0.02), Vec3::NEG_Y, 0.4, 0.9).expect("a hit");
    assert!((uv - Vec2::new(0.02 / std::f32::consts::TAU, 0.25)).length() < 0.01, "{uv}");
    let texel = weather.mask().at(uv);
    assert!((texel[3] - 0.9).abs() < 1e-6 && (Vec2::new(texel[0], texel[1]) - uv).length() < 1e-6);
    assert!(
        weather.splash(&assets.mesh, Vec3::new(0.0, 5.0, 0.0), Vec3::NEG_Y, 0.4, 0.9).is_none(),
        "the hole misses"
    );
}

#[test]
fn explicit_droplets_in_the_configuration_wet_the_start() {
    use crate::fur::assets::FurAssets;
    use crate::settings::config::Config;
    let config = Config::from_toml(
        "[fur.texture]\nsize = 16\n[[wetness.droplets]]\nuv = [0.5, 0.3]\nradius = 0.05\nwetness = 0.7\n",
        "t",
    )
    .unwrap();
    let assets = FurAssets::prepare(torus(&TorusParams::default()).unwrap(), &config).unwrap();
    let weather = Weather::new(&assets, &config).unwrap();
    assert_eq!(weather.mask().at(Vec2::new(0.5, 0.3)), [0.5, 0.3, 0.05, 0.7]);
    assert!(Config::from_toml("[[wetness.droplets]]\nuv = [0.5, 0.3]\nradius = 0.0\nwetness = 0.7\n", "t")
        .is_err());
}

#[test]
fn the_revision_changes_with_the_texels_and_never_repeats_across_masks() {
    let (mut mask, other) = (open_mask(32), open_mask(32));
    assert_ne!(mask.revision(), other.revision(), "two new masks are told apart");
    let before = mask.revision();
    let _ = (mask.at(Vec2::new(0.5, 0.5)), mask.take_dirty());
    assert_eq!(mask.revision(), before, "reading changes nothing");
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 0.6));
    let wet = mask.revision();
    assert_ne!(wet, before);
    mask.evaporate(0.1, 1.0);
    assert_ne!(mask.revision(), wet, "drying changes it too");
}

#[test]
fn soaking_sets_rho_exactly_and_parts_the_surface_into_round_clumps() {
    let metric = Vec2::new(2.0, 0.5);
    let mut mask = open_mask(128).with_metric(metric);
    mask.blend_droplet(drop(0.3, 0.3, 0.1, 0.9));
    mask.soak(0.05, 0.3, 7);
    let texels = mask.texels();
    assert!(texels.iter().all(|t| t[3] == 0.3), "every texel at ρ = 0.3, the earlier drop overwritten");
    let mut centres: Vec<[u32; 2]> = texels.iter().map(|t| [t[0].to_bits(), t[1].to_bits()]).collect();
    centres.sort();
    centres.dedup();
    // Spacing 2·0.05 on the surface: 1/(0.1/2) × 1/(0.1/0.5) = 20 × 5 cells.
    assert_eq!(centres.len(), 100);
    let mut span = [0.0f32; 2];
    for (i, t) in texels.iter().enumerate() {
        let p = mask.texel_center(i as u32 % 128, i as u32 / 128);
        let c = Vec2::new(t[0], t[1]);
        assert!(mask.distance(p, c) <= t[2], "texel {i} lies outside its clump's radius");
        span = [span[0].max((p.x - c.x).abs()), span[1].max((p.y - c.y).abs())];
    }
    // Round on the surface: 4× longer in V than in U in UV units.
    let aspect = span[1] / span[0];
    assert!((3.0..5.5).contains(&aspect), "clump aspect in UV {aspect}");
    mask.soak(0.05, 0.0, 7);
    assert!(!mask.is_wet() && mask.texels().iter().all(|t| *t == [0.0; 4]), "soaking to 0 dries");
}

#[test]
fn droplets_are_round_in_the_masks_metric() {
    let mut mask = open_mask(64).with_metric(Vec2::new(2.0, 0.5));
    mask.blend_droplet(drop(0.5, 0.5, 0.1, 1.0));
    // Reach: 0.05 along U, 0.2 along V.
    assert!(mask.at(Vec2::new(0.54, 0.5))[3] > 0.0 && mask.at(Vec2::new(0.57, 0.5))[3] == 0.0);
    assert!(mask.at(Vec2::new(0.5, 0.68))[3] > 0.0 && mask.at(Vec2::new(0.5, 0.72))[3] == 0.0);
}

#[test]
fn water_taken_into_a_finer_mask_keeps_its_clumps() {
    let mut coarse = open_mask(64);
    coarse.blend_droplet(drop(0.5, 0.5, 0.1, 0.7));
    let mut fine = open_mask(256);
    fine.take_water(&coarse);
    assert_eq!(fine.at(Vec2::new(0.52, 0.47)), [0.5, 0.5, 0.1, 0.7]);
    assert_eq!(fine.at(Vec2::new(0.5, 0.65)), [0.0; 4]);
    assert!((fine.wet_fraction() - coarse.wet_fraction()).abs() < 0.01, "{}", fine.wet_fraction());
}
