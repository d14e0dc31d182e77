//! One style map over the UV square: linear values per texel, sampled with bilinear filtering and
//! wrapping like the renderer's repeat sampler, read from and written to PNG (8- or 16-bit).

use std::path::Path;

use glam::Vec2;
use image::ImageEncoder as _;

use super::MapKind;
use crate::input::color_texture::TextureError;
use crate::output::write_atomic;

/// The largest side a map keeps; bigger ones are resampled down (and the user told).
pub const MAX_MAP_SIDE: u32 = 4096;

/// Row-major texels from v = 0 (the top row of the image file), `channels` floats each, in the
/// map's own units: fractions for length, density, curl and clumpiness, the comb's tangent-space
/// (x, y) in [−1, 1] for direction, sRGB in [0, 1] for the tip colour.
#[derive(Debug, Clone, PartialEq)]
pub struct StyleMap {
    /// Texels across.
    pub width: u32,
    /// Texels down.
    pub height: u32,
    /// Values a texel.
    pub channels: usize,
    /// `width × height × channels` values, row by row, top row first.
    pub values: Vec<f32>,
}

impl StyleMap {
    /// A map of `kind` holding its neutral value everywhere (what no map means).
    pub fn neutral(kind: MapKind, width: u32, height: u32) -> StyleMap {
        let channels = kind.channels();
        let values = kind.neutral()[..channels].repeat(width as usize * height as usize);
        StyleMap { width, height, channels, values }
    }

    /// The texel at column `x`, row `y`.
    pub fn texel(&self, x: u32, y: u32) -> &[f32] {
        let at = (y as usize * self.width as usize + x as usize) * self.channels;
        &self.values[at..at + self.channels]
    }

    /// (See `texel`.)
    pub fn texel_mut(&mut self, x: u32, y: u32) -> &mut [f32] {
        let at = (y as usize * self.width as usize + x as usize) * self.channels;
        &mut self.values[at..at + self.channels]
    }

    /// Bilinear between texel centres, wrapping at the UV square's edges; channels past
    /// `channels` read 0. `a + (b − a)·t` keeps a constant map exactly constant.
    pub fn sample(&self, uv: Vec2) -> [f32; 4] {
        let (w, h) = (self.width as i64, self.height as i64);
        // Wrapped into [0, 1) first, so any UV (a huge one, an infinite one: NaN → 0) is a texel.
        let wrap_uv = |t: f32| {
            let t = t.rem_euclid(1.0);
            if t.is_finite() {
                t
            } else {
                0.0
            }
        };
        let x = wrap_uv(uv.x) * self.width as f32 - 0.5;
        let y = wrap_uv(uv.y) * self.height as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (tx, ty) = (x - x0, y - y0);
        let wrap = |i: i64, n: i64| i.rem_euclid(n) as u32;
        let (xa, xb) = (wrap(x0 as i64, w), wrap(x0 as i64 + 1, w));
        let (ya, yb) = (wrap(y0 as i64, h), wrap(y0 as i64 + 1, h));
        let mut out = [0.0; 4];
        for (c, o) in out.iter_mut().enumerate().take(self.channels) {
            let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
            let top = lerp(self.texel(xa, ya)[c], self.texel(xb, ya)[c], tx);
            let bottom = lerp(self.texel(xa, yb)[c], self.texel(xb, yb)[c], tx);
            *o = lerp(top, bottom, ty);
        }
        out
    }

    /// This map bilinearly resampled to `width` × `height` (texel centres onto texel centres).
    pub fn resampled(&self, width: u32, height: u32) -> StyleMap {
        let mut out = StyleMap { width, height, channels: self.channels, values: Vec::new() };
        out.values.reserve(width as usize * height as usize * self.channels);
        for y in 0..height {
            for x in 0..width {
                let uv = Vec2::new((x as f32 + 0.5) / width as f32, (y as f32 + 0.5) / height as f32);
                out.values.extend_from_slice(&self.sample(uv)[..self.channels]);
            }
        }
        out
    }

