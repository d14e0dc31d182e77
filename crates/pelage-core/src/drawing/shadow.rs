//! Self-shadowing (beyond the paper): a deep opacity map (Yuksel & Keyser 2008) seen from the light.
//!
//! Passes from a directional light, orthographic over the furry mesh's bounding sphere: the depth
//! of the skin (an ordinary shadow map: the skin is opaque), the depth z0 of the fur's outer
//! envelope (the outermost shell), then every fragment of the fur layers adds its optical depth
//! σ = −ln(1 − α) to one of four channels by its depth behind z0. A fragment of the main view sums
//! the channels in front of it (interpolating within its own) less a bias, and is lit by
//! T = exp(−κ·σ), or not at all behind the skin. The paper's γ stays as an option.

use glam::{Mat4, Vec3, Vec4};
use serde::{Deserialize, Serialize};

/// `[shadows]`: self-shadowing by a deep opacity map from the light.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ShadowConfig {
    /// Fur shadows itself and the skin under it; off: lit everywhere (γ alone darkens inner layers).
    pub enabled: bool,
    /// How dark full shadow is: 0 none, 1 black.
    pub strength: f32,
    /// κ: optical depth per unit of accumulated −ln(1 − α); 1 is physical, less lets more through.
    pub opacity: f32,
    /// Edge of the opacity map, texels.
    pub resolution: u32,
    /// Fur layers drawn into the opacity map (opacity-corrected to stand for all N).
    pub layers: u32,
    /// Depth a receiver's own fur is skipped by, in fur lengths: no self-shadow acne.
    pub bias: f32,
    /// Where the shells read the map: per fragment, or per vertex of each layer.
    pub receivers: ShadowReceivers,
}

/// Where the shells read the light's map. The skin and the fins always read it per fragment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShadowReceivers {
    /// `vertex` on a CPU rasterizer (lavapipe, llvmpipe, SwiftShader), `fragment` on a GPU.
    #[default]
    Auto,
    /// Every shell fragment takes its own tap: the map's full detail, strand-scale shade. On
    /// lavapipe the receivers cost about a quarter of the frame whatever the tap (one or three,
    /// filtered or not, half or 8-bit texels; 16 layers), the whole feature 1.38× (BENCHMARKS.md).
    Fragment,
    /// Each shell vertex takes the tap, its fragments interpolate it: shadow at the mesh's
    /// resolution (what falls across a triangle is smoothed). On lavapipe the receivers cost
    /// +4–11 % of the frame, the whole feature 1.02× (BENCHMARKS.md).
    Vertex,
}

impl ShadowReceivers {
    /// Whether the shells read the map per vertex, on an adapter that is (or is not) a CPU.
    pub fn per_vertex(self, cpu_adapter: bool) -> bool {
        match self {
            ShadowReceivers::Auto => cpu_adapter,
            ShadowReceivers::Fragment => false,
            ShadowReceivers::Vertex => true,
        }
    }
}

impl Default for ShadowConfig {
    fn default() -> Self {
        ShadowConfig {
            enabled: true,
            strength: 0.8,
            opacity: 0.5,
            resolution: 256,
            layers: 8,
            bias: 0.1,
            receivers: ShadowReceivers::Auto,
        }
    }
}

/// The light's view: orthographic along `toward_light` (unit, from the surface to the light),
/// framing a sphere of `radius` around `center`, depth 0 to 1 over the sphere's diameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightView {
    /// World → the light's clip space.
    pub view_projection: Mat4,
    /// World units per unit of light depth.
    pub depth_scale: f32,
}

impl LightView {
    /// The view along `toward_light` framing the sphere of `radius` around `center`.
    pub fn fit(toward_light: Vec3, center: Vec3, radius: f32) -> LightView {
        let l = toward_light.normalize_or(Vec3::Y);
        let radius = radius.max(1e-6);
        let eye = center + l * (2.0 * radius);
        let view =
            crate::Camera { eye, target: center, fov_y: 1.0, aspect: 1.0, near: radius, far: 3.0 * radius }
                .view();
        // Orthographic, right-handed view (looking down −z), depth 0 at `radius` to 1 at 3·radius.
        let (near, depth) = (radius, 2.0 * radius);
        let projection = Mat4::from_cols(
            Vec4::new(1.0 / radius, 0.0, 0.0, 0.0),
            Vec4::new(0.0, 1.0 / radius, 0.0, 0.0),
            Vec4::new(0.0, 0.0, -1.0 / depth, 0.0),
            Vec4::new(0.0, 0.0, -near / depth, 1.0),
        );
        LightView { view_projection: projection * view, depth_scale: depth }
    }

