//! Positions at any scale: a mesh whose bounding radius lies far from 1 (a file in light years or
//! in nanometres) is centred and scaled on load, so f32 precision, squared lengths and the
//! code's small absolute guards behave alike whatever the file's units. The scale is a power of
//! two, so scaling is exact; only centring rounds, by less than the file's own precision there.

use glam::{DVec3, Vec3};

/// Bounding radii (half the bounding box's diagonal) kept as they are: inside this span every
/// computation has room in f32 (squares near 1e8 at most, guards like 1e-6 far below a texel).
pub const COMFORTABLE_RADIUS: [f64; 2] = [1e-3, 1e4];

/// How the loaded positions relate to the file's: file = centre + internal · scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// The file's point the internal origin is.
    pub centre: Vec3,
    /// File units per internal unit.
    pub scale: f32,
}

impl Default for Units {
    fn default() -> Self {
        Units::FILE
    }
}

/// Half the bounding box's diagonal and its centre, in f64 (f32 overflows past 1e19).
pub fn bounds_f64(positions: &[Vec3]) -> (DVec3, f64) {
    let (min, max) = positions
        .iter()
        .fold((DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)), |(lo, hi), p| {
            (lo.min(p.as_dvec3()), hi.max(p.as_dvec3()))
        });
    ((min + max) * 0.5, (max - min).length() * 0.5)
}

impl Units {
    /// The file's own units.
    pub const FILE: Units = Units { centre: Vec3::ZERO, scale: 1.0 };

    /// What these positions need — the file's units inside `COMFORTABLE_RADIUS`, else the centre
    /// and the power of two nearest the bounding radius — and that radius, in file units.
    pub fn needed(positions: &[Vec3]) -> (Units, f64) {
        let (centre, radius) = bounds_f64(positions);
        let [lo, hi] = COMFORTABLE_RADIUS;
        if positions.is_empty() || !(radius > 0.0) || (lo..=hi).contains(&radius) {
            return (Units::FILE, radius);
        }
        let scale = 2f64.powi(radius.log2().round() as i32) as f32;
        (Units { centre: centre.as_vec3(), scale }, radius)
    }

    /// Positions are the file's own.
    pub fn is_file(&self) -> bool {
        *self == Units::FILE
    }

    /// A point in file units (a splash's origin) in internal ones, in f64 so huge coordinates do
    /// not overflow on the way.
    pub fn point(&self, p: Vec3) -> Vec3 {
        ((p.as_dvec3() - self.centre.as_dvec3()) / self.scale as f64).as_vec3()
    }

    /// An internal point back in file units (what a host engine draws the mesh in).
    pub fn file_point(&self, p: Vec3) -> Vec3 {
        self.centre + p * self.scale
    }

    /// File positions to internal ones.
    pub fn to_internal(&self, positions: &mut [Vec3]) {
        for p in positions {
            *p = self.point(*p);
        }
    }

    /// A length in the file's units (`camera.distance`) in internal ones.
    pub fn length(&self, file_units: f32) -> f32 {
        file_units / self.scale
    }

    /// What loading says about a mesh it rescaled, of this bounding radius in file units.
    pub fn note(&self, radius: f64) -> String {
        format!(
            "positions span a bounding radius of {radius:.3e} file units: centred and scaled by 2^{} \
             inside Pelage, so precision does not depend on the units (camera.distance stays in file units)",
            -(self.scale as f64).log2().round()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comfortable_meshes_keep_their_units_and_extreme_ones_come_to_one() {
        let cube = |s: f32, at: f32| -> Vec<Vec3> {
            (0..8)
                .map(|i| Vec3::new((i & 1) as f32, ((i >> 1) & 1) as f32, (i >> 2) as f32) * s + at)
                .collect()
        };
        assert!(Units::needed(&cube(1.0, 5.0)).0.is_file());
        assert!(Units::needed(&cube(1000.0, 0.0)).0.is_file());
        for s in [1e19, 1e-10, 1e-30, 3e5] {
            let mut points = cube(s, 2.0 * s);
            let (units, _) = Units::needed(&points);
            assert_eq!(units.scale.log2().fract(), 0.0, "a power of two");
            units.to_internal(&mut points);
            let (centre, radius) = bounds_f64(&points);
            assert!(centre.length() < 1e-5 && (0.5..2.0).contains(&radius), "{s}: R = {radius}");
            // Scaling is exact: the unit cube's corners come back as exact multiples.
            let edge = points[1].x - points[0].x;
            assert!(points.iter().all(|p| ((p.y - points[0].y) / edge).fract() == 0.0), "{s}");
        }
        let units = Units { centre: Vec3::ZERO, scale: 0.5 };
        assert_eq!(units.length(3.0), 6.0);
        let units = Units { centre: Vec3::new(1e19, 0.0, 0.0), scale: 2f32.powi(60) };
        assert_eq!(units.point(Vec3::new(1e19, 2f32.powi(61), 0.0)), Vec3::new(0.0, 2.0, 0.0));
    }
}
