//! The viewer panel's widgets. A tunable's widget comes from its declaration (`tunables::TABLE`):
//! the kind from its field, the slider's span from its rule (typing reaches the whole allowed
//! range), the label from its key and the tooltip from its doc, symbol, unit and range.

use egui::Ui;
use pelage::core::settings::tunables::{self, Rule, Slot, Tunable, Unit};
use pelage::Config;

/// The declaration of a key the panel shows (every key it names is tested to be declared).
fn declared(key: &str) -> &'static Tunable {
    tunables::find(key).unwrap_or_else(|| panic!("the viewer shows an undeclared tunable {key}"))
}

/// The declaration's doc, symbol, unit and range, made only while the pointer is on the widget.
fn tip(response: egui::Response, t: &Tunable) -> egui::Response {
    response.on_hover_ui(|ui| {
        ui.label(t.describe());
    })
}

/// A slider over the declared view span that accepts, typed in, the whole allowed range.
fn number<N: egui::emath::Numeric>(ui: &mut Ui, t: &Tunable, text: &str, value: &mut N) {
    let Rule::Range { min, max, view: [lo, hi] } = t.rule else { return };
    let slider = egui::Slider::new(value, N::from_f64(lo)..=N::from_f64(hi))
        .text(text)
        .clamping(egui::SliderClamping::Never)
        .logarithmic(lo > 0.0 && hi / lo >= 100.0);
    tip(ui.add(slider), t);
    *value = N::from_f64(value.to_f64().clamp(min, max));
}

fn radio_numbers(ui: &mut Ui, t: &Tunable, value: &mut u32, options: &[u32]) {
    ui.horizontal(|ui| {
        for &option in options {
            tip(ui.radio_value(value, option, option.to_string()), t);
        }
        ui.label(t.label());
    });
}

fn names(ui: &mut Ui, t: &Tunable, choice: &mut dyn tunables::Named, names: &[&str]) {
    ui.horizontal_wrapped(|ui| {
        let current = choice.name();
        for name in names {
            if tip(ui.radio(current == *name, *name), t).clicked() {
                choice.select(name);
            }
        }
        tip(ui.label(t.label()), t);
    });
}

/// The widget of one tunable, editing `config` in place.
pub fn tunable(ui: &mut Ui, config: &mut Config, key: &str) {
    let t = declared(key);
    let text = t.label();
    match ((t.field)(config), t.rule) {
        (Slot::Float(v), _) => number(ui, t, &text, v),
        (Slot::Count(v), Rule::OneOf(options)) => radio_numbers(ui, t, v, options),
        (Slot::Count(v), _) => number(ui, t, &text, v),
        (Slot::Switch(v), _) => {
            tip(ui.checkbox(v, text), t);
        }
        (Slot::Vector(v), _) if t.unit == Unit::Srgb => {
            ui.horizontal(|ui| {
                ui.color_edit_button_rgb(v);
                tip(ui.label(text), t);
            });
        }
        (Slot::Vector(v), _) => vector(ui, t, &text, v),
        (Slot::Span(v), _) => {
            let [mut lo, mut hi] = *v;
            number(ui, t, &format!("{text}: from"), &mut lo);
            number(ui, t, &format!("{text}: to"), &mut hi);
            // Whichever end moved past the other pushes it along.
            *v = if lo != v[0] { [lo, hi.max(lo)] } else { [lo.min(hi), hi] };
        }
        (Slot::Choice(choice), Rule::Named(list)) => names(ui, t, choice, list),
        (Slot::MaybeFloat(v), _) => optional_number(ui, t, &text, v),
        (Slot::Seed(v), _) => {
            tip(ui.add(egui::DragValue::new(v).prefix(format!("{text} "))), t);
        }
        (slot, _) => {
            tip(ui.label(format!("{text}: {}", slot.text())), t);
        }
    }
}

/// An optional number: a slider, and "auto" (absent: the program chooses) beside it. While auto the
/// slider shows the declaration's example, and dragging it sets that value.
fn optional_number(ui: &mut Ui, t: &Tunable, text: &str, value: &mut Option<f32>) {
    ui.horizontal(|ui| {
        let mut shown = value.unwrap_or_else(|| t.example.parse().unwrap_or(0.0));
        let before = shown;
        number(ui, t, text, &mut shown);
        let mut auto = value.is_none();
        let toggled = tip(ui.checkbox(&mut auto, "auto"), t).changed();
        *value = if (toggled && auto) || (!toggled && value.is_none() && shown == before) {
            None
        } else {
            Some(shown)
        };
    });
}

/// A slider for a value the viewer keeps outside the configuration that mirrors a tunable (the
/// orbit camera's yaw mirrors `camera.yaw`): the same span, limits and tooltip.
pub fn mirrored(ui: &mut Ui, key: &str, value: &mut f32) {
    let t = declared(key);
    number(ui, t, &t.label(), value);
}

/// A slider for a viewer-only value (the droplet tools, the turntable's speed).
pub fn slider(ui: &mut Ui, label: &str, value: &mut f32, range: std::ops::RangeInclusive<f32>, tip: &str) {
    ui.add(egui::Slider::new(value, range).text(label)).on_hover_text(tip);
}

/// X, Y, Z drag values and the label.
fn vector(ui: &mut Ui, t: &Tunable, label: &str, value: &mut [f32; 3]) {
    ui.horizontal(|ui| {
        for v in value.iter_mut() {
            ui.add(egui::DragValue::new(v).speed(0.05));
        }
        tip(ui.label(label), t);
    });
}
