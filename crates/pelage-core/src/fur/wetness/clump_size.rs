//! How big clumps are on a given fur (docs/METHOD.md, "Clump size follows the fur's length"):
//! radii in fur lengths turned into the mask's UV radii, and the mask's edge that resolves them.

use glam::Vec2;

use super::WetnessConfig;

/// The fewest mask texels a default clump's radius spans: below it clumps become single texels
/// and their outlines stairs.
const MIN_TEXELS_PER_RADIUS: f32 = 3.0;
/// The largest edge the mask is raised to by itself (64 MiB of RGBA32F on the GPU).
pub const MAX_AUTOMATIC_MASK: u32 = 2048;

/// Surface length of one UV unit, the geometric mean of U and V (`uv_stretch` is world length
/// per UV unit along each); 1 where it cannot be measured.
pub fn uv_length(uv_stretch: Vec2) -> f32 {
    let s = uv_stretch;
    if s.x > 0.0 && s.y > 0.0 && s.is_finite() {
        (s.x * s.y).sqrt()
    } else {
        1.0
    }
}

/// `lengths` fur lengths (`fur_length`, mesh units) on the surface as a radius in the mask's
/// metric.
fn in_uv(lengths: f32, fur_length: f32, uv_length: f32) -> f32 {
    lengths * fur_length / uv_length
}

/// The radius of a soaking's or a painting's clumps in the mask's metric: `clump_radius` as
/// written, else `clump_size` fur lengths on the surface.
pub fn clump_radius(config: &WetnessConfig, fur_length: f32, uv_length: f32) -> f32 {
    config.clump_radius.unwrap_or(in_uv(config.clump_size, fur_length, uv_length))
}

/// The mask's edge: `mask_size`, raised to a power of two (at most `MAX_AUTOMATIC_MASK`) until
/// the smallest clump sized in fur lengths — soaking's, unless `clump_radius` is written, and the
/// rain's smallest drop — spans `MIN_TEXELS_PER_RADIUS` texels. Short fur's small clumps need the
/// finer mask; a radius written in UV units is drawn on the mask that was asked for.
pub fn mask_size(config: &WetnessConfig, fur_length: f32, uv_length: f32) -> u32 {
    let soak = match config.clump_radius {
        None => in_uv(config.clump_size, fur_length, uv_length),
        Some(_) => f32::MAX,
    };
    let drop = in_uv(config.rain.drop_radius[0], fur_length, uv_length);
    let smallest = if drop > 0.0 { soak.min(drop) } else { soak };
    let mut size = config.mask_size;
    while size < MAX_AUTOMATIC_MASK && smallest * (size as f32) < MIN_TEXELS_PER_RADIUS {
        size = (size * 2).next_power_of_two().min(MAX_AUTOMATIC_MASK);
    }
    size
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_radius_follows_the_length_and_an_explicit_one_stays() {
        let mut config = WetnessConfig::default();
        let short = clump_radius(&config, 0.06, 4.0);
        assert!((clump_radius(&config, 0.24, 4.0) / short - 4.0).abs() < 1e-5);
        assert!((short - 0.06 / 3.0 / 4.0).abs() < 1e-7);
        config.clump_radius = Some(0.02);
        assert_eq!(clump_radius(&config, 0.06, 4.0), 0.02);
        assert_eq!(uv_length(Vec2::new(4.0, 1.0)), 2.0);
        assert_eq!(uv_length(Vec2::new(f32::NAN, 1.0)), 1.0);
    }

    #[test]
    fn the_mask_is_raised_until_the_smallest_clump_spans_three_texels() {
        let config = WetnessConfig::default();
        // The paper's torus: L0 = 0.233, one UV unit 3.83 long: radius 0.020 UV, 5 texels of 256.
        assert_eq!(mask_size(&config, 0.233, 3.83), 256);
        // A quarter of that length: 1.3 texels at 256, 5.2 at 1024.
        assert_eq!(mask_size(&config, 0.058, 3.83), 1024);
        assert_eq!(mask_size(&config, 1e-6, 3.83), MAX_AUTOMATIC_MASK);
        let odd = WetnessConfig { mask_size: 300, ..WetnessConfig::default() };
        assert_eq!(mask_size(&odd, 0.058, 3.83), 1024, "doubled to the next power of two");
        let written = WetnessConfig { clump_radius: Some(0.002), ..WetnessConfig::default() };
        assert_eq!(mask_size(&written, 0.233, 3.83), 256, "a UV radius as written");
    }

    /// Soaked, then rained on, at 0.03, 0.06 and 0.12 R: the soaking's clump spacing on the
    /// surface and the rain's clump radius, each over L0, and the share of the coat the rain wet.
    fn clumps_over_length(length: f32) -> (f32, f32, f32) {
        use crate::fur::assets::FurAssets;
        use crate::fur::wetness::Weather;
        use crate::input::mesh::{torus, TorusParams};
        use crate::settings::config::Config;
        let mut config = Config::default();
        config.fur.texture.size = 16;
        config.fur.length = Some(length);
        let params = TorusParams::default();
        let assets = FurAssets::prepare(torus(&params).unwrap(), &config).unwrap();
        let l0 = assets.fur_length(&config);
        let wet = |weather: &Weather| {
            let texels = weather.mask().texels().iter().filter(|t| t[3] > 0.0);
            texels.copied().collect::<Vec<[f32; 4]>>()
        };
        config.wetness.initial_soak = 1.0;
        let soaked = wet(&Weather::new(&assets, &config).unwrap());
        let centres: std::collections::HashSet<_> =
            soaked.iter().map(|t| (t[0].to_bits(), t[1].to_bits())).collect();
        let area = 4.0 * std::f32::consts::PI.powi(2) * params.major_radius * params.minor_radius;
        let spacing = (area / centres.len() as f32).sqrt();
        config.wetness.initial_soak = 0.0;
        config.wetness.initial_rain = 2.0;
        let weather = Weather::new(&assets, &config).unwrap();
        let rained = wet(&weather);
        let uv = assets.uv_length();
        let radius = rained.iter().map(|t| t[2]).sum::<f32>() / rained.len() as f32 * uv;
        (spacing / l0, radius / l0, weather.mask().wet_fraction())
    }

    #[test]
    fn clumps_on_the_surface_scale_with_the_fur_length() {
        let long = clumps_over_length(0.12);
        // Soaking parts the surface into cells 2·L0/3 wide; drops are L0/3 to 2L0/3.
        assert!((long.0 - 2.0 / 3.0).abs() < 0.1 && long.1 > 0.3 && long.1 < 0.8, "{long:?}");
        for length in [0.03, 0.06] {
            let (spacing, radius, share) = clumps_over_length(length);
            eprintln!(
                "{length} R: spacing {spacing:.3} L0, drop radius {radius:.3} L0, {share:.2} of the coat wet (0.12 R: {long:?})"
            );
            // Smaller drops fall more often: a shower wets the same share of a short coat.
            assert!(
                (share / long.2 - 1.0).abs() < 0.3,
                "rain at {length} R wet {share:.2} of the coat, not {:.2}",
                long.2
            );
            assert!(
                (spacing / long.0 - 1.0).abs() < 0.3,
                "soaked at {length} R: spacing {spacing} L0 against {}",
                long.0
            );
            assert!(
                (radius / long.1 - 1.0).abs() < 0.3,
                "rain at {length} R: radius {radius} L0 against {}",
                long.1
            );
        }
    }
}
