//! Sampling the fur's height as the screen needs: the number of shells drawn follows the fur's
//! projected length in pixels (the layer LOD), and each shell's fragment samples its slab of the
//! fur as often as its strands move sideways there (`slab_samples`).
//!
//! The count is continuous. With n (≥ 1, ≤ N) layers wanted, ⌈n⌉ are drawn at heights
//! h_i = 1 − (⌈n⌉ − 1 − i)/n: the outermost stays at h = 1, so the silhouette does not move, and
//! the spacing is 1/n. The innermost layer fades in by n − (⌈n⌉ − 1), so a camera moving in or out
//! sees the shells slide rather than pop. Each drawn layer's alpha is opacity-corrected,
//! α' = 1 − (1 − α)^(N/n), so that n layers stack to the coverage N layers give.

use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};

use crate::FrameView;

/// `[lod]`: how many shells to draw, and how finely each samples its slab, by the fur's size on screen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LodConfig {
    /// Follow the projected fur length; off draws every layer at every distance.
    pub enabled: bool,
    /// Never fewer layers than this (nor more than `fur.layers`).
    pub min_layers: u32,
    /// Pixels of projected fur length per layer drawn: 1 puts the shells one pixel apart at the
    /// silhouette, where closer layers cannot be told apart.
    pub pixels_per_layer: f32,
    /// The most samples one shell's fragment takes through its slab of the fur, where its strands
    /// move sideways there (1: the shell's own height alone, as the paper draws it).
    pub sub_samples: u32,
    /// Texels of the fur tile a strand's lookup may move between two samples.
    pub sub_texels: f32,
    /// Pixels on screen a strand's lookup may move between two samples, where a texel of the
    /// tile is smaller than a pixel (far fur needs no more samples than the screen shows).
    pub sub_pixels: f32,
}

impl Default for LodConfig {
    fn default() -> Self {
        LodConfig {
            enabled: true,
            min_layers: 4,
            pixels_per_layer: 1.0,
            sub_samples: 12,
            sub_texels: 1.0,
            sub_pixels: 0.25,
        }
    }
}

/// The fur's length on screen, in pixels, at the point of the furry mesh nearest the camera:
/// `fur_length` (world units, the mesh placed by `model`, a rigid motion) seen from `view` at the
/// distance of the nearest point of the sphere around the mesh (`center`, `radius` in mesh units).
pub fn projected_fur_pixels(
    view: &FrameView,
    model: Mat4,
    (center, radius): (Vec3, f32),
    fur_length: f32,
) -> f32 {
    let center = model.transform_point3(center);
    let nearest = ((center - view.eye).length() - radius).max(view.near);
    let focal = view.viewport.y * 0.5 * view.focal_y;
    fur_length * focal / nearest
}

impl LodConfig {
    /// The most samples per shell fragment: `sub_samples`, or 1 with the LOD off.
    pub fn sub_samples(&self) -> u32 {
        if self.enabled {
            self.sub_samples.max(1)
        } else {
            1
        }
    }

    /// n, the layers wanted for fur `pixels` long on screen, out of `layers` (N).
    pub fn layers(&self, layers: u32, pixels: f32) -> f32 {
        let full = layers as f32;
        if !self.enabled || !pixels.is_finite() {
            return full;
        }
        let floor = (self.min_layers.max(1) as f32).min(full);
        (pixels / self.pixels_per_layer).clamp(floor, full)
    }
}

/// How many samples one shell's fragment takes through its slab of the fur (`slab_samples` in
/// common.wgsl computes the same): its lookups sweep `texels` of the fur tile there (the view
/// ray's parallax, the bend and curl, the clump's contraction), and a pixel spans
/// `texels_per_pixel` of the tile. One sample each `sub_texels` of the tile, or each `sub_pixels`
/// on screen where that takes fewer (far fur), at least 1 and at most `sub_samples()`.
pub fn slab_samples(texels: f32, texels_per_pixel: f32, lod: &LodConfig) -> u32 {
    let pixels = texels / texels_per_pixel.max(1e-6);
    let wanted = (texels / lod.sub_texels).min(pixels / lod.sub_pixels);
    wanted.ceil().clamp(1.0, lod.sub_samples() as f32) as u32
}

/// How many instances draw n layers: ⌈n⌉.
pub fn drawn(layers: f32) -> u32 {
    layers.ceil().max(1.0) as u32
}

