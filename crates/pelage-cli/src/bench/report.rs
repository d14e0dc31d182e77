//! The benchmark's outputs: the ratios (printed and saved), a Markdown table shaped like the
//! paper's Table 1 with its numbers beside ours, CSV and JSON.

use std::fmt::Write as _;
use std::path::Path;

use pelage::core::output::write_atomic;
use serde::Serialize;

use super::case::CaseResult;
use super::stats::Interval;
use super::table::{Align, Markdown};

/// Per case: P1 = full ÷ plain shells, P2 = full ÷ fill/blend floor (medians over interleaved
/// repetitions, with their interquartile ranges), P3 = one substep ÷ memcpy of the strand state,
/// and the step's share of the frame.
#[derive(Debug, Clone, Serialize)]
pub struct Ratios {
    pub case: String,
    pub p1_full_over_plain: f64,
    pub p2_full_over_floor: f64,
    pub p1: Interval,
    pub p2: Interval,
    /// P4 = the full method with every style map on ÷ without (target: ≤ 1.10).
    pub p4: Interval,
    pub p3_substep_over_memcpy: f64,
    pub step_share_of_frame: f64,
}

/// t(64 layers)/t(16 layers) or t(1680×1050)/t(800×600) for one model and the other setting.
#[derive(Debug, Clone, Serialize)]
pub struct Scaling {
    pub model: String,
    pub at: String,
    pub ratio: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub adapter: String,
    pub ratios: Vec<Ratios>,
    pub layer_scaling: Vec<Scaling>,
    pub resolution_scaling: Vec<Scaling>,
    pub targets: &'static str,
}

pub fn label(r: &CaseResult) -> String {
    format!("{} {}L {}×{}", r.paper, r.layers, r.width, r.height)
}

impl Summary {
    pub fn new(results: &[CaseResult], adapter: &str) -> Summary {
        let ratios = results
            .iter()
            .map(|r| {
                let frame = r.full.median_ms.max(1e-9);
                Ratios {
                    case: label(r),
                    p1_full_over_plain: r.p1.median,
                    p2_full_over_floor: r.p2.median,
                    p1: r.p1,
                    p2: r.p2,
                    p4: r.p4,
                    p3_substep_over_memcpy: r.substep_ms / r.memcpy_ms.max(1e-9),
                    step_share_of_frame: r.step.median_ms / (frame + r.step.median_ms),
                }
            })
            .collect();
        let scaling = |same: &dyn Fn(&CaseResult, &CaseResult) -> bool,
                       low: &dyn Fn(&CaseResult) -> bool,
                       at: &dyn Fn(&CaseResult) -> String| {
            results
                .iter()
                .filter(|r| low(r))
                .filter_map(|lo| {
                    let hi = results.iter().find(|hi| !low(hi) && same(lo, hi))?;
                    Some(Scaling {
                        model: lo.paper.clone(),
                        at: at(lo),
                        ratio: hi.full.median_ms / lo.full.median_ms.max(1e-9),
                    })
                })
                .collect::<Vec<_>>()
        };
        let layer_scaling = scaling(
            &|a, b| a.paper == b.paper && a.width == b.width && b.layers == 64,
            &|r| r.layers == 16,
            &|r| format!("{}×{}", r.width, r.height),
        );
        let resolution_scaling = scaling(
            &|a, b| a.paper == b.paper && a.layers == b.layers && b.width == 1680,
            &|r| r.width == 800,
            &|r| format!("{} layers", r.layers),
        );
        Summary {
            adapter: adapter.to_string(),
            ratios,
            layer_scaling,
            resolution_scaling,
            targets: "P1 ≤ 1.10, P2 ≤ 1.5, P3 ≤ 2, P4 ≤ 1.10; the paper: 64 layers ≈ 3× the time of 16",
        }
    }

