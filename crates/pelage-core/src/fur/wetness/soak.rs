//! Soaking: the whole surface set to one wetness at once, parted into clumps.

use glam::Vec2;

use super::mask::WetnessMask;
use crate::rng::Rng;

/// How far (0–1 of a cell) a clump centre may sit from its cell's corner: off the grid, but
/// never so close to a neighbour that its clump vanishes.
const JITTER: [f32; 2] = [0.15, 0.85];

impl WetnessMask {
    /// Soaks every chart texel to exactly ρ = `wetness` (docs/METHOD.md, "Wetness mask and droplets": the user sets ρ;
    /// overlapping droplets would add up instead — `--soak 0.3` used to give a median ρ of 0.9).
    /// The surface is parted into clumps of radius ≈ `clump_radius` (mask radius units): each
    /// texel joins the nearest of a jittered grid of centres, spaced 2·`clump_radius` on the
    /// surface, and stores as r the farthest any texel of its clump lies from the centre.
    /// `wetness` ≤ 0 dries everything. Deterministic for a seed.
    pub fn soak(&mut self, clump_radius: f32, wetness: f32, seed: u64) {
        let metric = self.metric();
        let spacing = Vec2::splat(2.0 * clump_radius.max(1e-3)) / metric;
        // (A hair under 1/spacing first, so an exact fit does not round up to one more cell.)
        let cells = (Vec2::ONE / spacing - 1e-3).ceil().max(Vec2::ONE).as_uvec2();
        let mut rng = Rng::new(seed);
        let centers: Vec<Vec2> = (0..cells.x * cells.y)
            .map(|k| {
                let cell = Vec2::new((k % cells.x) as f32, (k / cells.x) as f32);
                (cell + Vec2::new(rng.range(JITTER[0], JITTER[1]), rng.range(JITTER[0], JITTER[1])))
                    / cells.as_vec2()
            })
            .collect();
        let size = self.size();
        let nearest: Vec<usize> = (0..size * size)
            .map(|i| self.nearest_center(self.texel_center(i % size, i / size), &centers, cells))
            .collect();
        // r of each clump: its farthest texel centre plus half a texel's diagonal, so every
        // fragment of its texels lies within r.
        let half_texel = (Vec2::splat(0.5 / size as f32) * metric).length();
        let mut radius = vec![0.0f32; centers.len()];
        for (i, &c) in nearest.iter().enumerate() {
            let p = self.texel_center(i as u32 % size, i as u32 / size);
            radius[c] = radius[c].max(self.distance(p, centers[c]) + half_texel);
        }
        let rho = wetness.min(1.0);
        self.assign(|x, y| {
            let c = nearest[(y * size + x) as usize];
            [centers[c].x, centers[c].y, radius[c], rho]
        });
    }

    /// The index of the centre nearest to `p` (the nearest lies within two cells of p's own).
    fn nearest_center(&self, p: Vec2, centers: &[Vec2], cells: glam::UVec2) -> usize {
        let home = (p * cells.as_vec2()).floor().as_ivec2();
        let mut best = (f32::MAX, 0);
        for dy in -2..=2 {
            for dx in -2..=2 {
                let (x, y) = (home.x + dx, home.y + dy);
                if x < 0 || y < 0 || x >= cells.x as i32 || y >= cells.y as i32 {
                    continue;
                }
                let k = (y as u32 * cells.x + x as u32) as usize;
                let d = self.distance(p, centers[k]);
                if d < best.0 {
                    best = (d, k);
                }
            }
        }
        best.1
    }
}