    /// Decodes an image file's bytes as a map of `kind`: grey maps read the image's luminance,
    /// direction its red and green, the tip colour its RGB (8-bit sRGB, as colour textures are).
    pub fn decode(kind: MapKind, bytes: &[u8]) -> Result<StyleMap, String> {
        // The size is checked from the header before anything is decoded (`picture::decode`);
        // a map is resampled to MAX_MAP_SIDE a side anyway.
        let image = crate::input::picture::decode(bytes, "style map")
            .map_err(|e| format!("{e} (expected a PNG, 8- or 16-bit)"))?;
        let (width, height) = (image.width(), image.height());
        let sixteen = matches!(image.color().bytes_per_pixel() / image.color().channel_count(), 2);
        if width == 0 || height == 0 {
            return Err("the image is empty".into());
        }
        let values: Vec<f32> = match kind {
            MapKind::TipColor if sixteen => {
                return Err("a tip colour is an 8-bit sRGB image, like the colour texture, and this one is \
                            16-bit: save it as 8-bit RGB"
                    .into())
            }
            MapKind::TipColor => image.to_rgb8().into_raw().into_iter().map(|b| b as f32 / 255.0).collect(),
            MapKind::Direction if sixteen => image
                .to_rgb16()
                .pixels()
                .flat_map(|p| [p[0], p[1]].map(|v| comb_from(v as f32, 32768.0, 32767.0)))
                .collect(),
            MapKind::Direction => image
                .to_rgb8()
                .pixels()
                .flat_map(|p| [p[0], p[1]].map(|v| comb_from(v as f32, 128.0, 127.0)))
                .collect(),
            _ if sixteen => image.to_luma16().into_raw().into_iter().map(|v| v as f32 / 65535.0).collect(),
            _ => image.to_luma8().into_raw().into_iter().map(|v| v as f32 / 255.0).collect(),
        };
        Ok(StyleMap { width, height, channels: kind.channels(), values })
    }

    /// Reads a map of `kind` from `path`; errors name the file and the `[groom]` key.
    pub fn load(kind: MapKind, path: &Path) -> Result<StyleMap, TextureError> {
        let what = format!("groom.{} map", kind.name());
        let bytes = crate::input::files::read_regular(path, crate::input::files::MAX_IMAGE_BYTES, &what)
            .map_err(|e| TextureError { path: e.path, reason: e.reason })?;
        StyleMap::decode(kind, &bytes)
            .map_err(|e| TextureError { path: path.display().to_string(), reason: format!("{what}: {e}") })
    }

    /// Encodes as PNG: data maps as 16-bit (grey, or RGB with blue 0 for direction) so a reload
    /// gives the same values to 1/65535; the tip colour as 8-bit sRGB.
    pub fn encode(&self, kind: MapKind) -> Result<Vec<u8>, String> {
        let mut encoded = Vec::new();
        let encoder = image::codecs::png::PngEncoder::new(&mut encoded);
        let unit = |v: f32| (v.clamp(0.0, 1.0) * 65535.0).round() as u16;
        let (samples, colour): (Vec<u8>, _) = match kind {
            MapKind::TipColor => (
                self.values.iter().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect(),
                image::ExtendedColorType::Rgb8,
            ),
            MapKind::Direction => (
                self.values
                    .chunks_exact(2)
                    .flat_map(|c| [comb_to(c[0]), comb_to(c[1]), 0])
                    .flat_map(u16::to_ne_bytes)
                    .collect(),
                image::ExtendedColorType::Rgb16,
            ),
            _ => (
                self.values.iter().map(|&v| unit(v)).flat_map(u16::to_ne_bytes).collect(),
                image::ExtendedColorType::L16,
            ),
        };
        encoder.write_image(&samples, self.width, self.height, colour).map_err(|e| e.to_string())?;
        Ok(encoded)
    }

    /// Writes the map as the PNG a preset's `[groom]` reads for `kind`.
    pub fn save(&self, kind: MapKind, path: &Path) -> Result<(), String> {
        let bytes = self.encode(kind).map_err(|e| format!("{}: {e}", path.display()))?;
        write_atomic(path, &bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
    }
}

/// A direction channel's stored value → comb component: `zero` is no comb, ±`span` the extremes.
fn comb_from(v: f32, zero: f32, span: f32) -> f32 {
    ((v - zero) / span).clamp(-1.0, 1.0)
}

fn comb_to(c: f32) -> u16 {
    (32768.0 + c.clamp(-1.0, 1.0) * 32767.0).round() as u16
}
