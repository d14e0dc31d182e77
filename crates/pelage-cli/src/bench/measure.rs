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

/// Minimum, median, 95th percentile and maximum of a set of times, milliseconds.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Stats {
    pub min_ms: f64,
    pub median_ms: f64,
    pub p95_ms: f64,
    pub max_ms: f64,
    pub frames: usize,
}

impl Stats {
    fn of(mut times: Vec<Duration>) -> Stats {
        times.sort();
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        let at = |q: f64| ms(times[((times.len() - 1) as f64 * q).round() as usize]);
        Stats { min_ms: at(0.0), median_ms: at(0.5), p95_ms: at(0.95), max_ms: at(1.0), frames: times.len() }
    }

    pub fn fps(&self) -> f64 {
        1e3 / self.median_ms.max(1e-9)
    }
}

/// A ratio measured once per repetition: its median and interquartile range.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Interval {
    pub median: f64,
    pub q1: f64,
    pub q3: f64,
}

impl Interval {
    pub fn of(mut values: Vec<f64>) -> Interval {
        values.sort_by(f64::total_cmp);
        let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
        Interval { median: at(0.5), q1: at(0.25), q3: at(0.75) }
    }

    /// The interquartile range is wider than ±10 % of the median: load moved it; no exact number.
    pub fn noisy(&self) -> bool {
        (self.q3 - self.q1) > 0.2 * self.median.abs()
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
    /// P1 = full ÷ plain and P2 = full ÷ floor, taken per repetition (the variants interleaved:
    /// full, plain, floor, full, …) so load that changes between repetitions cancels out.
    pub p1: Interval,
    pub p2: Interval,
    /// The full method with every style map on (512² each), and P4 = groomed ÷ full.
    pub groomed: Stats,
    pub p4: Interval,
    /// Fins, shadows and the LOD each on ÷ the paper's method.
    pub beyond: super::beyond::Beyond,
    /// The shells front to back with early rejection ÷ back to front.
    pub early_exit: super::early_exit::EarlyExit,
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
    // Table 1 is the paper's method (back to front): fins, shadows, the LOD and drawing front to
    // back are variants of their own.
    let mut c = base.clone().paper_method();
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

/// Every style map at the viewer's default 512², every lookup done but no fur taken away (full
/// length and density, so P4 is what the maps cost, not what thinner fur saves): a comb along u,
/// curls at 0.7, clumpiness 0.8, cream tips blended half in.
fn bench_groom() -> pelage::core::groom::Groom {
    use pelage::core::groom::{Groom, MapKind, StyleMap, DEFAULT_MAP_SIDE as SIDE};
    let mut groom = Groom::default();
    for kind in MapKind::ALL {
        let mut map = StyleMap::neutral(kind, SIDE, SIDE);
        for (i, texel) in map.values.chunks_exact_mut(kind.channels()).enumerate() {
            let u = (i as u32 % SIDE) as f32 / SIDE as f32;
            match kind {
                MapKind::Length | MapKind::Density => texel[0] = 1.0,
                MapKind::Clumpiness => texel[0] = 0.8,
                MapKind::Direction => texel[0] = 0.4 * u,
                MapKind::Curl => texel[0] = 0.7,
                MapKind::TipColor => texel.copy_from_slice(&[0.95, 0.9, 0.8]),
            }
        }
        groom.replace(kind, Some(map));
    }
    groom
}

/// One variant's renderer and simulation, drawing a frame at a time.
pub struct Runner<'a> {
    ctx: &'a GpuContext,
    config: &'a Config,
    assets: &'a FurAssets,
    offscreen: OffscreenRenderer,
    simulation: FurSimulation,
    step: bool,
    steps: Vec<Duration>,
    /// The shells the last frame drew.
    pub layers: u32,
}

impl<'a> Runner<'a> {
    pub fn new(
        ctx: &'a GpuContext,
        config: &'a Config,
        assets: &'a FurAssets,
        shading: ShellShading,
        step: bool,
    ) -> Result<Runner<'a>, String> {
        let offscreen = OffscreenRenderer::with_shading(ctx, assets, config, shading)?;
        let mut simulation = FurSimulation::new(assets, config)?;
        simulation.settle(config);
        Ok(Runner { ctx, config, assets, offscreen, simulation, step, steps: Vec::new(), layers: 0 })
    }

