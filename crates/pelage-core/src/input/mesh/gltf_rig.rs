//! A glTF file's animation data read into a [`Rig`]: the node hierarchy, skins (JOINTS_0/1,
//! WEIGHTS_0/1, weights renormalized), morph targets and clips. The JSON's indices were checked by
//! `gltf_checks`; what only the data shows (joint indices, zero weights, bad keys) is checked here.

use glam::{Mat4, Quat, Vec3};

use super::MeshError;
use crate::input::animation::{
    parent_first_order, Channel, Clip, Curve, Influences, Interpolation, Local, MorphTarget, Part, Property,
    Rig, RigNode, Skin,
};

fn invalid(message: String) -> MeshError {
    MeshError::Invalid(format!("glTF: {message}"))
}

fn mesh_name(mesh: &gltf::Mesh) -> String {
    match mesh.name() {
        Some(name) => format!("mesh {} ({name:?})", mesh.index()),
        None => format!("mesh {}", mesh.index()),
    }
}

/// The nodes and skins, before any primitive is added.
pub fn start_rig(document: &gltf::Document, buffers: &[Vec<u8>]) -> Rig {
    let mut parents = vec![None; document.nodes().len()];
    for node in document.nodes() {
        for child in node.children() {
            parents[child.index()] = Some(node.index());
        }
    }
    let nodes = document
        .nodes()
        .map(|node| RigNode {
            name: node.name().map(str::to_owned),
            parent: parents[node.index()],
            rest: match node.transform() {
                gltf::scene::Transform::Matrix { matrix } => Local::Matrix(Mat4::from_cols_array_2d(&matrix)),
                gltf::scene::Transform::Decomposed { translation, rotation, scale } => Local::Trs {
                    translation: Vec3::from_array(translation),
                    rotation: Quat::from_array(rotation).normalize(),
                    scale: Vec3::from_array(scale),
                },
            },
            weights: node_weights(&node),
        })
        .collect();
    let skins = document
        .skins()
        .map(|skin| {
            let joints: Vec<usize> = skin.joints().map(|j| j.index()).collect();
            let reader = skin.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
            let inverse_bind = match reader.read_inverse_bind_matrices() {
                Some(m) => m.map(|m| Mat4::from_cols_array_2d(&m)).collect(),
                None => vec![Mat4::IDENTITY; joints.len()],
            };
            Skin { name: skin.name().map(str::to_owned), joints, inverse_bind }
        })
        .collect();
    Rig {
        order: parent_first_order(&parents),
        nodes,
        skins,
        clips: Vec::new(),
        parts: Vec::new(),
        bind_positions: Vec::new(),
        influences: Vec::new(),
    }
}

/// The node's own morph weights, else its mesh's, else zeros — one per target.
fn node_weights(node: &gltf::Node) -> Vec<f32> {
    let targets =
        node.mesh().map_or(0, |m| m.primitives().map(|p| p.morph_targets().len()).max().unwrap_or(0));
    let given = node.weights().or_else(|| node.mesh().and_then(|m| m.weights())).unwrap_or(&[]);
    (0..targets).map(|i| given.get(i).copied().unwrap_or(0.0)).collect()
}

/// Adds one triangle primitive as placed by `node`; its mesh-space positions are already in the
/// raw mesh at `start` (its normals are carried from the loaded mesh by the `Deformer`).
pub fn add_part(
    rig: &mut Rig,
    node: &gltf::Node,
    primitive: &gltf::Primitive,
    buffers: &[Vec<u8>],
    positions: &[Vec3],
) -> Result<(), MeshError> {
    let Some(mesh) = node.mesh() else { return Ok(()) };
    let reader = primitive.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let count = positions.len();
    let start = rig.bind_positions.len() as u32;
    let skin = node.skin().filter(|_| reader.read_joints(0).is_some());
    let mut influences = vec![Influences::default(); count];
    if let Some(skin) = &skin {
        let sets: Vec<(Vec<[u16; 4]>, Vec<[f32; 4]>)> = (0..2)
            .map_while(|set| {
                Some((
                    reader.read_joints(set)?.into_u16().collect(),
                    reader.read_weights(set)?.into_f32().collect(),
                ))
            })
            .collect();
        read_influences(&sets, &mut influences, rig.skins[skin.index()].joints.len(), &mesh_name(&mesh))?;
    }
    let mut targets = Vec::new();
    for (t, (p, n, tangent)) in reader.read_morph_targets().enumerate() {
        let target = MorphTarget {
            positions: p.map(|i| i.map(Vec3::from_array).collect()).unwrap_or_default(),
            normals: n.map(|i| i.map(Vec3::from_array).collect()).unwrap_or_default(),
            tangents: tangent.map(|i| i.map(Vec3::from_array).collect()).unwrap_or_default(),
        };
        let lengths = [target.positions.len(), target.normals.len(), target.tangents.len()];
        if lengths.iter().any(|&l| l != 0 && l != count) {
            return Err(invalid(format!(
                "{} morph target {t} has deltas for {lengths:?} vertices, but the primitive has {count}",
                mesh_name(&mesh)
            )));
        }
        let finite = |v: &Vec<Vec3>| v.iter().all(|d| d.is_finite());
        if !(finite(&target.positions) && finite(&target.normals) && finite(&target.tangents)) {
            return Err(invalid(format!("{} morph target {t} has a non-finite delta", mesh_name(&mesh))));
        }
        targets.push(target);
    }
    rig.parts.push(Part {
        node: node.index(),
        skin: skin.map(|s| s.index()),
        start,
        count: count as u32,
        targets,
    });
    rig.bind_positions.extend_from_slice(positions);
    rig.influences.extend(influences);
    Ok(())
}

