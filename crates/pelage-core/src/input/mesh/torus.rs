//! The procedural torus: the paper's test object and Pelage's embedded default (no files needed).

use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::{Mesh, MeshError, RawMesh};

/// A torus lying in the xz plane (y up). U runs around the ring, V around the tube, both over [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TorusParams {
    /// R, the ring's radius.
    pub major_radius: f32,
    /// r, the tube's radius.
    pub minor_radius: f32,
    /// Quads around the ring.
    pub major_segments: u32,
    /// Quads around the tube.
    pub minor_segments: u32,
}

impl Default for TorusParams {
    /// 78 × 60 segments = 9,360 triangles, the size of the paper's torus (Table 1).
    fn default() -> Self {
        TorusParams { major_radius: 1.0, minor_radius: 0.35, major_segments: 78, minor_segments: 60 }
    }
}

/// The torus of `params`, in the xz plane, with UVs (u around the ring, v around the tube).
pub fn torus(params: &TorusParams) -> Result<Mesh, MeshError> {
    let TorusParams { major_radius: big_r, minor_radius: r, major_segments: nu, minor_segments: nv } =
        *params;
    if nu < 3 || nv < 3 || nu.saturating_mul(nv) > 4_000_000 {
        return Err(MeshError::Invalid(format!(
            "torus segments {nu}×{nv}: each must be ≥ 3, the product ≤ 4,000,000"
        )));
    }
    if !(r > 0.0 && big_r > r) {
        return Err(MeshError::Invalid(format!("torus radii: need major ({big_r}) > minor ({r}) > 0")));
    }
    let mut raw = RawMesh::default();
    for i in 0..nu {
        let theta = TAU * i as f32 / nu as f32;
        for j in 0..nv {
            let phi = TAU * j as f32 / nv as f32;
            let normal = Vec3::new(phi.cos() * theta.cos(), phi.sin(), phi.cos() * theta.sin());
            let ring = Vec3::new(theta.cos(), 0.0, theta.sin()) * big_r;
            raw.positions.push(ring + normal * r);
            raw.normals.push(normal);
        }
    }
    // UVs include the closing row and column, so the seams are real UV seams as in an authored mesh.
    for i in 0..=nu {
        for j in 0..=nv {
            raw.uvs.push(Vec2::new(i as f32 / nu as f32, j as f32 / nv as f32));
        }
    }
    let position = |i: u32, j: u32| (i % nu) * nv + (j % nv);
    let uv = |i: u32, j: u32| i * (nv + 1) + j;
    for i in 0..nu {
        for j in 0..nv {
            // Counter-clockwise seen from outside.
            for (a, b) in [(0, 0), (0, 1), (1, 1), (0, 0), (1, 1), (1, 0)] {
                raw.position_indices.push(position(i + a, j + b));
                raw.uv_indices.push(uv(i + a, j + b));
                raw.normal_indices.push(position(i + a, j + b));
            }
        }
    }
    Mesh::from_raw(raw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_torus_is_the_papers_and_faces_outward() {
        let mesh = torus(&TorusParams::default()).unwrap();
        assert_eq!(mesh.triangle_count(), 9_360);
        assert_eq!(mesh.positions.len(), 79 * 61);
        let (lo, hi) = mesh.uvs.iter().fold((Vec2::MAX, Vec2::MIN), |(lo, hi), &t| (lo.min(t), hi.max(t)));
        assert_eq!((lo, hi), (Vec2::ZERO, Vec2::ONE));
        for tri in crate::input::mesh::triangles(&mesh.indices) {
            let p = tri.map(|i| mesh.positions[i as usize]);
            let face = (p[1] - p[0]).cross(p[2] - p[0]);
            assert!(face.dot(mesh.normals[tri[0] as usize]) > 0.0, "triangle {tri:?} faces inward");
        }
        let b = mesh.bounds();
        assert!((b.max - Vec3::new(1.35, 0.35, 1.35)).abs().max_element() < 2e-3, "{b:?}");
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert!(torus(&TorusParams { major_segments: 2, ..Default::default() }).is_err());
        assert!(torus(&TorusParams { minor_radius: 2.0, ..Default::default() }).is_err());
    }
}
