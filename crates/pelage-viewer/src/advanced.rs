//! The panel's advanced group: numerics, seeds, sizes, the torus, the unwrap, and file paths. The
//! controls come from the tunables' declarations; only the path fields are drawn here.

use egui::Ui;
use pelage::Config;

use crate::widgets::tunable;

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

/// The settings most sessions leave alone, in the order they are shown.
pub const KEYS: &[&str] = &[
    "fur.control_point",
    "fur.curl_units",
    "output.msaa",
    "output.shell_order",
    "output.opaque_alpha",
    "output.layers_per_batch",
    "output.float_blending",
    "fur.texture.size",
    "fur.texture.min_spacing",
    "dynamics.substep",
    "dynamics.settle",
    "dynamics.wind.gust_scale",
    "dynamics.wind.seed",
    "wetness.mask_size",
    "shadows.resolution",
    "shadows.layers",
    "fins.segments",
    "wetness.clump_radius",
    "wetness.rain.drop_radius",
    "wetness.rain.wetness",
    "wetness.rain.seed",
    "wetness.initial_rain",
    "wetness.initial_soak",
    "torus.major_radius",
    "torus.minor_radius",
    "torus.major_segments",
    "torus.minor_segments",
    "unwrap.fur_uvs",
    "unwrap.page_size",
    "unwrap.padding",
    "unwrap.max_chart_angle",
    "unwrap.max_area_distortion",
];

/// Numerics, seeds, sizes, the torus, the unwrap and, where the host has files, the file paths.
pub fn show(ui: &mut Ui, c: &mut Config, fields: Option<&mut PathFields>) {
    if let Some(fields) = fields {
        paths(ui, c, fields);
    }
    for key in KEYS {
        tunable(ui, c, key);
    }
}
