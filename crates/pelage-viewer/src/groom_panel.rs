//! The panel's Groom group: the brush, its settings, undo and redo, and saving the groom.

use egui::Ui;
use pelage::core::fur::groom::{BrushKind, Mirror};

use crate::panel_state::PanelState;
use crate::scene::ViewerScene;
use crate::widgets::tunable;

/// What the brush's `value` means for each kind (None: it has none).
fn value_label(kind: BrushKind) -> Option<&'static str> {
    match kind {
        BrushKind::Comb => Some("lean (0 upright … 0.98 flat)"),
        BrushKind::Cut => Some("length to cut to"),
        BrushKind::Density => Some("density to paint"),
        BrushKind::Curl => Some("curl to paint"),
        _ => None,
    }
}

pub fn show(ui: &mut Ui, scene: &mut ViewerScene, state: &mut PanelState) {
    ui.checkbox(&mut scene.groom.active, "Paint with the brush")
        .on_hover_text("Left drag paints where it meets the fur; right drag orbits meanwhile");
    let brush = &mut scene.groom.brush;
    ui.horizontal_wrapped(|ui| {
        for kind in BrushKind::ALL {
            ui.radio_value(&mut brush.kind, kind, kind.name());
        }
    });
    ui.add(egui::Slider::new(&mut brush.radius, 0.01..=0.5).text("radius (R)"));
    ui.add(egui::Slider::new(&mut brush.strength, 0.0..=1.0).text("strength"));
    ui.add(egui::Slider::new(&mut brush.falloff, 0.0..=1.0).text("falloff"));
    if let Some(label) = value_label(brush.kind) {
        ui.add(egui::Slider::new(&mut brush.value, 0.0..=1.0).text(label));
    }
    if brush.kind == BrushKind::Tint {
        ui.horizontal(|ui| {
            ui.color_edit_button_rgb(&mut brush.color);
            ui.label("tint (sRGB)");
        });
    }
    ui.horizontal(|ui| {
        ui.label("mirror");
        for mirror in Mirror::ALL {
            ui.radio_value(&mut brush.mirror, mirror, mirror.name());
        }
    });
    tunable(ui, &mut scene.config, "groom.tip_blend");
    ui.horizontal(|ui| {
        if ui.add_enabled(scene.groom.can_undo(), egui::Button::new("Undo")).on_hover_text("Ctrl+Z").clicked() {
            scene.undo(false);
        }
        if ui.add_enabled(scene.groom.can_redo(), egui::Button::new("Redo")).on_hover_text("Ctrl+Y").clicked() {
            scene.undo(true);
        }
        let save = ui.add_enabled(state.file_system, egui::Button::new("Save groom")).on_hover_text(
            "Writes every map as a PNG in NAME-groom/ beside the preset named above, and the preset naming them",
        ).on_disabled_hover_text("Writes PNG files beside a preset: `pelage view` can, a browser cannot");
        if save.clicked() {
            let path = state.preset_field.trim();
            state.message = Some(if path.is_empty() {
                "name a preset (.toml) above to save the groom beside".into()
            } else {
                scene.save_groom(std::path::Path::new(path)).unwrap_or_else(|e| e)
            });
        }
    });
}
