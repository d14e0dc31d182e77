//! The viewer's grooming state: the brush, the painter with its undo history, the ray caster of
//! the pose, what changed since the last upload, the brush outline.

use pelage::core::fur::groom::{Brush, Changed, Painter};
use pelage::core::input::mesh::raycast::Raycaster;
use pelage::glam::Vec2;

/// Pointer pixels between two dabs of a stroke.
pub(crate) const DAB_STEP: f32 = 3.0;

#[derive(Default)]
pub struct GroomTools {
    /// A left drag paints with the brush (the right button orbits meanwhile).
    pub active: bool,
    pub brush: Brush,
    pub(crate) painter: Option<Painter>,
    /// The ray caster of the mesh as it stands, and the simulation time of that pose (None: the
    /// rest pose, which never changes): a playing clip builds one a frame, not one a pointer move.
    pub(crate) raycaster: Option<(Option<f32>, Raycaster)>,
    /// What changed since the last upload.
    pub(crate) changed: Changed,
    /// A tint stroke was made: `Save groom` writes the colour texture too.
    pub tinted: bool,
    /// The stroke's last dab, view pixels.
    pub(crate) last_dab: Option<Vec2>,
    /// The brush outline under the pointer: a circle of the brush's radius in the surface's plane
    /// at the hit, as a closed line in view pixels.
    pub cursor: Vec<Vec2>,
}

impl GroomTools {
    pub fn can_undo(&self) -> bool {
        self.painter.as_ref().is_some_and(Painter::can_undo)
    }

    pub fn can_redo(&self) -> bool {
        self.painter.as_ref().is_some_and(Painter::can_redo)
    }
}
