//! Which parameterization the fur grows on. An artist's UVs serve a colour texture: they stretch
//! where the painter did not mind (Wuson's body runs 3:1 along some charts), and a fur tile laid on
//! them stretches its strands into streaks, wood grain. The fur wants a map that keeps lengths:
//! Pelage's own unwrap (charts of L2 stretch ≈ 1), made on the rest pose, while the colour texture
//! keeps the file's UVs.

use glam::{DVec2, Vec3};
use serde::{Deserialize, Serialize};

use super::{triangles, RawMesh};

/// Where the fur's tile, clumps, wetness mask and style maps live (`unwrap.fur_uvs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FurUvs {
    /// Pelage's unwrap where the file's UVs stretch the fur more than `STRETCH_LIMIT` (after the
    /// tile's own aspect correction, `fur.isotropic_tiling`), else the file's.
    #[default]
    Auto,
    /// The file's UVs, however they stretch (style maps painted on them read as painted).
    File,
    /// Always Pelage's unwrap.
    Unwrap,
}

/// Above this local stretch the fur leaves the file's UVs (`FurUvs::Auto`). The torus' UVs measure
/// 1.25 (its inner ring's texels are half as long around as the outer's), Spot's 1.60, the textured
/// bunny's 2.05, Wuson's 4.69; Pelage's own unwraps of them 1.02 to 1.03.
pub const STRETCH_LIMIT: f32 = 1.4;

/// How much a UV map stretches a square tile laid on it, once the tile is scaled to the map's mean
/// aspect (what `fur.isotropic_tiling` does): the area-weighted mean of each triangle's
/// anisotropy σ₁/σ₂ (the ratio of its Jacobian's singular values, capped at `ANISOTROPY_CAP` so a
/// few degenerate UV triangles do not decide), 1 for a map that keeps shapes. Scale changes alone
/// do not count: they make the strands denser or sparser, not streaks. Infinite where nothing can
/// be measured.
pub fn local_stretch(
    positions: &[Vec3],
    position_indices: &[u32],
    uvs: &[glam::Vec2],
    uv_indices: &[u32],
) -> f32 {
    let jacobians = uv_jacobians(positions, position_indices, uvs, uv_indices);
    // The mean aspect: the area-weighted geometric mean of |∇u| / |∇v| (robust to outliers).
    let (mut log_aspect, mut surface) = (0.0, 0.0);
    for &(area, jx, jy) in &jacobians {
        let (grad_u, grad_v) = (DVec2::new(jx.x, jy.x).length(), DVec2::new(jx.y, jy.y).length());
        if grad_u > 0.0 && grad_v > 0.0 && (grad_u / grad_v).is_finite() {
            log_aspect += area * (grad_u / grad_v).ln();
            surface += area;
        }
    }
    if !(surface > 0.0) {
        return f32::INFINITY;
    }
    let v_scale = (log_aspect / surface).exp();
    let total: f64 = jacobians.iter().map(|t| t.0).sum();
    let anisotropy: f64 = jacobians
        .iter()
        .map(|&(area, jx, jy)| {
            let (jx, jy) = (DVec2::new(jx.x, jx.y * v_scale), DVec2::new(jy.x, jy.y * v_scale));
            // Singular values of [jx jy] from its Frobenius norm and determinant.
            let (f2, det) = (jx.length_squared() + jy.length_squared(), (jx.x * jy.y - jy.x * jx.y).abs());
            let root = (f2 * f2 - 4.0 * det * det).max(0.0).sqrt();
            let (s1, s2) = (((f2 + root) * 0.5).sqrt(), ((f2 - root) * 0.5).max(0.0).sqrt());
            let ratio = if s2 > 0.0 { (s1 / s2).min(ANISOTROPY_CAP) } else { ANISOTROPY_CAP };
            area * if ratio.is_finite() { ratio } else { ANISOTROPY_CAP }
        })
        .sum();
    (anisotropy / total) as f32
}

/// A triangle stretched this much or more counts as this much (`local_stretch`).
const ANISOTROPY_CAP: f64 = 8.0;

