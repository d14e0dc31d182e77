//! `pelage bench --quality`: how close each way of sampling the fur's height comes to the fur's
//! own continuum, and what it costs. Scenes (dry, soaked and Figure 7's three curls, each from the
//! default camera and close up) against settings (fixed shell counts, the paper's way, and the
//! default sampler); per cell FLIP and the fur-scale structure against the scene's reference
//! (`pelage render --reference`), and the frame's median time.

use std::path::Path;

use pelage::core::drawing::reference::{downsample, reference_config, REFERENCE_SUPERSAMPLE};
use pelage::core::input::mesh::torus;
use pelage::{Config, FurAssets, GpuContext, OffscreenRenderer};
use serde::Serialize;

use super::table::{Align, Markdown};

/// One scene of the table: the torus with these curls (Kα in R, ω) and this soak, framed by
/// default or close up.
pub struct Scene {
    pub name: &'static str,
    pub curl: (f32, f32),
    pub soak: f32,
    pub close_up: bool,
}

const fn scene(name: &'static str, curl: (f32, f32), soak: f32, close_up: bool) -> Scene {
    Scene { name, curl, soak, close_up }
}

/// Dry, soaked and Figure 7's wavy, large and small curls (`presets/fig7-*.toml`), each from the
/// default camera and close up (the camera at the tube's outer side: pitch 0, yaw 0, distance 3).
pub const SCENES: [Scene; 10] = [
    scene("dry", (0.0, 0.0), 0.0, false),
    scene("dry, close", (0.0, 0.0), 0.0, true),
    scene("soaked", (0.0, 0.0), 1.0, false),
    scene("soaked, close", (0.0, 0.0), 1.0, true),
    scene("wavy", (0.05, 1.0), 0.0, false),
    scene("wavy, close", (0.05, 1.0), 0.0, true),
    scene("large curls", (0.039, 2.3), 0.0, false),
    scene("large curls, close", (0.039, 2.3), 0.0, true),
    scene("small curls", (0.009, 7.2), 0.0, false),
    scene("small curls, close", (0.009, 7.2), 0.0, true),
];

/// How a cell samples the fur: a fixed count of shells, each at its own height (the paper's way,
/// no fins, no LOD), or the configuration's defaults.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Setting {
    Fixed(u32),
    Default,
}

pub const SETTINGS: [Setting; 6] = [
    Setting::Fixed(8),
    Setting::Fixed(16),
    Setting::Fixed(32),
    Setting::Fixed(64),
    Setting::Fixed(128),
    Setting::Default,
];

impl Setting {
    pub fn label(self) -> String {
        match self {
            Setting::Fixed(n) => format!("{n} layers"),
            Setting::Default => "default".into(),
        }
    }

    fn apply(self, config: &Config) -> Config {
        match self {
            Setting::Fixed(layers) => {
                let mut c = config.clone();
                (c.fur.layers, c.lod.enabled, c.fins.enabled) = (layers, false, false);
                c
            }
            Setting::Default => config.clone(),
        }
    }
}

/// The table's size: pictures of this many pixels (the references twice that, averaged down).
pub const SIZE: (u32, u32) = (400, 300);

impl Scene {
    /// The scene on `base` (shadows off, so the sampling alone differs).
    pub fn config(&self, base: &Config) -> Config {
        let mut c = base.clone();
        (c.output.width, c.output.height) = SIZE;
        c.shadows.enabled = false;
        (c.fur.curl_radius, c.fur.curl_frequency) = self.curl;
        c.wetness.initial_soak = self.soak;
        if self.close_up {
            (c.camera.pitch, c.camera.yaw, c.camera.distance) = (0.0, Some(0.0), Some(3.0));
        }
        c
    }
}

/// One cell: FLIP and structure against the scene's reference, the frame's median time and the
/// shells drawn.
#[derive(Debug, Clone, Serialize)]
pub struct Cell {
    pub scene: &'static str,
    pub setting: Setting,
    pub flip: f64,
    pub structure: f64,
    pub median_ms: f64,
    pub layers: u32,
}

