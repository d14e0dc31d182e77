//! Fur on a Bevy-skinned mesh: the mesh's joints and weights become a Pelage `Rig`, and each
//! frame the joints' `GlobalTransform`s become its `Pose`, so the fur's surface is deformed as
//! Bevy deforms the skin and every strand feels its own root's motion.

use std::sync::Arc;

use bevy::math::Mat4;
use bevy::mesh::{Mesh, VertexAttributeValues};
use pelage_core::glam;
use pelage_core::input::animation::{parent_first_order, Influences, Local, Part, Pose, Rig, RigNode, Skin};
use pelage_core::input::mesh::RawMesh;

fn core(m: &Mat4) -> glam::Mat4 {
    glam::Mat4::from_cols_array(&m.to_cols_array())
}

/// Per Bevy vertex: its joints and weights (`ATTRIBUTE_JOINT_INDEX`, `ATTRIBUTE_JOINT_WEIGHT`).
type JointsAndWeights<'a> = (&'a [[u16; 4]], &'a [[f32; 4]]);

fn influences(mesh: &Mesh) -> Result<JointsAndWeights<'_>, String> {
    let joints = match mesh.try_attribute_option(Mesh::ATTRIBUTE_JOINT_INDEX).map_err(|e| e.to_string())? {
        Some(VertexAttributeValues::Uint16x4(j)) => j.as_slice(),
        _ => return Err("it is skinned but has no Uint16x4 joint indices (ATTRIBUTE_JOINT_INDEX)".into()),
    };
    let weights = match mesh.try_attribute_option(Mesh::ATTRIBUTE_JOINT_WEIGHT).map_err(|e| e.to_string())? {
        Some(VertexAttributeValues::Float32x4(w)) => w.as_slice(),
        _ => return Err("it is skinned but has no Float32x4 joint weights (ATTRIBUTE_JOINT_WEIGHT)".into()),
    };
    Ok((joints, weights))
}

/// The rig of a mesh Bevy skins with `inverse_bindposes`: node j is joint j (at rest in its bind
/// pose), the last node the mesh, one skin over every joint, one part over every raw position of
/// `raw` (welded from the Bevy vertices `indices` name, corner by corner).
pub fn rig(mesh: &Mesh, raw: &RawMesh, indices: &[u32], inverse_bindposes: &[Mat4]) -> Result<Rig, String> {
    let (joints, weights) = influences(mesh)?;
    let count = inverse_bindposes.len();
    let mut first = vec![u32::MAX; raw.positions.len()];
    for (&p, &v) in raw.position_indices.iter().zip(indices) {
        if first[p as usize] == u32::MAX {
            first[p as usize] = v;
        }
    }
    let influences = first
        .iter()
        .map(|&v| {
            let (j, w) = (
                joints.get(v as usize).copied().unwrap_or_default(),
                weights.get(v as usize).copied().unwrap_or_default(),
            );
            if let Some(bad) = j.iter().zip(&w).find(|(&j, &w)| w != 0.0 && j as usize >= count) {
                return Err(format!("a vertex is bound to joint {} of {count}", bad.0));
            }
            let sum: f32 = w.iter().sum();
            let mut out = Influences::default();
            out.joints[..4].copy_from_slice(&j);
            if sum > 0.0 {
                out.weights[..4].copy_from_slice(&w.map(|w| w / sum));
            }
            Ok(out)
        })
        .collect::<Result<Vec<_>, String>>()?;
    let node = |rest| RigNode { name: None, parent: None, rest, weights: Vec::new() };
    let mut nodes: Vec<RigNode> =
        inverse_bindposes.iter().map(|ibm| node(Local::Matrix(core(ibm).inverse()))).collect();
    nodes.push(node(Local::Matrix(glam::Mat4::IDENTITY)));
    let parents: Vec<Option<usize>> = nodes.iter().map(|n| n.parent).collect();
    Ok(Rig {
        order: parent_first_order(&parents),
        nodes,
        skins: vec![Skin {
            name: None,
            joints: (0..count).collect(),
            inverse_bind: inverse_bindposes.iter().map(core).collect(),
        }],
        clips: Vec::new(),
        parts: vec![Part {
            node: count,
            skin: Some(0),
            start: 0,
            count: raw.positions.len() as u32,
            targets: Vec::new(),
        }],
        bind_positions: raw.positions.clone(),
        influences,
    })
}

/// The skeleton's pose now: each joint's world matrix (Bevy skins straight to world space), the
/// mesh node (the rig's last, `rig`) at the origin.
pub fn pose(joints: impl Iterator<Item = Mat4>) -> Pose {
    let mut globals: Vec<glam::Mat4> = joints.map(|m| core(&m)).collect();
    globals.push(glam::Mat4::IDENTITY);
    let weights = vec![Vec::new(); globals.len()];
    Pose { globals, weights }
}

/// `raw` with the rig Bevy's skinning implies.
pub fn with_rig(
    mesh: &Mesh,
    mut raw: RawMesh,
    indices: &[u32],
    inverse_bindposes: &[Mat4],
) -> Result<RawMesh, String> {
    raw.rig = Some(Arc::new(rig(mesh, &raw, indices, inverse_bindposes)?));
    Ok(raw)
}
