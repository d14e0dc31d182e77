//! Fins at the silhouette (beyond the paper, after Lengyel et al. 2001): where shells are seen edge-on
//! they turn into stripes, so each mesh edge near the silhouette also draws a quad standing out of
//! the surface, bent along the same β + φ as the shells and textured with the same strands seen
//! from the side.
//!
//! The edges come from a list made once (every edge of the mesh, seam copies merged, with the
//! corners opposite it in its two triangles); the vertex stage keeps the silhouette edges (one face
//! towards the eye, one away, or an open border), fades each fin in by how edge-on its surface is,
//! and collapses the rest.

use serde::{Deserialize, Serialize};

use crate::fur::fur_texture::{scatter, strand_radius, FurTextureParams};
use crate::input::mesh::{triangles, Mesh};

/// `[fins]`: strips at the silhouette, where the shells are seen edge-on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FinConfig {
    /// Draw fins where the surface is seen edge-on; off: shells alone.
    pub enabled: bool,
    /// Fins show where |n·v| (the unit normal against the unit view) is below this, fully at 0.
    pub band: f32,
    /// How much the shells fade where the fins show fully (0 not at all, 1 gone).
    pub shell_fade: f32,
    /// Segments along a fin's height: how closely it follows a bent or curled strand.
    pub segments: u32,
}

impl Default for FinConfig {
    /// Off **\[measured\]**: against the fur's continuum (`pelage render --reference`) fins raised
    /// FLIP at every sampling tried — 8, 16 and 64 fixed shells and the default sampler, dry and
    /// soaked, from the default camera and close up (the dry torus: 0.025 without, 0.084 with) —
    /// because the shells' samples already follow a grazing ray through each slab, and a fin's
    /// strands seen from the side draw a rim and wedges the fur does not have.
    fn default() -> Self {
        FinConfig { enabled: false, band: 0.35, shell_fade: 0.3, segments: 8 }
    }
}

/// The fourth corner of an edge on an open border: it has one triangle.
pub const NO_TRIANGLE: u32 = u32::MAX;

/// Each edge of the mesh once: [a, b, c, d], its two vertices and the corner opposite it in the
/// first triangle that has it (a → b → c wound as the mesh) and in the second (`NO_TRIANGLE` on a
/// border). Seam copies (vertices at one position with different UVs) make one edge, drawn with
/// the first triangle's vertices.
pub fn fin_edges(mesh: &Mesh) -> Vec<[u32; 4]> {
    let mut seen = std::collections::HashMap::new();
    let mut edges: Vec<[u32; 4]> = Vec::new();
    for t in triangles(&mesh.indices) {
        for (a, b, c) in [(t[0], t[1], t[2]), (t[1], t[2], t[0]), (t[2], t[0], t[1])] {
            let (pa, pb) = (mesh.weld[a as usize], mesh.weld[b as usize]);
            if pa == pb {
                continue;
            }
            match seen.entry((pa.min(pb), pa.max(pb))) {
                std::collections::hash_map::Entry::Vacant(e) => {
                    e.insert(edges.len());
                    edges.push([a, b, c, NO_TRIANGLE]);
                }
                std::collections::hash_map::Entry::Occupied(e) => {
                    let edge = &mut edges[*e.get()];
                    if edge[3] == NO_TRIANGLE {
                        edge[3] = c;
                    }
                }
            }
        }
    }
    edges
}

/// The height (of L0) a fin fades in over from its root: below it the shells are dense even
/// edge-on, and a fin's dense root would draw a line across fur not quite at the silhouette.
pub const FIN_ROOT_FADE: f32 = 0.5;

/// Height rows of the fin texture.
pub const FIN_ROWS: u32 = 64;

/// The share of the tile's depth (y) a fin shows: the strands whose roots lie within it, seen
/// along y. A silhouette's single fin stands for about this much fur grazed (chosen by eye against
/// the shells: denser fins read as a rim of fur, thinner ones leave the stripes).
pub const FIN_SLAB: f32 = 1.0 / 12.0;

/// The fin texture: `size` columns (the tile's x, wrapping) by `FIN_ROWS` rows (the height h, root
/// first), the coverage of the strands in the slab seen from the side, 8-bit.
#[derive(Debug, Clone, PartialEq)]
pub struct FinTexture {
    /// Columns: the tile's x.
    pub width: u32,
    /// Rows: `FIN_ROWS`, root first.
    pub height: u32,
    /// The strands' coverage, one byte a texel, row by row.
    pub texels: Vec<u8>,
}

