//! How thick a mesh is where it is thinnest (limbs, ears, tails): the fur's default length is held
//! under a share of it (`FurConfig::thickness_share`), so a new mesh looks like fur on its first
//! render instead of its legs turning into fuzzy columns.

use glam::Vec3;

use super::raycast::Raycaster;
use super::{triangles, Mesh};

/// Rays cast inward (at most this many, spread over the surface by area).
const RAYS: usize = 256;

/// The quantile of the inward thicknesses taken: the thin parts, not the body.
pub const THIN_QUANTILE: f32 = 0.1;

/// The 10th percentile of the mesh's thickness: from points spread evenly over its area (by the
/// cumulative area, so the same mesh always gives the same number), the distance along the inward
/// normal to the surface across. None where under half the rays find a far side (an open sheet:
/// no thickness to keep).
pub fn thin_thickness(mesh: &Mesh) -> Option<f32> {
    let faces: Vec<[Vec3; 3]> =
        triangles(&mesh.indices).map(|t| t.map(|i| mesh.positions[i as usize])).collect();
    let areas: Vec<f32> = faces.iter().map(|p| (p[1] - p[0]).cross(p[2] - p[0]).length() * 0.5).collect();
    let total: f32 = areas.iter().sum();
    if faces.is_empty() || !(total > 0.0) {
        return None;
    }
    let caster = Raycaster::new(mesh);
    let rays = RAYS.min(faces.len());
    let (mut face, mut below) = (0usize, 0.0f32);
    let mut depths = Vec::with_capacity(rays);
    for k in 0..rays {
        let at = (k as f32 + 0.5) / rays as f32 * total;
        while face + 1 < faces.len() && below + areas[face] < at {
            below += areas[face];
            face += 1;
        }
        let p = faces[face];
        let Some(inward) = (p[2] - p[0]).cross(p[1] - p[0]).try_normalize() else { continue };
        let centre = (p[0] + p[1] + p[2]) / 3.0;
        // Off the surface a hair, so the ray does not meet its own triangle.
        let lift = 1e-4 * (p[1] - p[0]).length().max((p[2] - p[0]).length());
        if let Some(hit) = caster.cast(centre + inward * lift, inward) {
            depths.push(hit.distance + lift);
        }
    }
    if depths.len() * 2 < rays {
        return None;
    }
    depths.sort_by(f32::total_cmp);
    Some(depths[((depths.len() - 1) as f32 * THIN_QUANTILE).round() as usize])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{torus, RawMesh, TorusParams};
    use glam::Vec2;

    /// A closed box `size`, as a mesh (flat faces, each its own UVs).
    pub fn box_mesh(size: Vec3) -> Mesh {
        let mut raw = RawMesh::default();
        for corner in 0..8u32 {
            let s = Vec3::new((corner & 1) as f32, ((corner >> 1) & 1) as f32, ((corner >> 2) & 1) as f32);
            raw.positions.push((s - 0.5) * size);
        }
        raw.uvs = vec![Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y];
        // Each face counter-clockwise seen from outside.
        for quad in [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]] {
            for (a, b, c) in [(0, 1, 2), (0, 2, 3)] {
                raw.position_indices.extend([quad[a], quad[b], quad[c]]);
                raw.uv_indices.extend([a as u32, b as u32, c as u32]);
            }
        }
        Mesh::from_raw(raw).unwrap()
    }

    #[test]
    fn the_thin_parts_are_measured_across() {
        // The torus' tube is 0.7 thick everywhere (measured along the inward normal).
        let t = thin_thickness(&torus(&TorusParams::default()).unwrap()).unwrap();
        assert!((t - 0.7).abs() < 0.02, "{t}");
        // A long thin bar: its 10th percentile is its width, not its length.
        let bar = thin_thickness(&box_mesh(Vec3::new(0.1, 0.1, 2.0))).unwrap();
        assert!((bar - 0.1).abs() < 1e-3, "{bar}");
        assert_eq!(thin_thickness(&box_mesh(Vec3::new(0.1, 0.1, 2.0))), Some(bar), "deterministic");
    }

    #[test]
    fn an_open_sheet_has_no_thickness() {
        let square = Mesh::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/figures/square.obj"),
        )
        .unwrap();
        assert_eq!(thin_thickness(&square), None);
    }
}
