//! The fur geometry texture (docs/METHOD.md, "Fur geometry texture"): N layers of strand cross-sections,
//! after Lengyel 2000 / Papaioannou 2002. Layer n holds the strands still present at h = (1+n)/N.

use rayon::prelude::*;

use crate::fur::shells::layer_height;
use crate::rng::Rng;

/// How the strands of one tile are scattered and shaped. Lengths are fractions of the fur length L0;
/// radii and spacing are in texels of the tile.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FurTextureParams {
    /// Tile edge in texels (the paper: 256).
    pub size: u32,
    /// Strands scattered per tile.
    pub density: u32,
    /// Smallest distance between two roots, in texels.
    pub min_spacing: f32,
    /// Shortest strand as a fraction of the fur length (l_min); lengths are uniform in [l_min, 1].
    pub length_min: f32,
    /// Strand radius at the root, in texels.
    pub root_radius: f32,
    /// How much thinner the tip is than the root: 0 = cylinder, 1 = comes to a point.
    pub taper: f32,
    /// The strands' random seed.
    pub seed: u64,
}

impl Default for FurTextureParams {
    fn default() -> Self {
        FurTextureParams {
            size: 256,
            density: 3000,
            min_spacing: 2.0,
            length_min: 0.6,
            root_radius: 1.6,
            taper: 0.8,
            seed: 1,
        }
    }
}

/// One strand of the tile: root position in texels, length as a fraction of L0, root radius.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StrandSeed {
    pub x: f32,
    pub y: f32,
    pub length: f32,
    pub radius: f32,
}

/// Alpha (coverage) of every layer, layer-major: `texels[n * size * size + y * size + x]`, and
/// each texel's strand rank: a random value per strand (0..=254, uniform), written over the strand
/// and its surroundings (the nearest root's), so a density map keeps the strands whose rank is
/// below it and thinning removes whole strands instead of fading them.
#[derive(Debug, Clone, PartialEq)]
pub struct FurGeometryTexture {
    /// Texels along a side of the tile.
    pub size: u32,
    /// Layers: the fur's height, root first.
    pub layers: u32,
    /// Coverage, one byte a texel, layer after layer, row by row.
    pub texels: Vec<u8>,
    /// `size`² ranks, row-major, the same for every layer (strands are straight in the tile).
    pub ranks: Vec<u8>,
}

/// The largest rank byte: ranks are below 255, so density 1 keeps every strand.
pub const MAX_RANK: u8 = 254;

impl FurGeometryTexture {
    /// Layer `n`'s texels.
    pub fn layer(&self, n: u32) -> &[u8] {
        let area = (self.size * self.size) as usize;
        &self.texels[n as usize * area..(n as usize + 1) * area]
    }

    /// Fraction of layer n's area covered by strands.
    pub fn coverage(&self, n: u32) -> f32 {
        self.coverage_kept(n, 1.0)
    }

    /// Fraction of layer n's area covered by the strands a density of `density` keeps (rank/255
    /// below it), as the shell shader decides.
    pub fn coverage_kept(&self, n: u32, density: f32) -> f32 {
        let kept = self.layer(n).iter().zip(&self.ranks).filter(|(_, &r)| (r as f32 / 255.0) < density);
        kept.map(|(&a, _)| a as f32 / 255.0).sum::<f32>() / (self.size * self.size) as f32
    }

    /// What the GPU's two-channel array holds, level by level (level 0 of every layer, then level
    /// 1, …): alpha and rank per texel. Alpha levels are `mip_levels`; ranks are point-sampled
    /// (each texel takes its top-left child's), so every level keeps ranks uniform and a density
    /// thins distant fur by the same share. Returns the number of levels with them.
    pub fn alpha_rank_levels(&self) -> (u32, Vec<u8>) {
        let alpha_levels = self.mip_levels();
        let mut out = Vec::with_capacity(self.texels.len() * 3);
        let (mut size, mut ranks) = (self.size as usize, self.ranks.clone());
        for alpha in std::iter::once(&self.texels).chain(&alpha_levels) {
            for layer in alpha.chunks_exact(size * size) {
                out.extend(layer.iter().zip(&ranks).flat_map(|(&a, &r)| [a, r]));
            }
            let half = size / 2;
            ranks = (0..half * half).map(|i| ranks[(i / half) * 2 * size + (i % half) * 2]).collect();
            size = half;
        }
        (1 + alpha_levels.len() as u32, out)
    }
}

