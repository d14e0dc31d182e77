//! Shared by the image tests: one headless GPU context, scenes loaded from `tests/scenes/*.toml`,
//! and golden-image comparison that writes `-actual` and `-difference` images when it fails.

#![allow(dead_code)]

pub mod metrics;

#[allow(unused_imports)]
pub use metrics::{flip, structure};

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::torus;
use pelage::{Config, FurAssets, GpuContext, RenderedImage};

/// The context for all tests in this binary; the adapter comes from WGPU_BACKEND / WGPU_ADAPTER_NAME.
/// Without an adapter the tests fail (they must not pass by doing nothing), unless
/// PELAGE_SKIP_GPU_TESTS=1 says to skip them.
pub fn gpu() -> Option<&'static GpuContext> {
    static CONTEXT: OnceLock<Option<GpuContext>> = OnceLock::new();
    CONTEXT
        .get_or_init(|| match GpuContext::headless() {
            Ok(ctx) => Some(ctx),
            Err(e) if std::env::var("PELAGE_SKIP_GPU_TESTS").is_ok_and(|v| v == "1") => {
                eprintln!("skipping GPU tests: {e}");
                None
            }
            Err(e) => panic!("{e} (set PELAGE_SKIP_GPU_TESTS=1 to skip GPU tests)"),
        })
        .as_ref()
}

pub fn scene_path(name: &str, extension: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes").join(format!("{name}.{extension}"))
}

pub fn scene_config(name: &str) -> Config {
    // Some scenes name the shared test models beside the repository, outside their folder.
    Config::load_with(&scene_path(name, "toml"), PathPolicy::Anywhere).unwrap_or_else(|e| panic!("{e}"))
}

/// `presets/NAME.toml`.
pub fn preset_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets").join(format!("{name}.toml"))
}

/// A shipped preset from `presets/`, shrunk to test size (256×192; its own layer count, which
/// Figure 7's curls need).
pub fn preset_config(name: &str) -> Config {
    let mut config = Config::load(&preset_path(name)).unwrap_or_else(|e| panic!("{e}"));
    (config.output.width, config.output.height) = (256, 192);
    config.camera.distance = Some(4.6);
    config
}

/// Fraction of each image half (left, right) covered by the furry object.
pub fn half_coverage(image: &RenderedImage, config: &Config) -> (f64, f64) {
    let w = image.width;
    (coverage_in(image, config, 0..w / 2), coverage_in(image, config, w / 2..w))
}

/// A test mesh: shipped in `assets/models/`, or among the shared ones (`PELAGE_MODELS`); None,
/// having said so, when it is in neither (the test then skips).
pub fn shared_model(name: &str) -> Option<PathBuf> {
    pelage::core::input::test_models::find(name)
}

/// Renders `mesh` as `config` says.
pub fn render_mesh(ctx: &GpuContext, config: &Config, mesh: &Path) -> RenderedImage {
    let assets = FurAssets::prepare(pelage::Mesh::load(mesh).unwrap(), config).unwrap();
    pelage::render_image(ctx, &assets, config).unwrap()
}

/// The same scene lit so that only fur shows: black skin and background, no specular. Its mean
/// brightness measures how much fur covers the frame.
/// The paper's furry square (u = x, v = −z, 8 × 8 quads), `presets/figures/square.obj`.
pub fn square_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/figures/square.obj")
}

/// Keeps `image` as `NAME.png` in the temporary folder's `folder`, to look at.
pub fn write_picture(folder: &str, name: &str, image: &RenderedImage) {
    let folder = std::env::temp_dir().join(folder);
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join(format!("{name}.png"));
    pelage::core::output::write_png(&path, image.width, image.height, &image.rgba).unwrap();
}

/// Renders the square, keeping the picture as `NAME.png` in the temporary folder's `folder` (to
/// look at).
pub fn render_square(config: &Config, folder: &str, name: &str) -> RenderedImage {
    let ctx = gpu().expect("checked by the caller");
    let assets = FurAssets::prepare(pelage::Mesh::load(&square_path()).unwrap(), config).unwrap();
    let image = pelage::render_image(ctx, &assets, config).unwrap();
    write_picture(folder, name, &image);
    image
}

