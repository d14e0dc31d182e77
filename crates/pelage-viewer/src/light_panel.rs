//! The panel's fins, shadows and LOD group (with the samples each shell takes), and the light pad: a disc to drag the light
//! over, so the self-shadow can be seen to move.

use egui::{Color32, Ui};
use pelage::glam::Vec3;

use crate::scene::ViewerScene;
use crate::widgets::tunable;

/// What the group shows, from the declarations.
pub const KEYS: &[&str] = &[
    "fins.enabled",
    "fins.band",
    "fins.shell_fade",
    "shadows.enabled",
    "shadows.strength",
    "shadows.opacity",
    "shadows.bias",
    "shadows.receivers",
    "lod.enabled",
    "lod.min_layers",
    "lod.pixels_per_layer",
    "lod.sub_samples",
    "lod.sub_texels",
    "lod.sub_pixels",
];

/// Size of the light pad.
const PAD: f32 = 110.0;

/// The light direction from a point of the pad: (x, y) in the unit disc, seen from the camera, on
/// the hemisphere towards the camera (or, `behind`, away from it: a rim light).
pub fn light_from_pad(pad: [f32; 2], behind: bool, (right, up, back): (Vec3, Vec3, Vec3)) -> Vec3 {
    let [x, y] = pad;
    let r = (x * x + y * y).sqrt();
    let (x, y) = if r > 1.0 { (x / r, y / r) } else { (x, y) };
    let z = (1.0 - x * x - y * y).max(0.0).sqrt() * if behind { -1.0 } else { 1.0 };
    (right * x + up * y + back * z).normalize_or(back)
}

/// Where a light direction lies on the pad, and whether it is behind the object.
pub fn pad_from_light(light: Vec3, (right, up, back): (Vec3, Vec3, Vec3)) -> ([f32; 2], bool) {
    let l = light.normalize_or(back);
    ([l.dot(right), l.dot(up)], l.dot(back) < 0.0)
}

/// Drag on the disc to move the light; the dot is the light as the camera sees it, hollow when
/// it is behind the object.
fn light_pad(ui: &mut Ui, scene: &mut ViewerScene) {
    let camera = scene.view_camera();
    let back = (camera.eye - camera.target).normalize_or(Vec3::Z);
    let right = Vec3::Y.cross(back).try_normalize().unwrap_or(Vec3::X);
    let basis = (right, back.cross(right), back);
    let light = &mut scene.config.shading.light_direction;
    let ([x, y], mut behind) = pad_from_light(Vec3::from_array(*light), basis);
    ui.horizontal(|ui| {
        let (rect, response) = ui.allocate_exact_size(egui::vec2(PAD, PAD), egui::Sense::drag());
        let response = response.on_hover_text("Drag to move the light (the fur's shadow follows)");
        let (center, radius) = (rect.center(), PAD * 0.5 - 4.0);
        if let Some(p) = response.interact_pointer_pos() {
            let pad = [(p.x - center.x) / radius, (center.y - p.y) / radius];
            *light = light_from_pad(pad, behind, basis).to_array();
        }
        let painter = ui.painter_at(rect);
        painter.circle_stroke(center, radius, egui::Stroke::new(1.0, Color32::GRAY));
        let dot = center + egui::vec2(x, -y) * radius;
        if behind {
            painter.circle_stroke(dot, 5.0, egui::Stroke::new(2.0, Color32::YELLOW));
        } else {
            painter.circle_filled(dot, 5.0, Color32::YELLOW);
        }
        if ui
            .checkbox(&mut behind, "behind")
            .on_hover_text("Light from behind the object: a rim light")
            .changed()
        {
            *light = light_from_pad([x, y], behind, basis).to_array();
        }
    });
}

pub fn show(ui: &mut Ui, scene: &mut ViewerScene) {
    light_pad(ui, scene);
    for key in KEYS {
        tunable(ui, &mut scene.config, key);
    }
    let layers = scene.config.fur.layers;
    ui.label(format!("layers drawn: {} of {layers}", scene.layers_drawn.unwrap_or(layers)));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pad_and_the_light_agree() {
        let basis = (Vec3::X, Vec3::Y, Vec3::Z);
        for (pad, behind) in
            [([0.0, 0.0], false), ([0.5, 0.3], false), ([-0.2, 0.7], true), ([0.9, -0.1], true)]
        {
            let light = light_from_pad(pad, behind, basis);
            assert!((light.length() - 1.0).abs() < 1e-5);
            let (back, was_behind) = pad_from_light(light, basis);
            assert!((back[0] - pad[0]).abs() < 1e-5 && (back[1] - pad[1]).abs() < 1e-5, "{pad:?} → {back:?}");
            assert_eq!(was_behind, behind);
        }
        // Outside the disc: on its rim, the light grazing the object.
        let rim = light_from_pad([2.0, 0.0], false, basis);
        assert!((rim - Vec3::X).length() < 1e-5, "{rim}");
    }
}
