//! The clump offset of Eq. 5 and Algorithm 2, on the CPU: the reference `common.wgsl` implements.

use glam::Vec2;

use super::WetnessMask;

/// f(h) = (1 − w)·h + w·(1 + ln h / ln N) **[choice, docs/METHOD.md]**: rises from 0 at h = 1/N to 1 at the tip
/// (the paper's printed k = −ln N would fall from 2 to 1, against its Figure 9), 0 below 1/N. N is
/// the fur's own `shells::VOLUME_LAYERS`, not the shells drawn. One layer: f = 1.
pub fn clump_profile(h: f32, layers: u32, w: f32) -> f32 {
    let bent = if layers > 1 { (1.0 + h.ln() / (layers as f32).ln()).max(0.0) } else { 1.0 };
    (1.0 - w) * h + w * bent
}

/// A fragment's clump (Eq. 5, Algorithm 2): where its lookups move to, and whether it is kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clump {
    /// d, added to the colour and geometry lookups.
    pub offset: Vec2,
    /// False where Algorithm 2 discards the fragment.
    pub keep: bool,
}

/// Two texels belong to one clump when their centres are this close (UV units); as in the shader.
pub const CLUMP_IDENTITY: f32 = 1e-5;

/// Which lookup Algorithm 2's step 1 ("ignore pixel from a different clump") tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClumpTest {
    /// **[choice, docs/METHOD.md]** The displaced lookup c_pixel + d: it must lie within r_mask of
    /// c_mask and on a texel of the same clump. Soaked fur parts into converging bundles.
    #[default]
    Displaced,
    /// The first reading: c_pixel itself, inside its own clump by construction, so soaked fur
    /// kept 95 % of its wet fragments and showed no clumps (kept to compare).
    Undisplaced,
}

/// How the offset d contracts a clump's strands towards its centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Contraction {
    /// Eq. 5 as printed: d = a·(c_pixel − c_mask), a = strength·f(h)·ρ. The strand pattern at
    /// distance s from the centre shows at s/(1 + a): at a soaked tip a bundle half as wide.
    Paper,
    /// **[deviation, default]** The exact inverse of a linear contraction: d = a/(1 − a)·(c_pixel −
    /// c_mask), so the pattern at s shows at s·(1 − a) and soaked bundles converge to points at their
    /// tips, as the paper's Figures 1 d and 13 show. Chosen by measurement on the soaked torus
    /// (800×600): skin seen through the fur 40 % of the mesh (dry 12 %) against 28 % for Eq. 5 as
    /// printed, clump-scale contrast ×1.39 against ×1.35.
    #[default]
    Linear,
}

/// The most a linear contraction may reach (1 would divide by zero at a soaked tip).
pub const MAX_CONTRACTION: f32 = 0.97;

/// How clumps are shaped: w and strength of Eq. 5, the contraction and the step-1 test.
#[derive(Debug, Clone, Copy)]
pub struct ClumpParams {
    /// N, the fur's layers.
    pub layers: u32,
    /// w, Eq. 5's shape.
    pub shape: f32,
    /// Eq. 5's strength.
    pub strength: f32,
    /// How the clump contracts with ρ.
    pub contraction: Contraction,
    /// Algorithm 2's first test.
    pub test: ClumpTest,
}

/// The factor d = factor·(c_pixel − c_mask) for a = strength·f(h)·ρ.
pub fn contraction_factor(a: f32, contraction: Contraction) -> f32 {
    match contraction {
        Contraction::Paper => a,
        Contraction::Linear => {
            let a = a.min(MAX_CONTRACTION);
            a / (1.0 - a)
        }
    }
}