    /// Upper depths (light depth units, behind z0) of the map's first three channels for fur
    /// `fur_length` long; the fourth takes everything deeper (the far side, the skin).
    pub fn channel_depths(&self, fur_length: f32) -> [f32; 3] {
        CHANNEL_DEPTHS.map(|d| d * fur_length / self.depth_scale)
    }
}

/// The channels' upper depths in fur lengths: the outer fur, the middle, down to the skin at a
/// slant (a light at 60° crosses two fur lengths of fur).
pub const CHANNEL_DEPTHS: [f32; 3] = [0.3, 0.8, 2.0];

/// σ = −ln(1 − α), capped where a strand is opaque.
pub fn optical_depth(alpha: f32) -> f32 {
    (-(1.0 - alpha.clamp(0.0, 1.0)).max(MIN_TRANSMISSION).ln()).max(0.0)
}

/// The least a single fur fragment lets through (caps σ at −ln of it).
pub const MIN_TRANSMISSION: f32 = 1.0 / 64.0;

/// The accumulated σ in front of depth `dz` behind z0, from the four channels (`channel_depths`),
/// each taken to be spread evenly over its depth range; the fourth spans as deep as the third.
pub fn opacity_at(channels: [f32; 4], depths: [f32; 3], dz: f32) -> f32 {
    let last = depths[2] + (depths[2] - depths[1]);
    let bounds = [0.0, depths[0], depths[1], depths[2], last];
    (0..4)
        .map(|k| {
            let (lo, hi) = (bounds[k], bounds[k + 1]);
            channels[k] * ((dz - lo) / (hi - lo)).clamp(0.0, 1.0)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_light_view_holds_the_sphere() {
        for l in [Vec3::Y, Vec3::new(0.4, 0.8, 0.45), Vec3::new(-1.0, 0.1, 0.0), Vec3::NEG_Y] {
            let center = Vec3::new(1.0, -2.0, 0.5);
            let view = LightView::fit(l, center, 1.5);
            for d in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X, -Vec3::Y, -Vec3::Z] {
                let p = view.view_projection.project_point3(center + d * 1.5);
                assert!(p.abs().max_element() <= 1.0 + 1e-4 && p.z >= -1e-4, "{l} {d}: {p}");
            }
            // Nearer the light, smaller depth.
            let near = view.view_projection.project_point3(center + l.normalize() * 1.0).z;
            let far = view.view_projection.project_point3(center - l.normalize() * 1.0).z;
            assert!(near < far && (far - near - 2.0 / 3.0).abs() < 1e-4, "{near} {far}");
        }
    }

    #[test]
    fn auto_reads_the_map_per_vertex_on_a_cpu_only() {
        assert!(ShadowReceivers::Auto.per_vertex(true));
        assert!(!ShadowReceivers::Auto.per_vertex(false));
        for cpu in [false, true] {
            assert!(ShadowReceivers::Vertex.per_vertex(cpu));
            assert!(!ShadowReceivers::Fragment.per_vertex(cpu));
        }
        assert_eq!(ShadowConfig::default().receivers, ShadowReceivers::Auto);
    }

    #[test]
    fn opacity_grows_with_depth_through_the_channels() {
        let depths = [0.1, 0.3, 0.6];
        let channels = [1.0, 2.0, 3.0, 16.0];
        assert_eq!(opacity_at(channels, depths, 0.0), 0.0, "at the envelope nothing is in front");
        assert!((opacity_at(channels, depths, 0.05) - 0.5).abs() < 1e-6, "half the first channel");
        assert!((opacity_at(channels, depths, 0.3) - 3.0).abs() < 1e-6);
        assert_eq!(opacity_at(channels, depths, 5.0), 22.0, "behind everything: all of it");
        let mut last = 0.0;
        for i in 0..100 {
            let o = opacity_at(channels, depths, i as f32 * 0.01);
            assert!(o >= last);
            last = o;
        }
        assert_eq!(optical_depth(0.0), 0.0);
        assert!((optical_depth(0.5) - std::f32::consts::LN_2).abs() < 1e-6);
        assert!((optical_depth(1.0) - 64f32.ln()).abs() < 1e-5, "opaque fur is capped");
    }
}
