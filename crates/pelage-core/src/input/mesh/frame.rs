//! Normals and tangent frames. The tangent frame (u, v) follows the UV parameterization
//! (docs/METHOD.md, "Inputs"; MikkTSpace-style: per-triangle UV derivatives, accumulated and
//! orthogonalized).

use glam::{Vec2, Vec3};

use super::triangles;

/// Angle-weighted vertex normals (Thürmer & Wüthrich), robust to uneven triangulation.
pub fn angle_weighted_normals(positions: &[Vec3], indices: &[u32]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; positions.len()];
    for tri in triangles(indices) {
        let p = tri.map(|i| positions[i as usize]);
        let Some(face) = (p[1] - p[0]).cross(p[2] - p[0]).try_normalize() else {
            continue;
        };
        for corner in 0..3 {
            let a = (p[(corner + 1) % 3] - p[corner]).normalize_or_zero();
            let b = (p[(corner + 2) % 3] - p[corner]).normalize_or_zero();
            sum[tri[corner] as usize] += face * a.dot(b).clamp(-1.0, 1.0).acos();
        }
    }
    sum.into_iter().map(|n| n.try_normalize().unwrap_or(Vec3::Y)).collect()
}

/// dP/dU and dP/dV of one triangle (world units per UV unit), or None where the UVs are degenerate.
fn triangle_uv_derivatives(p: [Vec3; 3], t: [Vec2; 3]) -> Option<(Vec3, Vec3)> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (t[1] - t[0], t[2] - t[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det.abs() < 1e-12 || !det.is_finite() {
        return None;
    }
    Some(((e1 * d2.y - e2 * d1.y) / det, (e2 * d1.x - e1 * d2.x) / det))
}

/// Per-vertex unit tangent u and bitangent v, orthogonal to the normal; v keeps the UV handedness.
/// Vertices with the same `group` (seam copies of one position) get one frame, summed over all
/// their triangles: the curl offset φ(h) is built from it, so shells stay closed across UV seams.
pub fn tangent_frames(
    positions: &[Vec3],
    normals: &[Vec3],
    uvs: &[Vec2],
    indices: &[u32],
    group: &[u32],
) -> (Vec<Vec3>, Vec<Vec3>) {
    let groups = group.iter().max().map_or(0, |&g| g as usize + 1);
    let mut tan = vec![Vec3::ZERO; groups];
    let mut bit = vec![Vec3::ZERO; groups];
    for tri in triangles(indices) {
        let p = tri.map(|i| positions[i as usize]);
        let Some((du, dv)) = triangle_uv_derivatives(p, tri.map(|i| uvs[i as usize])) else {
            continue;
        };
        let area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length();
        for i in tri {
            tan[group[i as usize] as usize] += du.normalize_or_zero() * area;
            bit[group[i as usize] as usize] += dv.normalize_or_zero() * area;
        }
    }
    let mut tangents = Vec::with_capacity(positions.len());
    let mut bitangents = Vec::with_capacity(positions.len());
    for (&n, &g) in normals.iter().zip(group) {
        let (t, b) = (tan[g as usize], bit[g as usize]);
        let u = (t - n * n.dot(t)).try_normalize().unwrap_or_else(|| n.any_orthonormal_vector());
        let sign = if n.cross(u).dot(b) < 0.0 { -1.0 } else { 1.0 };
        tangents.push(u);
        bitangents.push(n.cross(u) * sign);
    }
    (tangents, bitangents)
}

/// Area-weighted mean world length of one UV unit along U and along V. Their ratio tells how
/// anisotropic the parameterization is, so a square fur tile can be kept round on the surface.
pub fn uv_stretch(positions: &[Vec3], uvs: &[Vec2], indices: &[u32]) -> Vec2 {
    let (mut sum, mut total) = (Vec2::ZERO, 0.0);
    for tri in triangles(indices) {
        let p = tri.map(|i| positions[i as usize]);
        let Some((du, dv)) = triangle_uv_derivatives(p, tri.map(|i| uvs[i as usize])) else {
            continue;
        };
        let area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length();
        sum += Vec2::new(du.length(), dv.length()) * area;
        total += area;
    }
    if total > 0.0 {
        sum / total
    } else {
        Vec2::ONE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_weighting_ignores_how_a_side_is_split() {
        // A corner of a cube: one face split into two triangles, the others whole.
        // Area or count weighting would tilt the normal toward the split face; angles do not.
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, 1.0, 0.0)];
        let idx = [0, 2, 4, 0, 4, 1, 0, 1, 3, 0, 3, 2];
        let n = angle_weighted_normals(&p, &idx)[0];
        assert!((n - Vec3::splat(-1.0).normalize()).length() < 1e-5, "{n}");
    }

    #[test]
    fn tangent_frame_follows_uv_and_is_orthonormal() {
        let p = [Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -3.0)];
        let uv = [Vec2::ZERO, Vec2::X, Vec2::Y];
        let n = vec![Vec3::Y; 3];
        let (t, b) = tangent_frames(&p, &n, &uv, &[0, 1, 2], &[0, 1, 2]);
        assert!((t[0] - Vec3::X).length() < 1e-6);
        assert!((b[0] - Vec3::NEG_Z).length() < 1e-6);
        assert!(t[0].dot(n[0]).abs() < 1e-6 && b[0].dot(t[0]).abs() < 1e-6);
        // Mirrored UVs flip the bitangent, not the tangent.
        let mirrored = [Vec2::ZERO, Vec2::X, Vec2::NEG_Y];
        let (t2, b2) = tangent_frames(&p, &n, &mirrored, &[0, 1, 2], &[0, 1, 2]);
        assert!((t2[0] - Vec3::X).length() < 1e-6 && (b2[0] - Vec3::Z).length() < 1e-6);
        let s = uv_stretch(&p, &uv, &[0, 1, 2]);
        assert!((s - Vec2::new(2.0, 3.0)).length() < 1e-5, "{s}");
    }
}
