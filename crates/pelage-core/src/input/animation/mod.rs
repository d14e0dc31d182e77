//! Animated characters (glTF skins, morph targets and clips), without a GPU and without the glTF
//! crates: a [`Rig`] is what a file's animation data becomes once read and checked. It poses the
//! node hierarchy at a clip time ([`Rig::pose`]) and deforms the mesh into that pose
//! ([`Deformer`]), once per frame — the base pass and every shell then read the same surface.

mod bones;
mod deform;
mod player;
mod sampler;
mod tables;

pub use bones::rig_along_axis;
pub use deform::{cofactor, normal_matrix, pose_points, Deformer, Posed, Surface};
pub use player::{clip_time, AnimationConfig, NO_CLIP};
pub use sampler::{slerp, Curve, Interpolation};
pub use tables::{evaluate_point, tables_error, DeformTables, PointEntry};

use glam::{Mat4, Quat, Vec3};

/// A node's own transform: translation, rotation, scale — or a matrix, which glTF forbids
/// animating.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Local {
    /// Translation, rotation and scale, applied scale first.
    Trs {
        /// Where the node's origin goes.
        translation: Vec3,
        /// Its rotation.
        rotation: Quat,
        /// Its scale along each axis.
        scale: Vec3,
    },
    /// A whole matrix.
    Matrix(Mat4),
}

impl Local {
    /// The transform as one matrix.
    pub fn matrix(&self) -> Mat4 {
        match *self {
            Local::Trs { translation, rotation, scale } => {
                Mat4::from_scale_rotation_translation(scale, rotation, translation)
            }
            Local::Matrix(m) => m,
        }
    }
}

/// A node of the file's hierarchy.
#[derive(Debug, Clone, PartialEq)]
pub struct RigNode {
    /// Its name in the file.
    pub name: Option<String>,
    /// Its parent node; none for a root.
    pub parent: Option<usize>,
    /// Its transform at rest.
    pub rest: Local,
    /// Morph weights the node starts with (its own, else its mesh's defaults).
    pub weights: Vec<f32>,
}

/// Joints (node indices) and their inverse bind matrices, one each.
#[derive(Debug, Clone, PartialEq)]
pub struct Skin {
    /// Its name in the file.
    pub name: Option<String>,
    /// The joints' node indices.
    pub joints: Vec<usize>,
    /// Each joint's inverse bind matrix.
    pub inverse_bind: Vec<Mat4>,
}

/// Which property of a node a channel animates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Property {
    /// The translation, three floats a key.
    Translation,
    /// The rotation, a quaternion a key.
    Rotation,
    /// The scale, three floats a key.
    Scale,
    /// The morph weights, one a target a key.
    Weights,
}

/// One animated property of one node.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// The node it moves.
    pub node: usize,
    /// What of it moves.
    pub property: Property,
    /// The keys.
    pub curve: Curve,
}

/// One animation: its channels, played together; `duration` is its last key.
#[derive(Debug, Clone, PartialEq)]
pub struct Clip {
    /// Its name in the file.
    pub name: String,
    /// Seconds.
    pub duration: f32,
    /// The properties it animates.
    pub channels: Vec<Channel>,
}

/// Morph target deltas of one part, per vertex of the part (empty where the file gives none).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MorphTarget {
    /// Position deltas.
    pub positions: Vec<Vec3>,
    /// Normal deltas.
    pub normals: Vec<Vec3>,
    /// Tangent deltas.
    pub tangents: Vec<Vec3>,
}

/// One triangle primitive as placed by one node: the raw positions `start..start + count` of the
/// loaded mesh, in the primitive's own (mesh) space.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// The node that places it.
    pub node: usize,
    /// The skin that poses it, if any.
    pub skin: Option<usize>,
    /// Its first raw position.
    pub start: u32,
    /// How many raw positions it has.
    pub count: u32,
    /// Its morph targets.
    pub targets: Vec<MorphTarget>,
}

/// Up to eight joint influences of one raw position (JOINTS_0/1, WEIGHTS_0/1): indices into its
/// skin's joint list, and weights that sum to one.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Influences {
    /// Joint indices.
    pub joints: [u16; 8],
    /// Their weights.
    pub weights: [f32; 8],
}

