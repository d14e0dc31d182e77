//! The side panel: every configuration value as a control (tooltips give the unit and the paper's
//! symbol), presets, the water tools, the wetness mask and the frame-time graph.

use std::path::PathBuf;

use egui::{Color32, RichText, Ui};
use pelage::core::wetness::{ClumpTest, Contraction};
use pelage::Config;

use super::scene::ViewerScene;
use super::widgets::{slider, slider_u32, vector};
use super::{advanced, timeline};

/// What the panel asks the window to do, beyond editing the scene.
#[derive(Default)]
pub struct PanelRequests {
    pub open_mesh: Option<String>,
    pub load_preset: Option<String>,
    pub save_preset: Option<String>,
    pub figure7: Option<&'static str>,
    pub screenshot: bool,
    pub vsync: Option<bool>,
}

/// Text fields and history the panel keeps between frames.
pub struct PanelState {
    pub mesh_field: String,
    pub preset_field: String,
    /// Recent frame times, milliseconds.
    pub frame_ms: std::collections::VecDeque<f32>,
    pub vsync: bool,
    pub message: Option<String>,
    /// Path fields of the advanced group: the colour texture and the wetness image.
    pub paths: advanced::PathFields,
}

/// Colour of the frame-time bars (plain rectangles, so a screenshot shows exactly this colour).
pub const GRAPH_COLOUR: Color32 = Color32::from_rgb(90, 220, 120);
const GRAPH_FRAMES: usize = 120;
/// Width of the side panel, points.
pub const PANEL_WIDTH: f32 = 300.0;
/// Edge of the wetness-mask thumbnail in the view's bottom-left corner, points (8 from the edges).
pub const MASK_SIZE: f32 = 160.0;

/// The Figure 7 curl presets, built in so they are one click away wherever the binary runs.
pub const FIGURE7: [(&str, &str); 4] = [
    ("straight", include_str!("../../../../presets/fig7-straight.toml")),
    ("wavy", include_str!("../../../../presets/fig7-wavy.toml")),
    ("large curls", include_str!("../../../../presets/fig7-large-curls.toml")),
    ("small curls", include_str!("../../../../presets/fig7-small-curls.toml")),
];

impl PanelState {
    pub fn new(mesh: Option<&PathBuf>) -> PanelState {
        PanelState {
            mesh_field: mesh.map(|p| p.display().to_string()).unwrap_or_default(),
            preset_field: "preset.toml".into(),
            frame_ms: Default::default(),
            vsync: true,
            message: None,
            paths: advanced::PathFields::default(),
        }
    }

    pub fn record_frame(&mut self, ms: f32) {
        if self.frame_ms.len() == GRAPH_FRAMES {
            self.frame_ms.pop_front();
        }
        self.frame_ms.push_back(ms);
    }
}

fn fur(ui: &mut Ui, c: &mut Config) {
    let f = &mut c.fur;
    slider_u32(
        ui,
        "layers",
        &mut f.layers,
        1..=128,
        "Number of shells N (Lengyel 2001; the paper uses 16–64)",
    );
    slider(
        ui,
        "length",
        &mut f.length,
        0.005..=0.5,
        "Fur length L0, as a fraction of the mesh's bounding radius",
    );
    slider(ui, "tiling", &mut f.tiling, 0.5..=40.0, "Repeats of the fur tile over the UV square");
    ui.checkbox(&mut f.isotropic_tiling, "isotropic tiling")
        .on_hover_text("Keep strands round where the UV map stretches");
    ui.checkbox(&mut f.mipmaps, "mipmaps")
        .on_hover_text("Filter the geometry texture by distance (softer, no shimmer)");
    let t = &mut f.texture;
    slider_u32(ui, "density", &mut t.density, 100..=20_000, "Strands per fur tile");
    slider(ui, "root radius", &mut t.root_radius, 0.3..=6.0, "Strand radius at the root, texels of the tile");
    slider(ui, "taper", &mut t.taper, 0.0..=1.0, "Tip thinning: 0 cylinders, 1 pointed");
    slider(ui, "shortest", &mut t.length_min, 0.0..=1.0, "Shortest strand as a fraction of L0");
    ui.add(egui::DragValue::new(&mut t.seed).prefix("seed ")).on_hover_text("Seed of the strand scattering");
}

fn curls(ui: &mut Ui, c: &mut Config, requests: &mut PanelRequests) {
    slider(
        ui,
        "curl radius",
        &mut c.fur.curl_radius,
        0.0..=0.15,
        "Kα of Eq. 3, in units of R (the mesh's bounding radius)",
    );
    slider(
        ui,
        "curl frequency",
        &mut c.fur.curl_frequency,
        0.0..=20.0,
        "ω of Eq. 3, radians over the strand",
    );
    ui.horizontal_wrapped(|ui| {
        for (name, _) in FIGURE7 {
            if ui.button(name).on_hover_text("The paper's Figure 7").clicked() {
                requests.figure7 = Some(name);
            }
        }
    });
}