/// JOINTS_0/WEIGHTS_0 and, where present, the second set; weights renormalized to sum to one.
fn read_influences(
    sets: &[(Vec<[u16; 4]>, Vec<[f32; 4]>)],
    out: &mut [Influences],
    joint_count: usize,
    mesh: &str,
) -> Result<(), MeshError> {
    if sets.is_empty() {
        return Err(invalid(format!("{mesh} is skinned but has no WEIGHTS_0")));
    }
    for (set, (joints, weights)) in sets.iter().enumerate() {
        if joints.len() != out.len() || weights.len() != out.len() {
            return Err(invalid(format!(
                "{mesh}: JOINTS_{set} or WEIGHTS_{set} has not one entry per vertex"
            )));
        }
        for (v, (j, w)) in joints.iter().zip(weights).enumerate() {
            for k in 0..4 {
                if !(w[k].is_finite() && w[k] >= 0.0) {
                    return Err(invalid(format!(
                        "{mesh} vertex {v}: weight {} is not a non-negative number",
                        w[k]
                    )));
                }
                if w[k] > 0.0 && j[k] as usize >= joint_count {
                    return Err(invalid(format!(
                        "{mesh} vertex {v} uses joint {}, but its skin has {joint_count} joints",
                        j[k]
                    )));
                }
                out[v].joints[4 * set + k] = if w[k] > 0.0 { j[k] } else { 0 };
                out[v].weights[4 * set + k] = w[k];
            }
        }
    }
    for (v, influence) in out.iter_mut().enumerate() {
        let sum: f32 = influence.weights.iter().sum();
        if !(sum > 0.0) {
            return Err(invalid(format!(
                "{mesh} vertex {v} has all joint weights zero: a skinned vertex needs at least one"
            )));
        }
        influence.weights.iter_mut().for_each(|w| *w /= sum);
    }
    Ok(())
}

/// Every animation as a clip; names are made unique ("animation N" where there is none).
pub fn add_clips(rig: &mut Rig, document: &gltf::Document, buffers: &[Vec<u8>]) -> Result<(), MeshError> {
    for animation in document.animations() {
        let mut name =
            animation.name().map_or_else(|| format!("animation {}", animation.index()), str::to_owned);
        if rig.clips.iter().any(|c| c.name == name) {
            name = format!("{name} ({})", animation.index());
        }
        let mut channels = Vec::new();
        for channel in animation.channels() {
            let what = format!("animation {} ({name:?}) channel {}", animation.index(), channel.index());
            channels.push(read_channel(rig, &channel, buffers).map_err(|e| invalid(format!("{what}: {e}")))?);
        }
        let duration = channels.iter().map(|c| c.curve.end()).fold(0.0, f32::max);
        rig.clips.push(Clip { name, duration, channels });
    }
    Ok(())
}

fn read_channel(
    rig: &Rig,
    channel: &gltf::animation::Channel,
    buffers: &[Vec<u8>],
) -> Result<Channel, String> {
    use gltf::animation::util::ReadOutputs;
    let node = channel.target().node().index();
    let reader = channel.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let times: Vec<f32> = reader.read_inputs().ok_or("its sampler has no key times")?.collect();
    let outputs = reader.read_outputs().ok_or("its sampler has no output values")?;
    let (property, values, width): (Property, Vec<f32>, usize) = match outputs {
        ReadOutputs::Translations(t) => (Property::Translation, t.flatten().collect(), 3),
        ReadOutputs::Rotations(r) => (Property::Rotation, r.into_f32().flatten().collect(), 4),
        ReadOutputs::Scales(s) => (Property::Scale, s.flatten().collect(), 3),
        ReadOutputs::MorphTargetWeights(w) => {
            let targets = rig.nodes[node].weights.len();
            if targets == 0 {
                return Err(format!("animates the morph weights of node {node}, which has no morph targets"));
            }
            (Property::Weights, w.into_f32().collect(), targets)
        }
    };
    if property != Property::Weights && matches!(rig.nodes[node].rest, Local::Matrix(_)) {
        return Err(format!(
            "animates node {node}, whose transform is a matrix (glTF 2.0 §3.11: it must be TRS)"
        ));
    }
    let interpolation = match channel.sampler().interpolation() {
        gltf::animation::Interpolation::Step => Interpolation::Step,
        gltf::animation::Interpolation::Linear => Interpolation::Linear,
        gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
    };
    let curve = Curve::new(times, values, width, interpolation, property == Property::Rotation)?;
    Ok(Channel { node, property, curve })
}
