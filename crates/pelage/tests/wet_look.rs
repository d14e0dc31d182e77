//! The wet look (docs/METHOD.md, "Rendering"): wet fur darkens as Lekner and Dorf's model of a wet
//! rough surface says, and packed wet clumps keep their strands.

mod common;

use common::*;
use pelage::core::drawing::shading::WET_REFLECTANCE;
use pelage::core::input::color_texture::srgb_to_linear;
use pelage::{Config, RenderedImage};

/// Mean linear luminance of the pixels `dry` covers (its fur: skin and background are black).
fn fur_luminance(image: &RenderedImage, dry: &RenderedImage) -> f64 {
    let linear = |p: &[u8]| {
        let [r, g, b] = [p[0], p[1], p[2]].map(|c| f64::from(srgb_to_linear(c as f32 / 255.0)));
        0.2126 * r + 0.7152 * g + 0.0722 * b
    };
    let (sum, count) = image
        .rgba
        .chunks(4)
        .zip(dry.rgba.chunks(4))
        .filter(|(_, d)| d[..3].iter().any(|&c| c > 8))
        .fold((0.0, 0usize), |(sum, count), (p, _)| (sum + linear(p), count + 1));
    sum / count as f64
}

/// The torus in one grey of linear albedo `albedo`, only its fur lit, no highlight.
fn grey_torus(albedo: f32) -> Config {
    let mut config = fur_only(&Config::default());
    (config.output.width, config.output.height, config.fur.layers) = (160, 120, 8);
    config.dynamics.enabled = false;
    let folder = std::env::temp_dir().join(format!("pelage-wet-look-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join(format!("grey-{albedo}.png"));
    // The sRGB byte whose linear value is nearest the albedo.
    let byte = (0..=255u8)
        .min_by_key(|&b| ((srgb_to_linear(b as f32 / 255.0) - albedo).abs() * 1e6) as u32)
        .unwrap();
    pelage::core::output::write_png(&path, 4, 4, &[byte, byte, byte, 255].repeat(16)).unwrap();
    config.fur.color_texture = Some(path);
    config
}

#[test]
fn wet_fur_darkens_as_lekner_and_dorf_predict() {
    let Some(ctx) = gpu() else { return };
    for albedo in [0.2f32, 0.5, 0.8] {
        let mut config = grey_torus(albedo);
        let dry = render(ctx, &config);
        // Wet all over without clumps (`wetness.global`): the darkening alone.
        config.wetness.global = 1.0;
        let wet = render(ctx, &config);
        let ratio = fur_luminance(&wet, &dry) / fur_luminance(&dry, &dry);
        let r = f64::from(WET_REFLECTANCE);
        let model = (1.0 - r) / (1.0 - r * f64::from(albedo));
        eprintln!("albedo {albedo}: wet/dry {ratio:.3}, Lekner and Dorf {model:.3}");
        assert!(
            (ratio / model - 1.0).abs() < 0.04,
            "albedo {albedo}: wet/dry {ratio:.3}, the model {model:.3}"
        );
        // Soaked into clumps, the coat departs from the model: the clumps open gaps onto the
        // (here black) skin, and their strands' tone varies about the same mean.
        config.wetness.global = 0.0;
        config.wetness.initial_soak = 1.0;
        let soaked = fur_luminance(&render(ctx, &config), &dry) / fur_luminance(&dry, &dry);
        eprintln!("  soaked into clumps: wet/dry {soaked:.3}");
        assert!(soaked < ratio, "clumps show the skin between them: {soaked:.3} against {ratio:.3}");
    }
}

/// Luminance of an image, row-major.
fn luminance(image: &RenderedImage) -> Vec<f64> {
    image.rgba.chunks(4).map(|p| 0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64).collect()
}

/// The mean of `k` × `k` boxes around every pixel (clamped at the borders).
fn box_mean(v: &[f64], w: usize, h: usize, k: usize) -> Vec<f64> {
    let r = (k / 2) as isize;
    let at = |x: isize, y: isize| {
        v[(y.clamp(0, h as isize - 1) as usize) * w + x.clamp(0, w as isize - 1) as usize]
    };
    (0..h * w)
        .map(|i| {
            let (x, y) = ((i % w) as isize, (i / w) as isize);
            let mut sum = 0.0;
            for dy in -r..=r {
                for dx in -r..=r {
                    sum += at(x + dx, y + dy);
                }
            }
            sum / (k * k) as f64
        })
        .collect()
}

/// Strand-scale gradient energy: the squared gradient of what a 5 × 5 box blur takes away, mean
/// over the pixels where `inside` holds.
fn strand_energy(image: &RenderedImage, inside: &[bool]) -> f64 {
    let (w, h) = (image.width as usize, image.height as usize);
    let l = luminance(image);
    let blur = box_mean(&l, w, h, 5);
    let d: Vec<f64> = l.iter().zip(&blur).map(|(a, b)| a - b).collect();
    let (mut sum, mut count) = (0.0, 0);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            if inside[y * w + x] {
                let gx = (d[y * w + x + 1] - d[y * w + x - 1]) * 0.5;
                let gy = (d[(y + 1) * w + x] - d[(y - 1) * w + x]) * 0.5;
                (sum, count) = (sum + gx * gx + gy * gy, count + 1);
            }
        }
    }
    sum / count as f64
}

