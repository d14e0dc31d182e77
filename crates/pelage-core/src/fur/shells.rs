//! Layer heights and the layer offset v_offset(h) = β(h) + φ(h) (docs/METHOD.md, "Layers", "Strand dynamics",
//! "Curls"). This is the CPU reference of what `common.wgsl` computes per vertex.

use glam::Vec3;

/// The most shells a render may draw (a reference takes up to this many; `reference`).
pub const MAX_LAYERS: u32 = 1024;

/// The fur's own layer count **\[choice\]**: the volume every sampling draws is the paper's N = 16
/// layer fur made continuous. Eq. 5's clump profile f(h) takes ln N with this N (the bend starts at
/// h = 1/16 whatever is drawn), and a slab 1/16 of the fur deep has the geometry texture's opacity
/// (s samples each take α' = 1 − (1 − α)^(16/s)). With N tied to the shells drawn, as the paper
/// writes it, 128 shells would draw other clumps and a denser coat than 16 — not the same fur
/// sampled finely, so no count could be judged against a finer one.
pub const VOLUME_LAYERS: u32 = 16;

/// The fewest and most layers of the geometry texture (`texture_layers`).
pub const TEXTURE_LAYERS: (u32, u32) = (64, 256);

/// The geometry texture's budget, bytes (two bytes a texel, a third more for the mip levels).
pub const TEXTURE_BUDGET: u64 = 256 << 20;

/// The geometry texture's layers for `layers` shells on a `tile`-texel tile: the height resolution
/// the strands are stored at (their tips and taper), apart from how many shells are drawn. The
/// power of two at or above the shells, from 64 (every layer of a 16-, 32- or 64-shell draw at its
/// exact height, 8 MB at the default 256² tile) to 256, then halved until it fits
/// `TEXTURE_BUDGET` (a large tile keeps fewer), never below 16.
pub fn texture_layers(layers: u32, tile: u32) -> u32 {
    let (fewest, most) = TEXTURE_LAYERS;
    let mut count = layers.max(1).checked_next_power_of_two().unwrap_or(most).clamp(fewest, most);
    let per_layer = (tile as u64).pow(2) * 2 * 4 / 3;
    while count > 16 && per_layer * count as u64 > TEXTURE_BUDGET {
        count /= 2;
    }
    count
}

/// Normalized height of layer n of N: h = (1+n)/N, so h ∈ (0, 1] and never 0.
pub fn layer_height(n: u32, layer_count: u32) -> f32 {
    (1 + n) as f32 / layer_count as f32
}

/// Which middle control point the strand's quadratic Bézier uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlPoint {
    /// docs/METHOD.md's choice: p_root + ½L0·n, so the layers are evenly spaced at rest.
    #[default]
    Midpoint,
    /// The paper taken literally: p0, which bunches the layers towards the tip.
    Literal,
    /// (p_root + p)/2: the strand is the straight line to its tip, so every layer shifts linearly
    /// with h — the tangent-space displacement of Lengyel et al. 2001, the paper's Figure 6 (b).
    Straight,
}

/// What the curl radius Kα is measured in (docs/METHOD.md, "Curls").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CurlUnits {
    /// **[choice, docs/METHOD.md]** Units of R, the mesh's bounding radius (half its bounding box's
    /// diagonal), the radius the fur length is a fraction of: Figure 7's numbers as printed.
    #[default]
    BoundingRadius,
    /// The first reading: units of the fur length L0. Every Figure 7 curl then stays under the
    /// spacing between strands and the four styles render alike (kept to compare).
    FurLength,
}

impl CurlUnits {
    /// Kα in mesh units, for a mesh of bounding radius R and fur length L0.
    pub fn scale(self, radius: f32, bounding_radius: f32, fur_length: f32) -> f32 {
        match self {
            CurlUnits::BoundingRadius => radius * bounding_radius,
            CurlUnits::FurLength => radius * fur_length,
        }
    }
}

/// The surface frame and strand state at one vertex.
#[derive(Debug, Clone, Copy)]
pub struct StrandFrame {
    /// The surface normal.
    pub normal: Vec3,
    /// The tangent (along u).
    pub tangent: Vec3,
    /// The bitangent (along v).
    pub bitangent: Vec3,
    /// p − p0: how far the simulated tip has left its rest position.
    pub tip_delta: Vec3,
}

/// Curl parameters in absolute units: Kα in mesh units (see `CurlUnits::scale`), and the wetness ρ at
/// the vertex.
#[derive(Debug, Clone, Copy)]
pub struct Curl {
    /// K, the curl's radius.
    pub radius: f32,
    /// α, the curl's frequency.
    pub frequency: f32,
    /// ρ at the vertex.
    pub wetness: f32,
}

/// β(h): the Bézier strand's point at h, relative to the root.
pub fn beta(h: f32, fur_length: f32, f: &StrandFrame, control: ControlPoint) -> Vec3 {
    let (along, bend) = match control {
        ControlPoint::Midpoint => (h, h * h),
        ControlPoint::Literal => (2.0 * h - h * h, h * h),
        ControlPoint::Straight => (h, h),
    };
    f.normal * (along * fur_length) + f.tip_delta * bend
}

