//! The procedural coat on a mesh whose colour UVs are cut into charts. A 2D coat laid on such UVs
//! breaks at every chart border (the cat's 58 charts draw their outlines in its patches); this one
//! is a solid texture (Peachey 1985, Perlin 1985): value noise evaluated at the rest-pose surface
//! and baked into the colour UVs, so both sides of a border take the colour of one point of space.

use glam::{Vec2, Vec3};

use crate::input::color_texture::{coat_tone, ColorTexture};
use crate::input::mesh::{triangles, Mesh};
use crate::input::raster::for_each_texel_in;
use crate::rng::hash2;

/// Edge of the baked coat: charts need more texels than the torus' one square.
pub const SOLID_COAT_SIZE: u32 = 512;

/// Texels grown around every chart, so filtering at a border never reads the empty atlas.
const BLEED: u32 = 4;

/// Whether the 2D procedural coat is seamless on `mesh`: every copy of a point has the colour UV
/// of its first copy, or one whole repeat away (the torus' wrap-around seam).
pub fn seamless_color_uvs(mesh: &Mesh) -> bool {
    let mut first = std::collections::HashMap::new();
    mesh.weld.iter().zip(&mesh.color_uvs).all(|(&w, &uv)| {
        let d = uv - *first.entry(w).or_insert(uv);
        (d - d.round()).abs().max_element() < 1e-4
    })
}

/// The coat of `seed` baked from `mesh`'s rest-pose surface into its colour UVs: the same two tones
/// and two octaves as `ColorTexture::procedural`, their cells sized on the mesh's bounding radius.
pub fn solid_coat(mesh: &Mesh, seed: u64) -> ColorTexture {
    let size = SOLID_COAT_SIZE;
    let bounds = mesh.bounds();
    let (radius, centre) = (bounds.radius().max(f32::MIN_POSITIVE), bounds.center());
    let mut texels: Vec<Option<[u8; 3]>> = vec![None; (size * size) as usize];
    for tri in triangles(&mesh.indices) {
        let [a, b, c] = tri.map(|i| i as usize);
        let uv = [mesh.color_uvs[a], mesh.color_uvs[b], mesh.color_uvs[c]];
        // Colour UVs that repeat: the texel grid is the unit square's.
        let shift = uv[0].floor();
        let uv = uv.map(|t| t - shift);
        let area = (uv[1] - uv[0]).perp_dot(uv[2] - uv[0]);
        let p = [a, b, c].map(|i| (mesh.positions[i] - centre) / radius);
        for_each_texel_in(uv, [size, size], |x, y| {
            let at = Vec2::new((x as f32 + 0.5) / size as f32, (y as f32 + 0.5) / size as f32);
            let wb = (at - uv[0]).perp_dot(uv[2] - uv[0]) / area;
            let wc = (uv[1] - uv[0]).perp_dot(at - uv[0]) / area;
            let point = p[0] * (1.0 - wb - wc) + p[1] * wb + p[2] * wc;
            let n = 0.6 * value_noise(point * 2.0, seed) + 0.4 * value_noise(point * 4.5, seed + 1);
            texels[(y * size + x) as usize] = Some(coat_tone(n));
        });
    }
    bleed(&mut texels, size);
    let fill = coat_tone(0.5);
    let rgba = texels.iter().flat_map(|t| t.unwrap_or(fill).into_iter().chain([255])).collect();
    ColorTexture { width: size, height: size, rgba }
}

/// Grows the baked texels `BLEED` texels into the empty ones around them.
fn bleed(texels: &mut [Option<[u8; 3]>], size: u32) {
    let n = size as i32;
    for _ in 0..BLEED {
        let before = texels.to_vec();
        for y in 0..n {
            for x in 0..n {
                if before[(y * n + x) as usize].is_some() {
                    continue;
                }
                let near = [(-1, 0), (1, 0), (0, -1), (0, 1)]
                    .into_iter()
                    .map(|(dx, dy)| (x + dx, y + dy))
                    .filter(|&(x, y)| (0..n).contains(&x) && (0..n).contains(&y))
                    .find_map(|(x, y)| before[(y * n + x) as usize]);
                texels[(y * n + x) as usize] = near;
            }
        }
    }
}

/// Value noise on the integer lattice of space, smoothly interpolated, in [0, 1].
fn value_noise(p: Vec3, seed: u64) -> f32 {
    let cell = p.floor();
    let f = p - cell;
    let s = f * f * (Vec3::splat(3.0) - 2.0 * f);
    let [i, j, k] = cell.to_array().map(|v| v as i32);
    let at = |di: i32, dj: i32, dk: i32| {
        hash2(i + di, (j + dj).wrapping_mul(7_919) ^ (k + dk).wrapping_mul(104_729), seed)
    };
    let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let face = |dk: i32| {
        let near = lerp(at(0, 0, dk), at(1, 0, dk), s.x);
        let far = lerp(at(0, 1, dk), at(1, 1, dk), s.x);
        lerp(near, far, s.y)
    };
    lerp(face(0), face(1), s.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{torus, unwrap, UnwrapConfig};

    /// Seam copies of a point with another colour UV than its first copy, and the largest step in a
    /// channel between the texels the two read.
    fn border_step(mesh: &Mesh, coat: &ColorTexture) -> (usize, i32) {
        let size = coat.width as usize;
        let texel = |uv: Vec2| {
            let (x, y) = (
                ((uv.x * size as f32) as usize).min(size - 1),
                ((uv.y * size as f32) as usize).min(size - 1),
            );
            let i = (y * size + x) * 4;
            [coat.rgba[i], coat.rgba[i + 1], coat.rgba[i + 2]].map(i32::from)
        };
        let mut first = std::collections::HashMap::new();
        let (mut seams, mut worst) = (0, 0);
        for (v, &w) in mesh.weld.iter().enumerate() {
            let here = mesh.color_uvs[v];
            let there = *first.entry(w).or_insert(here);
            if here != there {
                seams += 1;
                let (a, b) = (texel(here), texel(there));
                worst = worst.max((0..3).map(|c| (a[c] - b[c]).abs()).max().unwrap());
            }
        }
        (seams, worst)
    }

    #[test]
    fn the_torus_wraps_seamlessly_and_its_unwrap_does_not() {
        let mesh = torus(&Default::default()).unwrap();
        assert!(seamless_color_uvs(&mesh), "the torus' seam is a whole repeat");
        let mut raw = crate::input::test_models::bare_torus();
        unwrap(&mut raw, &UnwrapConfig::default(), &|_| {}).unwrap();
        let charts = Mesh::from_raw(raw).unwrap();
        assert!(!seamless_color_uvs(&charts), "charts cut the coat");
        // Across every chart border, the two copies of a point take one colour; a coat laid on the
        // UVs does not.
        let coat = solid_coat(&charts, 3);
        let (seams, worst) = border_step(&charts, &coat);
        let (_, flat) = border_step(&charts, &ColorTexture::procedural(SOLID_COAT_SIZE, 3));
        assert!(seams > 20, "{seams} seam copies");
        // One texel apart on the surface at most: the coat's gradient over one texel.
        assert!(worst < 24, "a border's two sides differ by {worst} in a channel");
        assert!(flat > 60, "the UV coat's borders differ by only {flat}: the measure sees nothing");
        let red: Vec<u8> = coat.rgba.chunks(4).map(|p| p[0]).collect();
        assert!(red.iter().max().unwrap() - red.iter().min().unwrap() > 60, "two tones");
    }
}
