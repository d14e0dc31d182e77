//! The per-vertex buffers and the groom's texels as the shaders read them, from the CPU meshes.

use super::{GroomVertex, MeshVertex};
use crate::fur::groom::Groom;
use crate::input::animation::Surface;
use crate::Mesh;

/// The mesh's vertices: every seam copy reads its wetness at the first copy's UV (`wet_uv`).
pub fn mesh_vertices(mesh: &Mesh) -> Vec<MeshVertex> {
    let shared = mesh.shared_uvs();
    (0..mesh.positions.len())
        .map(|i| MeshVertex {
            wet_uv: shared[i].to_array(),
            position: mesh.positions[i].to_array(),
            normal: mesh.normals[i].to_array(),
            tangent: mesh.tangents[i].to_array(),
            bitangent: mesh.bitangents[i].to_array(),
            uv: mesh.uvs[i].to_array(),
            color_uv: mesh.color_uvs[i].to_array(),
        })
        .collect()
}

/// The rest vertices in a deformed pose (a clip's or a host's skeleton's), into `out`: the
/// surface's positions and frames, the rest UVs. `out` keeps its allocation from frame to frame.
pub fn pose_vertices(rest: &[MeshVertex], surface: &Surface, out: &mut Vec<MeshVertex>) {
    assert_eq!(surface.positions.len(), rest.len(), "one deformed position per mesh vertex");
    out.clear();
    out.extend(rest.iter().enumerate().map(|(i, v)| MeshVertex {
        position: surface.positions[i].to_array(),
        normal: surface.normals[i].to_array(),
        tangent: surface.tangents[i].to_array(),
        bitangent: surface.bitangents[i].to_array(),
        ..*v
    }));
}

/// Per vertex of `mesh`, the groom's values there (`GroomVertex`).
pub fn groom_vertices(groom: &Groom, mesh: &Mesh) -> Vec<GroomVertex> {
    groom
        .vertex_values(mesh)
        .into_iter()
        .map(|[length, x, y, curl]| GroomVertex { length, lean: [x, y], curl })
        .collect()
}

/// The groom's fragment maps as Rgba16Float texels and their size; a 1×1 neutral texel without.
pub fn groom_fragment_texels(groom: &Groom) -> (u32, u32, Vec<u8>) {
    let (w, h, texels) = groom.fragment_texels().unwrap_or((1, 1, vec![[1.0; 4]]));
    (w, h, texels.iter().flatten().flat_map(|&v| f16_bits(v).to_le_bytes()).collect())
}

/// An f32 as IEEE half-float bits, rounded to nearest even (what Rgba16Float textures hold).
pub fn f16_bits(v: f32) -> u16 {
    let bits = v.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let a = v.abs();
    if a.is_nan() {
        return sign | 0x7e00;
    }
    if a >= 65520.0 {
        return sign | 0x7c00;
    }
    if a < 6.103_515_6e-5 {
        // Subnormal halves: multiples of 2⁻²⁴.
        return sign | (a * 16_777_216.0).round() as u16;
    }
    let a_bits = a.to_bits();
    let exponent = ((a_bits >> 23) as i32 - 127 + 15) as u32;
    let mantissa = a_bits & 0x7f_ffff;
    let mut half = (exponent << 10) | (mantissa >> 13);
    let rest = mantissa & 0x1fff;
    if rest > 0x1000 || (rest == 0x1000 && half & 1 == 1) {
        half += 1;
    }
    sign | half as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_floats_round_to_nearest() {
        assert_eq!(f16_bits(1.0), 0x3c00);
        assert_eq!(f16_bits(0.5), 0x3800);
        assert_eq!(f16_bits(0.0), 0);
        assert_eq!(f16_bits(-2.0), 0xc000);
        assert_eq!(f16_bits(65504.0), 0x7bff);
        assert_eq!(f16_bits(1e6), 0x7c00);
        assert_eq!(f16_bits(1.0 / 3.0), 0x3555);
        assert_eq!(f16_bits(2f32.powi(-24)), 1, "the smallest subnormal");
    }

    #[test]
    fn seam_copies_read_wetness_at_one_uv() {
        let mesh = crate::input::mesh::torus(&Default::default()).unwrap();
        let vertices = mesh_vertices(&mesh);
        let mut seen = std::collections::HashMap::new();
        let mut seam_copies = 0;
        for (v, &p) in vertices.iter().zip(&mesh.source_position) {
            let first = *seen.entry(p).or_insert(v);
            assert_eq!(first.wet_uv, v.wet_uv, "copies of position {p} read wetness at different UVs");
            seam_copies += usize::from(first.uv != v.uv);
        }
        assert!(seam_copies > 0, "the torus has seam copies with their own UVs");
    }
}