/// The picture of `config` and its median frame time over `frames` frames (after one unmeasured).
fn render_timed(ctx: &GpuContext, config: &Config, frames: u32) -> Result<(Vec<u8>, f64, u32), String> {
    let mesh = torus(&config.torus).map_err(|e| e.to_string())?;
    let assets = FurAssets::prepare(mesh, config).map_err(|e| e.to_string())?;
    let mut simulation = pelage::core::fur::dynamics::FurSimulation::new(&assets, config)?;
    simulation.settle(config);
    let mut offscreen = OffscreenRenderer::new(ctx, &assets, config)?;
    offscreen.draw(ctx, &assets, config, &mut simulation)?;
    let mut times = Vec::new();
    let mut layers = 0;
    for _ in 0..frames.max(1) {
        let frame = offscreen.draw(ctx, &assets, config, &mut simulation)?;
        times.push(frame.gpu.unwrap_or(frame.wall).as_secs_f64() * 1e3);
        layers = frame.layers;
    }
    Ok((offscreen.read(ctx)?, super::stats::median(times), layers))
}

/// The scene's reference at `layers` shells, kept in `cache` (a file per scene and configuration,
/// so a rerun with the same fur reuses it).
fn reference(
    ctx: &GpuContext,
    (name, config): (&str, &Config),
    layers: u32,
    cache: &Path,
) -> Result<Vec<u8>, String> {
    let fine = reference_config(config, layers, REFERENCE_SUPERSAMPLE)?;
    // FNV-1a of the reference's whole configuration: any change to the fur makes a new file.
    let key = fine
        .to_toml()
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x1000_0000_01b3));
    let slug = name.replace(", ", "-").replace(' ', "-");
    let path = cache.join(format!("{slug}-{key:016x}.png"));
    if let Ok(image) = image::open(&path) {
        return Ok(image.to_rgba8().into_raw());
    }
    let (rgba, _, _) = render_timed(ctx, &fine, 1)?;
    let (w, h) = (fine.output.width, fine.output.height);
    let small = downsample(w, h, &rgba, REFERENCE_SUPERSAMPLE);
    pelage::core::output::write_png(&path, w / REFERENCE_SUPERSAMPLE, h / REFERENCE_SUPERSAMPLE, &small)?;
    Ok(small)
}

/// Every scene against every setting; references (`layers` shells) cached in `cache`.
pub fn table(
    ctx: &GpuContext,
    base: &Config,
    (layers, frames): (u32, u32),
    cache: &Path,
) -> Result<Vec<Cell>, String> {
    std::fs::create_dir_all(cache).map_err(|e| format!("{}: {e}", cache.display()))?;
    let mut progress =
        crate::progress::Progress::labelled("quality ", "cells", SCENES.len() * SETTINGS.len());
    let mut cells = Vec::new();
    for scene in &SCENES {
        let config = scene.config(base);
        let truth = reference(ctx, (scene.name, &config), layers, cache)?;
        let truth = pelage_compare::Picture::new(SIZE.0, SIZE.1, &truth)?;
        for setting in SETTINGS {
            let (rgba, median_ms, drawn) = render_timed(ctx, &setting.apply(&config), frames)?;
            let test = pelage_compare::Picture::new(SIZE.0, SIZE.1, &rgba)?;
            let c = pelage_compare::compare(test, truth)?;
            cells.push(Cell {
                scene: scene.name,
                setting,
                flip: c.flip,
                structure: c.structure,
                median_ms,
                layers: drawn,
            });
            progress.update(cells.len());
        }
    }
    Ok(cells)
}

/// The table as markdown: a row per scene, FLIP / structure / ms per setting.
pub fn markdown(cells: &[Cell], adapter: &str, layers: u32) -> String {
    let mut out = format!(
        "### Sampling against the fur's continuum ({}×{}, shadows off, {adapter})\n\nEach cell: FLIP / structure / ms against the scene's reference ({layers} shells, {REFERENCE_SUPERSAMPLE}× supersampled). Fixed counts draw every shell at its own height (no fins, no LOD); default is `pelage render` as it ships.\n\n",
        SIZE.0, SIZE.1
    );
    let mut table = Markdown::new(
        std::iter::once(("scene".to_string(), Align::Left))
            .chain(SETTINGS.iter().map(|s| (s.label(), Align::Left))),
    );
    for scene in &SCENES {
        let cells = cells
            .iter()
            .filter(|c| c.scene == scene.name)
            .map(|c| format!("{:.3} / {:.2} / {:.0}", c.flip, c.structure, c.median_ms));
        table.row(std::iter::once(scene.name.to_string()).chain(cells));
    }
    out += &table.render();
    out
}
