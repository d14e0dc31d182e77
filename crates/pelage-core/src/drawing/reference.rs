//! The reference a picture of fur is judged against: the same fur sampled finely, its continuum
//! limit (`pelage render --reference`). Everything in the configuration stays but how the fur's
//! height is sampled: many shells, every one drawn (no LOD), each at its own height alone (no
//! samples within a slab, no fins), back to front, rendered at `supersample`× the size and
//! averaged down in linear light. Because the fur's volume does not depend on the shells drawn
//! (`shells::VOLUME_LAYERS`), more shells draw the same fur, and a reference converges.

use crate::drawing::shell_order::ShellOrder;
use crate::input::color_texture::srgb_to_linear;
use crate::settings::config::Config;

/// Shell counts a reference tries in turn, doubling until the picture stops changing.
pub const REFERENCE_LAYERS: [u32; 3] = [256, 512, 1024];

/// The supersampling of a reference (each pixel the mean of 2 × 2).
pub const REFERENCE_SUPERSAMPLE: u32 = 2;

/// FLIP between two successive references below which the finer is taken as converged.
pub const CONVERGED_FLIP: f64 = 0.02;

/// `config` drawn as its reference with `layers` shells, `supersample`× the picture's size; an
/// error names what to lower when that size is past what a picture may be.
pub fn reference_config(config: &Config, layers: u32, supersample: u32) -> Result<Config, String> {
    let mut c = config.clone();
    c.fur.layers = layers;
    c.lod.enabled = false;
    c.fins.enabled = false;
    c.output.shell_order = ShellOrder::BackToFront;
    c.output.msaa = 1;
    c.output.float_blending = true;
    let (width, height) = (config.output.width, config.output.height);
    let most = crate::settings::tunables::MAX_PICTURE_EDGE;
    match (width.checked_mul(supersample), height.checked_mul(supersample)) {
        (Some(w), Some(h)) if w <= most && h <= most => (c.output.width, c.output.height) = (w, h),
        _ => {
            return Err(format!(
                "the reference of a {width}×{height} picture is drawn at {supersample}× that, past {most} pixels; lower output.width/height to {} or less",
                most / supersample.max(1)
            ))
        }
    }
    Ok(c)
}

/// `factor`² pixels of an 8-bit sRGB RGBA picture averaged into one, in linear light (a
/// supersampled picture brought down to its size); a width or height that is not a multiple of
/// `factor` loses its last partial row or column.
pub fn downsample(width: u32, height: u32, rgba: &[u8], factor: u32) -> Vec<u8> {
    let (w, h, f) = (width as usize, height as usize, factor.max(1) as usize);
    let linear: Vec<f32> = (0..256).map(|v| srgb_to_linear(v as f32 / 255.0)).collect();
    let mut out = Vec::with_capacity(w / f * (h / f) * 4);
    for y in 0..h / f {
        for x in 0..w / f {
            let mut sum = [0.0f32; 4];
            for dy in 0..f {
                let row = (y * f + dy) * w;
                for dx in 0..f {
                    let p = &rgba[(row + x * f + dx) * 4..][..4];
                    for c in 0..3 {
                        sum[c] += linear[p[c] as usize];
                    }
                    sum[3] += p[3] as f32 / 255.0;
                }
            }
            let n = (f * f) as f32;
            let to_byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            out.extend([0, 1, 2].map(|c| to_byte(linear_to_srgb(sum[c] / n))));
            out.push(to_byte(sum[3] / n));
        }
    }
    out
}

fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reference_samples_finely_and_keeps_the_fur() {
        let mut config = Config::default();
        (config.wetness.initial_soak, config.fur.curl_radius) = (0.7, 0.03);
        let reference = reference_config(&config, 512, 2).unwrap();
        assert_eq!(reference.fur.layers, 512);
        assert!(!reference.lod.enabled && !reference.fins.enabled && reference.output.float_blending);
        assert_eq!((reference.output.width, reference.output.height), (1600, 1200));
        // The fur itself is untouched: the same wetness, curls, texture and camera.
        assert_eq!(reference.wetness, config.wetness);
        assert_eq!((reference.fur.curl_radius, &reference.fur.texture), (0.03, &config.fur.texture));
        assert_eq!(reference.camera, config.camera);
        config.output.width = 8000;
        let err = reference_config(&config, 512, 2).unwrap_err();
        assert!(err.contains("lower output.width/height to 4096"), "{err}");
    }

    #[test]
    fn downsampling_averages_in_linear_light() {
        // A 2×2 checker of black and white becomes one pixel of linear half grey (sRGB 188).
        let checker = [0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255];
        assert_eq!(downsample(2, 2, &checker, 2), vec![188, 188, 188, 255]);
        let flat = vec![77u8; 6 * 4 * 4];
        assert_eq!(downsample(6, 4, &flat, 2), vec![77u8; 3 * 2 * 4], "a flat colour stays");
        assert_eq!(downsample(6, 4, &flat, 1), flat, "a factor of 1 changes nothing");
        assert_eq!(downsample(5, 3, &vec![9u8; 5 * 3 * 4], 2).len(), 2 * 4, "partial rows go");
    }
}
