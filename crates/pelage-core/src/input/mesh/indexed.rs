//! An engine's mesh (Bevy's `Mesh`, a Godot `ArrayMesh`, a glTF primitive already read): one index
//! buffer for positions, normals and UVs, with seams already split into copies of a vertex. The
//! copies of one position are welded back together, so the fur on both sides of a seam moves as one
//! (`Mesh::source_position`), as it does for a mesh read from a file.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use super::{MeshError, RawMesh};

/// One index buffer over `count` vertices and their per-vertex normals and UVs (the lengths,
/// where present): every attribute one per vertex, every index in range. glTF primitives are
/// checked by this too.
pub(super) fn check_indexed(
    count: usize,
    [normals, uvs]: [Option<usize>; 2],
    indices: &[u32],
) -> Result<(), MeshError> {
    for (len, what) in [(normals, "normals"), (uvs, "UVs")] {
        if let Some(len) = len.filter(|&len| len != count) {
            return Err(MeshError::Invalid(format!(
                "{len} {what} for {count} vertices: give one per vertex"
            )));
        }
    }
    match indices.iter().find(|&&i| i as usize >= count) {
        Some(i) => Err(MeshError::Invalid(format!("vertex index {i} is out of range ({count} vertices)"))),
        None => Ok(()),
    }
}

impl RawMesh {
    /// `positions` with, per vertex, optional `normals` and `uvs` (each as long as `positions`),
    /// and triangles as `indices` into all three. Positions equal to the bit are welded.
    pub fn from_indexed(
        positions: &[[f32; 3]],
        normals: Option<&[[f32; 3]]>,
        uvs: Option<&[[f32; 2]]>,
        indices: &[u32],
    ) -> Result<RawMesh, MeshError> {
        check_indexed(positions.len(), [normals.map(<[_]>::len), uvs.map(<[_]>::len)], indices)?;
        if indices.len() % 3 != 0 {
            return Err(MeshError::Invalid(format!(
                "{} indices is not a whole number of triangles (a triangle list needs a multiple of 3)",
                indices.len()
            )));
        }
        // -0.0 and 0.0 are one place; NaNs are refused later, by `Mesh::from_raw`.
        let key = |p: &[f32; 3]| p.map(|c| if c == 0.0 { 0u32 } else { c.to_bits() });
        let mut welded = HashMap::new();
        let mut unique = Vec::new();
        let weld: Vec<u32> = positions
            .iter()
            .map(|p| {
                *welded.entry(key(p)).or_insert_with(|| {
                    unique.push(Vec3::from_array(*p));
                    unique.len() as u32 - 1
                })
            })
            .collect();
        let per_vertex = |present: bool| if present { indices.to_vec() } else { Vec::new() };
        Ok(RawMesh {
            positions: unique,
            position_indices: indices.iter().map(|&i| weld[i as usize]).collect(),
            normals: normals.map_or_else(Vec::new, |n| n.iter().map(|&n| Vec3::from_array(n)).collect()),
            normal_indices: per_vertex(normals.is_some()),
            uvs: uvs.map_or_else(Vec::new, |t| t.iter().map(|&t| Vec2::from_array(t)).collect()),
            uv_indices: per_vertex(uvs.is_some()),
            ..RawMesh::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{torus, Mesh, TorusParams};

    /// Positions, normals, UVs and indices.
    type Buffers = (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<[f32; 2]>, Vec<u32>);

    /// The torus as an engine holds it: one buffer per attribute, seams split.
    fn engine_torus() -> Buffers {
        let mesh =
            torus(&TorusParams { major_segments: 12, minor_segments: 8, ..Default::default() }).unwrap();
        let p = mesh.positions.iter().map(|p| p.to_array()).collect();
        let n = mesh.normals.iter().map(|n| n.to_array()).collect();
        let t = mesh.uvs.iter().map(|t| t.to_array()).collect();
        (p, n, t, mesh.indices)
    }

    #[test]
    fn seam_copies_are_welded_so_their_fur_moves_together() {
        let (p, n, t, i) = engine_torus();
        let raw = RawMesh::from_indexed(&p, Some(&n), Some(&t), &i).unwrap();
        assert!(raw.positions.len() < p.len(), "the seams' copies share a position");
        let mesh = Mesh::from_raw(raw).unwrap();
        assert_eq!(mesh.positions.len(), p.len(), "one vertex per (position, UV), as given");
        assert_eq!(mesh.triangle_count(), i.len() / 3);
        // Vertices at one place (both sides of a seam) name one source position.
        for a in 0..mesh.positions.len() {
            for b in a + 1..mesh.positions.len() {
                if mesh.positions[a] == mesh.positions[b] {
                    assert_eq!(mesh.source_position[a], mesh.source_position[b], "vertices {a} and {b}");
                }
            }
        }
    }

    #[test]
    fn mismatched_buffers_and_bad_indices_are_refused_in_words() {
        let (p, n, t, i) = engine_torus();
        let said = |r: Result<RawMesh, MeshError>| r.unwrap_err().to_string();
        assert!(said(RawMesh::from_indexed(&p, Some(&n[1..]), Some(&t), &i)).contains("normals for"));
        assert!(said(RawMesh::from_indexed(&p, Some(&n), Some(&t[1..]), &i)).contains("UVs for"));
        assert!(said(RawMesh::from_indexed(&p, None, Some(&t), &i[1..])).contains("multiple of 3"));
        let mut bad = i.clone();
        bad[4] = p.len() as u32;
        assert!(said(RawMesh::from_indexed(&p, None, Some(&t), &bad)).contains("out of range"));
        // Without UVs the mesh cannot carry fur textures: `Mesh::from_raw` says so.
        let raw = RawMesh::from_indexed(&p, Some(&n), None, &i).unwrap();
        assert!(matches!(Mesh::from_raw(raw), Err(MeshError::NoUvs)));
    }
}
