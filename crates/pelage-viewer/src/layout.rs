//! One frame's layout, the same in every host: the panel, the scene picture filling the rest, the
//! wetness mask in the view's corner, the brush outline.

use pelage::core::fur::wetness::{mask_visualization, WetnessMask};

use crate::panel;
use crate::panel_state::{PanelRequests, PanelState};
use crate::scene::ViewerScene;

/// The wetness mask as an egui texture, re-made only when the mask has changed.
#[derive(Default)]
pub struct MaskThumbnail {
    handle: Option<egui::TextureHandle>,
    revision: Option<u64>,
}

impl MaskThumbnail {
    /// The thumbnail of `mask`, uploaded again only when the mask changed.
    pub fn refresh(&mut self, ctx: &egui::Context, mask: &WetnessMask) -> &egui::TextureHandle {
        if self.revision != Some(mask.revision()) || self.handle.is_none() {
            let size = mask.size() as usize;
            let image = egui::ColorImage::from_rgba_unmultiplied([size, size], &mask_visualization(mask));
            match &mut self.handle {
                Some(handle) => handle.set(image, egui::TextureOptions::NEAREST),
                None => {
                    self.handle = Some(ctx.load_texture("wetness mask", image, egui::TextureOptions::NEAREST))
                }
            }
            self.revision = Some(mask.revision());
        }
        self.handle.as_ref().expect("made above")
    }
}

/// Lays out one frame: the panel, the scene picture filling the rest, the mask thumbnail.
/// Returns the panel's requests and the view's rectangle in points.
pub fn layout(
    root: &mut egui::Ui,
    scene: &mut ViewerScene,
    state: &mut PanelState,
    mask: &mut MaskThumbnail,
    scene_texture: Option<egui::TextureId>,
) -> (PanelRequests, egui::Rect) {
    let mask = mask.refresh(root.ctx(), scene.simulation.weather().mask()).clone();
    let requests = panel::show(root, scene, state, &mask);
    let mut rect = egui::Rect::NOTHING;
    egui::CentralPanel::no_frame().show(root, |ui| {
        rect = ui.max_rect();
        if let Some(id) = scene_texture {
            ui.put(rect, egui::Image::new((id, rect.size())));
        }
        // The brush's outline on the fur (view pixels → points).
        let ppp = ui.ctx().pixels_per_point();
        let outline: Vec<egui::Pos2> =
            scene.groom.cursor.iter().map(|p| rect.min + egui::vec2(p.x, p.y) / ppp).collect();
        if outline.len() > 1 {
            ui.painter().add(egui::Shape::line(outline, egui::Stroke::new(1.5, egui::Color32::WHITE)));
        }
    });
    (requests, rect)
}

/// Whether `point` (points) is over the 3D view `view`, and not over the mask in its corner.
pub fn over_view(view: egui::Rect, point: egui::Pos2) -> bool {
    let mask = egui::Rect::from_min_size(
        egui::pos2(view.left() + 8.0, view.bottom() - 8.0 - panel::MASK_SIZE),
        egui::vec2(panel::MASK_SIZE, panel::MASK_SIZE),
    );
    view.contains(point) && !mask.contains(point)
}
