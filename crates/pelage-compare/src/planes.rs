//! Single-channel image planes and the filters the ruler needs, written to match scipy.ndimage
//! (reflecting borders, Gaussians truncated at 4σ), so its figures agree with NumPy tooling.

use crate::Picture;

/// A single-channel image, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Plane {
    /// Values across.
    pub width: usize,
    /// Values down.
    pub height: usize,
    /// `width × height` values, top row first.
    pub values: Vec<f64>,
}

/// Rec. 709 luminance of the sRGB bytes (0–255, not linearized: what the eye's contrast follows).
pub fn luminance(p: Picture) -> Plane {
    let values = p
        .rgba
        .chunks_exact(4)
        .map(|c| 0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64)
        .collect();
    Plane { width: p.width as usize, height: p.height as usize, values }
}

/// Pixels that differ from the corner (background) colour by more than `tolerance` in some channel.
pub fn foreground(p: Picture, tolerance: i32) -> Vec<bool> {
    let bg = &p.rgba[..3];
    p.rgba.chunks_exact(4).map(|c| (0..3).any(|i| (c[i] as i32 - bg[i] as i32).abs() > tolerance)).collect()
}

/// Index reflected into 0..n the way scipy.ndimage's default mode ("reflect") does.
fn reflect(i: isize, n: usize) -> usize {
    let n = n as isize;
    let period = 2 * n;
    let m = i.rem_euclid(period);
    (if m < n { m } else { period - 1 - m }) as usize
}

/// Separable filter with `weights` centred at `origin`, along rows then columns.
pub fn convolve(plane: &Plane, weights: &[f64], origin: isize) -> Plane {
    let (w, h) = (plane.width, plane.height);
    let pass = |src: &[f64], along_rows: bool| -> Vec<f64> {
        let mut out = vec![0.0; w * h];
        for y in 0..h {
            for x in 0..w {
                out[y * w + x] = weights
                    .iter()
                    .enumerate()
                    .map(|(k, &wt)| {
                        let o = k as isize - origin;
                        let (sx, sy) = if along_rows {
                            (reflect(x as isize + o, w), y)
                        } else {
                            (x, reflect(y as isize + o, h))
                        };
                        wt * src[sy * w + sx]
                    })
                    .sum();
            }
        }
        out
    };
    let rows = pass(&plane.values, true);
    Plane { width: w, height: h, values: pass(&rows, false) }
}

/// scipy.ndimage.gaussian_filter(sigma), truncated at 4σ.
pub fn gaussian(plane: &Plane, sigma: f64) -> Plane {
    let radius = (4.0 * sigma + 0.5) as isize;
    let mut weights: Vec<f64> =
        (-radius..=radius).map(|i| (-(i * i) as f64 / (2.0 * sigma * sigma)).exp()).collect();
    let sum: f64 = weights.iter().sum();
    weights.iter_mut().for_each(|w| *w /= sum);
    convolve(plane, &weights, radius)
}
