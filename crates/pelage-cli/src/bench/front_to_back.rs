//! Front to back as a benchmark variant: the paper's method with its shells drawn front to back with
//! early rejection, against today's back to front (the Table 1 rows), per case. P6 = front to
//! back ÷ back to front, per repetition; the fragments the shells draw each way, counted with
//! occlusion queries in one frame each; and the saving `auto` predicted (`OpacityProfile`).

use std::time::Duration;

use pelage::core::drawing::shell_order::{ShellOrder, AUTO_MIN_SAVING};
use pelage::{Config, FurAssets, GpuContext};
use serde::Serialize;

use super::measure::{interleave_still, Runner};
use super::settings::BenchConfig;
use super::stats::{per_repetition, Interval};
use super::table::{Align, Markdown};

/// The paper's method (back to front) drawn front to back.
pub fn variant(paper: &Config) -> Config {
    let mut c = paper.clone();
    c.output.shell_order = ShellOrder::FrontToBack;
    c
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrontToBackRow {
    /// The share of the fragments front to back was predicted to skip (what `auto` decides by).
    pub predicted: Option<f64>,
    /// Front to back ÷ back to front.
    pub p6: Interval,
    /// The shells' fragments drawn in one frame each way (passing the depth test, not discarded).
    pub fragments_back_to_front: Option<u64>,
    pub fragments_front_to_back: Option<u64>,
}

impl FrontToBackRow {
    /// P6 from the two variants' interleaved times, then one more frame of each with its shells'
    /// fragments counted, and the saving the front-to-back runner predicted.
    pub fn measure(
        (back, front): (&mut Runner, &mut Runner),
        (back_times, front_times): (&[Duration], &[Duration]),
    ) -> Result<FrontToBackRow, String> {
        Ok(FrontToBackRow {
            predicted: front.predicted_saving(),
            p6: per_repetition(front_times, back_times),
            fragments_back_to_front: back.counted_frame()?,
            fragments_front_to_back: front.counted_frame()?,
        })
    }

    /// The share of the shells' fragments front to back does not shade.
    pub fn saved(&self) -> Option<f64> {
        let (back, front) = (self.fragments_back_to_front?, self.fragments_front_to_back?);
        (back > 0).then(|| 1.0 - front as f64 / back as f64)
    }
}

/// A coat that turns opaque well before the skin (thick strands, nearly all full length), where
/// front to back has the most to skip: the default torus at the sweep's size, as P6 alone.
pub fn plush_row(
    ctx: &GpuContext,
    base: &Config,
    bench: &BenchConfig,
) -> Result<(String, FrontToBackRow), String> {
    let mut back = base.clone().paper_method();
    bench.sweep.apply(&mut back);
    let t = &mut back.fur.texture;
    (t.root_radius, t.taper, t.length_min) = (3.0, 0.2, 0.9);
    let front = variant(&back);
    let mesh = pelage::core::input::mesh::torus(&back.torus).map_err(|e| e.to_string())?;
    let assets = FurAssets::prepare(mesh, &back).map_err(|e| e.to_string())?;
    let (mut runners, times) = interleave_still((ctx, bench), &assets, [&back, &front])?;
    let [b, f] = &mut runners;
    let row = FrontToBackRow::measure((b, f), (&times[0], &times[1]))?;
    let size = bench.sweep.label();
    Ok((format!("Torus, plush coat (root radius 3, taper 0.2, l_min 0.9), {size}, dry"), row))
}

/// The cases as Markdown, each with its P2 where measured.
pub fn table(cases: &[(String, FrontToBackRow, Option<Interval>)], adapter: &str) -> String {
    let mut out = format!(
        "\n## Front to back with early rejection\n\nAdapter: {adapter}. The paper's method drawn front to back (`output.shell_order`, defaults `opaque_alpha` and `layers_per_batch`) ÷ back to front, per repetition (median, IQR); the shells' fragments drawn (passing the depth test, not discarded) counted with occlusion queries in one frame each way. `auto` draws front to back where the predicted saving is at least {:.0} %.\n\n",
        100.0 * AUTO_MIN_SAVING
    );
    let mut table = Markdown::new([
        ("case", Align::Left),
        ("P6 front/back", Align::Right),
        ("P2 × P6", Align::Right),
        ("fragments back to front", Align::Right),
        ("fragments front to back", Align::Right),
        ("saved", Align::Right),
        ("predicted", Align::Right),
        ("auto", Align::Left),
    ]);
    let count = |n: Option<u64>| n.map_or("not counted".to_string(), |n| format!("{:.2} M", n as f64 / 1e6));
    for (case, e, p2) in cases {
        table.row([
            case.clone(),
            e.p6.to_string(),
            p2.map_or("—".to_string(), |p2| format!("{:.2}", e.p6.median * p2.median)),
            count(e.fragments_back_to_front),
            count(e.fragments_front_to_back),
            e.saved().map_or("—".to_string(), |s| format!("{:.1} %", 100.0 * s)),
            e.predicted.map_or("—".to_string(), |s| format!("{:.1} %", 100.0 * s)),
            if e.predicted.is_some_and(|s| ShellOrder::Auto.front_to_back(1, s)) {
                "front to back"
            } else {
                "back to front"
            }
            .to_string(),
        ]);
    }
    out += &table.render();
    out.push_str("\nTargets (lavapipe): P6 ≤ 1/1.5 = 0.67 at 64 layers on the default torus, the picture unchanged; P2 ≤ 1.2.\n");
    out
}