/// The strands of the fur texture (same seeds, lengths, radii and taper) in the slab y < FIN_SLAB,
/// each row the coverage at its height: 1 − Π(1 − c) over the strands in front of one another.
pub fn fin_texture(params: &FurTextureParams) -> FinTexture {
    let size = params.size.max(1);
    let slab = params.size as f32 * FIN_SLAB;
    let strands: Vec<_> = scatter(params).into_iter().filter(|s| s.y < slab).collect();
    let mut texels = vec![0u8; (size * FIN_ROWS) as usize];
    for row in 0..FIN_ROWS {
        let h = (row as f32 + 0.5) / FIN_ROWS as f32;
        let mut through = vec![1.0f32; size as usize];
        for s in strands.iter().filter(|s| h <= s.length) {
            let radius = strand_radius(s, params, h);
            let reach = (radius + 1.0).ceil() as i32;
            let cx = s.x.floor() as i32;
            for px in cx - reach..=cx + reach {
                let coverage = (radius + 0.5 - (px as f32 + 0.5 - s.x).abs()).clamp(0.0, 1.0);
                through[px.rem_euclid(size as i32) as usize] *= 1.0 - coverage;
            }
        }
        for (x, t) in through.iter().enumerate() {
            texels[(row * size) as usize + x] = ((1.0 - t) * 255.0).round() as u8;
        }
    }
    FinTexture { width: size, height: FIN_ROWS, texels }
}

impl FinTexture {
    /// Mean coverage of row `row` (0 = roots).
    pub fn row_coverage(&self, row: u32) -> f32 {
        let texels = &self.texels[(row * self.width) as usize..][..self.width as usize];
        texels.iter().map(|&t| t as f32 / 255.0).sum::<f32>() / self.width as f32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_edge_once_and_seams_merged() {
        let mesh = crate::input::mesh::torus(&Default::default()).unwrap();
        let edges = fin_edges(&mesh);
        // A closed triangle mesh has 3/2 edges per triangle.
        assert_eq!(edges.len() * 2, mesh.indices.len(), "{} edges", edges.len());
        let mut keys: Vec<_> = edges
            .iter()
            .map(|&[a, b, _, _]| {
                let (pa, pb) = (mesh.source_position[a as usize], mesh.source_position[b as usize]);
                (pa.min(pb), pa.max(pb))
            })
            .collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), edges.len(), "no edge twice");
        // Closed: every edge has its two triangles, the opposite corners off the edge.
        for &[a, b, c, d] in &edges {
            assert_ne!(d, NO_TRIANGLE, "the torus is closed");
            let p = |i: u32| mesh.source_position[i as usize];
            assert!(![p(a), p(b)].contains(&p(c)) && ![p(a), p(b)].contains(&p(d)) && p(c) != p(d));
        }
        let square = Mesh::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/figures/square.obj"),
        )
        .unwrap();
        let border = fin_edges(&square).iter().filter(|e| e[3] == NO_TRIANGLE).count();
        assert_eq!(border, 32, "an 8 × 8 grid of quads has 32 border edges");
    }

    #[test]
    fn fins_are_dense_at_the_roots_and_thin_out_to_the_tips() {
        let params = FurTextureParams { size: 128, density: 800, ..Default::default() };
        let fin = fin_texture(&params);
        assert_eq!((fin.width, fin.height), (128, FIN_ROWS));
        let (root, middle, tip) =
            (fin.row_coverage(0), fin.row_coverage(FIN_ROWS / 2), fin.row_coverage(FIN_ROWS - 1));
        assert!(root > 0.3 && root > middle && middle > tip, "root {root}, middle {middle}, tip {tip}");
        // Past the longest strand nothing is left; below the shortest every strand is there.
        assert!(tip < 0.2 * root, "tips: {tip} of {root}");
        assert_eq!(fin_texture(&params), fin, "the same seed gives the same fin");
        let other = fin_texture(&FurTextureParams { seed: 2, ..params });
        assert_ne!(other, fin, "another seed, other strands");
    }
}
