//! Where droplets come from: rain over the surface (area-weighted, seeded), a greyscale image
//! painted into the mask (the paper's Fig. 12c). Soaking is `WetnessMask::soak`.

use glam::Vec2;

use super::mask::{Droplet, WetnessMask};
use crate::input::mesh::{triangles, Mesh};
use crate::rng::Rng;

/// Samples surface points uniformly by area and turns world-space radii into UV radii locally.
pub struct SurfaceSampler {
    /// Cumulative triangle areas, for picking a triangle in proportion to its area.
    cumulative: Vec<f32>,
    /// Per triangle: UV length per world length, √(UV area / world area).
    uv_per_world: Vec<f32>,
    uvs: Vec<[Vec2; 3]>,
}

impl SurfaceSampler {
    /// A sampler of points on `mesh`, uniform by area.
    pub fn new(mesh: &Mesh) -> SurfaceSampler {
        let (mut cumulative, mut uv_per_world, mut uvs) = (Vec::new(), Vec::new(), Vec::new());
        let mut total = 0.0;
        for tri in triangles(&mesh.indices) {
            let p = tri.map(|i| mesh.positions[i as usize]);
            let t = tri.map(|i| mesh.uvs[i as usize]);
            let world = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length();
            let uv = 0.5 * (t[1] - t[0]).perp_dot(t[2] - t[0]).abs();
            total += world;
            cumulative.push(total);
            uv_per_world.push(if world > 0.0 { (uv / world).sqrt() } else { 0.0 });
            uvs.push(t);
        }
        SurfaceSampler { cumulative, uv_per_world, uvs }
    }

    /// A uniformly random surface point: its triangle and UV.
    pub fn sample(&self, rng: &mut Rng) -> Option<(usize, Vec2)> {
        let total = *self.cumulative.last()?;
        if !(total > 0.0) {
            return None;
        }
        let pick = rng.next_f32() * total;
        let tri = self.cumulative.partition_point(|&c| c <= pick).min(self.cumulative.len() - 1);
        let (a, b) = (rng.next_f32().sqrt(), rng.next_f32());
        let t = self.uvs[tri];
        Some((tri, t[0] * (1.0 - a) + t[1] * (a * (1.0 - b)) + t[2] * (a * b)))
    }

    /// A world-space radius at triangle `tri`, in UV units.
    pub fn uv_radius(&self, tri: usize, world_radius: f32) -> f32 {
        world_radius * self.uv_per_world[tri]
    }
}

/// Rain: droplets at `rate` per second over the whole surface; fractional drops carry over between
/// steps, so the count over time is exact and deterministic.
pub struct Rain {
    rng: Rng,
    carry: f64,
}

/// Ranges a raindrop's size and wetness are drawn from. Radii are world units.
#[derive(Debug, Clone, Copy)]
pub struct DropRanges {
    /// Smallest and largest.
    pub radius: [f32; 2],
    /// Smallest and largest ρ_drop.
    pub wetness: [f32; 2],
}

impl Rain {
    /// Rain seeded by `seed`.
    pub fn new(seed: u64) -> Rain {
        Rain { rng: Rng::new(seed), carry: 0.0 }
    }

    /// Lets `rate` drops a second fall for `dt` seconds: each blended into `mask` (`blend_droplet`).
    pub fn fall(
        &mut self,
        mask: &mut WetnessMask,
        sampler: &SurfaceSampler,
        rate: f32,
        dt: f32,
        ranges: DropRanges,
    ) -> usize {
        self.carry += (rate.max(0.0) * dt.max(0.0)) as f64;
        let count = self.carry.floor() as usize;
        self.carry -= count as f64;
        for _ in 0..count {
            let Some((tri, uv)) = sampler.sample(&mut self.rng) else {
                return 0;
            };
            let radius = sampler.uv_radius(tri, self.rng.range(ranges.radius[0], ranges.radius[1]));
            let wetness = self.rng.range(ranges.wetness[0], ranges.wetness[1]);
            mask.blend_droplet(Droplet { center: uv, radius, wetness });
        }
        count
    }
}

/// Paints a greyscale image into the mask: droplets on a jittered grid of clump-sized cells (square
/// on the surface, in the mask's metric), each as wet as the image is bright there (black = dry).
/// The image spans the UV square, row 0 at v = 0.
pub fn paint_image(
    mask: &mut WetnessMask,
    grey: &[u8],
    width: u32,
    height: u32,
    clump_radius: f32,
    wetness: f32,
    seed: u64,
) {
    let mut rng = Rng::new(seed);
    let cells = (mask.metric() / clump_radius.max(1e-3)).ceil().max(Vec2::ONE).as_uvec2();
    for j in 0..cells.y {
        for i in 0..cells.x {
            let c = Vec2::new(
                (i as f32 + rng.range(0.25, 0.75)) / cells.x as f32,
                (j as f32 + rng.range(0.25, 0.75)) / cells.y as f32,
            );
            let (x, y) = (
                ((c.x * width as f32) as u32).min(width - 1),
                ((c.y * height as f32) as u32).min(height - 1),
            );
            let value = grey[(y * width + x) as usize] as f32 / 255.0;
            if value > 0.0 {
                mask.blend_droplet(Droplet { center: c, radius: clump_radius, wetness: wetness * value });
            }
        }
    }
}
