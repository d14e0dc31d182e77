//! fps against triangles, log–log, one line per layers × resolution: the paper's Table 1 as a
//! picture, next to what this adapter does.

use std::path::Path;

use plotters::prelude::*;

use super::case::CaseResult;

pub const FONT: &str = "sans-serif";

pub fn write(path: &Path, results: &[CaseResult]) -> Result<(), String> {
    chart_png(path, |root| draw(root, results))
}

pub type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// A 960 × 640 chart that `draw` fills, written to `path` as PNG.
pub fn chart_png(
    path: &Path,
    draw: impl FnOnce(&Area) -> Result<(), Box<dyn std::error::Error>>,
) -> Result<(), String> {
    // Text needs a font; the one egui ships is embedded, so no system fonts are required.
    let _ = plotters::style::register_font(FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    let (width, height) = (960u32, 640u32);
    let mut pixels = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
        draw(&root).map_err(|e| format!("plot: {e}"))?;
        root.present().map_err(|e| format!("plot: {e}"))?;
    }
    let rgba: Vec<u8> = pixels.chunks(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect();
    pelage::core::output::write_png(path, width, height, &rgba)
}

fn draw(root: &Area, results: &[CaseResult]) -> Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let tri = |r: &CaseResult| r.triangles as f64;
    let (lo_t, hi_t) = results.iter().map(tri).fold((f64::MAX, 1.0f64), |(a, b), t| (a.min(t), b.max(t)));
    let (lo_f, hi_f) =
        results.iter().map(|r| r.full.fps()).fold((f64::MAX, 0.0f64), |(a, b), f| (a.min(f), b.max(f)));
    let mut chart = ChartBuilder::on(root)
        .caption("Pelage: fps vs triangles (full method)", (FONT, 26))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d((lo_t * 0.8..hi_t * 1.25).log_scale(), (lo_f * 0.5..hi_f * 2.0).log_scale())?;
    chart.configure_mesh().x_desc("triangles").y_desc("frames per second").label_style((FONT, 16)).draw()?;
    let mut series: Vec<(u32, u32, u32)> = results.iter().map(|r| (r.layers, r.width, r.height)).collect();
    series.sort();
    series.dedup();
    for (i, &(layers, w, h)) in series.iter().enumerate() {
        let colour = Palette99::pick(i).to_rgba();
        let mut points: Vec<(f64, f64)> = results
            .iter()
            .filter(|r| (r.layers, r.width, r.height) == (layers, w, h))
            .map(|r| (tri(r), r.full.fps()))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?
            .label(format!("{layers} layers, {w}×{h}"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
        chart.draw_series(points.into_iter().map(|p| Circle::new(p, 4, colour.filled())))?;
    }
    chart
        .configure_series_labels()
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}