/// Layer i of n: its height h and the fade of the innermost (1 elsewhere). The shell shader does
/// the same (`shell_layer` in common.wgsl); this is the reference the tests hold it to.
pub fn layer(i: u32, layers: f32) -> (f32, f32) {
    let k = drawn(layers) as f32;
    let h = 1.0 - (k - 1.0 - i as f32) / layers;
    let fade = if i == 0 { layers - (k - 1.0) } else { 1.0 };
    (h, fade)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Camera, CameraConfig};

    #[test]
    fn whole_layer_counts_are_the_shells_of_that_count() {
        for n in [1u32, 4, 12, 32] {
            for i in 0..n {
                let (h, fade) = layer(i, n as f32);
                assert!((h - (i + 1) as f32 / n as f32).abs() < 1e-5, "n {n} layer {i}: h {h}");
                assert_eq!(fade, 1.0);
            }
        }
    }

    #[test]
    fn the_count_changes_continuously() {
        // Just past a whole count a new innermost layer appears near the root with no weight; the
        // others move by a hair: nothing pops.
        let (below, above) = (6.0f32, 6.0 + 1e-3);
        assert_eq!((drawn(below), drawn(above)), (6, 7));
        let (h0, fade0) = layer(0, above);
        assert!(h0 < 1e-3 && fade0 < 2e-3, "new layer: h {h0}, fade {fade0}");
        for i in 0..6 {
            let (a, _) = layer(i, below);
            let (b, _) = layer(i + 1, above);
            assert!((a - b).abs() < 1e-3, "layer {i}: {a} vs {b}");
        }
        assert_eq!(layer(6, above).0, 1.0, "the outermost stays at the tips");
    }

    #[test]
    fn a_slab_takes_no_fewer_samples_closer_up() {
        let lod = LodConfig::default();
        assert_eq!(slab_samples(0.0, 2.0, &lod), 1, "a slab the lookups do not cross: one sample");
        assert_eq!(slab_samples(100.0, 0.5, &lod), 12, "capped at sub_samples");
        assert_eq!(
            slab_samples(100.0, 0.5, &LodConfig { enabled: false, ..lod.clone() }),
            1,
            "the LOD off: the paper's one"
        );
        // The same sweep seen closer (fewer texels a pixel): never fewer samples.
        for texels in [0.5f32, 1.5, 3.0, 6.0, 20.0] {
            let mut last = 0;
            for texels_per_pixel in [8.0f32, 4.0, 2.0, 1.0, 0.5, 0.25] {
                let n = slab_samples(texels, texels_per_pixel, &lod);
                assert!(n >= last, "{texels} texels at {texels_per_pixel} a pixel: {n} after {last}");
                last = n;
            }
        }
        // Close up the texels decide (one each), far away the pixels (one each quarter pixel).
        assert_eq!(slab_samples(3.0, 0.5, &lod), 3);
        assert_eq!(slab_samples(3.0, 8.0, &lod), 2);
    }

    #[test]
    fn the_count_follows_the_projected_length() {
        let lod = LodConfig::default();
        assert_eq!(lod.layers(32, 100.0), 32.0, "close: all of them");
        assert_eq!(lod.layers(32, 10.0), 10.0);
        assert_eq!(lod.layers(32, 0.5), 4.0, "never below min_layers");
        assert_eq!(lod.layers(2, 0.5), 2.0, "nor above N");
        assert_eq!(LodConfig { enabled: false, ..lod }.layers(32, 0.5), 32.0);
        // Farther away, fewer pixels: a zoom-out never asks for more layers.
        let center = (Vec3::ZERO, 1.0);
        let mut last = f32::MAX;
        for d in [3.0f32, 4.0, 6.0, 10.0, 20.0] {
            let config = CameraConfig { distance: Some(d), ..Default::default() };
            let camera = Camera::orbit(Vec3::ZERO, &config, 1.0, 1.0);
            let pixels = projected_fur_pixels(&camera.frame_view(600), Mat4::IDENTITY, center, 0.2);
            assert!(pixels < last, "distance {d}: {pixels} px");
            last = pixels;
        }
        // At distance 3 the nearest point is 2 away: 0.2 × 300 / tan(17.5°) / 2.
        let camera =
            Camera::orbit(Vec3::ZERO, &CameraConfig { distance: Some(3.0), ..Default::default() }, 1.0, 1.0);
        let pixels = projected_fur_pixels(&camera.frame_view(600), Mat4::IDENTITY, center, 0.2);
        assert!((pixels - 0.2 * 300.0 / (17.5f32).to_radians().tan() / 2.0).abs() < 1e-3, "{pixels}");
    }
}