    pub fn ratios_table(&self) -> String {
        let mut table = Markdown::new([
            ("case", Align::Left),
            ("P1 full/plain (IQR)", Align::Right),
            ("P2 full/floor (IQR)", Align::Right),
            ("P3 substep/memcpy", Align::Right),
            ("step share", Align::Right),
            ("P4 maps on/off (IQR)", Align::Right),
        ]);
        for r in &self.ratios {
            table.row([
                r.case.clone(),
                r.p1.to_string(),
                r.p2.to_string(),
                format!("{:.2}", r.p3_substep_over_memcpy),
                format!("{:.1}%", r.step_share_of_frame * 100.0),
                r.p4.to_string(),
            ]);
        }
        let mut out = format!("\n{}", table.render());
        let _ = writeln!(
            out,
            "\nP1, P2 and P4 are taken per repetition (full, plain, floor and groomed drawn in turn; groomed: every style map on at 512²), median and interquartile range; \"noisy\": the range is wider than ±10 % of the median."
        );
        for (title, rows) in
            [("t(64)/t(16)", &self.layer_scaling), ("t(1680×1050)/t(800×600)", &self.resolution_scaling)]
        {
            if !rows.is_empty() {
                let mut table =
                    Markdown::new([("model", Align::Left), ("at", Align::Left), (title, Align::Right)]);
                for s in rows {
                    table.row([s.model.clone(), s.at.clone(), format!("{:.2}", s.ratio)]);
                }
                out += &format!("\n{}", table.render());
            }
        }
        let _ = writeln!(out, "\nTargets: {}.", self.targets);
        out
    }
}

fn markdown(results: &[CaseResult], summary: &Summary) -> String {
    let timing = if results.iter().all(|r| r.gpu_timed) {
        "GPU pass time (timestamp queries)"
    } else {
        "wall time per frame, queue drained"
    };
    let mut out = format!(
        "# Pelage benchmark\n\nAdapter: {}. Frame times: {timing}; fps = 1000 / median.\n\n",
        summary.adapter
    );
    let mut table = Markdown::new([
        ("paper model (triangles)", Align::Left),
        ("mesh here", Align::Left),
        ("triangles", Align::Right),
        ("layers", Align::Right),
        ("resolution", Align::Left),
        ("paper fps", Align::Right),
        ("fps (full)", Align::Right),
        ("ms min / median / max", Align::Right),
        ("p95 ms", Align::Right),
        ("plain fps", Align::Right),
        ("floor fps", Align::Right),
        ("step ms", Align::Right),
    ]);
    for r in results {
        table.row([
            r.paper.clone(),
            r.source.clone(),
            r.triangles.to_string(),
            r.layers.to_string(),
            format!("{}×{}", r.width, r.height),
            r.paper_fps.map_or("–".to_string(), |f| format!("{f}")),
            format!("{:.1}", r.full.fps()),
            format!("{:.1} / {:.1} / {:.1}", r.full.min_ms, r.full.median_ms, r.full.max_ms),
            format!("{:.1}", r.full.p95_ms),
            format!("{:.1}", r.plain.fps()),
            format!("{:.1}", r.floor.fps()),
            format!("{:.2}", r.step.median_ms),
        ]);
    }
    out += &table.render();
    out.push_str("\nThe paper's numbers: GeForce 8800 GTS, Intel quad core 3 GHz (Table 1).\n");
    out.push_str(&summary.ratios_table());
    out
}

pub fn write_all(folder: &Path, results: &[CaseResult], summary: &Summary) -> Result<(), String> {
    #[derive(Serialize)]
    struct Everything<'a> {
        summary: &'a Summary,
        cases: &'a [CaseResult],
    }
    let json =
        serde_json::to_string_pretty(&Everything { summary, cases: results }).map_err(|e| e.to_string())?;
    // Every field of every case, by its dotted name (`full.median_ms`, `beyond.fins.median`).
    let csv = super::table::csv(results)?;
    for (name, text) in
        [("results.md", markdown(results, summary)), ("results.csv", csv), ("results.json", json)]
    {
        let path = folder.join(name);
        write_atomic(&path, text.as_bytes()).map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    }
    Ok(())
}
