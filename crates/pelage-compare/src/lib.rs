//! Pelage's ruler: how far a picture of fur is from its reference (`pelage render --reference`,
//! the same fur sampled finely). Two figures, both 0 or 1 when the pictures are the same:
//!
//! - [`flip`]: NVIDIA's LDR-FLIP mean error (0 = identical, 1 = as different as can be), at 67
//!   pixels per degree (a 0.7 m view of a 24-inch 4K screen, FLIP's default);
//! - [`structure`]: the fur-scale detail kept — the standard deviation of a band-pass (difference
//!   of Gaussians, σ 1.5 − 6 px) of the luminance over the reference's fur, the test's ÷ the
//!   reference's. Below 1 the test is blurrier or flatter (strands merged into felt); above 1 it
//!   has detail the reference lacks (noise, dotted slices).
//!
//! Pictures are 8-bit sRGB RGBA, row-major, top row first; alpha is ignored. No GPU API.

#![deny(missing_docs)]

mod planes;

pub use planes::{convolve, foreground, gaussian, luminance, Plane};

/// One picture: its size and `width × height × 4` bytes of sRGB RGBA.
#[derive(Debug, Clone, Copy)]
pub struct Picture<'a> {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// `width × height` pixels of four bytes, sRGB red, green, blue and alpha.
    pub rgba: &'a [u8],
}

impl<'a> Picture<'a> {
    /// A picture of this size, or why the bytes are not one.
    pub fn new(width: u32, height: u32, rgba: &'a [u8]) -> Result<Picture<'a>, String> {
        let expected = (width as usize).checked_mul(height as usize).and_then(|n| n.checked_mul(4));
        if width == 0 || height == 0 || expected != Some(rgba.len()) {
            return Err(format!("{width}×{height} RGBA needs {expected:?} bytes, got {}", rgba.len()));
        }
        Ok(Picture { width, height, rgba })
    }

    fn rgb(&self) -> Vec<u8> {
        self.rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect()
    }
}

/// What `compare` measures of a test picture against its reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// FLIP's mean error over the picture.
    pub flip: f64,
    /// Fur-scale structure kept, test ÷ reference (1 = all of it).
    pub structure: f64,
    /// FLIP's error per pixel, row-major (what `heatmap` colours).
    pub error_map: Vec<f32>,
}

/// Pixels per degree of visual angle FLIP assumes (its default).
pub const PIXELS_PER_DEGREE: f32 = 67.0;

/// Both figures; the pictures must have one size.
pub fn compare(test: Picture, reference: Picture) -> Result<Comparison, String> {
    same_size(test, reference)?;
    let (flip, error_map) = flip_map(test, reference);
    Ok(Comparison { flip, structure: structure(test, reference)?, error_map })
}

/// FLIP's mean error of `test` against `reference`.
pub fn flip(test: Picture, reference: Picture) -> Result<f64, String> {
    same_size(test, reference)?;
    Ok(flip_map(test, reference).0)
}

fn flip_map(test: Picture, reference: Picture) -> (f64, Vec<f32>) {
    let image = |p: Picture| nv_flip::FlipImageRgb8::with_data(p.width, p.height, &p.rgb());
    let map = nv_flip::flip(image(reference), image(test), PIXELS_PER_DEGREE);
    let mean = nv_flip::FlipPool::from_image(&map).mean() as f64;
    (mean, map.to_vec())
}

/// The error map as a picture (RGBA): FLIP's magma colours, black for none, yellow-white for most.
pub fn heatmap(width: u32, height: u32, error_map: &[f32]) -> Vec<u8> {
    let map = nv_flip::FlipImageFloat::with_data(width, height, error_map);
    map.apply_color_lut(&nv_flip::magma_lut())
        .to_vec()
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect()
}

/// Fur-scale structure kept: std of the band-pass (σ 1.5 − 6 px) of `test`'s luminance over the
/// reference's fur (pixels more than 10 levels off its corner colour), ÷ the reference's own.
pub fn structure(test: Picture, reference: Picture) -> Result<f64, String> {
    same_size(test, reference)?;
    let mask = foreground(reference, 10);
    if !mask.iter().any(|&m| m) {
        return Err("the reference shows no fur (every pixel is the background's colour)".into());
    }
    let band = |p: Picture| {
        let l = luminance(p);
        let (fine, coarse) = (gaussian(&l, 1.5), gaussian(&l, 6.0));
        let values: Vec<f64> =
            (0..mask.len()).filter(|&i| mask[i]).map(|i| fine.values[i] - coarse.values[i]).collect();
        std(&values)
    };
    let reference_band = band(reference);
    if reference_band == 0.0 {
        return Err("the reference's fur is one flat colour: no structure to keep".into());
    }
    Ok(band(test) / reference_band)
}

fn same_size(a: Picture, b: Picture) -> Result<(), String> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(format!(
            "the pictures differ in size: {}×{} against {}×{}",
            a.width, a.height, b.width, b.height
        ));
    }
    Ok(())
}

fn std(values: &[f64]) -> f64 {
    let n = values.len().max(1) as f64;
    let mean = values.iter().sum::<f64>() / n;
    (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt()
}

#[cfg(test)]
mod tests;
