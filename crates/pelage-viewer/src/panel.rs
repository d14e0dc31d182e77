//! The side panel: every configuration value as a control (tooltips give the unit and the paper's
//! symbol), presets, the water tools, the wetness mask and the frame-time graph.

use egui::{Color32, RichText, Ui};
use pelage::Config;

use crate::panel_state::{PanelRequests, PanelState, GRAPH_FRAMES};
use crate::scene::ViewerScene;
use crate::widgets::{mirrored, slider, tunable};
use crate::{advanced, timeline};

/// Colour of the frame-time bars (plain rectangles, so a screenshot shows exactly this colour).
pub const GRAPH_COLOUR: Color32 = Color32::from_rgb(90, 220, 120);
/// Width of the side panel, points.
pub const PANEL_WIDTH: f32 = 300.0;
/// Edge of the wetness-mask thumbnail in the view's bottom-left corner, points (8 from the edges).
pub const MASK_SIZE: f32 = 160.0;

/// The Figure 7 curl presets, built in so they are one click away wherever the binary runs.
pub const FIGURE7: [(&str, &str); 4] = [
    ("straight", include_str!("../../../presets/fig7-straight.toml")),
    ("wavy", include_str!("../../../presets/fig7-wavy.toml")),
    ("large curls", include_str!("../../../presets/fig7-large-curls.toml")),
    ("small curls", include_str!("../../../presets/fig7-small-curls.toml")),
];

/// The tunables of each group, in the order they are shown; their widgets, ranges and tooltips
/// come from their declarations.
const FUR: &[&str] = &[
    "fur.layers",
    "fur.length",
    "fur.thickness_share",
    "fur.tiling",
    "fur.isotropic_tiling",
    "fur.mipmaps",
    "fur.texture.density",
    "fur.texture.root_radius",
    "fur.texture.taper",
    "fur.texture.length_min",
    "fur.texture.seed",
];
const CURLS: &[&str] = &["fur.curl_radius", "fur.curl_frequency"];
const DYNAMICS: &[&str] = &[
    "dynamics.enabled",
    "output.show_strands",
    "dynamics.stiffness",
    "dynamics.damping",
    "dynamics.mass",
    "dynamics.gravity",
    "dynamics.wind.direction",
    "dynamics.wind.strength",
    "dynamics.wind.gusts",
    "dynamics.wind.gust_frequency",
];
const WETNESS: &[&str] = &[
    "wetness.global",
    "wetness.evaporation",
    "wetness.clump_shape",
    "wetness.clump_strength",
    "wetness.clump_size",
    "wetness.clump_test",
    "wetness.clump_contraction",
    "wetness.round_clumps",
    "wetness.clump_packing",
    "wetness.wet_look",
];
const SHADING: &[&str] = &[
    "shading.light_direction",
    "shading.specular_strength",
    "shading.specular_exponent",
    "shading.k_shadow",
    "shading.skin_brightness",
    "shading.background",
];
/// The orbit camera mirrors these (it lives outside the configuration while the view runs).
const CAMERA: &[&str] = &["camera.yaw", "camera.pitch", "camera.fov"];

fn group(ui: &mut Ui, c: &mut Config, keys: &[&str]) {
    for key in keys {
        tunable(ui, c, key);
    }
}

fn curls(ui: &mut Ui, c: &mut Config, requests: &mut PanelRequests) {
    group(ui, c, CURLS);
    ui.horizontal_wrapped(|ui| {
        for (name, _) in FIGURE7 {
            if ui.button(name).on_hover_text("The paper's Figure 7").clicked() {
                requests.figure7 = Some(name);
            }
        }
    });
}

fn dynamics(ui: &mut Ui, scene: &mut ViewerScene) {
    group(ui, &mut scene.config, DYNAMICS);
    ui.checkbox(&mut scene.turntable, "turntable (T)")
        .on_hover_text("Spin the object about y; the fur feels it");
    slider(ui, "turntable speed", &mut scene.turntable_speed, -360.0..=360.0, "Degrees per second");
}

