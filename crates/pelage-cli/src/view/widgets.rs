//! The viewer panel's small widgets: labelled sliders with tooltips and a 3-vector editor, shared
//! by the main groups (`panel`) and the advanced group (`advanced`).

use egui::Ui;

pub fn slider(ui: &mut Ui, label: &str, value: &mut f32, range: std::ops::RangeInclusive<f32>, tip: &str) {
    ui.add(egui::Slider::new(value, range).text(label)).on_hover_text(tip);
}

pub fn slider_u32(
    ui: &mut Ui,
    label: &str,
    value: &mut u32,
    range: std::ops::RangeInclusive<u32>,
    tip: &str,
) {
    ui.add(egui::Slider::new(value, range).text(label)).on_hover_text(tip);
}

pub fn vector(ui: &mut Ui, label: &str, value: &mut [f32; 3], tip: &str) {
    ui.horizontal(|ui| {
        for v in value.iter_mut() {
            ui.add(egui::DragValue::new(v).speed(0.05));
        }
        ui.label(label).on_hover_text(tip);
    });
}
