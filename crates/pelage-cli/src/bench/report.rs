//! The benchmark's outputs: the ratios (printed and saved), a Markdown table shaped like the
//! paper's Table 1 with its numbers beside ours, CSV and JSON.

use std::fmt::Write as _;
use std::path::Path;

use pelage::core::output::write_atomic;
use serde::Serialize;

use super::case::CaseResult;
use super::stats::Interval;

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
        let mut out = String::from("\n| case | P1 full/plain (IQR) | P2 full/floor (IQR) | P3 substep/memcpy | step share | P4 maps on/off (IQR) |\n|---|---:|---:|---:|---:|---:|\n");
        for r in &self.ratios {
            let _ = writeln!(
                out,
                "| {} | {} | {} | {:.2} | {:.1}% | {} |",
                r.case,
                r.p1,
                r.p2,
                r.p3_substep_over_memcpy,
                r.step_share_of_frame * 100.0,
                r.p4
            );
        }
        let _ = writeln!(
            out,
            "\nP1, P2 and P4 are taken per repetition (full, plain, floor and groomed drawn in turn; groomed: every style map on at 512²), median and interquartile range; \"noisy\": the range is wider than ±10 % of the median."
        );
        for (title, rows) in
            [("t(64)/t(16)", &self.layer_scaling), ("t(1680×1050)/t(800×600)", &self.resolution_scaling)]
        {
            if !rows.is_empty() {
                let _ = writeln!(out, "\n| model | at | {title} |\n|---|---|---:|");
                for s in rows {
                    let _ = writeln!(out, "| {} | {} | {:.2} |", s.model, s.at, s.ratio);
                }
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
    out.push_str("| paper model (triangles) | mesh here | triangles | layers | resolution | paper fps | fps (full) | ms min / median / max | p95 ms | plain fps | floor fps | step ms |\n|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in results {
        let paper = r.paper_fps.map_or("–".to_string(), |f| format!("{f}"));
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {}×{} | {} | {:.1} | {:.1} / {:.1} / {:.1} | {:.1} | {:.1} | {:.1} | {:.2} |",
            r.paper,
            r.source,
            r.triangles,
            r.layers,
            r.width,
            r.height,
            paper,
            r.full.fps(),
            r.full.min_ms,
            r.full.median_ms,
            r.full.max_ms,
            r.full.p95_ms,
            r.plain.fps(),
            r.floor.fps(),
            r.step.median_ms
        );
    }
    out.push_str("\nThe paper's numbers: GeForce 8800 GTS, Intel quad core 3 GHz (Table 1).\n");
    out.push_str(&summary.ratios_table());
    out
}

fn csv(results: &[CaseResult]) -> String {
    let mut out = String::from("paper,source,triangles,layers,width,height,paper_fps,full_median_ms,full_p95_ms,full_fps,plain_median_ms,floor_median_ms,step_median_ms,substep_ms,memcpy_ms,gpu_timed\n");
    for r in results {
        let paper = r.paper_fps.map_or(String::new(), |f| f.to_string());
        let _ = writeln!(
            out,
            "{},\"{}\",{},{},{},{},{},{:.3},{:.3},{:.2},{:.3},{:.3},{:.3},{:.4},{:.4},{}",
            r.paper,
            r.source,
            r.triangles,
            r.layers,
            r.width,
            r.height,
            paper,
            r.full.median_ms,
            r.full.p95_ms,
            r.full.fps(),
            r.plain.median_ms,
            r.floor.median_ms,
            r.step.median_ms,
            r.substep_ms,
            r.memcpy_ms,
            r.gpu_timed
        );
    }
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
    for (name, text) in
        [("results.md", markdown(results, summary)), ("results.csv", csv(results)), ("results.json", json)]
    {
        let path = folder.join(name);
        write_atomic(&path, text.as_bytes()).map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    }
    Ok(())
}