pub fn fur_only(config: &Config) -> Config {
    let mut c = config.clone();
    c.shading.skin_brightness = 0.0;
    c.shading.background = [0.0; 3];
    c.shading.specular_strength = 0.0;
    c
}

pub fn mean_brightness(image: &RenderedImage) -> f64 {
    image.rgba.chunks(4).map(|p| (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0).sum::<f64>()
        / (image.width * image.height) as f64
}

/// Renders the torus as `config` says.
pub fn render(ctx: &GpuContext, config: &Config) -> RenderedImage {
    let assets = FurAssets::prepare(torus(&config.torus).unwrap(), config).unwrap();
    pelage::render_image(ctx, &assets, config).unwrap()
}

/// The torus' reference as `config` describes it (`pelage render --reference`): `layers` shells,
/// twice the size, averaged down.
pub fn reference(ctx: &GpuContext, config: &Config, layers: u32) -> RenderedImage {
    use pelage::core::drawing::reference::{downsample, reference_config, REFERENCE_SUPERSAMPLE as SS};
    let fine = reference_config(config, layers, SS).unwrap();
    let mut image = render(ctx, &fine);
    image.rgba = downsample(image.width, image.height, &image.rgba, SS);
    (image.width, image.height) = (image.width / SS, image.height / SS);
    image
}

/// Fraction of pixels that differ from the background by more than a few levels.
pub fn coverage(image: &RenderedImage, config: &Config) -> f64 {
    coverage_in(image, config, 0..image.width)
}

/// `coverage` over a band of columns.
pub fn coverage_in(image: &RenderedImage, config: &Config, columns: std::ops::Range<u32>) -> f64 {
    let bg = config.shading.background.map(|c| (c * 255.0).round() as i32);
    let covered = image
        .rgba
        .chunks(4)
        .enumerate()
        .filter(|(i, p)| {
            columns.contains(&(*i as u32 % image.width)) && (0..3).any(|c| (p[c] as i32 - bg[c]).abs() > 6)
        })
        .count();
    covered as f64 / (columns.len() as u32 * image.height) as f64
}

/// Mean absolute difference per channel, in levels of 255.
pub fn mean_difference(a: &RenderedImage, b: &RenderedImage) -> f64 {
    let sum: u64 =
        a.rgba.iter().zip(&b.rgba).map(|(&x, &y)| (x as i32 - y as i32).unsigned_abs() as u64).sum();
    sum as f64 / a.rgba.len() as f64
}

/// Centroid (x, y) in pixels of the brightest `share` of the pixels: where the highlight is.
pub fn highlight_centroid(image: &RenderedImage, share: f64) -> (f64, f64) {
    let luminance: Vec<f64> = image
        .rgba
        .chunks(4)
        .map(|p| 0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64)
        .collect();
    let mut sorted = luminance.clone();
    sorted.sort_by(f64::total_cmp);
    let threshold = sorted[((1.0 - share) * (sorted.len() - 1) as f64) as usize];
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
    for (i, &l) in luminance.iter().enumerate() {
        if l >= threshold {
            sx += (i as u32 % image.width) as f64;
            sy += (i as u32 / image.width) as f64;
            n += 1.0;
        }
    }
    (sx / n, sy / n)
}

/// Tolerance: at most 0.5% of pixels may differ by more than 6/255 in some channel, and the mean
/// difference must stay under 1/255. Golden images were made on lavapipe (Mesa 22.3.6, LLVM 15).
pub const LEVEL_TOLERANCE: i32 = 6;
const PIXEL_FRACTION: f64 = 0.005;
const MEAN_TOLERANCE: f64 = 1.0;

/// Whether the goldens apply: they are tied to lavapipe (Mesa's Vulkan on the CPU). On any other
/// adapter the comparison is skipped, saying so, and every property check still runs.
fn goldens_apply() -> bool {
    let Some(ctx) = gpu() else { return false };
    let info = ctx.adapter.get_info();
    let lavapipe = info.backend == wgpu::Backend::Vulkan && info.name.contains("llvmpipe");
    if !lavapipe {
        static SAID: std::sync::Once = std::sync::Once::new();
        SAID.call_once(|| {
            eprintln!(
                "golden images skipped: they are made on lavapipe, this adapter is {} ({:?}); the property checks still run",
                info.name, info.backend
            )
        });
    }
    lavapipe
}

/// The largest difference over R, G and B of two RGBA pixels.
fn largest_difference(a: &[u8], b: &[u8]) -> i32 {
    (0..3).map(|c| (a[c] as i32 - b[c] as i32).abs()).max().unwrap()
}

/// The share of pixels beyond `LEVEL_TOLERANCE` and the mean difference per channel (levels).
fn difference_of(a: &[u8], b: &[u8]) -> (f64, f64) {
    let bad =
        a.chunks(4).zip(b.chunks(4)).filter(|(x, y)| largest_difference(x, y) > LEVEL_TOLERANCE).count();
    let mean =
        a.iter().zip(b).map(|(&x, &y)| (x as i32 - y as i32).abs() as f64).sum::<f64>() / b.len() as f64;
    (bad as f64 / (b.len() / 4) as f64, mean)
}

/// `difference_of` two pictures of one size.
pub fn golden_difference(a: &RenderedImage, b: &RenderedImage) -> (f64, f64) {
    assert_eq!((a.width, a.height), (b.width, b.height), "pictures of one size");
    difference_of(&a.rgba, &b.rgba)
}

/// Whether a difference is within what a golden comparison allows.
pub fn within_golden_tolerance(fraction: f64, mean: f64) -> bool {
    fraction <= PIXEL_FRACTION && mean <= MEAN_TOLERANCE
}

/// Compares against `tests/scenes/NAME.png` (on lavapipe only, see `goldens_apply`).
/// PELAGE_BLESS=1 writes the golden instead.
pub fn assert_matches_golden(name: &str, image: &RenderedImage) {
    if !goldens_apply() {
        return;
    }
    let golden_path = scene_path(name, "png");
    let write = |path: &Path, rgba: &[u8]| {
        pelage::core::output::write_png(path, image.width, image.height, rgba).unwrap()
    };
    if std::env::var("PELAGE_BLESS").is_ok_and(|v| v == "1") {
        write(&golden_path, &image.rgba);
        return;
    }
    let golden = image::open(&golden_path)
        .unwrap_or_else(|e| panic!("{}: {e}; run with PELAGE_BLESS=1 to create it", golden_path.display()))
        .to_rgba8();
    assert_eq!((golden.width(), golden.height()), (image.width, image.height), "{name}: golden size");
    let golden = golden.into_raw();
    let (fraction, mean) = difference_of(&image.rgba, &golden);
    if !within_golden_tolerance(fraction, mean) {
        let difference: Vec<u8> = image
            .rgba
            .chunks(4)
            .zip(golden.chunks(4))
            .flat_map(|(a, b)| {
                let shown = (largest_difference(a, b) * 8).min(255) as u8;
                [shown, shown, shown, 255]
            })
            .collect();
        write(&scene_path(&format!("{name}-actual"), "png"), &image.rgba);
        write(&scene_path(&format!("{name}-difference"), "png"), &difference);
        panic!("{name}: {:.3}% of pixels differ by more than {LEVEL_TOLERANCE}/255 (mean {mean:.2}/255); see {name}-actual.png and {name}-difference.png in tests/scenes", fraction * 100.0);
    }
}

/// A small torus ready to draw offscreen (24×16, 2 layers): its configuration, assets, renderer
/// and simulation.
pub fn small_torus(
    ctx: &GpuContext,
) -> (Config, FurAssets, pelage::OffscreenRenderer, pelage::core::fur::dynamics::FurSimulation) {
    let mut config = Config::default();
    (config.output.width, config.output.height, config.fur.layers) = (24, 16, 2);
    let assets = FurAssets::prepare(torus(&config.torus).unwrap(), &config).unwrap();
    let offscreen = pelage::OffscreenRenderer::new(ctx, &assets, &config).unwrap();
    let simulation = pelage::core::fur::dynamics::FurSimulation::new(&assets, &config).unwrap();
    (config, assets, offscreen, simulation)
}