fn dynamics(ui: &mut Ui, scene: &mut ViewerScene) {
    let d = &mut scene.config.dynamics;
    ui.checkbox(&mut d.enabled, "strands move")
        .on_hover_text("One mass-spring strand per triangle bends the shells (β)");
    ui.checkbox(&mut scene.config.output.show_strands, "show strands")
        .on_hover_text("Draw the virtual strands, root to tip, as white lines (the paper's Figure 4)");
    let d = &mut scene.config.dynamics;
    slider(ui, "stiffness", &mut d.stiffness, 0.0..=400.0, "Spring constant k, 1/s² per unit mass");
    slider(ui, "damping", &mut d.damping, 0.0..=60.0, "Damping c, 1/s per unit mass");
    slider(ui, "mass", &mut d.mass, 0.05..=10.0, "Strand mass m (scales wind, not gravity)");
    vector(ui, "gravity", &mut d.gravity, "Gravity g, fur lengths/s²");
    vector(ui, "wind direction", &mut d.wind.direction, "Wind direction (world)");
    slider(ui, "wind", &mut d.wind.strength, 0.0..=200.0, "Wind force, fur lengths/s² per unit mass");
    slider(ui, "gusts", &mut d.wind.gusts, 0.0..=2.0, "Gust amplitude, a fraction of the wind");
    slider(ui, "gust frequency", &mut d.wind.gust_frequency, 0.0..=5.0, "Gusts per second");
    ui.checkbox(&mut scene.turntable, "turntable (T)")
        .on_hover_text("Spin the object about y; the fur feels it");
    slider(ui, "turntable speed", &mut scene.turntable_speed, -360.0..=360.0, "Degrees per second");
}

fn wetness(ui: &mut Ui, scene: &mut ViewerScene) {
    let w = &mut scene.config.wetness;
    slider(
        ui,
        "global wetness",
        &mut w.global,
        0.0..=1.0,
        "ρ everywhere: wet fur loses its curl, α = (1 − ρ)Kα·h",
    );
    slider(ui, "evaporation", &mut w.evaporation, 0.0..=2.0, "Drying: ρ lost per second");
    slider(
        ui,
        "clump shape",
        &mut w.clump_shape,
        0.0..=1.0,
        "w of Eq. 5: 0 lean straight in, 1 bend in along the strand",
    );
    slider(ui, "clump strength", &mut w.clump_strength, 0.0..=3.0, "Scales the clump offset d (Eq. 5)");
    slider(
        ui,
        "clump radius",
        &mut w.clump_radius,
        0.002..=0.1,
        "Clump radius for soaking and images, UV units",
    );
    let mut displaced = w.clump_test == ClumpTest::Displaced;
    ui.checkbox(&mut displaced, "displaced clump test").on_hover_text(
        "Algorithm 2 step 1 on c_pixel + d (SPEC): bundles with gaps. Off: the first reading, no clumps",
    );
    w.clump_test = if displaced { ClumpTest::Displaced } else { ClumpTest::Undisplaced };
    let mut pointed = w.clump_contraction == Contraction::Linear;
    ui.checkbox(&mut pointed, "pointed clumps").on_hover_text(
        "Linear contraction, the exact inverse of Eq. 5's: bundles converge to points. Off: Eq. 5 as printed",
    );
    w.clump_contraction = if pointed { Contraction::Linear } else { Contraction::Paper };
    ui.checkbox(&mut w.round_clumps, "round clumps")
        .on_hover_text("Clump radii measured on the surface, not in UV (stretched UV maps)");
    ui.checkbox(&mut w.wet_look, "wet look").on_hover_text("Not in the paper: wet fur darker and glossier");
    ui.separator();
    let t = &mut scene.tools;
    slider(ui, "droplet radius", &mut t.radius, 0.01..=0.5, "Click droplets, a fraction of the mesh radius");
    slider(ui, "droplet wetness", &mut t.wetness, 0.05..=1.0, "ρ a droplet brings (Algorithm 1)");
    ui.checkbox(&mut t.raining, "rain (R)").on_hover_text("Seeded rain over the whole surface");
    slider(ui, "rain rate", &mut scene.config.wetness.rain.rate, 0.0..=3000.0, "Drops per second");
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

fn shading(ui: &mut Ui, c: &mut Config) {
    let s = &mut c.shading;
    vector(ui, "light", &mut s.light_direction, "Direction towards the light (world)");
    slider(ui, "specular", &mut s.specular_strength, 0.0..=2.0, "Kajiya–Kay specular strength");
    slider(ui, "shininess", &mut s.specular_exponent, 1.0..=200.0, "Kajiya–Kay specular exponent");
    slider(ui, "self-shadow", &mut s.shadow, 1.0..=8.0, "γ: fur darkens towards the skin as h^γ");
    slider(ui, "skin", &mut s.skin_brightness, 0.0..=1.0, "Brightness of the skin under the fur");
    ui.horizontal(|ui| {
        ui.color_edit_button_rgb(&mut s.background);
        ui.label("background");
    });
}

fn camera(ui: &mut Ui, scene: &mut ViewerScene) {
    let c = &mut scene.camera;
    slider(ui, "yaw", &mut c.yaw, 0.0..=360.0, "Degrees about the vertical (left drag)");
    slider(ui, "pitch", &mut c.pitch, -89.0..=89.0, "Degrees above the horizon (left drag)");
    slider(ui, "fov", &mut c.fov, 5.0..=120.0, "Vertical field of view, degrees");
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
            egui::CollapsingHeader::new("Fur").default_open(true).show(ui, |ui| fur(ui, &mut scene.config));
            egui::CollapsingHeader::new("Curls")
                .default_open(true)
                .show(ui, |ui| curls(ui, &mut scene.config, &mut requests));
            egui::CollapsingHeader::new("Animation").show(ui, |ui| timeline::show(ui, scene));
            egui::CollapsingHeader::new("Dynamics").show(ui, |ui| dynamics(ui, scene));
            egui::CollapsingHeader::new("Wetness and clumps")
                .default_open(true)
                .show(ui, |ui| wetness(ui, scene));
            egui::CollapsingHeader::new("Shading").show(ui, |ui| shading(ui, &mut scene.config));
            egui::CollapsingHeader::new("Camera").show(ui, |ui| camera(ui, scene));
            egui::CollapsingHeader::new("Advanced")
                .show(ui, |ui| advanced::show(ui, &mut scene.config, &mut state.paths));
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
