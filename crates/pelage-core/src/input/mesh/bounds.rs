//! A mesh's axis-aligned bounds and R, its bounding radius.

use glam::Vec3;

/// Axis-aligned bounds, for camera framing, and R (`radius`), the bounding radius that the fur
/// length, the curl radius and every other size given relative to the mesh are fractions of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The least x, y and z.
    pub min: Vec3,
    /// The greatest.
    pub max: Vec3,
}

impl Bounds {
    /// The bounds of `points`.
    pub fn of(points: &[Vec3]) -> Bounds {
        let init = Bounds { min: Vec3::splat(f32::MAX), max: Vec3::splat(f32::MIN) };
        points.iter().fold(init, |b, &p| Bounds { min: b.min.min(p), max: b.max.max(p) })
    }
    /// The box's centre.
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }
    /// R: half the bounding box's diagonal (not the smallest enclosing sphere's radius).
    pub fn radius(&self) -> f32 {
        (self.max - self.min).length() * 0.5
    }
}