/// dβ/dh.
pub fn beta_derivative(h: f32, fur_length: f32, f: &StrandFrame, control: ControlPoint) -> Vec3 {
    let (along, bend) = match control {
        ControlPoint::Midpoint => (1.0, 2.0 * h),
        ControlPoint::Literal => (2.0 - 2.0 * h, 2.0 * h),
        ControlPoint::Straight => (1.0, 1.0),
    };
    f.normal * (along * fur_length) + f.tip_delta * bend
}

/// φ(h) = α(h)(cos(ωh)u + sin(ωh)v), α(h) = (1 − ρ)Kα·h.
pub fn curl_offset(h: f32, f: &StrandFrame, c: &Curl) -> Vec3 {
    let alpha = (1.0 - c.wetness) * c.radius * h;
    let angle = c.frequency * h;
    (f.tangent * angle.cos() + f.bitangent * angle.sin()) * alpha
}

/// dφ/dh.
pub fn curl_derivative(h: f32, f: &StrandFrame, c: &Curl) -> Vec3 {
    let k = (1.0 - c.wetness) * c.radius;
    let (s, co) = (c.frequency * h).sin_cos();
    let w = c.frequency * h;
    (f.tangent * (co - w * s) + f.bitangent * (s + w * co)) * k
}

/// v_offset(h) = β(h) + φ(h).
pub fn vertex_offset(h: f32, fur_length: f32, f: &StrandFrame, c: &Curl, control: ControlPoint) -> Vec3 {
    beta(h, fur_length, f, control) + curl_offset(h, f, c)
}

/// The shading tangent T: the normalized derivative of the whole offset, falling back to the
/// normal where the derivative vanishes (the literal control point at h = 1 with the strand at rest).
pub fn strand_tangent(h: f32, fur_length: f32, f: &StrandFrame, c: &Curl, control: ControlPoint) -> Vec3 {
    (beta_derivative(h, fur_length, f, control) + curl_derivative(h, f, c))
        .try_normalize()
        .unwrap_or(f.normal)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRAME: StrandFrame =
        StrandFrame { normal: Vec3::Y, tangent: Vec3::X, bitangent: Vec3::Z, tip_delta: Vec3::ZERO };
    const STRAIGHT: Curl = Curl { radius: 0.0, frequency: 0.0, wetness: 0.0 };

    #[test]
    fn heights_are_one_over_n_to_one() {
        assert_eq!(layer_height(0, 16), 1.0 / 16.0);
        assert_eq!(layer_height(15, 16), 1.0);
        assert_eq!(layer_height(0, 1), 1.0);
    }

    #[test]
    fn the_texture_keeps_every_drawn_height_within_its_budget() {
        assert_eq!(texture_layers(16, 256), 64, "16 shells: each at its exact texture layer");
        assert_eq!(texture_layers(1, 256), 64);
        assert_eq!(texture_layers(100, 256), 128);
        assert_eq!(texture_layers(1024, 256), 256, "a reference is capped at 256");
        // A 2048² tile is 10.7 MB a layer with its mips: 16 layers fit the budget, 32 do not.
        assert_eq!(texture_layers(64, 2048), 16);
        assert!(texture_layers(u32::MAX, 1024) <= 64, "no overflow, within the budget");
        for tile in [8, 256, 1024, 2048] {
            let layers = texture_layers(1024, tile) as u64;
            assert!((tile as u64).pow(2) * 2 * 4 / 3 * layers <= TEXTURE_BUDGET || layers == 16);
        }
    }

    #[test]
    fn beta_at_rest() {
        for n in 0..8 {
            let h = layer_height(n, 8);
            assert_eq!(beta(h, 0.5, &FRAME, ControlPoint::Midpoint), Vec3::Y * (h * 0.5));
            let literal = beta(h, 0.5, &FRAME, ControlPoint::Literal);
            assert!((literal - Vec3::Y * ((2.0 * h - h * h) * 0.5)).length() < 1e-6);
        }
        assert_eq!(strand_tangent(1.0, 0.5, &FRAME, &STRAIGHT, ControlPoint::Literal), Vec3::Y);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let frame = StrandFrame { tip_delta: Vec3::new(0.1, -0.05, 0.2), ..FRAME };
        let curl = Curl { radius: 0.05, frequency: 7.2, wetness: 0.3 };
        for control in [ControlPoint::Midpoint, ControlPoint::Literal, ControlPoint::Straight] {
            for h in [0.1f32, 0.5, 0.9] {
                let e = 1e-3;
                let numeric = (vertex_offset(h + e, 0.5, &frame, &curl, control)
                    - vertex_offset(h - e, 0.5, &frame, &curl, control))
                    / (2.0 * e);
                let analytic = beta_derivative(h, 0.5, &frame, control) + curl_derivative(h, &frame, &curl);
                assert!((numeric - analytic).length() < 1e-3, "{control:?} h={h}: {numeric} vs {analytic}");
            }
        }
    }

    #[test]
    fn curl_follows_its_formula_and_vanishes_when_wet() {
        let curl = Curl { radius: 0.04, frequency: 2.3, wetness: 0.25 };
        let h = 0.7;
        let expected = 0.75 * 0.04 * h * ((2.3f32 * h).cos() * Vec3::X + (2.3f32 * h).sin() * Vec3::Z);
        assert!((curl_offset(h, &FRAME, &curl) - expected).length() < 1e-7);
        let soaked = Curl { wetness: 1.0, ..curl };
        assert_eq!(curl_offset(h, &FRAME, &soaked), Vec3::ZERO);
    }
}