fn wetness(ui: &mut Ui, scene: &mut ViewerScene) {
    group(ui, &mut scene.config, WETNESS);
    ui.separator();
    let t = &mut scene.tools;
    slider(
        ui,
        "droplet radius",
        &mut t.radius,
        0.1..=4.0,
        "Click droplets, in fur lengths (as the rain's drops: short fur, small clumps)",
    );
    slider(ui, "droplet wetness", &mut t.wetness, 0.05..=1.0, "ρ a droplet brings (Algorithm 1)");
    ui.checkbox(&mut t.raining, "rain (R)").on_hover_text("Seeded rain over the whole surface");
    tunable(ui, &mut scene.config, "wetness.rain.rate");
    ui.horizontal(|ui| {
        if ui.button("soak all (S)").clicked() {
            scene.soak_all();
        }
        if ui.button("dry all (D)").clicked() {
            scene.dry_all();
        }
    });
    ui.label(RichText::new("click: droplet · ctrl+click: dry · right drag: spray").small());
}

fn camera(ui: &mut Ui, scene: &mut ViewerScene) {
    let c = &mut scene.camera;
    let mut yaw = c.yaw_degrees();
    for (key, value) in CAMERA.iter().zip([&mut yaw, &mut c.pitch, &mut c.fov]) {
        mirrored(ui, key, value);
    }
    if yaw != c.yaw_degrees() {
        c.yaw = Some(yaw);
    }
    if ui.button("frame all (F)").clicked() {
        scene.frame_all();
    }
}