/// The file's UVs' local stretch (`local_stretch`); infinite without UVs.
pub fn file_stretch(raw: &RawMesh) -> f32 {
    if raw.uv_indices.is_empty() {
        return f32::INFINITY;
    }
    local_stretch(&raw.positions, &raw.position_indices, &raw.uvs, &raw.uv_indices)
}

impl FurUvs {
    /// Whether the fur of a file whose UVs stretch by `stretch` grows on Pelage's unwrap.
    pub fn unwraps(self, stretch: f32) -> bool {
        match self {
            FurUvs::Auto => !(stretch <= STRETCH_LIMIT),
            FurUvs::File => false,
            FurUvs::Unwrap => true,
        }
    }
}

/// Per proper triangle: its area and the Jacobian of its UV map in its own plane, as columns
/// ∂uv/∂x and ∂uv/∂y (x along its first edge). Both stretch measures read it.
pub(super) fn uv_jacobians(
    positions: &[Vec3],
    position_indices: &[u32],
    uvs: &[glam::Vec2],
    uv_indices: &[u32],
) -> Vec<(f64, DVec2, DVec2)> {
    triangles(position_indices)
        .zip(triangles(uv_indices))
        .filter_map(|(p, t)| {
            let [p0, p1, p2] = p.map(|i| positions[i as usize].as_dvec3());
            let [t0, t1, t2] = t.map(|i| uvs[i as usize].as_dvec2());
            let (e1, e2) = (p1 - p0, p2 - p0);
            let area = e1.cross(e2).length() * 0.5;
            let x = e1.try_normalize()?;
            let y = e1.cross(e2).cross(e1).try_normalize()?;
            // The surface triangle in its own plane: (|e1|, 0) and (e2·x, e2·y).
            let (a, b) = (DVec2::new(e1.length(), 0.0), DVec2::new(e2.dot(x), e2.dot(y)));
            let det = a.x * b.y - a.y * b.x;
            if !(area > 0.0 && det != 0.0) {
                return None;
            }
            // J = [d1 d2] · [a b]⁻¹.
            let (d1, d2) = (t1 - t0, t2 - t0);
            Some((area, (d1 * b.y - d2 * a.y) / det, (d2 * a.x - d1 * b.x) / det))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    /// A unit square of `n`×`n` quads, its UVs squashed `squash`× along V on the right half.
    fn sheet(n: u32, squash: f32) -> RawMesh {
        let mut raw = RawMesh::default();
        for j in 0..=n {
            for i in 0..=n {
                let (x, y) = (i as f32 / n as f32, j as f32 / n as f32);
                raw.positions.push(Vec3::new(x, 0.0, y));
                let v = if x > 0.5 { y / squash } else { y };
                raw.uvs.push(Vec2::new(x, v));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let c = j * (n + 1) + i;
                raw.position_indices.extend([c, c + 1, c + n + 2, c, c + n + 2, c + n + 1]);
            }
        }
        raw.uv_indices = raw.position_indices.clone();
        raw
    }

    #[test]
    fn an_even_map_keeps_shapes_and_a_squashed_half_stretches() {
        assert!((file_stretch(&sheet(8, 1.0)) - 1.0).abs() < 1e-4);
        // A uniform 3:1 aspect is the tile's own correction, not stretch.
        let mut wide = sheet(8, 1.0);
        wide.uvs.iter_mut().for_each(|t| t.x *= 3.0);
        assert!((file_stretch(&wide) - 1.0).abs() < 1e-4, "{}", file_stretch(&wide));
        let squashed = file_stretch(&sheet(8, 4.0));
        assert!(squashed > STRETCH_LIMIT, "{squashed}");
        assert!(FurUvs::Auto.unwraps(squashed) && !FurUvs::Auto.unwraps(1.0));
        assert!(FurUvs::Auto.unwraps(file_stretch(&RawMesh::default())), "no UVs: unwrap");
        assert!(!FurUvs::File.unwraps(squashed) && FurUvs::Unwrap.unwraps(1.0));
    }
}
