//! One benchmark case: the full method, plain shells and the fill/blend floor on the same mesh,
//! layers and resolution; frame times (GPU where timestamps exist, else wall with the queue
//! drained) and the strand step's time.

use std::time::{Duration, Instant};

use pelage::core::dynamics::FurSimulation;
use pelage::uniforms::ShellShading;
use pelage::{Config, FurAssets, GpuContext, Mesh, OffscreenRenderer};
use serde::Serialize;

use super::{BenchConfig, BenchModel};

pub struct Case<'a> {
    pub model: &'a BenchModel,
    pub source: &'a str,
    pub mesh: &'a Mesh,
    pub layers: u32,
    pub width: u32,
    pub height: u32,
}

/// Median and 95th percentile of a set of times, milliseconds.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Stats {
    pub median_ms: f64,
    pub p95_ms: f64,
    pub frames: usize,
}

impl Stats {
    fn of(mut times: Vec<Duration>) -> Stats {
        times.sort();
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        let at = |q: f64| ms(times[((times.len() - 1) as f64 * q).round() as usize]);
        Stats { median_ms: at(0.5), p95_ms: at(0.95), frames: times.len() }
    }

    pub fn fps(&self) -> f64 {
        1e3 / self.median_ms.max(1e-9)
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    pub paper: String,
    pub source: String,
    pub triangles: usize,
    pub layers: u32,
    pub width: u32,
    pub height: u32,
    /// The full method: dynamics stepping, curls, a partly wet mask with clumps.
    pub full: Stats,
    /// Plain shells (Lengyel 2001): no dynamics, curls or clumps.
    pub plain: Stats,
    /// The same geometry with a trivial blended shader.
    pub floor: Stats,
    /// One frame's strand simulation (1/60 s of dynamics, substeps included).
    pub step: Stats,
    /// One strand substep alone (every force on), and copying the strand state's bytes once: the
    /// streaming floor that substep is compared with (P3).
    pub substep_ms: f64,
    pub memcpy_ms: f64,
    /// Whether frame times are GPU pass times (timestamp queries) or wall times.
    pub gpu_timed: bool,
    pub paper_fps: Option<f32>,
}

/// The full method's conditions on top of the preset: wavy curls, a shower's worth of clumps,
/// gusty wind and a slow turntable (so the strands really step).
fn full_method(base: &Config, case: &Case) -> Config {
    let mut c = base.clone();
    (c.fur.layers, c.output.width, c.output.height) = (case.layers, case.width, case.height);
    // One sample per pixel, as the paper's numbers are taken.
    c.output.msaa = 1;
    (c.fur.curl_radius, c.fur.curl_frequency) = (0.05, 1.0);
    c.wetness.initial_rain = 1.0;
    c.wetness.rain.rate = 150.0;
    c.dynamics.wind.strength = 15.0;
    c.scenario = pelage::core::scenario::Scenario {
        events: vec![pelage::core::scenario::Event::Spin { start: 0.0, end: 1e4, speed: 30.0, ramp: 0.5 }],
    };
    c
}

/// Plain shells: the same fur, dry, straight and at rest.
fn plain_shells(full: &Config) -> Config {
    let mut c = full.clone();
    (c.fur.curl_radius, c.fur.curl_frequency) = (0.0, 0.0);
    c.wetness = Default::default();
    c.dynamics.enabled = false;
    c.scenario = Default::default();
    c
}

/// Times `frames` draws after `warmup`, stopping early past the time budget.
fn time_frames(
    bench: &BenchConfig,
    mut frame: impl FnMut() -> Result<(Duration, Option<Duration>), String>,
) -> Result<(Vec<Duration>, bool), String> {
    for _ in 0..bench.warmup_frames {
        frame()?;
    }
    let (start, mut times, mut gpu_timed) = (Instant::now(), Vec::new(), true);
    while times.len() < bench.max_frames as usize
        && (times.len() < 3 || start.elapsed().as_secs_f32() < bench.seconds)
    {
        let (wall, gpu) = frame()?;
        gpu_timed &= gpu.is_some();
        times.push(gpu.unwrap_or(wall));
    }
    Ok((times, gpu_timed))
}

fn variant(
    ctx: &GpuContext,
    bench: &BenchConfig,
    config: &Config,
    assets: &FurAssets,
    shading: ShellShading,
    step: bool,
) -> Result<(Vec<Duration>, Vec<Duration>, bool), String> {
    let offscreen = OffscreenRenderer::with_shading(ctx, assets, config, shading)?;
    let mut simulation = FurSimulation::new(assets, config)?;
    simulation.settle(config);
    let mut steps = Vec::new();
    let (frames, gpu_timed) = time_frames(bench, || {
        if step {
            let start = Instant::now();
            simulation.advance(assets, config, 1.0 / 60.0);
            steps.push(start.elapsed());
        }
        offscreen.draw(ctx, assets, config, &mut simulation)
    })?;
    Ok((frames, steps, gpu_timed))
}

pub fn run_case(
    ctx: &GpuContext,
    base: &Config,
    bench: &BenchConfig,
    case: &Case,
) -> Result<CaseResult, String> {
    let full_config = full_method(base, case);
    full_config.validate().map_err(|e| e.to_string())?;
    let plain_config = plain_shells(&full_config);
    // The three variants share the mesh and textures; only shading and conditions differ.
    let assets = FurAssets::prepare(case.mesh.clone(), &full_config).map_err(|e| e.to_string())?;
    let (full, steps, gpu_full) = variant(ctx, bench, &full_config, &assets, ShellShading::Full, true)?;
    let (plain, _, gpu_plain) = variant(ctx, bench, &plain_config, &assets, ShellShading::Plain, false)?;
    let (floor, _, gpu_floor) = variant(ctx, bench, &plain_config, &assets, ShellShading::Floor, false)?;
    let column = match (case.layers, case.width) {
        (16, 800) => Some(0),
        (16, 1680) => Some(1),
        (64, 800) => Some(2),
        (64, 1680) => Some(3),
        _ => None,
    };
    Ok(CaseResult {
        paper: case.model.paper.clone(),
        source: case.source.to_string(),
        triangles: case.mesh.triangle_count(),
        layers: case.layers,
        width: case.width,
        height: case.height,
        full: Stats::of(full),
        plain: Stats::of(plain),
        floor: Stats::of(floor),
        step: Stats::of(steps),
        substep_ms: substep_seconds(case.mesh, &full_config) * 1e3,
        memcpy_ms: memcpy_seconds(case.mesh.triangle_count()) * 1e3,
        gpu_timed: gpu_full && gpu_plain && gpu_floor,
        paper_fps: column.map(|c| case.model.paper_fps[c]),
    })
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Seconds of one substep of the case's strands with gravity, gusty wind and rotation all on.
fn substep_seconds(mesh: &Mesh, config: &Config) -> f64 {
    use pelage::core::dynamics::{Forcing, StrandSystem};
    use pelage::glam::Vec3;
    let mut strands = StrandSystem::new(mesh, 0.05, Vec3::ZERO, &config.dynamics.wind);
    let forcing = Forcing::benchmark();
    median(
        (0..15)
            .map(|_| {
                let start = Instant::now();
                strands.substep(&config.dynamics, config.dynamics.substep, &forcing);
                start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

/// Seconds to copy the strand state of `strands` strands (72 bytes each: q, dq/dt, n, the rest tip
/// and the gust coefficients, what a substep reads), median of several runs, one thread: the
/// streaming floor P3 compares the substep with.
pub fn memcpy_seconds(strands: usize) -> f64 {
    let bytes = strands.max(1) * 72;
    let source = vec![1u8; bytes];
    let mut target = vec![0u8; bytes];
    target.copy_from_slice(&source); // fault the pages in before timing
    median(
        (0..15)
            .map(|_| {
                let start = Instant::now();
                target.copy_from_slice(std::hint::black_box(&source));
                std::hint::black_box(&target);
                start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}