impl FurGeometryTexture {
    /// The mip chain below the full tile, each level all layers (layer-major), level 1 first: a 2×2
    /// box filter, so coverage is preserved and strands fade instead of aliasing at a distance.
    /// Stops at 1×1 or at an odd size.
    pub fn mip_levels(&self) -> Vec<Vec<u8>> {
        let mut levels: Vec<Vec<u8>> = Vec::new();
        let mut size = self.size;
        while size > 1 && size % 2 == 0 {
            let (from, half) = (levels.last().map_or(&self.texels, |l| l), size / 2);
            let mut next = Vec::with_capacity((half * half * self.layers) as usize);
            for layer in from.chunks_exact((size * size) as usize) {
                for y in 0..half {
                    for x in 0..half {
                        let at = |dx: u32, dy: u32| layer[((2 * y + dy) * size + 2 * x + dx) as usize] as u32;
                        next.push(((at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4) as u8);
                    }
                }
            }
            levels.push(next);
            size = half;
        }
        levels
    }
}

/// Shortest offset from `a` to `b` on a torus of circumference `size`: what makes the tile seamless.
fn wrapped_delta(a: f32, b: f32, size: f32) -> f32 {
    let d = b - a;
    d - size * (d / size).round()
}

/// Dart throwing with a minimum spacing, on a grid of cells so each dart checks its neighbours only.
/// The fin texture (`fins`) sees the same strands from the side.
pub(crate) fn scatter(params: &FurTextureParams) -> Vec<StrandSeed> {
    let size = params.size as f32;
    let spacing = params.min_spacing.max(0.0);
    let cells = ((size / spacing.max(1.0)).floor() as usize).clamp(1, 1024);
    let cell = size / cells as f32;
    let reach = (spacing / cell).ceil() as isize;
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); cells * cells];
    let mut rng = Rng::new(params.seed);
    let mut strands = Vec::with_capacity(params.density as usize);
    let mut attempts = 0u64;
    while strands.len() < params.density as usize && attempts < params.density as u64 * 30 {
        attempts += 1;
        let (x, y) = (rng.range(0.0, size), rng.range(0.0, size));
        let (cx, cy) =
            (((x / cell) as isize).min(cells as isize - 1), ((y / cell) as isize).min(cells as isize - 1));
        let crowded = (-reach..=reach).any(|dy| {
            (-reach..=reach).any(|dx| {
                let c = (cy + dy).rem_euclid(cells as isize) as usize * cells
                    + (cx + dx).rem_euclid(cells as isize) as usize;
                grid[c].iter().any(|&s| {
                    let o: &StrandSeed = &strands[s];
                    wrapped_delta(x, o.x, size).hypot(wrapped_delta(y, o.y, size)) < spacing
                })
            })
        });
        if crowded {
            continue;
        }
        let length = rng.range(params.length_min.clamp(0.0, 1.0), 1.0);
        let radius = params.root_radius * rng.range(0.85, 1.15);
        grid[cy as usize * cells + cx as usize].push(strands.len());
        strands.push(StrandSeed { x, y, length, radius });
    }
    strands
}

/// A strand's radius at height h (of L0): its taper towards the tip.
pub(crate) fn strand_radius(s: &StrandSeed, params: &FurTextureParams, h: f32) -> f32 {
    s.radius * (1.0 - params.taper * h / s.length)
}

