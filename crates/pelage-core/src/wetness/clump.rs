//! The clump offset of Eq. 5 and Algorithm 2, on the CPU: the reference `common.wgsl` implements.

use glam::Vec2;

use super::WetnessMask;

/// f(h) = (1 − w)·h + w·(1 + ln h / ln N) **[choice, SPEC]**: rises from 0 at h = 1/N to 1 at the tip
/// (the paper's printed k = −ln N would fall from 2 to 1, against its Figure 9). One layer: f = 1.
pub fn clump_profile(h: f32, layers: u32, w: f32) -> f32 {
    let bent = if layers > 1 { 1.0 + h.ln() / (layers as f32).ln() } else { 1.0 };
    (1.0 - w) * h + w * bent
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clump {
    /// d, added to the colour and geometry lookups.
    pub offset: Vec2,
    /// False where Algorithm 2 discards the fragment.
    pub keep: bool,
}

/// Two texels belong to one clump when their centres are this close (UV units); as in the shader.
pub const CLUMP_IDENTITY: f32 = 1e-5;

/// How clumps are shaped: w and strength of Eq. 5, and whether step 2 also separates clumps.
#[derive(Debug, Clone, Copy)]
pub struct ClumpParams {
    pub layers: u32,
    pub shape: f32,
    pub strength: f32,
    pub separate: bool,
}

/// Algorithm 2, steps 1–3, for the fragment at `c_pixel` (UV) of the layer at height h:
/// d = strength · f(h) · ρ_mask · (c_pixel − c_mask). Dry texels keep their own coordinates.
pub fn clump_offset(mask: &WetnessMask, c_pixel: Vec2, h: f32, p: ClumpParams) -> Clump {
    let [cu, cv, r, rho] = mask.at(c_pixel);
    if rho == 0.0 {
        return Clump { offset: Vec2::ZERO, keep: true };
    }
    let centre = Vec2::new(cu, cv);
    if c_pixel.distance(centre) > r {
        return Clump { offset: Vec2::ZERO, keep: false };
    }
    let offset = (c_pixel - centre) * (p.strength * clump_profile(h, p.layers, p.shape) * rho);
    let landing = mask.at(c_pixel + offset);
    let other_clump = p.separate && Vec2::new(landing[0], landing[1]).distance(centre) > CLUMP_IDENTITY;
    Clump { offset, keep: landing[3] != 0.0 && !other_clump }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wetness::Droplet;

    fn params(strength: f32) -> ClumpParams {
        ClumpParams { layers: 16, shape: 1.0, strength, separate: false }
    }

    #[test]
    fn profile_ends_as_spec_says() {
        for n in [4u32, 16, 64] {
            assert!(clump_profile(1.0 / n as f32, n, 1.0).abs() < 1e-6);
            assert!((clump_profile(1.0, n, 1.0) - 1.0).abs() < 1e-6);
            for k in 1..=n {
                let h = k as f32 / n as f32;
                assert!((clump_profile(h, n, 0.0) - h).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn offset_points_away_from_the_centre_and_dry_fur_stays() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        let centre = Vec2::new(0.5, 0.5);
        mask.blend_droplet(Droplet { center: centre, radius: 0.1, wetness: 0.8 });
        let pixel = Vec2::new(0.55, 0.52);
        let clump = clump_offset(&mask, pixel, 1.0, params(1.0));
        assert!(clump.keep);
        assert!(clump.offset.dot(pixel - centre) > 0.0, "{clump:?}");
        assert!((clump.offset - (pixel - centre) * 0.8).length() < 1e-5);
        // The root layer of w = 1 fur does not move; a dry texel never moves.
        assert!(clump_offset(&mask, pixel, 1.0 / 16.0, params(1.0)).offset.length() < 1e-6);
        let dry = clump_offset(&mask, Vec2::new(0.05, 0.05), 1.0, params(1.0));
        assert_eq!(dry, Clump { offset: Vec2::ZERO, keep: true });
    }

    #[test]
    fn fragments_outside_their_clump_or_leaving_the_wet_area_are_discarded() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        mask.blend_droplet(Droplet { center: Vec2::new(0.5, 0.5), radius: 0.09, wetness: 1.0 });
        // Texel 37 (centre 0.586) is wet, but a fragment at its outer edge lies beyond r: step 1.
        assert!(mask.at(Vec2::new(0.593, 0.5))[3] > 0.0);
        assert!(!clump_offset(&mask, Vec2::new(0.593, 0.5), 0.5, params(1.0)).keep);
        assert!(clump_offset(&mask, Vec2::new(0.52, 0.5), 0.5, params(1.0)).keep);
        // Strength 3 pushes the lookup of an edge fragment beyond the wet disc: step 2.
        let edge = clump_offset(&mask, Vec2::new(0.42, 0.5), 1.0, params(3.0));
        assert!(!edge.keep && edge.offset.x < 0.0, "{edge:?}");
    }

    #[test]
    fn separated_clumps_discard_lookups_that_land_in_a_neighbour() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        mask.blend_droplet(Droplet { center: Vec2::new(0.4, 0.5), radius: 0.1, wetness: 1.0 });
        mask.blend_droplet(Droplet { center: Vec2::new(0.6, 0.5), radius: 0.1, wetness: 1.0 });
        // A fragment of the left clump near the boundary looks up inside the right clump.
        let pixel = Vec2::new(0.48, 0.5);
        let [cu, ..] = mask.at(pixel);
        assert!((cu - 0.4).abs() < 1e-6 || (cu - 0.6).abs() < 1e-6);
        assert!(clump_offset(&mask, pixel, 1.0, params(1.0)).keep, "SPEC's step 2: still wet, kept");
        let separate = ClumpParams { separate: true, ..params(1.0) };
        assert!(!clump_offset(&mask, pixel, 1.0, separate).keep, "separated: it left its clump");
    }
}
