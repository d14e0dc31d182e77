//! Skinning and morphing on the CPU: the reference the GPU follows, and what runs wherever compute
//! is missing. Positions: p = M·(b + Σ wᵢδᵢ) with M = Σ w_j·G_j·IBM_j (linear blend skinning) or the
//! node's global matrix for an unskinned part. Normals and tangent frames are carried from the rest
//! pose by M's linear part (normals by its cofactor), so seam copies of one position stay welded
//! and keep one frame.

use std::sync::Arc;

use glam::{Mat3, Mat4, Vec3};
use rayon::prelude::*;

use super::{Pose, Rig};
use crate::input::mesh::Mesh;

/// One raw position in a pose: where it is, the linear part of its transform, and the morph
/// targets' normal and tangent deltas at the pose's weights (mesh space).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posed {
    /// Where it is.
    pub position: Vec3,
    /// The linear part of its transform (for normals and tangents).
    pub linear: Mat3,
    /// The morph targets' normal delta.
    pub normal_delta: Vec3,
    /// Their tangent delta.
    pub tangent_delta: Vec3,
}

/// cof(M) = det(M)·M⁻ᵀ, built from cross products so it stays finite for a singular M: it maps
/// normals (covectors) the way M maps points.
pub fn cofactor(m: Mat3) -> Mat3 {
    Mat3::from_cols(m.y_axis.cross(m.z_axis), m.z_axis.cross(m.x_axis), m.x_axis.cross(m.y_axis))
}

/// How M's linear part L maps normals: cof(L) with det(L)'s sign, i.e. the direction of L⁻ᵀ·n
/// (a mirroring node keeps its normals pointing the same side of the surface).
pub fn normal_matrix(linear: Mat3) -> Mat3 {
    cofactor(linear) * if linear.determinant() < 0.0 { -1.0 } else { 1.0 }
}

/// Every raw position of the rig in `pose`.
pub fn pose_points(rig: &Rig, pose: &Pose) -> Vec<Posed> {
    let joint_matrices: Vec<Vec<Mat4>> = rig
        .skins
        .iter()
        .map(|s| s.joints.iter().zip(&s.inverse_bind).map(|(&j, ibm)| pose.globals[j] * *ibm).collect())
        .collect();
    let mut out = vec![
        Posed {
            position: Vec3::ZERO,
            linear: Mat3::IDENTITY,
            normal_delta: Vec3::ZERO,
            tangent_delta: Vec3::ZERO
        };
        rig.bind_positions.len()
    ];
    for part in &rig.parts {
        let range = part.start as usize..(part.start + part.count) as usize;
        let weights = &pose.weights[part.node];
        let node_matrix = pose.globals[part.node];
        let joints = part.skin.map(|s| &joint_matrices[s][..]);
        out[range.clone()].par_iter_mut().with_min_len(1024).enumerate().for_each(|(i, o)| {
            let raw = range.start + i;
            let mut p = rig.bind_positions[raw];
            let (mut dn, mut dt) = (Vec3::ZERO, Vec3::ZERO);
            for (target, &w) in part.targets.iter().zip(weights) {
                p += target.positions.get(i).map_or(Vec3::ZERO, |d| *d * w);
                dn += target.normals.get(i).map_or(Vec3::ZERO, |d| *d * w);
                dt += target.tangents.get(i).map_or(Vec3::ZERO, |d| *d * w);
            }
            let m = match joints {
                Some(joints) => {
                    let inf = &rig.influences[raw];
                    let mut m = Mat4::ZERO;
                    for (&j, &w) in inf.joints.iter().zip(&inf.weights) {
                        if w != 0.0 {
                            m += joints[j as usize] * w;
                        }
                    }
                    m
                }
                None => node_matrix,
            };
            *o = Posed {
                position: m.transform_point3(p),
                linear: Mat3::from_mat4(m),
                normal_delta: dn,
                tangent_delta: dt,
            };
        });
    }
    out
}

