//! Rasterizing UV triangles onto a square texel grid: the wetness chart mask and the unwrapper's
//! overlap check both ask which texel centres a UV triangle covers.

use glam::Vec2;

/// Calls `visit(x, y)` for every texel of a `size` × `size` grid whose centre lies inside the UV
/// triangle `uv` (UVs in [0, 1], either winding). Centres exactly on an edge follow the top-left
/// rule, so a texel on an edge shared by two triangles belongs to exactly one of them.
pub fn for_each_texel(uv: [Vec2; 3], size: u32, visit: impl FnMut(u32, u32)) {
    for_each_texel_in(uv, [size, size], visit)
}

/// `for_each_texel` on a `width` × `height` grid.
pub fn for_each_texel_in(uv: [Vec2; 3], [width, height]: [u32; 2], mut visit: impl FnMut(u32, u32)) {
    let n = Vec2::new(width as f32, height as f32);
    let mut t = uv.map(|p| p * n);
    let area = (t[1] - t[0]).perp_dot(t[2] - t[0]);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    if area < 0.0 {
        t.swap(1, 2);
    }
    let edges = [(t[1], t[2]), (t[2], t[0]), (t[0], t[1])];
    // An edge owns the centres on it when it runs "up" (or exactly left): a shared edge runs the
    // other way in the neighbouring (same-winding) triangle, which then does not.
    let owns = edges.map(|(a, b)| {
        let d = b - a;
        d.y > 0.0 || (d.y == 0.0 && d.x < 0.0)
    });
    let lo = t[0].min(t[1]).min(t[2]).floor().max(Vec2::ZERO);
    let hi = t[0].max(t[1]).max(t[2]).ceil().min(n);
    for y in lo.y as u32..hi.y as u32 {
        for x in lo.x as u32..hi.x as u32 {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let inside = edges.iter().zip(owns).all(|(&(a, b), owns)| {
                let w = edge_function(a, b, p);
                w > 0.0 || (w == 0.0 && owns)
            });
            if inside {
                visit(x, y);
            }
        }
    }
}

/// Which side of the edge a → b the point p is on. Evaluated from the edge's lexicographically
/// smaller end, so the neighbour that has the edge as b → a gets exactly the negated value and the
/// two never both (or neither) claim a centre on the edge through rounding.
fn edge_function(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    if (a.x, a.y) <= (b.x, b.y) {
        (b - a).perp_dot(p - a)
    } else {
        -(a - b).perp_dot(p - b)
    }
}

/// How many triangles cover each texel centre of a `size`² grid (row-major, saturating at 255).
pub fn coverage_counts(uvs: &[Vec2], indices: &[u32], size: u32) -> Vec<u8> {
    let mut count = vec![0u8; (size * size) as usize];
    for tri in indices.chunks_exact(3) {
        let corners = [tri[0], tri[1], tri[2]].map(|i| uvs[i as usize]);
        for_each_texel(corners, size, |x, y| {
            let c = &mut count[(y * size + x) as usize];
            *c = c.saturating_add(1);
        });
    }
    count
}

/// How many texel centres of a `size`² grid are covered by more than one triangle: zero for a
/// parameterization without folds or overlapping charts.
pub fn overlapping_texels(uvs: &[Vec2], indices: &[u32], size: u32) -> usize {
    coverage_counts(uvs, indices, size).iter().filter(|&&c| c > 1).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grid of `cells`² squares, each split into two triangles, covering [0, 1]².
    fn grid(cells: u32) -> (Vec<Vec2>, Vec<u32>) {
        let n = cells + 1;
        let uvs = (0..n * n).map(|i| Vec2::new((i % n) as f32, (i / n) as f32) / cells as f32).collect();
        let mut indices = Vec::new();
        for y in 0..cells {
            for x in 0..cells {
                let i = y * n + x;
                indices.extend([i, i + 1, i + n + 1, i, i + n + 1, i + n]);
            }
        }
        (uvs, indices)
    }

    #[test]
    fn a_tiling_covers_every_texel_exactly_once() {
        // Texel centres fall on the cells' diagonals, the case the rule exists for; with sevenths
        // the UVs are inexact, so both neighbours' edge tests must round alike.
        for (cells, size) in [(8, 16), (7, 21)] {
            let (uvs, indices) = grid(cells);
            let count = coverage_counts(&uvs, &indices, size);
            assert!(count.iter().all(|&c| c == 1), "{cells} cells on {size}: {count:?}");
            assert_eq!(overlapping_texels(&uvs, &indices, size), 0);
        }
    }

    #[test]
    fn a_folded_copy_is_counted_as_overlap() {
        let (mut uvs, mut indices) = grid(2);
        // A reversed-winding triangle laid over the grid: every texel it covers is covered twice.
        let base = uvs.len() as u32;
        uvs.extend([Vec2::new(0.125, 0.0), Vec2::new(0.625, 0.0), Vec2::new(0.625, 0.5)]);
        indices.extend([base, base + 2, base + 1]);
        let overlap = overlapping_texels(&uvs, &indices, 32);
        // Its legs are 16 texels long, so it covers about 16 × 16 / 2 = 128 texel centres.
        assert!((112..=136).contains(&overlap), "{overlap}");
    }
}