/// Spot close up (its texture, the default fur), soaked to `soak`.
fn spot_close(soak: f32, fur_only_lit: bool) -> RenderedImage {
    let ctx = gpu().expect("checked by the caller");
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models");
    let mut config = Config::default();
    (config.output.width, config.output.height) = (400, 300);
    config.fur.color_texture = Some(models.join("spot_texture.png"));
    config.camera.distance = Some(1.0);
    config.wetness.initial_soak = soak;
    if fur_only_lit {
        config = fur_only(&config);
    }
    render_mesh(ctx, &config, &models.join("spot_triangulated.obj"))
}

#[test]
fn a_soaked_tuft_shows_its_strands() {
    if gpu().is_none() {
        return;
    }
    // Inside the soaked tufts: every pixel within 5 of it covered by fur (black skin, no highlight).
    let covered = spot_close(1.0, true);
    let (w, h) = (covered.width as usize, covered.height as usize);
    let l = luminance(&covered);
    let inside: Vec<bool> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            (x >= 5 && y >= 5 && x + 5 < w && y + 5 < h)
                && (y - 5..=y + 5).all(|yy| (x - 5..=x + 5).all(|xx| l[yy * w + xx] > 40.0))
        })
        .collect();
    let share = inside.iter().filter(|&&i| i).count() as f64 / inside.len() as f64;
    let (dry, soaked) = (spot_close(0.0, false), spot_close(1.0, false));
    write_picture("pelage-wet-look", "spot-close-dry", &dry);
    write_picture("pelage-wet-look", "spot-close-soaked", &soaked);
    let ratio = strand_energy(&soaked, &inside) / strand_energy(&dry, &inside);
    eprintln!("inside the tufts ({:.0}% of the frame): strand detail {ratio:.1}x dry fur's", share * 100.0);
    // Measured: 2.7× with one tone and one tangent per tuft (smooth sheets), 9.5× with each
    // strand's tone and its run toward the tuft's tip.
    assert!(share > 0.2, "the close-up shows few tufts: {share:.2}");
    assert!(ratio > 5.0, "a soaked tuft's strands do not show: {ratio:.1}x dry fur's detail");
}

/// The torus seen from its side at fur length `length` R, soaked to `soak`, only the fur lit:
/// the top of its outline over the middle of the frame, a row per column (the topmost fur pixel),
/// less its 31-column running mean (the outline's own curve). The roughness of that: tufts.
fn outline_roughness(length: f32, soak: f32, clump_size: f32) -> f64 {
    let ctx = gpu().expect("checked by the caller");
    let mut config = fur_only(&Config::default());
    (config.output.width, config.output.height) = (960, 480);
    config.fur.length = Some(length);
    config.dynamics.enabled = false;
    (config.camera.pitch, config.camera.yaw, config.camera.distance) = (0.0, Some(0.0), Some(3.2));
    config.wetness.initial_soak = soak;
    config.wetness.clump_size = clump_size;
    let image = render(ctx, &config);
    write_picture("pelage-wet-look", &format!("outline-{length}-{soak}-{clump_size}"), &image);
    let (w, h) = (image.width as usize, image.height as usize);
    let covered =
        |x: usize, y: usize| image.rgba[(y * w + x) * 4..][..3].iter().map(|&c| c as u32).sum::<u32>() > 30;
    let top: Vec<f64> =
        (w * 3 / 10..w * 7 / 10).map(|x| (0..h).find(|&y| covered(x, y)).unwrap_or(h) as f64).collect();
    let k = 15;
    let residual: Vec<f64> = (0..top.len())
        .map(|i| {
            let window = &top[i.saturating_sub(k)..(i + k + 1).min(top.len())];
            top[i] - window.iter().sum::<f64>() / window.len() as f64
        })
        .collect();
    let mean = residual.iter().sum::<f64>() / residual.len() as f64;
    (residual.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / residual.len() as f64).sqrt()
}

#[test]
fn soaked_fur_shows_pointed_tufts_at_every_length() {
    if gpu().is_none() {
        return;
    }
    let size = pelage::core::fur::wetness::WetnessConfig::default().clump_size;
    let mut soaked = Vec::new();
    for length in [0.03, 0.06, 0.12] {
        let (dry, wet) = (outline_roughness(length, 0.0, size), outline_roughness(length, 1.0, size));
        eprintln!("{length} R: the outline's roughness {dry:.2} px dry, {wet:.2} soaked");
        // Measured: 2.4×, 3.0× and 2.3× dry's.
        assert!(
            wet > 1.5 * dry,
            "soaked at {length} R, the outline shows no tufts: {wet:.2} px against {dry:.2} dry"
        );
        soaked.push(wet);
    }
    assert!(soaked[0] < soaked[1] && soaked[1] < soaked[2], "tufts grow with the fur: {soaked:?}");
    // Clumps wider than the fur is long (2.5 L0, the size short fur had before clumps followed
    // the length) lie flat: 0.66× dry's roughness.
    let flat = outline_roughness(0.03, 1.0, 2.5);
    assert!(flat < 1.5 * outline_roughness(0.03, 0.0, size), "flat clumps read as tufts: {flat:.2}");
}
