//! FLIP against milliseconds for every setting of the quality table: each scene a point, each
//! setting's mean over the scenes a larger one, and the Pareto front of those means (the settings
//! no other beats in both).

use std::path::Path;

use plotters::prelude::*;

use super::plot::{chart_png, Area, FONT};
use super::quality::{Cell, Setting, SETTINGS};

/// Each setting's mean frame time and FLIP over the scenes.
pub fn means(cells: &[Cell]) -> Vec<(Setting, f64, f64)> {
    SETTINGS
        .iter()
        .map(|&setting| {
            let of: Vec<&Cell> = cells.iter().filter(|c| c.setting == setting).collect();
            let n = of.len().max(1) as f64;
            (
                setting,
                of.iter().map(|c| c.median_ms).sum::<f64>() / n,
                of.iter().map(|c| c.flip).sum::<f64>() / n,
            )
        })
        .collect()
}

/// The settings no other is both faster and closer than, fastest first.
pub fn pareto(points: &[(Setting, f64, f64)]) -> Vec<(Setting, f64, f64)> {
    let mut front: Vec<_> = points
        .iter()
        .filter(|&&(_, ms, flip)| {
            !points.iter().any(|&(_, m, f)| m <= ms && f <= flip && (m < ms || f < flip))
        })
        .copied()
        .collect();
    front.sort_by(|a, b| a.1.total_cmp(&b.1));
    front
}

pub fn write(path: &Path, cells: &[Cell], adapter: &str) -> Result<(), String> {
    chart_png(path, |root| draw(root, cells, adapter))
}

fn draw(root: &Area, cells: &[Cell], adapter: &str) -> Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let (lo_ms, hi_ms) =
        cells.iter().fold((f64::MAX, 0.0f64), |(a, b), c| (a.min(c.median_ms), b.max(c.median_ms)));
    let hi_flip = cells.iter().map(|c| c.flip).fold(0.0f64, f64::max);
    let mut chart = ChartBuilder::on(root)
        .caption(format!("FLIP against the continuum vs frame time ({adapter})"), (FONT, 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d((lo_ms * 0.8..hi_ms * 1.25).log_scale(), 0.0..hi_flip * 1.1)?;
    chart
        .configure_mesh()
        .x_desc("ms a frame (median)")
        .y_desc("FLIP (0 = the continuum)")
        .x_labels(6)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .label_style((FONT, 16))
        .draw()?;
    let means = means(cells);
    for (i, &(setting, ms, flip)) in means.iter().enumerate() {
        let colour = Palette99::pick(i).to_rgba();
        let scenes = cells.iter().filter(|c| c.setting == setting).map(|c| (c.median_ms, c.flip));
        chart.draw_series(scenes.map(|p| Circle::new(p, 3, colour.mix(0.5).filled())))?;
        chart
            .draw_series(std::iter::once(Circle::new((ms, flip), 8, colour.filled())))?
            .label(format!("{} (mean {flip:.3} at {ms:.0} ms)", setting.label()))
            .legend(move |(x, y)| Circle::new((x + 10, y), 6, colour.filled()));
    }
    let front: Vec<(f64, f64)> = pareto(&means).iter().map(|&(_, ms, flip)| (ms, flip)).collect();
    chart
        .draw_series(LineSeries::new(front, BLACK.stroke_width(2)))?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    chart
        .configure_series_labels()
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_keeps_what_nothing_beats_in_both() {
        let points = [
            (Setting::Fixed(8), 60.0, 0.09),
            (Setting::Fixed(16), 120.0, 0.06),
            (Setting::Fixed(32), 240.0, 0.065), // slower and worse than 16: off the front
            (Setting::Fixed(64), 480.0, 0.04),
            (Setting::Default, 300.0, 0.03), // beats 64 in both
        ];
        let front: Vec<Setting> = pareto(&points).iter().map(|p| p.0).collect();
        assert_eq!(front, [Setting::Fixed(8), Setting::Fixed(16), Setting::Default]);
    }
}
