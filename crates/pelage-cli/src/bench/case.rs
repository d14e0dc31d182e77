//! One benchmark case: the full method, plain shells and the fill/blend floor on the same mesh,
//! layers and resolution, with the groomed and beyond-the-paper variants drawn in the same turns,
//! and the strand step's time.

use std::time::Duration;

use pelage::core::shader_interface::ShellShading;
use pelage::{Config, FurAssets, GpuContext, Mesh};
use serde::Serialize;

use super::beyond::{self, Beyond};
use super::front_to_back::{self, FrontToBackRow};
use super::measure::{interleave, memcpy_seconds, substep_seconds, Runner};
use super::settings::{BenchConfig, BenchModel};
use super::stats::{per_repetition, Interval, Stats};

/// What one case draws: a model's mesh at a layer count and resolution.
pub struct Case<'a> {
    pub model: &'a BenchModel,
    pub source: &'a str,
    pub mesh: &'a Mesh,
    pub layers: u32,
    pub width: u32,
    pub height: u32,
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
    pub beyond: Beyond,
    /// The shells front to back with early rejection ÷ back to front.
    pub front_to_back: FrontToBackRow,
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
    c.scenario = pelage::core::fur::scenario::Scenario {
        events: vec![pelage::core::fur::scenario::Event::Spin {
            start: 0.0,
            end: 1e4,
            speed: 30.0,
            ramp: 0.5,
        }],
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
fn bench_groom() -> pelage::core::fur::groom::Groom {
    use pelage::core::fur::groom::{Groom, MapKind, StyleMap, DEFAULT_MAP_SIDE as SIDE};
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

/// Measures one case: every variant interleaved, then the ratios.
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
    let [fins, vertex_shadows, fragment_shadows, lod] = beyond::variants(&full_config);
    let front_to_back = front_to_back::variant(&full_config);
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
    let steps = runners[0].take_steps();
    let lod_layers = runners[7].layers;
    let [full, plain, floor, groomed, fins, vertex_shadows, fragment_shadows, lod, front_to_back]: [Vec<
        Duration,
    >; 9] = times.try_into().expect("nine variants");
    let (back, front) = runners.split_at_mut(8);
    let front_to_back_row = FrontToBackRow::measure((&mut back[0], &mut front[0]), (&full, &front_to_back))?;
    let beyond = Beyond::of(&full, [&fins, &vertex_shadows, &fragment_shadows, &lod], lod_layers);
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
        groomed: Stats::of(&groomed),
        beyond,
        front_to_back: front_to_back_row,
        full: Stats::of(&full),
        plain: Stats::of(&plain),
        floor: Stats::of(&floor),
        step: Stats::of(&steps),
        substep_ms: substep_seconds(case.mesh, &full_config) * 1e3,
        memcpy_ms: memcpy_seconds(case.mesh.triangle_count()) * 1e3,
        gpu_timed,
        paper_fps: column.map(|c| case.model.paper_fps[c]),
    })
}
