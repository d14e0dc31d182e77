//! The panel's advanced group: numerics, seeds, sizes, the torus, the unwrap, and file paths.

use egui::Ui;
use pelage::Config;

use super::widgets::{slider, slider_u32};

/// The text of the path fields, kept between frames while the user types.
#[derive(Default)]
pub struct PathFields {
    pub color: String,
    pub image: String,
}

/// A path field with a button that sets (or, left empty, clears) a configured file.
fn path_field(
    ui: &mut Ui,
    field: &mut String,
    value: &mut Option<std::path::PathBuf>,
    label: &str,
    tip: &str,
) {
    ui.horizontal(|ui| {
        ui.add(egui::TextEdit::singleline(field).desired_width(150.0).hint_text(label));
        if ui.button("set").on_hover_text(tip).clicked() {
            let path = field.trim();
            *value = (!path.is_empty()).then(|| path.into());
        }
    });
}

fn paths(ui: &mut Ui, c: &mut Config, fields: &mut PathFields) {
    path_field(
        ui,
        &mut fields.color,
        &mut c.fur.color_texture,
        "colour texture (PNG/JPEG)",
        "Fur colour texture; empty = the material's or the procedural coat",
    );
    path_field(
        ui,
        &mut fields.image,
        &mut c.wetness.image,
        "wetness image (PNG)",
        "Greyscale image painted into the mask at the start (applies on reopen)",
    );
}

/// The settings most sessions leave alone: numerics, seeds, sizes, the torus and the unwrap.
pub fn show(ui: &mut Ui, c: &mut Config, fields: &mut PathFields) {
    paths(ui, c, fields);
    use pelage::core::shells::ControlPoint;
    ui.horizontal(|ui| {
        ui.radio_value(&mut c.fur.control_point, ControlPoint::Midpoint, "midpoint")
            .on_hover_text("Bézier control point p_root + ½L0·n (SPEC): even layers");
        ui.radio_value(&mut c.fur.control_point, ControlPoint::Literal, "literal p0")
            .on_hover_text("The paper's p0: layers bunch towards the tip");
        ui.radio_value(&mut c.fur.control_point, ControlPoint::Straight, "straight")
            .on_hover_text("Layers shift linearly (Lengyel 2001; the paper's Figure 6 b)");
    });
    ui.horizontal(|ui| {
        use pelage::core::shells::CurlUnits;
        ui.radio_value(&mut c.fur.curl_units, CurlUnits::BoundingRadius, "Kα in R")
            .on_hover_text("Curl radius in units of the bounding radius (SPEC)");
        ui.radio_value(&mut c.fur.curl_units, CurlUnits::FurLength, "Kα in L0")
            .on_hover_text("The first reading: in fur lengths (Figure 7 styles look alike)");
    });
    ui.horizontal(|ui| {
        ui.radio_value(&mut c.output.msaa, 1, "1 sample");
        ui.radio_value(&mut c.output.msaa, 4, "4× MSAA").on_hover_text("Multisampling of the 3D view");
    });
    let d = &mut c.dynamics;
    slider(ui, "substep", &mut d.substep, 0.001..=0.05, "Fixed simulation step h, seconds");
    slider(ui, "settle", &mut d.settle, 0.0..=10.0, "Seconds the fur settles before the first frame");
    slider(
        ui,
        "gust scale",
        &mut d.wind.gust_scale,
        0.01..=10.0,
        "Size of a gust over the surface, mesh radii",
    );
    ui.add(egui::DragValue::new(&mut d.wind.seed).prefix("wind seed "));
    let w = &mut c.wetness;
    slider_u32(
        ui,
        "mask size",
        &mut w.mask_size,
        16..=1024,
        "Edge of the wetness mask, texels (the paper: 256)",
    );
    slider(
        ui,
        "rain: smallest drop",
        &mut w.rain.radius[0],
        0.0..=0.5,
        "Rain drop radius range, fraction of the mesh radius",
    );
    slider(
        ui,
        "rain: largest drop",
        &mut w.rain.radius[1],
        0.0..=0.5,
        "Rain drop radius range, fraction of the mesh radius",
    );
    slider(ui, "rain: driest drop", &mut w.rain.wetness[0], 0.0..=1.0, "Rain drop wetness range ρ");
    slider(ui, "rain: wettest drop", &mut w.rain.wetness[1], 0.0..=1.0, "Rain drop wetness range ρ");
    ui.add(egui::DragValue::new(&mut w.rain.seed).prefix("rain seed "));
    slider(
        ui,
        "start: rain seconds",
        &mut w.initial_rain,
        0.0..=10.0,
        "Seconds of rain before the start (applies on reopen)",
    );
    slider(
        ui,
        "start: soak",
        &mut w.initial_soak,
        0.0..=1.0,
        "ρ everything is soaked to at the start (applies on reopen)",
    );
    let t = &mut c.torus;
    slider(ui, "torus R", &mut t.major_radius, 0.1..=5.0, "Default mesh: major radius");
    slider(ui, "torus r", &mut t.minor_radius, 0.05..=2.0, "Default mesh: minor radius");
    slider_u32(ui, "torus segments", &mut t.major_segments, 3..=400, "Around the ring");
    slider_u32(ui, "torus rings", &mut t.minor_segments, 3..=300, "Around the tube");
    let u = &mut c.unwrap;
    slider_u32(
        ui,
        "unwrap page",
        &mut u.page_size,
        64..=4096,
        "Atlas the charts of a mesh without UVs are packed for, texels",
    );
    slider_u32(ui, "unwrap padding", &mut u.padding, 0..=16, "Texels between charts in that atlas");
    slider(
        ui,
        "unwrap chart angle",
        &mut u.max_chart_angle,
        5.0..=89.0,
        "Largest angle between a face and its chart, degrees",
    );
    slider(
        ui,
        "unwrap distortion",
        &mut u.max_area_distortion,
        1.0..=20.0,
        "Largest area distortion before a chart is split",
    );
}
