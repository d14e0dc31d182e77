//! Grooming in the viewer: the brush, painting where the pointer's ray meets the fur (the water's
//! ray cast), its outline on the surface, undo and redo, and saving the groom beside a preset.

use std::path::Path;

use pelage::core::fur::groom::{rest_point, save_groomed_preset, Changed, Groom, MapKind, Painter};
use pelage::core::input::mesh::raycast::Raycaster;
use pelage::core::ColorTexture;
use pelage::glam::{Vec2, Vec3};
use pelage::GpuContext;

use crate::groom_tools::{GroomTools, DAB_STEP};
use crate::scene::ViewerScene;

impl ViewerScene {
    /// Where the pixel's ray meets the mesh as it stands: the rest-pose point, and the posed point
    /// and face normal in the world.
    fn groom_hit(&mut self, pixel: Vec2) -> Option<(Vec3, Vec3, Vec3)> {
        let [w, h] = self.size();
        let (origin, direction) = self.view_camera().ray(pixel.x, pixel.y, w as f32, h as f32);
        let to_world = self.simulation.model_matrix(&self.config);
        let to_model = to_world.inverse();
        let (o, d) = (to_model.transform_point3(origin), to_model.transform_vector3(direction).normalize());
        let posed = self.simulation.posed_mesh(&self.assets);
        let pose = self.simulation.skinned().map(|_| self.simulation.time());
        if self.groom.raycaster.as_ref().is_none_or(|(at, _)| *at != pose) {
            self.groom.raycaster = Some((pose, Raycaster::new(posed)));
        }
        let hit = self.groom.raycaster.as_ref().expect("just made").1.cast(o, d)?;
        let point = rest_point(&self.assets.mesh, &posed.positions, hit.triangle, hit.position);
        let corner = |k: usize| posed.positions[posed.indices[3 * hit.triangle + k] as usize];
        let normal = (corner(1) - corner(0)).cross(corner(2) - corner(0));
        let world_normal = to_world.transform_vector3(normal).normalize_or(Vec3::Y);
        Some((point, to_world.transform_point3(hit.position), world_normal))
    }

    /// One dab where the pixel's ray hits; spaced `DAB_STEP` pixels apart along a drag.
    pub fn paint_at(&mut self, pixel: Vec2) {
        if self.groom.last_dab.is_some_and(|last| last.distance(pixel) < DAB_STEP) {
            return;
        }
        self.groom.last_dab = Some(pixel);
        let Some((point, ..)) = self.groom_hit(pixel) else { return };
        let assets = &mut self.assets;
        let painter =
            self.groom.painter.get_or_insert_with(|| Painter::new(&assets.mesh, &assets.color_texture));
        let brush = self.groom.brush.clone();
        let changed = painter.dab(&assets.mesh, &mut assets.groom, &mut assets.color_texture, &brush, point);
        self.groom.changed.merge(changed);
        self.groom.tinted |= changed.color;
    }

    /// Ends the brush stroke: the next dab starts a new one.
    pub fn end_stroke(&mut self) {
        self.groom.last_dab = None;
        if let Some(painter) = &mut self.groom.painter {
            painter.end(&mut self.assets.groom, &mut self.assets.color_texture);
        }
    }

    /// Undoes (or with `redo`, redoes) a stroke; false when there is none.
    pub fn undo(&mut self, redo: bool) -> bool {
        self.end_stroke();
        let Some(painter) = &mut self.groom.painter else { return false };
        let (groom, color) = (&mut self.assets.groom, &mut self.assets.color_texture);
        let done = if redo { painter.redo(groom, color) } else { painter.undo(groom, color) };
        if done {
            self.groom.changed = Changed::ALL;
        }
        done
    }

    /// Moves the brush outline to the pointer: the brush's circle laid on the surface there.
    pub fn hover(&mut self, pixel: Vec2) {
        self.groom.cursor.clear();
        if !self.groom.active {
            return;
        }
        let Some((_, at, normal)) = self.groom_hit(pixel) else { return };
        let radius = self.groom.brush.radius * self.assets.bounds.radius();
        let (u, v) = normal.any_orthonormal_pair();
        let [w, h] = self.size().map(|s| s as f32);
        let view_projection = self.view_camera().view_projection();
        self.groom.cursor = (0..=48)
            .map(|k| {
                let angle = k as f32 / 48.0 * std::f32::consts::TAU;
                let ndc = view_projection.project_point3(at + (u * angle.cos() + v * angle.sin()) * radius);
                Vec2::new((ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h)
            })
            .collect();
    }

    /// Writes the groom beside `preset` and the preset naming it; what to tell the user.
    pub fn save_groom(&mut self, preset: &Path) -> Result<String, String> {
        self.end_stroke();
        let color = self.groom.tinted.then_some(&self.assets.color_texture);
        let mut config = self.config.clone();
        config.mesh = None;
        let saved = save_groomed_preset(preset, &self.assets.groom, color, &config)?;
        let maps = MapKind::ALL.iter().filter(|&&k| saved.groom.path(k).is_some()).count();
        let mesh = self.source.path().map_or(String::new(), |m| {
            format!("; open it with its mesh: pelage view {} --preset {}", m.display(), preset.display())
        });
        Ok(format!("saved {} with {maps} style maps{mesh}", preset.display()))
    }

    /// Uploads what the brushes changed since the last frame, and lets the strands lean anew when
    /// the comb changed.
    pub fn upload_groom(&mut self, ctx: &GpuContext) {
        let changed = std::mem::take(&mut self.groom.changed);
        let renderer = &mut self.offscreen.renderer;
        renderer.upload_groom(&ctx.device, &ctx.queue, &self.assets, changed);
        if changed.map(MapKind::Direction) {
            self.simulation.regroom(&self.assets);
        }
        if changed.color {
            renderer.upload_color_texture(&ctx.queue, &self.assets.color_texture);
        }
    }

    /// Takes back what the brushes painted before the assets were rebuilt (layers, texture …
    /// changed), strokes and undo list included.
    /// The colour texture is the same file's (the caller checks), so it keeps its size.
    pub fn carry_groom(&mut self, (groom, color, tools): (Groom, ColorTexture, GroomTools)) {
        (self.assets.groom, self.assets.color_texture) = (groom, color);
        self.groom = GroomTools { changed: Changed::ALL, raycaster: None, ..tools };
    }

    /// Starts the groom over on another scene: the brush settings stay, the strokes go.
    pub fn keep_brush(&mut self, from: &GroomTools) {
        (self.groom.active, self.groom.brush) = (from.active, from.brush.clone());
    }
}