/// The surface the renderer draws, per render vertex.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Surface {
    /// Per render vertex, mesh units.
    pub positions: Vec<Vec3>,
    /// Unit normals.
    pub normals: Vec<Vec3>,
    /// Unit tangents.
    pub tangents: Vec<Vec3>,
    /// Unit bitangents.
    pub bitangents: Vec<Vec3>,
}

/// Deforms one loaded mesh by its rig: holds each render vertex's frame brought back to mesh
/// space (so the morph deltas can be added there) and its bitangent's handedness.
pub struct Deformer {
    rig: Arc<Rig>,
    source: Vec<u32>,
    normals: Vec<Vec3>,
    tangents: Vec<Vec3>,
    handedness: Vec<f32>,
}

impl Deformer {
    /// `mesh` must have been loaded from the rig's file at its rest pose (`Mesh::rig`).
    pub fn new(rig: Arc<Rig>, mesh: &Mesh) -> Deformer {
        let rest = pose_points(&rig, &rig.rest_pose());
        let mut deformer = Deformer {
            rig,
            source: mesh.source_position.clone(),
            normals: Vec::with_capacity(mesh.positions.len()),
            tangents: Vec::with_capacity(mesh.positions.len()),
            handedness: Vec::with_capacity(mesh.positions.len()),
        };
        for v in 0..mesh.positions.len() {
            let r = &rest[mesh.source_position[v] as usize];
            let (n, t, b) = (mesh.normals[v], mesh.tangents[v], mesh.bitangents[v]);
            // n ∝ L⁻ᵀ·m, so m ∝ Lᵀ·n; t = L·τ, so τ = L⁻¹·t.
            let m = (r.linear.transpose() * n).normalize_or(n);
            let inverse =
                if r.linear.determinant().abs() > 1e-20 { r.linear.inverse() } else { Mat3::IDENTITY };
            let tau = (inverse * t).normalize_or(t);
            deformer.normals.push(m - r.normal_delta);
            deformer.tangents.push(tau - r.tangent_delta);
            deformer.handedness.push(if n.cross(t).dot(b) < 0.0 { -1.0 } else { 1.0 });
        }
        deformer
    }

    /// The rig it poses.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// Per render vertex: the rest normal and tangent brought to mesh space (less the rest pose's
    /// morph deltas), the bitangent's handedness, and the raw position it deforms with.
    pub fn rest_frames(&self) -> (&[Vec3], &[Vec3], &[f32], &[u32]) {
        (&self.normals, &self.tangents, &self.handedness, &self.source)
    }

    /// Only the positions of the mesh in `pose` (what the strands' roots need), into `out`.
    pub fn deform_positions(&self, pose: &Pose, out: &mut Vec<Vec3>) {
        let posed = pose_points(&self.rig, pose);
        out.clear();
        out.extend(self.source.iter().map(|&s| posed[s as usize].position));
    }

    /// The mesh in `pose`, into `out` (resized to the vertex count).
    pub fn deform(&self, pose: &Pose, out: &mut Surface) {
        let posed = pose_points(&self.rig, pose);
        let count = self.source.len();
        out.positions.resize(count, Vec3::ZERO);
        out.normals.resize(count, Vec3::ZERO);
        out.tangents.resize(count, Vec3::ZERO);
        out.bitangents.resize(count, Vec3::ZERO);
        let frames =
            out.normals.par_iter_mut().zip(out.tangents.par_iter_mut()).zip(out.bitangents.par_iter_mut());
        out.positions.par_iter_mut().zip(frames).enumerate().with_min_len(1024).for_each(
            |(v, (position, ((normal, tangent), bitangent)))| {
                let p = &posed[self.source[v] as usize];
                *position = p.position;
                let n = (normal_matrix(p.linear) * (self.normals[v] + p.normal_delta)).normalize_or(Vec3::Y);
                let t = p.linear * (self.tangents[v] + p.tangent_delta);
                let t = (t - n * n.dot(t)).try_normalize().unwrap_or_else(|| n.any_orthonormal_vector());
                *normal = n;
                *tangent = t;
                *bitangent = n.cross(t) * self.handedness[v];
            },
        );
    }
}