/// Algorithm 2, steps 1–3, for the fragment at `c_pixel` (UV) of the layer at height h:
/// d = strength · f(h) · ρ_mask · (c_pixel − c_mask) (Eq. 5; see `Contraction` for the linear
/// variant). Dry texels keep their own coordinates.
/// Distances to the centre are measured in the mask's metric (round clumps on the surface).
pub fn clump_offset(mask: &WetnessMask, c_pixel: Vec2, h: f32, p: ClumpParams) -> Clump {
    let [cu, cv, r, rho] = mask.at(c_pixel);
    if rho == 0.0 {
        return Clump { offset: Vec2::ZERO, keep: true };
    }
    let centre = Vec2::new(cu, cv);
    let a = p.strength * clump_profile(h, p.layers, p.shape) * rho;
    let offset = (c_pixel - centre) * contraction_factor(a, p.contraction);
    let lookup = c_pixel + offset;
    let landing = mask.at(lookup);
    // Step 1: the fragment (or its lookup) left its clump; step 2: the lookup left the wet area.
    let outside = match p.test {
        ClumpTest::Displaced => {
            mask.distance(lookup, centre) > r
                || Vec2::new(landing[0], landing[1]).distance(centre) > CLUMP_IDENTITY
        }
        ClumpTest::Undisplaced => mask.distance(c_pixel, centre) > r,
    };
    Clump { offset, keep: !outside && landing[3] != 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fur::wetness::Droplet;

    /// Eq. 5 as printed (the examples below are worked out for it).
    fn params(strength: f32, test: ClumpTest) -> ClumpParams {
        ClumpParams { layers: 16, shape: 1.0, strength, contraction: Contraction::Paper, test }
    }

    #[test]
    fn the_linear_contraction_is_the_exact_inverse() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        let centre = Vec2::new(0.5, 0.5);
        mask.blend_droplet(Droplet { center: centre, radius: 0.2, wetness: 1.0 });
        let linear = ClumpParams { contraction: Contraction::Linear, ..params(0.5, DISPLACED) };
        // a = 0.5 at the tip: the lookup lies at s/(1 − a) = 2s, so the pattern shows at s·(1 − a).
        let pixel = Vec2::new(0.54, 0.5);
        let clump = clump_offset(&mask, pixel, 1.0, linear);
        assert!((pixel + clump.offset - (centre + (pixel - centre) * 2.0)).length() < 1e-6, "{clump:?}");
        assert_eq!(contraction_factor(0.3, Contraction::Paper), 0.3);
        assert!(
            (contraction_factor(1.0, Contraction::Linear) - MAX_CONTRACTION / (1.0 - MAX_CONTRACTION)).abs()
                < 1e-3
        );
    }

    const DISPLACED: ClumpTest = ClumpTest::Displaced;
    const UNDISPLACED: ClumpTest = ClumpTest::Undisplaced;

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
        let clump = clump_offset(&mask, pixel, 1.0, params(1.0, DISPLACED));
        assert!(clump.keep, "the lookup lands at 0.097 of r = 0.1");
        assert!(clump.offset.dot(pixel - centre) > 0.0, "{clump:?}");
        assert!((clump.offset - (pixel - centre) * 0.8).length() < 1e-5);
        // The root layer of w = 1 fur does not move; a dry texel never moves.
        assert!(clump_offset(&mask, pixel, 1.0 / 16.0, params(1.0, DISPLACED)).offset.length() < 1e-6);
        let dry = clump_offset(&mask, Vec2::new(0.05, 0.05), 1.0, params(1.0, DISPLACED));
        assert_eq!(dry, Clump { offset: Vec2::ZERO, keep: true });
    }

    #[test]
    fn the_displaced_test_discards_lookups_that_leave_the_clump() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        mask.blend_droplet(Droplet { center: Vec2::new(0.5, 0.5), radius: 0.09, wetness: 1.0 });
        // At the tip of soaked fur the lookup lies twice as far out: 0.046 → 0.092 > r, on
        // texel 37 (centre 0.586), still wet: only the displaced test discards it.
        let pixel = Vec2::new(0.546, 0.5);
        assert!(!clump_offset(&mask, pixel, 1.0, params(1.0, DISPLACED)).keep);
        assert!(clump_offset(&mask, pixel, 1.0, params(1.0, UNDISPLACED)).keep, "first reading keeps it");
        // Halfway up (f = 0.75) a fragment 0.045 out looks up 0.079 out: inside, kept.
        assert!(clump_offset(&mask, Vec2::new(0.545, 0.5), 0.5, params(1.0, DISPLACED)).keep);
        // The first reading's step 1: a wet texel's fragment beyond r (texel 37, centre 0.586).
        assert!(mask.at(Vec2::new(0.593, 0.5))[3] > 0.0);
        assert!(!clump_offset(&mask, Vec2::new(0.593, 0.5), 0.5, params(1.0, UNDISPLACED)).keep);
        // Step 2 alone: strength 3 pushes an edge fragment's lookup off the wet disc.
        let edge = clump_offset(&mask, Vec2::new(0.42, 0.5), 1.0, params(3.0, UNDISPLACED));
        assert!(!edge.keep && edge.offset.x < 0.0, "{edge:?}");
    }

    #[test]
    fn lookups_that_land_in_a_neighbouring_clump_are_discarded() {
        let mut mask = WetnessMask::new(64, vec![true; 64 * 64]);
        mask.blend_droplet(Droplet { center: Vec2::new(0.4, 0.5), radius: 0.15, wetness: 1.0 });
        mask.blend_droplet(Droplet { center: Vec2::new(0.6, 0.5), radius: 0.15, wetness: 1.0 });
        // Texels from 0.45 on took the second droplet's centre (a = ρ_drop/ρ_total = 1).
        let pixel = Vec2::new(0.43, 0.5);
        let [cu, _, r, _] = mask.at(pixel);
        assert!((cu - 0.4).abs() < 1e-6, "{cu}");
        let lookup = pixel.x + (pixel.x - cu);
        assert!(lookup - cu < r && (mask.at(Vec2::new(lookup, 0.5))[0] - cu).abs() > 1e-3);
        assert!(!clump_offset(&mask, pixel, 1.0, params(1.0, DISPLACED)).keep, "another clump's texel");
        assert!(clump_offset(&mask, pixel, 1.0, params(1.0, UNDISPLACED)).keep);
    }

    /// At the tip of a soaked mask Algorithm 2 must part the fur into clumps — keep at
    /// most 40 % of the wet fragments (the first reading kept 95 %).
    #[test]
    fn soaked_tips_keep_few_fragments() {
        let mut mask = WetnessMask::new(256, vec![true; 256 * 256]).with_metric(Vec2::new(1.7, 1.0 / 1.7));
        mask.soak(0.02, 1.0, 3);
        let kept = |p: ClumpParams| {
            let n = 400;
            let grid = (0..n * n).map(|i| Vec2::new((i % n) as f32 + 0.37, (i / n) as f32 + 0.61) / n as f32);
            grid.filter(|&c| clump_offset(&mask, c, 1.0, p).keep).count() as f32 / (n * n) as f32
        };
        let (displaced, undisplaced) = (kept(params(1.0, DISPLACED)), kept(params(1.0, UNDISPLACED)));
        let pointed = kept(ClumpParams { contraction: Contraction::Linear, ..params(1.0, DISPLACED) });
        eprintln!("tip layer keeps {pointed:.3} of soaked fragments (Eq. 5 as printed {displaced:.3}, undisplaced {undisplaced:.3})");
        assert!(displaced <= 0.4 && displaced > 0.1, "displaced test keeps {displaced}");
        assert!(pointed < 0.05, "linear contraction: bundles end in points, keeps {pointed}");
        assert!(undisplaced > 0.9, "undisplaced test keeps {undisplaced}");
    }
}