/// A file's animation data, checked: every index in range, every curve well formed.
#[derive(Debug, Clone, PartialEq)]
pub struct Rig {
    /// The hierarchy.
    pub nodes: Vec<RigNode>,
    /// The skins.
    pub skins: Vec<Skin>,
    /// The animations.
    pub clips: Vec<Clip>,
    /// The primitives and their nodes.
    pub parts: Vec<Part>,
    /// Per raw position: where its primitive stores it (mesh space), and its joint influences
    /// (all zero for a position of an unskinned part).
    pub bind_positions: Vec<Vec3>,
    /// Per raw position: its joints and weights.
    pub influences: Vec<Influences>,
    /// Nodes in an order that puts every parent before its children.
    pub order: Vec<usize>,
}

/// The node hierarchy at one instant: every node's global matrix and morph weights.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// Each node's world matrix.
    pub globals: Vec<Mat4>,
    /// Each node's morph weights.
    pub weights: Vec<Vec<f32>>,
}

impl Rig {
    /// Whether the file brings clips to play.
    pub fn is_animated(&self) -> bool {
        !self.clips.is_empty()
    }

    /// The clip called `name`; the error lists the clips there are.
    pub fn clip_index(&self, name: &str) -> Result<usize, String> {
        self.clips.iter().position(|c| c.name == name).ok_or_else(|| {
            let names: Vec<String> =
                // Escaped: a file's names may hold newlines or direction overrides.
                self.clips.iter().map(|c| format!("{} ({:.2} s)", c.name.escape_debug(), c.duration)).collect();
            if names.is_empty() {
                format!("no clip named {name:?}: the file has no animations")
            } else {
                format!("no clip named {name:?}; the file has {}", names.join(", "))
            }
        })
    }

    /// The nodes' own transforms and weights, with the clip (if any) applied at `time` seconds
    /// (clamped to the clip), composed down the hierarchy.
    pub fn pose(&self, clip: Option<usize>, time: f32) -> Pose {
        let mut locals: Vec<Local> = self.nodes.iter().map(|n| n.rest).collect();
        let mut weights: Vec<Vec<f32>> = self.nodes.iter().map(|n| n.weights.clone()).collect();
        for channel in clip.and_then(|c| self.clips.get(c)).map_or(&[][..], |c| &c.channels[..]) {
            let mut value = vec![0.0; channel.curve.width];
            channel.curve.sample(time, &mut value);
            let node = channel.node;
            if channel.property == Property::Weights {
                weights[node] = value;
                continue;
            }
            let Local::Trs { translation, rotation, scale } = &mut locals[node] else { continue };
            match channel.property {
                Property::Translation => *translation = Vec3::from_slice(&value),
                Property::Rotation => *rotation = Quat::from_slice(&value),
                Property::Scale => *scale = Vec3::from_slice(&value),
                Property::Weights => {}
            }
        }
        let mut globals = vec![Mat4::IDENTITY; self.nodes.len()];
        for &n in &self.order {
            let parent = self.nodes[n].parent.map_or(Mat4::IDENTITY, |p| globals[p]);
            globals[n] = parent * locals[n].matrix();
        }
        Pose { globals, weights }
    }

    /// The pose the file rests in: no clip, every node at its own transform.
    pub fn rest_pose(&self) -> Pose {
        self.pose(None, 0.0)
    }

    /// Counts for `pelage info`: joints over all skins, and morph targets over all parts.
    pub fn joint_count(&self) -> usize {
        self.skins.iter().map(|s| s.joints.len()).sum()
    }

    /// The most morph targets any part has.
    pub fn morph_target_count(&self) -> usize {
        self.parts.iter().map(|p| p.targets.len()).max().unwrap_or(0)
    }
}

/// Parents before children: the order poses are composed in.
pub fn parent_first_order(parents: &[Option<usize>]) -> Vec<usize> {
    let mut children = vec![Vec::new(); parents.len()];
    let mut stack = Vec::new();
    for (n, p) in parents.iter().enumerate() {
        match p {
            Some(p) => children[*p].push(n),
            None => stack.push(n),
        }
    }
    let mut order = Vec::with_capacity(parents.len());
    while let Some(n) = stack.pop() {
        order.push(n);
        stack.extend(children[n].iter().rev());
    }
    order
}

#[cfg(test)]
mod tests;