/// Draws every strand still present at height h as an anti-aliased disc, wrapping at the border.
fn draw_layer(strands: &[StrandSeed], params: &FurTextureParams, h: f32, out: &mut [u8]) {
    let size = params.size as i32;
    for s in strands.iter().filter(|s| h <= s.length) {
        let radius = strand_radius(s, params, h);
        if radius <= 0.0 {
            continue;
        }
        let reach = (radius + 1.0).ceil() as i32;
        let (cx, cy) = (s.x.floor() as i32, s.y.floor() as i32);
        for py in cy - reach..=cy + reach {
            for px in cx - reach..=cx + reach {
                let dist = (px as f32 + 0.5 - s.x).hypot(py as f32 + 0.5 - s.y);
                let coverage = (radius + 0.5 - dist).clamp(0.0, 1.0);
                let texel = &mut out[(py.rem_euclid(size) * size + px.rem_euclid(size)) as usize];
                *texel = (*texel).max((coverage * 255.0).round() as u8);
            }
        }
    }
}

/// Each texel's nearest root's rank, out to a strand's widest reach (texels farther hold no strand,
/// so their rank does not matter: 0). Ranks hash the strand's index with the seed, so adding them
/// changed no strand of the tile.
fn rank_map(strands: &[StrandSeed], params: &FurTextureParams) -> Vec<u8> {
    let size = params.size as i32;
    let mut ranks = vec![0u8; (size * size) as usize];
    let mut nearest = vec![f32::INFINITY; ranks.len()];
    for (i, s) in strands.iter().enumerate() {
        let rank = (crate::rng::hash2(i as i32, 0x5241, params.seed) * (MAX_RANK as f32 + 1.0)) as u8;
        let reach = (s.radius + 2.0).ceil() as i32;
        let (cx, cy) = (s.x.floor() as i32, s.y.floor() as i32);
        for py in cy - reach..=cy + reach {
            for px in cx - reach..=cx + reach {
                let dist = (px as f32 + 0.5 - s.x).hypot(py as f32 + 0.5 - s.y);
                let at = (py.rem_euclid(size) * size + px.rem_euclid(size)) as usize;
                if dist < nearest[at] {
                    (nearest[at], ranks[at]) = (dist, rank.min(MAX_RANK));
                }
            }
        }
    }
    ranks
}

