//! Rays against the mesh (a BVH from the `obvhs` crate): where water hits the surface, with the
//! barycentric UV of the hit — the viewer's click and any programmatic "splash here".

use glam::{Vec2, Vec3, Vec3A};
use obvhs::bvh2::leaf_collapser::collapse;
use obvhs::bvh2::reinsertion::ReinsertionOptimizer;
use obvhs::bvh2::Bvh2;
use obvhs::ploc::PlocBuilder;
use obvhs::ray::{Ray, RayHit};
use obvhs::triangle::Triangle;
use obvhs::BvhBuildParams;

use super::{triangles, Mesh};

/// Where a ray meets the mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance along the (normalized) ray.
    pub distance: f32,
    /// The triangle.
    pub triangle: usize,
    /// The point, mesh units.
    pub position: Vec3,
    /// The UV there.
    pub uv: Vec2,
}

/// Casts rays at a mesh: a bounding-volume hierarchy over its triangles.
pub struct Raycaster {
    bvh: Bvh2,
    triangles: Vec<Triangle>,
    uvs: Vec<[Vec2; 3]>,
}

/// obvhs' `build_bvh2` with its medium settings, without the build timer it keeps
/// (`std::time::Instant`, which panics in a browser).
fn build_bvh(tris: &[Triangle]) -> Bvh2 {
    let p = BvhBuildParams::medium_build();
    let indices = (0..tris.len() as u32).collect();
    let mut bvh = PlocBuilder::with_capacity(tris.len()).build(
        p.ploc_search_distance,
        tris,
        indices,
        p.sort_precision,
        p.search_depth_threshold,
    );
    let mut reinsertion = ReinsertionOptimizer::default();
    reinsertion.run(&mut bvh, p.reinsertion_batch_ratio, None);
    collapse(&mut bvh, p.max_prims_per_leaf.clamp(1, 255), p.collapse_traversal_cost);
    let after_collapse = p.reinsertion_batch_ratio * p.post_collapse_reinsertion_batch_ratio_multiplier;
    reinsertion.run(&mut bvh, after_collapse, None);
    bvh
}

impl Raycaster {
    /// The hierarchy for `mesh`.
    pub fn new(mesh: &Mesh) -> Raycaster {
        let mut tris = Vec::with_capacity(mesh.triangle_count());
        let mut uvs = Vec::with_capacity(mesh.triangle_count());
        for tri in triangles(&mesh.indices) {
            let p = tri.map(|i| Vec3A::from(mesh.positions[i as usize]));
            tris.push(Triangle { v0: p[0], v1: p[1], v2: p[2] });
            uvs.push(tri.map(|i| mesh.uvs[i as usize]));
        }
        Raycaster { bvh: build_bvh(&tris), triangles: tris, uvs }
    }

    /// The nearest hit of the ray from `origin` along `direction` (model space), if any.
    pub fn cast(&self, origin: Vec3, direction: Vec3) -> Option<Hit> {
        let direction = direction.try_normalize()?;
        if self.triangles.is_empty() || !origin.is_finite() {
            return None;
        }
        let ray = Ray::new_inf(origin.into(), direction.into());
        let mut hit = RayHit::none();
        if !self.bvh.ray_traverse(ray, &mut hit, |ray, id| {
            self.triangles[self.bvh.primitive_indices[id] as usize].intersect(ray)
        }) {
            return None;
        }
        let triangle = self.bvh.primitive_indices[hit.primitive_id as usize] as usize;
        let position = origin + direction * hit.t;
        let t = &self.triangles[triangle];
        let w = barycentric(position, [t.v0.into(), t.v1.into(), t.v2.into()]);
        let uv = self.uvs[triangle];
        Some(Hit { distance: hit.t, triangle, position, uv: uv[0] * w.x + uv[1] * w.y + uv[2] * w.z })
    }
}

/// Barycentric weights of p (on the triangle's plane) with respect to its corners.
fn barycentric(p: Vec3, t: [Vec3; 3]) -> Vec3 {
    let (e1, e2, d) = (t[1] - t[0], t[2] - t[0], p - t[0]);
    let (d11, d12, d22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let (d1p, d2p) = (e1.dot(d), e2.dot(d));
    let det = d11 * d22 - d12 * d12;
    if det.abs() < 1e-20 {
        return Vec3::new(1.0, 0.0, 0.0);
    }
    let v = (d22 * d1p - d12 * d2p) / det;
    let w = (d11 * d2p - d12 * d1p) / det;
    Vec3::new(1.0 - v - w, v, w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{torus, TorusParams};
    use std::f32::consts::TAU;

    #[test]
    fn rays_hit_the_torus_where_the_formula_says() {
        let params = TorusParams::default();
        let mesh = torus(&params).unwrap();
        let caster = Raycaster::new(&mesh);
        // Straight down onto the top of the tube at ring angle θ: hits y = r at radius R, with
        // U = θ/2π and V = 1/4 (a quarter way round the tube).
        for theta in [0.3f32, 1.7, 4.0] {
            let ring = Vec3::new(theta.cos(), 0.0, theta.sin());
            let hit = caster.cast(ring + Vec3::Y * 5.0, Vec3::NEG_Y).expect("hit");
            assert!((hit.position - (ring + Vec3::Y * 0.35)).length() < 2e-3, "{theta}: {hit:?}");
            assert!((hit.distance - (5.0 - 0.35)).abs() < 2e-3);
            assert!((hit.uv - Vec2::new(theta / TAU, 0.25)).length() < 2e-3, "{theta}: {hit:?}");
        }
        // From outside along the x axis: the outer equator, V = 0.
        let hit = caster.cast(Vec3::new(5.0, 0.0, 0.0), Vec3::NEG_X).unwrap();
        assert!((hit.position.x - 1.35).abs() < 2e-3 && hit.uv.y.min(1.0 - hit.uv.y) < 2e-3, "{hit:?}");
        // Through the hole, and away from the torus: misses.
        assert!(caster.cast(Vec3::Y * 5.0, Vec3::NEG_Y).is_none());
        assert!(caster.cast(Vec3::Y * 5.0, Vec3::Y).is_none());
    }
}
