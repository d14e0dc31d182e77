//! How visible an effect is, measured from rendered images: the Rust twins of
//! `../shared/tools/fur_metrics.py`. The background is the corner pixel's colour.

use pelage::RenderedImage;

use pelage_compare::{convolve, gaussian, Picture, Plane};

fn picture(image: &RenderedImage) -> Picture<'_> {
    Picture { width: image.width, height: image.height, rgba: &image.rgba }
}

fn channel(image: &RenderedImage, c: usize) -> Plane {
    let values = image.rgba.chunks(4).map(|p| p[c] as f64).collect();
    Plane { width: image.width as usize, height: image.height as usize, values }
}

fn luminance(image: &RenderedImage) -> Plane {
    pelage_compare::luminance(picture(image))
}

/// scipy.ndimage.uniform_filter(size): a box of `size` pixels, its origin at size/2.
fn box_blur(plane: &Plane, size: usize) -> Plane {
    convolve(plane, &vec![1.0 / size as f64; size], (size / 2) as isize)
}

/// Pixels that differ from the corner (background) colour by more than `tolerance` in some channel.
pub fn foreground(image: &RenderedImage, tolerance: i32) -> Vec<bool> {
    pelage_compare::foreground(picture(image), tolerance)
}

/// FLIP of `test` against `reference` (`pelage_compare`).
pub fn flip(test: &RenderedImage, reference: &RenderedImage) -> f64 {
    pelage_compare::flip(picture(test), picture(reference)).unwrap()
}

/// The fur-scale structure `test` keeps of `reference`'s (`pelage_compare::structure`).
pub fn structure(test: &RenderedImage, reference: &RenderedImage) -> f64 {
    pelage_compare::structure(picture(test), picture(reference)).unwrap()
}

fn same_size(a: &RenderedImage, b: &RenderedImage) {
    assert_eq!((a.width, a.height), (b.width, b.height), "images of different sizes");
}

/// b16: mean absolute RGB difference (0–255) over the fur of either image after a 16-px box blur
/// (8 px below 600 px wide): how different two renders look at the scale of curls and clumps.
pub fn b16(a: &RenderedImage, b: &RenderedImage) -> f64 {
    same_size(a, b);
    let size = if a.width >= 600 { 16 } else { 8 };
    let (fa, fb) = (foreground(a, 10), foreground(b, 10));
    let blurred: Vec<[Plane; 2]> =
        (0..3).map(|c| [box_blur(&channel(a, c), size), box_blur(&channel(b, c), size)]).collect();
    let (mut sum, mut n) = (0.0, 0usize);
    for i in 0..fa.len() {
        if fa[i] || fb[i] {
            sum += blurred.iter().map(|[x, y]| (x.values[i] - y.values[i]).abs()).sum::<f64>() / 3.0;
            n += 1;
        }
    }
    sum / n.max(1) as f64
}

/// Share of the skin-only render's mesh pixels that `image` shows within 3 levels: skin seen
/// through the fur.
pub fn skin_share(image: &RenderedImage, skin: &RenderedImage) -> f64 {
    same_size(image, skin);
    let mesh = foreground(skin, 10);
    let seen = image
        .rgba
        .chunks(4)
        .zip(skin.rgba.chunks(4))
        .zip(&mesh)
        .filter(|((a, b), &m)| m && (0..3).all(|c| (a[c] as i32 - b[c] as i32).abs() <= 3));
    seen.count() as f64 / mesh.iter().filter(|&&m| m).count().max(1) as f64
}

/// Share of the outer fringe — fur pixels of `dry` beyond the skin-only render's mesh — where
/// `image` shows the background within 3 levels.
pub fn fringe_background_share(image: &RenderedImage, dry: &RenderedImage, skin: &RenderedImage) -> f64 {
    same_size(image, dry);
    let (fur, mesh, covered) = (foreground(dry, 10), foreground(skin, 10), foreground(image, 3));
    let fringe: Vec<usize> = (0..fur.len()).filter(|&i| fur[i] && !mesh[i]).collect();
    fringe.iter().filter(|&&i| !covered[i]).count() as f64 / fringe.len().max(1) as f64
}

/// Clump-scale contrast: the std of a difference of Gaussians (σ 1.5 − 12) of the luminance over
/// `dry`'s fur, `wet` ÷ `dry`.
pub fn clump_contrast(wet: &RenderedImage, dry: &RenderedImage) -> f64 {
    same_size(wet, dry);
    let mask = foreground(dry, 10);
    let dog_std = |image: &RenderedImage| {
        let l = luminance(image);
        let (fine, coarse) = (gaussian(&l, 1.5), gaussian(&l, 12.0));
        let d: Vec<f64> =
            (0..mask.len()).filter(|&i| mask[i]).map(|i| fine.values[i] - coarse.values[i]).collect();
        std(&d)
    };
    dog_std(wet) / dog_std(dry)
}

/// Local contrast: the mean std of the 8×8 blocks whose mean is off the background by more than
/// 8 levels, `wet` ÷ `dry`.
pub fn local_contrast(wet: &RenderedImage, dry: &RenderedImage) -> f64 {
    same_size(wet, dry);
    let blocks = |image: &RenderedImage| {
        let l = luminance(image);
        let bg = l.values[0];
        let mut stds = Vec::new();
        for by in 0..l.height / 8 {
            for bx in 0..l.width / 8 {
                let block: Vec<f64> =
                    (0..64).map(|k| l.values[(by * 8 + k / 8) * l.width + bx * 8 + k % 8]).collect();
                if (block.iter().sum::<f64>() / 64.0 - bg).abs() > 8.0 {
                    stds.push(std(&block));
                }
            }
        }
        stds.iter().sum::<f64>() / stds.len().max(1) as f64
    };
    blocks(wet) / blocks(dry)
}

fn std(values: &[f64]) -> f64 {
    let n = values.len().max(1) as f64;
    let mean = values.iter().sum::<f64>() / n;
    (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt()
}