/// Generates all `layers` layers in parallel; the same parameters always give the same bytes.
pub fn generate_fur_texture(params: &FurTextureParams, layers: u32) -> FurGeometryTexture {
    let strands = scatter(params);
    let area = (params.size * params.size) as usize;
    let mut texels = vec![0u8; area * layers as usize];
    texels
        .par_chunks_mut(area.max(1))
        .enumerate()
        .for_each(|(n, layer)| draw_layer(&strands, params, layer_height(n as u32, layers), layer));
    FurGeometryTexture { size: params.size, layers, texels, ranks: rank_map(&strands, params) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> FurTextureParams {
        FurTextureParams { size: 64, density: 300, ..Default::default() }
    }

    #[test]
    fn coverage_falls_with_height() {
        let tex = generate_fur_texture(&small(), 8);
        let coverage: Vec<f32> = (0..8).map(|n| tex.coverage(n)).collect();
        assert!(coverage[0] > 0.2, "{coverage:?}");
        assert!(coverage.windows(2).all(|w| w[1] <= w[0]), "{coverage:?}");
        assert!(coverage[7] < coverage[0] * 0.5, "{coverage:?}");
    }

    #[test]
    fn taper_thins_the_tips() {
        let cylinder = generate_fur_texture(&FurTextureParams { taper: 0.0, length_min: 1.0, ..small() }, 4);
        let pointed = generate_fur_texture(&FurTextureParams { taper: 0.9, length_min: 1.0, ..small() }, 4);
        assert!((cylinder.coverage(3) - cylinder.coverage(0)).abs() < 1e-6);
        assert!(pointed.coverage(3) < 0.4 * pointed.coverage(0));
    }

    #[test]
    fn tile_is_seamless() {
        // Across the wrap, neighbouring columns must be as alike as neighbouring interior columns.
        let tex =
            generate_fur_texture(&FurTextureParams { size: 128, density: 1500, ..Default::default() }, 4);
        let n = 128usize;
        let column_diff = |a: usize, b: usize| -> f32 {
            (0..n).map(|y| (tex.texels[y * n + a] as f32 - tex.texels[y * n + b] as f32).abs()).sum()
        };
        let interior: f32 = (1..n).map(|x| column_diff(x - 1, x)).sum::<f32>() / (n - 1) as f32;
        let across = column_diff(n - 1, 0);
        assert!(across < 1.6 * interior, "across {across}, interior {interior}");
        let row_diff: f32 =
            (0..n).map(|x| (tex.texels[x] as f32 - tex.texels[(n - 1) * n + x] as f32).abs()).sum();
        assert!(row_diff < 1.6 * interior, "rows {row_diff}, interior {interior}");
    }

    #[test]
    fn seed_decides_the_bytes() {
        let a = generate_fur_texture(&small(), 4);
        assert_eq!(a, generate_fur_texture(&small(), 4));
        assert_ne!(a.texels, generate_fur_texture(&FurTextureParams { seed: 2, ..small() }, 4).texels);
    }

    #[test]
    fn mip_levels_keep_coverage_and_halve_down_to_one_texel() {
        let tex = generate_fur_texture(&small(), 3);
        let levels = tex.mip_levels();
        assert_eq!(levels.len(), 6, "64 → 32 → 16 → 8 → 4 → 2 → 1");
        assert_eq!(levels.last().unwrap().len(), 3, "one texel per layer at the end");
        let mean = |t: &[u8]| t.iter().map(|&v| v as f64).sum::<f64>() / t.len() as f64;
        for level in &levels {
            assert!((mean(level) - mean(&tex.texels)).abs() < 1.0, "a box filter keeps the coverage");
        }
        let odd = generate_fur_texture(&FurTextureParams { size: 24, ..small() }, 1);
        assert_eq!(odd.mip_levels().len(), 3, "24 → 12 → 6 → 3, then odd");
    }

    #[test]
    fn half_the_density_keeps_half_the_strands() {
        let tex =
            generate_fur_texture(&FurTextureParams { size: 128, density: 1200, ..Default::default() }, 4);
        for density in [0.25f32, 0.5, 0.75] {
            let share = tex.coverage_kept(0, density) / tex.coverage(0);
            assert!((share - density).abs() < 0.05, "density {density} kept {share} of the coverage");
        }
        assert_eq!(tex.coverage_kept(0, 1.0), tex.coverage(0), "density 1 keeps every strand");
        assert_eq!(tex.coverage_kept(0, 0.0), 0.0);
        // Whole strands go: a strand's texels share one rank, so no kept strand is cut into.
        let (root, n) = (tex.layer(0), 128usize);
        let strand_edges = (0..n * n)
            .filter(|&i| root[i] == 255 && root[(i + 1) % (n * n)] == 255)
            .filter(|&i| tex.ranks[i] != tex.ranks[(i + 1) % (n * n)])
            .count();
        let solid = root.iter().filter(|&&a| a == 255).count();
        assert!(strand_edges * 50 < solid, "{strand_edges} rank changes inside {solid} solid texels");
    }

    #[test]
    fn alpha_rank_levels_interleave_every_level() {
        let tex = generate_fur_texture(&small(), 2);
        let (levels, data) = tex.alpha_rank_levels();
        let texels: usize =
            std::iter::once(tex.texels.len()).chain(tex.mip_levels().iter().map(Vec::len)).sum();
        assert_eq!((levels, data.len()), (1 + tex.mip_levels().len() as u32, 2 * texels));
        assert_eq!((data[0], data[1]), (tex.texels[0], tex.ranks[0]));
        assert!(data.iter().skip(1).step_by(2).all(|&r| r <= MAX_RANK));
    }

    #[test]
    fn spacing_is_respected() {
        let params = FurTextureParams { min_spacing: 3.0, ..small() };
        let strands = scatter(&params);
        for (i, a) in strands.iter().enumerate() {
            for b in &strands[i + 1..] {
                let d = wrapped_delta(a.x, b.x, 64.0).hypot(wrapped_delta(a.y, b.y, 64.0));
                assert!(d >= 3.0, "{d}");
            }
        }
    }
}
