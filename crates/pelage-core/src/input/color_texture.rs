//! The fur colour texture (K_color in the Kajiya-Kay model), sampled at the mesh UV.

use std::path::Path;

use crate::rng::hash2;

/// RGBA8 texels in sRGB, row-major from the top-left (as image files store them).
#[derive(Debug, Clone, PartialEq)]
pub struct ColorTexture {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// RGBA8, sRGB, top row first.
    pub rgba: Vec<u8>,
}

/// Why a texture could not be made or read.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct TextureError {
    /// The file.
    pub path: String,
    /// Why.
    pub reason: String,
}

impl ColorTexture {
    /// Reads an image file (PNG or JPEG) within the pictures' caps.
    pub fn load(path: &Path) -> Result<ColorTexture, TextureError> {
        let bytes = crate::input::files::read_regular(path, crate::input::files::MAX_IMAGE_BYTES, "texture")
            .map_err(|e| TextureError { path: e.path, reason: e.reason })?;
        let image = crate::input::picture::decode(&bytes, "colour texture")
            .map_err(|e| TextureError {
                path: path.display().to_string(),
                reason: format!("{e} (expected a PNG or JPEG image)"),
            })?
            .to_rgba8();
        Ok(ColorTexture { width: image.width(), height: image.height(), rgba: image.into_raw() })
    }

    /// A soft two-tone coat: warm tan and dark brown mixed by tileable value noise, so patches
    /// stay continuous across the UV border.
    pub fn procedural(size: u32, seed: u64) -> ColorTexture {
        let mut rgba = Vec::with_capacity((size * size * 4) as usize);
        for y in 0..size {
            for x in 0..size {
                let (u, v) = (x as f32 / size as f32, y as f32 / size as f32);
                let n = 0.6 * periodic_noise(u, v, 4, seed) + 0.4 * periodic_noise(u, v, 9, seed + 1);
                rgba.extend(coat_tone(n));
                rgba.push(255);
            }
        }
        ColorTexture { width: size, height: size, rgba }
    }
}

/// The procedural coat's two tones for a noise value `n` in [0, 1]: light below 0.42, dark above
/// 0.62, blended between (sRGB bytes).
pub fn coat_tone(n: f32) -> [u8; 3] {
    let light = [0.80f32, 0.62, 0.42];
    let dark = [0.36f32, 0.22, 0.13];
    let t = smoothstep(0.42, 0.62, n);
    std::array::from_fn(|c| ((light[c] + (dark[c] - light[c]) * t) * 255.0).round() as u8)
}

/// An sRGB-encoded value in [0, 1] as linear light (IEC 61966-2-1).
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Value noise on a `period`×`period` lattice that wraps, evaluated at (u, v) ∈ [0, 1)².
fn periodic_noise(u: f32, v: f32, period: i32, seed: u64) -> f32 {
    let (x, y) = (u * period as f32, v * period as f32);
    let (x0, y0) = (x.floor() as i32, y.floor() as i32);
    let (fx, fy) = (smoothstep(0.0, 1.0, x - x0 as f32), smoothstep(0.0, 1.0, y - y0 as f32));
    let at = |i: i32, j: i32| hash2(i.rem_euclid(period), j.rem_euclid(period), seed);
    let top = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * fx;
    let bottom = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * fx;
    top + (bottom - top) * fy
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn procedural_coat_is_two_toned_and_tiles() {
        let tex = ColorTexture::procedural(64, 7);
        let red: Vec<u8> = tex.rgba.chunks(4).map(|p| p[0]).collect();
        let (lo, hi) = (*red.iter().min().unwrap(), *red.iter().max().unwrap());
        assert!(hi - lo > 60, "two tones expected, red spans {lo}..{hi}");
        let edge: i32 = (0..64).map(|y| (red[y * 64] as i32 - red[y * 64 + 63] as i32).abs()).max().unwrap();
        assert!(edge < 40, "left and right edges must nearly meet, max step {edge}");
        assert_eq!(tex, ColorTexture::procedural(64, 7));
    }

    #[test]
    fn a_file_that_is_not_an_image_names_itself() {
        let path = std::env::temp_dir().join(format!("pelage-not-an-image-{}.png", std::process::id()));
        std::fs::write(&path, b"not a png").unwrap();
        let message = ColorTexture::load(&path).unwrap_err().to_string();
        std::fs::remove_file(&path).unwrap();
        assert!(message.contains("pelage-not-an-image") && message.contains("PNG or JPEG"), "{message}");
    }
}