    /// One frame (after a strand step when stepping): its time, GPU where timestamps exist.
    pub fn frame(&mut self) -> Result<(Duration, bool), String> {
        if self.step {
            let start = Instant::now();
            self.simulation.advance(self.assets, self.config, 1.0 / 60.0);
            self.steps.push(start.elapsed());
        }
        let drawn = self.offscreen.draw(self.ctx, self.assets, self.config, &mut self.simulation)?;
        self.layers = drawn.layers;
        Ok((drawn.gpu.unwrap_or(drawn.wall), drawn.gpu.is_some()))
    }

    /// What front to back is predicted to save of this variant's shell fragments (after a frame).
    pub fn predicted_saving(&self) -> Option<f64> {
        self.offscreen.predicted_saving(self.config)
    }

    /// One more frame with the shells' fragments counted.
    pub fn counted_frame(&mut self) -> Result<Option<u64>, String> {
        self.offscreen.count_shell_fragments(self.ctx);
        let drawn = self.offscreen.draw(self.ctx, self.assets, self.config, &mut self.simulation)?;
        Ok(drawn.shell_fragments)
    }
}

/// Draws the variants in turn — a repetition is one frame of each, A B C A B C … — after
/// `warmup` frames each, until `max_frames` repetitions or the time budget (three at least).
/// Returns each variant's times and whether every time was a GPU time.
pub fn interleave<F>(bench: &BenchConfig, variants: &mut [F]) -> Result<(Vec<Vec<Duration>>, bool), String>
where
    F: FnMut() -> Result<(Duration, bool), String>,
{
    for frame in variants.iter_mut() {
        for _ in 0..bench.warmup_frames {
            frame()?;
        }
    }
    let budget = bench.seconds * variants.len() as f32;
    let (start, mut times, mut gpu_timed) = (Instant::now(), vec![Vec::new(); variants.len()], true);
    while times[0].len() < bench.max_frames as usize
        && (times[0].len() < 3 || start.elapsed().as_secs_f32() < budget)
    {
        for (frame, out) in variants.iter_mut().zip(&mut times) {
            let (time, gpu) = frame()?;
            gpu_timed &= gpu;
            out.push(time);
        }
    }
    Ok((times, gpu_timed))
}

/// Draws still (unstepped) variants of one fur in turn (`interleave`): each variant's runner
/// (to read back from) and times.
pub fn interleave_still<'a, const N: usize>(
    (ctx, bench): (&'a GpuContext, &BenchConfig),
    assets: &'a FurAssets,
    configs: [&'a Config; N],
) -> Result<([Runner<'a>; N], Vec<Vec<Duration>>), String> {
    let runners: Vec<Runner> = configs
        .iter()
        .map(|c| Runner::new(ctx, c, assets, ShellShading::Full, false))
        .collect::<Result<_, _>>()?;
    let mut runners: [Runner; N] = runners.try_into().map_err(|_| "one runner per configuration")?;
    let (times, _) = {
        let mut frames: Vec<_> = runners.iter_mut().map(|r| move || r.frame()).collect();
        interleave(bench, &mut frames)?
    };
    Ok((runners, times))
}

/// a[k] ÷ b[k] for each repetition k.
pub fn per_repetition(a: &[Duration], b: &[Duration]) -> Interval {
    Interval::of(a.iter().zip(b).map(|(x, y)| x.as_secs_f64() / y.as_secs_f64().max(1e-12)).collect())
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
    // The variants share the mesh and textures; only shading, conditions and the groom differ.
    let assets = FurAssets::prepare(case.mesh.clone(), &full_config).map_err(|e| e.to_string())?;
    let mut groomed_config = full_config.clone();
    groomed_config.groom.tip_blend = 0.5;
    let groomed_assets = FurAssets {
        groom: bench_groom(),
        ..FurAssets::prepare(case.mesh.clone(), &full_config).map_err(|e| e.to_string())?
    };
    let [fins, vertex_shadows, fragment_shadows, lod] = super::beyond::variants(&full_config);
    let front_to_back = super::early_exit::variant(&full_config);
    let mut runners = [
        Runner::new(ctx, &full_config, &assets, ShellShading::Full, true)?,
        Runner::new(ctx, &plain_config, &assets, ShellShading::Plain, false)?,
        Runner::new(ctx, &plain_config, &assets, ShellShading::Floor, false)?,
        Runner::new(ctx, &groomed_config, &groomed_assets, ShellShading::Full, true)?,
        Runner::new(ctx, &fins, &assets, ShellShading::Full, true)?,
        Runner::new(ctx, &vertex_shadows, &assets, ShellShading::Full, true)?,
        Runner::new(ctx, &fragment_shadows, &assets, ShellShading::Full, true)?,
        Runner::new(ctx, &lod, &assets, ShellShading::Full, true)?,
        Runner::new(ctx, &front_to_back, &assets, ShellShading::Full, true)?,
    ];
    let (times, gpu_timed) = {
        let mut frames: Vec<_> = runners.iter_mut().map(|r| move || r.frame()).collect();
        interleave(bench, &mut frames)?
    };
    let steps = std::mem::take(&mut runners[0].steps);
    let lod_layers = runners[7].layers;
    let [full, plain, floor, groomed, fins, vertex_shadows, fragment_shadows, lod, front_to_back]: [Vec<
        Duration,
    >; 9] = times.try_into().expect("nine variants");
    let (back, front) = runners.split_at_mut(8);
    let early_exit =
        super::early_exit::EarlyExit::measure((&mut back[0], &mut front[0]), (&full, &front_to_back))?;
    let beyond =
        super::beyond::Beyond::of(&full, [&fins, &vertex_shadows, &fragment_shadows, &lod], lod_layers);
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
        p1: per_repetition(&full, &plain),
        p2: per_repetition(&full, &floor),
        p4: per_repetition(&groomed, &full),
        groomed: Stats::of(groomed),
        beyond,
        early_exit,
        full: Stats::of(full),
        plain: Stats::of(plain),
        floor: Stats::of(floor),
        step: Stats::of(steps),
        substep_ms: substep_seconds(case.mesh, &full_config) * 1e3,
        memcpy_ms: memcpy_seconds(case.mesh.triangle_count()) * 1e3,
        gpu_timed,
        paper_fps: column.map(|c| case.model.paper_fps[c]),
    })
}