fn frame_graph(ui: &mut Ui, state: &PanelState) {
    let latest = state.frame_ms.back().copied().unwrap_or(0.0);
    ui.label(format!("{:.1} ms  ·  {:.1} fps", latest, 1000.0 / latest.max(1e-3)));
    let (rect, _) = ui.allocate_exact_size(egui::vec2(ui.available_width(), 48.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::from_gray(25));
    let worst = state.frame_ms.iter().copied().fold(1.0f32, f32::max);
    let bar = rect.width() / GRAPH_FRAMES as f32;
    for (i, &ms) in state.frame_ms.iter().enumerate() {
        let x = rect.left() + i as f32 * bar;
        let top = rect.bottom() - rect.height() * (ms / worst).clamp(0.02, 1.0);
        painter.rect_filled(
            egui::Rect::from_min_max(egui::pos2(x, top), egui::pos2(x + bar.max(1.0), rect.bottom())),
            0.0,
            GRAPH_COLOUR,
        );
    }
}

fn files(ui: &mut Ui, state: &mut PanelState, requests: &mut PanelRequests) {
    if !state.file_system {
        return picked_files(ui, state, requests);
    }
    ui.horizontal(|ui| {
        ui.add(
            egui::TextEdit::singleline(&mut state.mesh_field)
                .desired_width(170.0)
                .hint_text("mesh path (or drop a file)"),
        );
        if ui.button("open").clicked() {
            requests.open_mesh = Some(state.mesh_field.clone());
        }
    });
    ui.horizontal(|ui| {
        ui.add(egui::TextEdit::singleline(&mut state.preset_field).desired_width(130.0));
        if ui.button("load").clicked() {
            requests.load_preset = Some(state.preset_field.clone());
        }
        if ui.button("save").clicked() {
            requests.save_preset = Some(state.preset_field.clone());
        }
    });
    ui.horizontal(|ui| {
        if ui.button("screenshot (F12)").clicked() {
            requests.screenshot = true;
        }
        if ui.checkbox(&mut state.vsync, "vsync (V)").changed() {
            requests.vsync = Some(state.vsync);
        }
    });
}

/// Files without paths: the host's picker opens them, a save is a download named by the field.
fn picked_files(ui: &mut Ui, state: &mut PanelState, requests: &mut PanelRequests) {
    ui.horizontal(|ui| {
        if ui.button("open mesh…").on_hover_text("OBJ, PLY, GLB or glTF (or drop one on the page)").clicked()
        {
            requests.pick_mesh = true;
        }
        if ui.button("torus").clicked() {
            requests.open_mesh = Some(String::new());
        }
        ui.label(if state.mesh_field.is_empty() { "the torus" } else { &state.mesh_field });
    });
    ui.horizontal(|ui| {
        if ui.button("load preset…").clicked() {
            requests.pick_preset = true;
        }
        ui.add(egui::TextEdit::singleline(&mut state.preset_field).desired_width(110.0));
        if ui.button("save").on_hover_text("Downloads the preset under this name").clicked() {
            requests.save_preset = Some(state.preset_field.clone());
        }
    });
}

/// Draws the panel; returns what the window must do.
pub fn show(
    root: &mut Ui,
    scene: &mut ViewerScene,
    state: &mut PanelState,
    mask: &egui::TextureHandle,
) -> PanelRequests {
    let mut requests = PanelRequests::default();
    egui::Panel::right("pelage-panel").resizable(false).exact_size(PANEL_WIDTH).show(root, |ui| {
        ui.heading("Pelage");
        ui.label(format!("{} triangles", scene.triangles()));
        frame_graph(ui, state);
        if let Some(error) = &scene.error {
            ui.colored_label(Color32::from_rgb(255, 110, 90), error);
        }
        // Always one line, so the controls below stay where scripts and habits expect them.
        ui.label(state.message.as_deref().unwrap_or(" "));
        files(ui, state, &mut requests);
        egui::ScrollArea::vertical().show(ui, |ui| {
            egui::CollapsingHeader::new("Fur")
                .default_open(true)
                .show(ui, |ui| group(ui, &mut scene.config, FUR));
            egui::CollapsingHeader::new("Curls")
                .default_open(true)
                .show(ui, |ui| curls(ui, &mut scene.config, &mut requests));
            egui::CollapsingHeader::new("Animation").show(ui, |ui| timeline::show(ui, scene));
            egui::CollapsingHeader::new("Dynamics").show(ui, |ui| dynamics(ui, scene));
            egui::CollapsingHeader::new("Wetness and clumps")
                .default_open(true)
                .show(ui, |ui| wetness(ui, scene));
            egui::CollapsingHeader::new("Groom").show(ui, |ui| crate::groom_panel::show(ui, scene, state));
            egui::CollapsingHeader::new("Shading").show(ui, |ui| group(ui, &mut scene.config, SHADING));
            egui::CollapsingHeader::new("Light, shadows, fins, LOD")
                .show(ui, |ui| crate::light_panel::show(ui, scene));
            egui::CollapsingHeader::new("Camera").show(ui, |ui| camera(ui, scene));
            egui::CollapsingHeader::new("Advanced").show(ui, |ui| {
                advanced::show(ui, &mut scene.config, state.file_system.then_some(&mut state.paths))
            });
        });
    });
    egui::Area::new(egui::Id::unique("wetness-mask"))
        .anchor(egui::Align2::LEFT_BOTTOM, egui::vec2(8.0, -8.0))
        .show(root.ctx(), |ui| {
            ui.add(egui::Image::new(mask).fit_to_exact_size(egui::vec2(MASK_SIZE, MASK_SIZE)))
                .on_hover_text("Wetness mask: dry black, wet blue");
        });
    requests
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_the_panel_shows_is_declared() {
        // The widgets read their ranges and tooltips from the declarations, so a panel key must
        // be one; the camera's mirrors must be plain numbers.
        let groups = [
            FUR,
            CURLS,
            DYNAMICS,
            WETNESS,
            SHADING,
            CAMERA,
            advanced::KEYS,
            crate::light_panel::KEYS,
            &["wetness.rain.rate", "animation.speed"],
        ];
        for key in groups.iter().flat_map(|g| g.iter()) {
            let t = pelage::core::settings::tunables::find(key)
                .unwrap_or_else(|| panic!("{key} is not declared"));
            let mut config = Config::default();
            if CAMERA.contains(key) {
                // The yaw may be absent (face the widest side): the panel shows the one in use.
                let slot = (t.field)(&mut config);
                use pelage::core::settings::tunables::Slot;
                assert!(matches!(slot, Slot::Float(_) | Slot::MaybeFloat(_)), "{key}");
            }
        }
    }
}
