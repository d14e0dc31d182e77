//! The viewer panel's widgets. A tunable's widget comes from its declaration (`tunables::TABLE`):
//! the kind from its field, the slider's span from its rule (typing reaches the whole allowed
//! range), the label from its key and the tooltip from its doc, symbol, unit and range.

use egui::Ui;
use pelage::core::tunables::{self, Rule, Slot, Tunable, Unit};
use pelage::Config;

/// The declaration of a key the panel shows (every key it names is tested to be declared).
fn declared(key: &str) -> &'static Tunable {
    tunables::find(key).unwrap_or_else(|| panic!("the viewer shows an undeclared tunable {key}"))
}

/// The panel's label: the key's last part, with the wind's or the rain's table before it
/// ("rain rate"; the fur texture's keys read well alone).
pub fn label(t: &Tunable) -> String {
    let parts: Vec<&str> = t.key.split('.').collect();
    match parts.as_slice() {
        [_, table, last] if *table != "texture" => format!("{table} {last}").replace('_', " "),
        _ => t.label(),
    }
}

/// A slider over the declared view span that accepts, typed in, the whole allowed range.
fn number<N: egui::emath::Numeric>(ui: &mut Ui, t: &Tunable, text: &str, value: &mut N) {
    let Rule::Range { min, max, view: [lo, hi] } = t.rule else { return };
    let slider = egui::Slider::new(value, N::from_f64(lo)..=N::from_f64(hi))
        .text(text)
        .clamping(egui::SliderClamping::Never)
        .logarithmic(lo > 0.0 && hi / lo >= 100.0);
    ui.add(slider).on_hover_text(t.describe());
    *value = N::from_f64(value.to_f64().clamp(min, max));
}

fn radio_numbers(ui: &mut Ui, t: &Tunable, value: &mut u32, options: &[u32]) {
    ui.horizontal(|ui| {
        for &option in options {
            ui.radio_value(value, option, option.to_string()).on_hover_text(t.describe());
        }
        ui.label(label(t));
    });
}

fn names(ui: &mut Ui, t: &Tunable, choice: &mut dyn tunables::Named, names: &[&str]) {
    ui.horizontal_wrapped(|ui| {
        let current = choice.name();
        for name in names {
            if ui.radio(current == *name, *name).on_hover_text(t.describe()).clicked() {
                choice.select(name);
            }
        }
        ui.label(label(t)).on_hover_text(t.describe());
    });
}

/// The widget of one tunable, editing `config` in place.
pub fn tunable(ui: &mut Ui, config: &mut Config, key: &str) {
    let t = declared(key);
    let text = label(t);
    match ((t.field)(config), t.rule) {
        (Slot::Float(v), _) => number(ui, t, &text, v),
        (Slot::Count(v), Rule::OneOf(options)) => radio_numbers(ui, t, v, options),
        (Slot::Count(v), _) => number(ui, t, &text, v),
        (Slot::Switch(v), _) => {
            ui.checkbox(v, text).on_hover_text(t.describe());
        }
        (Slot::Vector(v), _) if t.unit == Unit::Srgb => {
            ui.horizontal(|ui| {
                ui.color_edit_button_rgb(v);
                ui.label(text).on_hover_text(t.describe());
            });
        }
        (Slot::Vector(v), _) => vector(ui, &text, v, &t.describe()),
        (Slot::Span(v), _) => {
            let [mut lo, mut hi] = *v;
            number(ui, t, &format!("{text}: from"), &mut lo);
            number(ui, t, &format!("{text}: to"), &mut hi);
            // Whichever end moved past the other pushes it along.
            *v = if lo != v[0] { [lo, hi.max(lo)] } else { [lo.min(hi), hi] };
        }
        (Slot::Choice(choice), Rule::Named(list)) => names(ui, t, choice, list),
        (Slot::Seed(v), _) => {
            ui.add(egui::DragValue::new(v).prefix(format!("{text} "))).on_hover_text(t.describe());
        }
        (slot, _) => {
            ui.label(format!("{text}: {}", slot.text())).on_hover_text(t.describe());
        }
    }
}

/// A slider for a value the viewer keeps outside the configuration that mirrors a tunable (the
/// orbit camera's yaw mirrors `camera.yaw`): the same span, limits and tooltip.
pub fn mirrored(ui: &mut Ui, key: &str, value: &mut f32) {
    let t = declared(key);
    number(ui, t, &label(t), value);
}

/// A slider for a viewer-only value (the droplet tools, the turntable's speed).
pub fn slider(ui: &mut Ui, label: &str, value: &mut f32, range: std::ops::RangeInclusive<f32>, tip: &str) {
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