/// The benchmark's one median (the upper middle of an even count; 0 for none).
pub fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(0.0)
}

/// The median of a set of times, in milliseconds.
pub fn median_ms(times: &[Duration]) -> f64 {
    median(times.iter().map(|d| d.as_secs_f64() * 1e3).collect())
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// A variant whose frame takes `base` ms times the machine's load, which rises with every
    /// frame anyone draws (another job ramping up between the variants).
    fn variant<'a>(base: f64, calls: &'a Cell<u32>) -> impl FnMut() -> Result<(Duration, bool), String> + 'a {
        move || {
            calls.set(calls.get() + 1);
            let load = 1.0 + 0.05 * calls.get() as f64;
            Ok((Duration::from_secs_f64(base * load * 1e-3), true))
        }
    }

    #[test]
    fn interleaved_ratios_ignore_a_load_that_changes_between_variants() {
        let bench = BenchConfig { warmup_frames: 1, max_frames: 20, seconds: 1e6, ..BenchConfig::default() };
        let calls = Cell::new(0);
        let mut variants = [variant(1.2, &calls), variant(1.0, &calls), variant(0.8, &calls)];
        let (times, gpu) = interleave(&bench, &mut variants).unwrap();
        assert!(gpu && times.iter().all(|t| t.len() == 20));
        let p1 = per_repetition(&times[0], &times[1]);
        let p2 = per_repetition(&times[0], &times[2]);
        // Within a repetition the load moves by one step only: the ratios stay within 5 %.
        assert!((p1.median - 1.2).abs() < 0.06 && !p1.noisy(), "{p1:?}");
        assert!((p2.median - 1.5).abs() < 0.08 && !p2.noisy(), "{p2:?}");
        // The same load, one variant after another: the ratio of medians is far off.
        let calls = Cell::new(0);
        let sequential: Vec<f64> = [1.2, 1.0]
            .map(|base| {
                let mut frame = variant(base, &calls);
                let mut t: Vec<f64> = (0..20).map(|_| frame().unwrap().0.as_secs_f64()).collect();
                t.sort_by(f64::total_cmp);
                t[10]
            })
            .into();
        assert!((sequential[0] / sequential[1] - 1.2).abs() > 0.12, "sequential {:?}", sequential);
    }
}
