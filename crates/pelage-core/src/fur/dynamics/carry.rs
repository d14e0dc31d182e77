//! Carries per-triangle tips to vertices by area weighting over the faces around each position
//! (docs/METHOD.md's choice): the shells stay watertight, and the copies of one position (UV seams, hard
//! edges) move as one.

use glam::Vec3;
use rayon::prelude::*;

use crate::input::mesh::{triangles, Mesh};

/// Carries the strands' motion to the mesh's vertices: each vertex follows the strands of its triangles.
pub struct VertexCarry {
    /// Per weld (`Mesh::weld`): the range of its faces in `faces` / `weights` (CSR).
    starts: Vec<u32>,
    faces: Vec<u32>,
    weights: Vec<f32>,
    /// Per render vertex: its weld.
    source: Vec<u32>,
}

impl VertexCarry {
    /// The carry for `mesh`.
    pub fn new(mesh: &Mesh) -> VertexCarry {
        let positions = mesh.weld.iter().map(|&p| p as usize + 1).max().unwrap_or(0);
        let mut around: Vec<Vec<(u32, f32)>> = vec![Vec::new(); positions];
        for (face, tri) in triangles(&mesh.indices).enumerate() {
            let p = tri.map(|i| mesh.positions[i as usize]);
            let area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length();
            for i in tri {
                around[mesh.weld[i as usize] as usize].push((face as u32, area));
            }
        }
        let mut carry = VertexCarry {
            starts: vec![0],
            faces: Vec::new(),
            weights: Vec::new(),
            source: mesh.weld.clone(),
        };
        for faces in around {
            let total: f32 = faces.iter().map(|f| f.1).sum();
            for (face, area) in &faces {
                carry.faces.push(*face);
                // Degenerate neighbourhoods (all areas zero) fall back to a plain average.
                carry.weights.push(if total > 0.0 { area / total } else { 1.0 / faces.len() as f32 });
            }
            carry.starts.push(carry.faces.len() as u32);
        }
        carry
    }

    /// Writes each render vertex's tip offset p − p0 (mesh units) from per-strand q (fur lengths).
    pub fn carry(&self, offset: impl Fn(usize) -> Vec3 + Sync, fur_length: f32, out: &mut [[f32; 3]]) {
        out.par_iter_mut().with_min_len(4096).zip(self.source.par_iter()).for_each(|(o, &s)| {
            let (a, b) = (self.starts[s as usize] as usize, self.starts[s as usize + 1] as usize);
            let sum: Vec3 = (a..b).map(|j| offset(self.faces[j] as usize) * self.weights[j]).sum();
            *o = (sum * fur_length).to_array();
        });
    }
}
