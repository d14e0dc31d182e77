//! What Pelage adds beyond the paper, as benchmark variants: fins, self-shadowing and the layer
//! LOD, each on alone over the paper's method (which the Table 1 rows keep: all three off), and
//! the LOD's saving over a distance sweep.

use std::fmt::Write as _;
use std::time::Duration;

use pelage::{Camera, Config, FurAssets, GpuContext};
use serde::Serialize;

use super::measure::interleave_still;
use super::settings::{BenchConfig, SweepSize};
use super::stats::{median_ms, per_repetition, Interval};
use super::table::{Align, Markdown};
use pelage::core::drawing::shadow::ShadowReceivers;

/// The paper's method with fins, with shadows read per vertex of the shells, per fragment, with
/// the LOD: one feature on each.
pub fn variants(paper: &Config) -> [Config; 4] {
    let with = |set: fn(&mut Config)| {
        let mut c = paper.clone();
        set(&mut c);
        c
    };
    let shadows = |receivers| {
        let mut c = with(|c| c.shadows.enabled = true);
        c.shadows.receivers = receivers;
        c
    };
    [
        with(|c| c.fins.enabled = true),
        shadows(ShadowReceivers::Vertex),
        shadows(ShadowReceivers::Fragment),
        with(|c| c.lod.enabled = true),
    ]
}

/// Each variant's time ÷ the paper's, per repetition, and the layers the LOD drew.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Beyond {
    pub fins: Interval,
    pub shadows_vertex: Interval,
    pub shadows_fragment: Interval,
    pub lod: Interval,
    pub lod_layers: u32,
}

impl Beyond {
    pub fn of(
        paper: &[Duration],
        [fins, vertex, fragment, lod]: [&[Duration]; 4],
        lod_layers: u32,
    ) -> Beyond {
        Beyond {
            fins: per_repetition(fins, paper),
            shadows_vertex: per_repetition(vertex, paper),
            shadows_fragment: per_repetition(fragment, paper),
            lod: per_repetition(lod, paper),
            lod_layers,
        }
    }
}

/// One distance of the LOD sweep: the torus at `factor` × its framing distance.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    pub factor: f32,
    pub layers_drawn: u32,
    pub lod_ms: f64,
    pub all_layers_ms: f64,
    /// LOD on ÷ off.
    pub ratio: Interval,
}

/// The default torus at the sweep's size, from its framing distance out to 4× (a quarter of the
/// projected size), LOD on and off interleaved.
pub fn lod_sweep(ctx: &GpuContext, base: &Config, bench: &BenchConfig) -> Result<Vec<SweepRow>, String> {
    let mut paper = base.clone().paper_method();
    bench.sweep.apply(&mut paper);
    let mesh = pelage::core::input::mesh::torus(&paper.torus).map_err(|e| e.to_string())?;
    let assets = FurAssets::prepare(mesh, &paper).map_err(|e| e.to_string())?;
    let aspect = bench.sweep.width as f32 / bench.sweep.height as f32;
    let framed = Camera::framing(&assets.mesh.positions, assets.fur_length(&paper), &paper.camera, aspect);
    let distance = (framed.eye - framed.target).length();
    let mut rows = Vec::new();
    for factor in [1.0f32, 2.0, 4.0] {
        let mut off = paper.clone();
        off.camera.distance = Some(distance * factor);
        let on = Config {
            lod: pelage::core::drawing::lod::LodConfig { enabled: true, ..off.lod.clone() },
            ..off.clone()
        };
        let (runners, times) = interleave_still((ctx, bench), &assets, [&on, &off])?;
        rows.push(SweepRow {
            factor,
            layers_drawn: runners[0].layers,
            lod_ms: median_ms(&times[0]),
            all_layers_ms: median_ms(&times[1]),
            ratio: per_repetition(&times[0], &times[1]),
        });
    }
    Ok(rows)
}

/// The variants per case and the sweep, as Markdown.
/// `auto`: which receivers `shadows.receivers = "auto"` picks on this adapter.
pub fn table(
    cases: &[(String, Beyond)],
    (sweep, size): (&[SweepRow], &SweepSize),
    (adapter, auto): (&str, &str),
) -> String {
    let mut out = format!(
        "\n## Beyond the paper\n\nAdapter: {adapter}. Each on alone ÷ the paper's method, per repetition (median, IQR). Shadows read by the shells' vertices or by their fragments (`shadows.receivers`; `auto` picks {auto} here).\n\n"
    );
    let mut table = Markdown::new([
        ("case", Align::Left),
        ("fins on/off", Align::Right),
        ("shadows (vertex) on/off", Align::Right),
        ("shadows (fragment) on/off", Align::Right),
        ("LOD on/off", Align::Right),
        ("layers the LOD draws", Align::Right),
    ]);
    for (case, b) in cases {
        table.row([
            case,
            &b.fins.to_string(),
            &b.shadows_vertex.to_string(),
            &b.shadows_fragment.to_string(),
            &b.lod.to_string(),
            &b.lod_layers.to_string(),
        ]);
    }
    out += &table.render();
    if !sweep.is_empty() {
        let _ = write!(out, "\nLOD over distance: the torus, {}, one sample.\n\n", size.label());
        let mut table = Markdown::new([
            ("distance (× framing)", Align::Right),
            ("layers drawn", Align::Right),
            ("ms LOD", Align::Right),
            ("ms all layers", Align::Right),
            ("LOD on/off", Align::Right),
        ]);
        for r in sweep {
            table.row([
                format!("{:.0}×", r.factor),
                r.layers_drawn.to_string(),
                format!("{:.1}", r.lod_ms),
                format!("{:.1}", r.all_layers_ms),
                r.ratio.to_string(),
            ]);
        }
        out += &table.render();
    }
    out.push_str(
        "\nTargets (lavapipe): fins ≤ 1.15, shadows ≤ 1.25, the LOD at a quarter of the size (4×) ≤ 0.60.\n",
    );
    out
}
