//! A rig made up for a mesh that has none: a few bones along its longest axis, each vertex bound
//! to the two nearest, and a clip that swings them. The benchmark skins large shared meshes with it
//! (the "skinned copy of a large mesh"); nothing in it comes from a file.

use glam::{Mat4, Quat, Vec3};

use super::{
    parent_first_order, Channel, Clip, Curve, Influences, Interpolation, Local, Part, Property, Rig, RigNode,
    Skin,
};
use crate::input::mesh::{Bounds, Mesh};

/// `bones` bones spaced along the bounds' longest axis; the clip "swing" turns each about a
/// perpendicular axis by up to `amplitude` radians, once a second, each a little later than the last.
pub fn rig_along_axis(mesh: &Mesh, bones: usize, amplitude: f32) -> Rig {
    let bones = bones.max(1);
    let count = mesh.source_position.iter().map(|&p| p as usize + 1).max().unwrap_or(0);
    let mut positions = vec![Vec3::ZERO; count];
    for (v, &p) in mesh.source_position.iter().enumerate() {
        positions[p as usize] = mesh.positions[v];
    }
    let bounds = Bounds::of(&mesh.positions);
    let extent = bounds.max - bounds.min;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let (along, across) = (Vec3::AXES[axis], Vec3::AXES[(axis + 1) % 3]);
    let pivot = |j: usize| bounds.min + extent * along * ((j as f32 + 0.5) / bones as f32);
    let spacing = (extent[axis] / bones as f32).max(1e-12);
    let influences = positions
        .iter()
        .map(|p| {
            // The two nearest pivots, weighted linearly by distance along the axis.
            let s = ((p[axis] - bounds.min[axis]) / spacing - 0.5).clamp(0.0, (bones - 1) as f32);
            let j = (s.floor() as usize).min(bones - 1);
            let f = s - j as f32;
            let mut inf = Influences::default();
            inf.joints[0] = j as u16;
            inf.weights[0] = 1.0 - f;
            inf.joints[1] = (j + 1).min(bones - 1) as u16;
            inf.weights[1] = f;
            inf
        })
        .collect();
    let root = RigNode {
        name: Some("root".into()),
        parent: None,
        rest: Local::Matrix(Mat4::IDENTITY),
        weights: Vec::new(),
    };
    let mut nodes = vec![root];
    let mut channels = Vec::new();
    for j in 0..bones {
        let rest = Local::Trs { translation: pivot(j), rotation: Quat::IDENTITY, scale: Vec3::ONE };
        nodes.push(RigNode { name: Some(format!("bone {j}")), parent: Some(0), rest, weights: Vec::new() });
        let times: Vec<f32> = (0..=30).map(|k| k as f32 / 30.0).collect();
        let values = times
            .iter()
            .flat_map(|t| {
                let phase = std::f32::consts::TAU * (t - j as f32 * 0.15);
                Quat::from_axis_angle(across, amplitude * phase.sin()).to_array()
            })
            .collect();
        let curve = Curve::new(times, values, 4, Interpolation::Linear, true).expect("well-formed keys");
        channels.push(Channel { node: j + 1, property: Property::Rotation, curve });
    }
    let parents: Vec<Option<usize>> = nodes.iter().map(|n| n.parent).collect();
    Rig {
        order: parent_first_order(&parents),
        nodes,
        skins: vec![Skin {
            name: Some("bones".into()),
            joints: (1..=bones).collect(),
            inverse_bind: (0..bones).map(|j| Mat4::from_translation(-pivot(j))).collect(),
        }],
        clips: vec![Clip { name: "swing".into(), duration: 1.0, channels }],
        parts: vec![Part { node: 0, skin: Some(0), start: 0, count: count as u32, targets: Vec::new() }],
        bind_positions: positions,
        influences,
    }
}
