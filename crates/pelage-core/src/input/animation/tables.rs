//! The deformation as flat tables, for a GPU compute pass that runs one invocation per render
//! vertex (`pelage`'s `deform.wgsl`): joint influences point into one list of matrices — every
//! skin's joints, then one slot per part for an unskinned part's node — and morph deltas into one
//! list of (position, normal, tangent) triples. The CPU [`Deformer`] stays the reference.

use glam::{Mat4, Vec3};

use super::{pose_points, Deformer, Pose, Rig};

/// One raw position: bind position, eight (slot, weight) influences, and its morph reference
/// (first delta triple, stride between targets, target count, first weight).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointEntry {
    /// Bind position, w = 1.
    pub position: [f32; 4],
    /// Matrix slots of its eight influences.
    pub joints: [u32; 8],
    /// Their weights.
    pub weights: [f32; 8],
    /// First delta triple, stride between targets, target count, first weight.
    pub morph: [u32; 4],
}

/// The rig flattened into the tables the deformation pass reads.
pub struct DeformTables {
    /// One entry per raw position.
    pub points: Vec<PointEntry>,
    /// Three per (part target, position): position, normal and tangent deltas.
    pub deltas: Vec<[f32; 4]>,
    /// Two per render vertex: the mesh-space rest normal with the bitangent's handedness in w,
    /// and the rest tangent with the vertex's raw position index (its bits) in w.
    pub rest_frames: Vec<[f32; 4]>,
    /// Where each skin's joints start in the matrix list, then where each part's own slot is.
    skin_slots: Vec<u32>,
    part_slots: Vec<u32>,
    /// Where each part's morph weights start.
    weight_starts: Vec<u32>,
    /// Matrices a pose fills.
    pub slot_count: usize,
    /// Morph weights a pose fills.
    pub weight_count: usize,
}

impl DeformTables {
    /// The tables for `deformer`'s rig and mesh.
    pub fn new(deformer: &Deformer) -> DeformTables {
        let rig = deformer.rig();
        let mut skin_slots = Vec::new();
        let mut next = 0u32;
        for skin in &rig.skins {
            skin_slots.push(next);
            next += skin.joints.len() as u32;
        }
        let part_slots: Vec<u32> = (0..rig.parts.len() as u32).map(|p| next + p).collect();
        let slot_count = next as usize + rig.parts.len();
        let (mut weight_starts, mut weight_count) = (Vec::new(), 0u32);
        let mut points = vec![PointEntry::default(); rig.bind_positions.len()];
        let mut deltas = Vec::new();
        for (p, part) in rig.parts.iter().enumerate() {
            weight_starts.push(weight_count);
            let delta_start = (deltas.len() / 3) as u32;
            for target in &part.targets {
                for i in 0..part.count as usize {
                    let get = |v: &Vec<Vec3>| v.get(i).copied().unwrap_or(Vec3::ZERO).extend(0.0).to_array();
                    deltas.extend([get(&target.positions), get(&target.normals), get(&target.tangents)]);
                }
            }
            for i in 0..part.count as usize {
                let raw = part.start as usize + i;
                let entry = &mut points[raw];
                entry.position = rig.bind_positions[raw].extend(1.0).to_array();
                entry.morph = [delta_start + i as u32, part.count, part.targets.len() as u32, weight_count];
                match part.skin {
                    Some(s) => {
                        let inf = &rig.influences[raw];
                        for k in 0..8 {
                            entry.joints[k] = skin_slots[s] + inf.joints[k] as u32;
                            entry.weights[k] = inf.weights[k];
                        }
                    }
                    None => {
                        entry.joints[0] = part_slots[p];
                        entry.weights[0] = 1.0;
                    }
                }
            }
            weight_count += part.targets.len() as u32;
        }
        let (normals, tangents, handedness, source) = deformer.rest_frames();
        let rest_frames = (0..source.len())
            .flat_map(|v| {
                [
                    normals[v].extend(handedness[v]).to_array(),
                    tangents[v].extend(f32::from_bits(source[v])).to_array(),
                ]
            })
            .collect();
        DeformTables {
            points,
            deltas,
            rest_frames,
            skin_slots,
            part_slots,
            weight_starts,
            slot_count,
            weight_count: weight_count as usize,
        }
    }

    /// The pose's matrices, slot by slot: G_j·IBM_j for each skin's joints, then each part's node.
    pub fn joint_matrices(&self, rig: &Rig, pose: &Pose) -> Vec<Mat4> {
        let mut out = vec![Mat4::IDENTITY; self.slot_count];
        for (skin, &start) in rig.skins.iter().zip(&self.skin_slots) {
            for (j, (&node, ibm)) in skin.joints.iter().zip(&skin.inverse_bind).enumerate() {
                out[start as usize + j] = pose.globals[node] * *ibm;
            }
        }
        for (part, &slot) in rig.parts.iter().zip(&self.part_slots) {
            out[slot as usize] = pose.globals[part.node];
        }
        out
    }

    /// The pose's morph weights, part by part.
    pub fn morph_weights(&self, rig: &Rig, pose: &Pose) -> Vec<f32> {
        let mut out = vec![0.0; self.weight_count];
        for (part, &start) in rig.parts.iter().zip(&self.weight_starts) {
            for (t, w) in pose.weights[part.node].iter().take(part.targets.len()).enumerate() {
                out[start as usize + t] = *w;
            }
        }
        out
    }
}

/// The tables' own evaluation of one raw position, as the shader does it: for the test that holds
/// them to `pose_points`.
pub fn evaluate_point(tables: &DeformTables, matrices: &[Mat4], weights: &[f32], raw: usize) -> Vec3 {
    let e = &tables.points[raw];
    let mut p = Vec3::from_slice(&e.position[..3]);
    for t in 0..e.morph[2] {
        let k = 3 * (e.morph[0] + t * e.morph[1]) as usize;
        p += Vec3::from_slice(&tables.deltas[k][..3]) * weights[(e.morph[3] + t) as usize];
    }
    let mut m = Mat4::ZERO;
    for k in 0..8 {
        m += matrices[e.joints[k] as usize] * e.weights[k];
    }
    m.transform_point3(p)
}

/// Largest distance between the tables' positions and the reference's in `pose`.
pub fn tables_error(rig: &Rig, tables: &DeformTables, pose: &Pose) -> f32 {
    let (matrices, weights) = (tables.joint_matrices(rig, pose), tables.morph_weights(rig, pose));
    let reference = pose_points(rig, pose);
    (0..reference.len())
        .map(|raw| (evaluate_point(tables, &matrices, &weights, raw) - reference[raw].position).length())
        .fold(0.0, f32::max)
}
