//! What the glTF crates do not check before they index or assume (found by fuzzing: they panic or
//! overflow the stack): every index a mesh or node refers to, each accessor's type, component type
//! and normalization against its semantic (glTF 2.0 §3.7.2.1), element strides, and a node
//! hierarchy that is a forest of bounded depth. Run on the JSON before the crates' own validation.

use gltf::json::accessor::{ComponentType, Type};
use gltf::json::mesh::Semantic;
use gltf::json::validation::Checked;
use gltf::json::Root;

use super::MeshError;

/// Deeper hierarchies are refused (real scenes nest a few dozen levels).
pub const MAX_NODE_DEPTH: usize = 4096;

/// The most elements one accessor may hold (64 Mi: a 20-million-triangle mesh's indices). Checked
/// before the glTF crates read it: an accessor with no buffer view (all zeros, or sparse) is
/// allocated from its count alone, so a 2 KB file could ask for gigabytes.
pub const MAX_ACCESSOR_ELEMENTS: usize = 1 << 26;

fn invalid(message: String) -> MeshError {
    MeshError::Invalid(format!("glTF: {message}"))
}

/// What a semantic allows: element types, and component types with whether each must be normalized.
fn allowed(semantic: &str) -> Option<(&'static [Type], &'static [(ComponentType, bool)])> {
    use ComponentType::{F32, U16, U32, U8};
    const FLOAT: &[(ComponentType, bool)] = &[(F32, false)];
    const FLOAT_OR_UNORM: &[(ComponentType, bool)] = &[(F32, false), (U8, true), (U16, true)];
    const SIGNED_OR_UNORM: &[(ComponentType, bool)] =
        &[(F32, false), (ComponentType::I8, true), (U8, true), (ComponentType::I16, true), (U16, true)];
    Some(match semantic {
        "POSITION" | "NORMAL" => (&[Type::Vec3], FLOAT),
        "TANGENT" => (&[Type::Vec4], FLOAT),
        "TEXCOORD" => (&[Type::Vec2], FLOAT_OR_UNORM),
        "COLOR" => (&[Type::Vec3, Type::Vec4], FLOAT_OR_UNORM),
        "JOINTS" => (&[Type::Vec4], &[(U8, false), (U16, false)]),
        "WEIGHTS" => (&[Type::Vec4], FLOAT_OR_UNORM),
        "indices" => (&[Type::Scalar], &[(U8, false), (U16, false), (U32, false)]),
        // Morph target deltas: XYZ displacements, TANGENT without its w.
        "POSITION delta" | "NORMAL delta" | "TANGENT delta" => {
            (&[Type::Vec3], &[(F32, false), (ComponentType::I8, true), (ComponentType::I16, true)])
        }
        // Skins (§3.8) and animations (§3.11).
        "inverse bind matrices" => (&[Type::Mat4], FLOAT),
        "key times" => (&[Type::Scalar], FLOAT),
        "translation" | "scale" => (&[Type::Vec3], FLOAT),
        "rotation" => (&[Type::Vec4], SIGNED_OR_UNORM),
        "weights" => (&[Type::Scalar], SIGNED_OR_UNORM),
        _ => return None,
    })
}

fn semantic_name(semantic: &Checked<Semantic>) -> Option<&'static str> {
    Some(match semantic {
        Checked::Valid(Semantic::Positions) => "POSITION",
        Checked::Valid(Semantic::Normals) => "NORMAL",
        Checked::Valid(Semantic::Tangents) => "TANGENT",
        Checked::Valid(Semantic::TexCoords(_)) => "TEXCOORD",
        Checked::Valid(Semantic::Colors(_)) => "COLOR",
        Checked::Valid(Semantic::Joints(_)) => "JOINTS",
        Checked::Valid(Semantic::Weights(_)) => "WEIGHTS",
        _ => return None,
    })
}

fn component_size(c: ComponentType) -> usize {
    match c {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

fn components(t: Type) -> usize {
    match t {
        Type::Scalar => 1,
        Type::Vec2 => 2,
        Type::Vec3 => 3,
        Type::Vec4 | Type::Mat2 => 4,
        Type::Mat3 => 9,
        Type::Mat4 => 16,
    }
}

/// Accessor `index`, used as `semantic` by `user`, exists and fits the semantic.
fn check_accessor(root: &Root, index: usize, semantic: &str, user: &str) -> Result<(), MeshError> {
    let accessor = root.accessors.get(index).ok_or_else(|| {
        invalid(format!(
            "{user}: {semantic} refers to accessor {index}, but there are {}",
            root.accessors.len()
        ))
    })?;
    let (Checked::Valid(t), Checked::Valid(c)) = (&accessor.type_, &accessor.component_type) else {
        return Err(invalid(format!("accessor {index}: unknown type or component type")));
    };
    let component = c.0;
    if let Some((types, comps)) = allowed(semantic) {
        if !types.contains(t) || !comps.contains(&(component, accessor.normalized)) {
            return Err(invalid(format!(
                "accessor {index} ({user}, {semantic}): {t:?} of {component:?}{} is not allowed for {semantic} (glTF 2.0 §3.7.2.1)",
                if accessor.normalized { " normalized" } else { "" }
            )));
        }
    }
    if accessor.count.0 == 0 {
        return Err(invalid(format!(
            "accessor {index} ({user}, {semantic}): count is 0 (must be at least 1)"
        )));
    }
    if accessor.count.0 as usize > MAX_ACCESSOR_ELEMENTS {
        return Err(invalid(format!(
            "accessor {index} ({user}, {semantic}): count {} is more than an accessor may hold ({MAX_ACCESSOR_ELEMENTS})",
            accessor.count.0
        )));
    }
    if let Some(sparse) = &accessor.sparse {
        if sparse.count.0 > accessor.count.0 {
            return Err(invalid(format!(
                "accessor {index} ({user}, {semantic}): {} sparse values for {} elements",
                sparse.count.0, accessor.count.0
            )));
        }
    }
    let element = component_size(component) * components(*t);
    if let Some(view) = accessor.buffer_view.and_then(|v| root.buffer_views.get(v.value())) {
        if let Some(stride) = view.byte_stride {
            if stride.0 < element || stride.0 % component_size(component) != 0 {
                return Err(invalid(format!(
                    "accessor {index} ({user}, {semantic}): byteStride {} of buffer view {} is smaller than its {element}-byte element or not a multiple of its component",
                    stride.0,
                    accessor.buffer_view.map_or(0, |v| v.value())
                )));
            }
        }
    }
    Ok(())
}

fn check_meshes(root: &Root) -> Result<(), MeshError> {
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let user = format!("mesh {m} primitive {p}");
            for (semantic, accessor) in &primitive.attributes {
                let name = semantic_name(semantic).unwrap_or("an attribute");
                check_accessor(root, accessor.value(), name, &user)?;
            }
            if let Some(indices) = primitive.indices {
                check_accessor(root, indices.value(), "indices", &user)?;
            }
            for (t, target) in primitive.targets.iter().flatten().enumerate() {
                let morph = [
                    ("POSITION delta", target.positions),
                    ("NORMAL delta", target.normals),
                    ("TANGENT delta", target.tangents),
                ];
                for (name, accessor) in morph {
                    if let Some(a) = accessor {
                        check_accessor(root, a.value(), name, &format!("{user} morph target {t}"))?;
                    }
                }
            }
        }
    }
    Ok(())
}

/// The nodes form a forest: indices in range, one parent at most, scene roots without a parent
/// (so no cycles), and no deeper than `MAX_NODE_DEPTH`.
fn check_nodes(root: &Root) -> Result<(), MeshError> {
    let count = root.nodes.len();
    let mut parent = vec![None; count];
    for (n, node) in root.nodes.iter().enumerate() {
        if node.mesh.is_some_and(|m| m.value() >= root.meshes.len()) {
            return Err(invalid(format!("node {n} refers to a mesh that does not exist")));
        }
        for child in node.children.iter().flatten() {
            let c = child.value();
            if c >= count {
                return Err(invalid(format!("node {n} has child {c}, but there are {count} nodes")));
            }
            if c == n {
                return Err(invalid(format!("node {n} is its own child")));
            }
            if let Some(other) = parent[c].replace(n) {
                return Err(invalid(format!(
                    "node {c} has two parents ({other} and {n}); the hierarchy must be a tree"
                )));
            }
        }
    }
    for (s, scene) in root.scenes.iter().enumerate() {
        for node in &scene.nodes {
            let n = node.value();
            if n >= count {
                return Err(invalid(format!("scene {s} lists node {n}, but there are {count} nodes")));
            }
            if let Some(p) = parent[n] {
                return Err(invalid(format!(
                    "scene {s} lists node {n} as a root, but it is a child of node {p} (a cycle)"
                )));
            }
        }
    }
    // With one parent each, every node reached from a parentless root is reached once.
    for start in 0..count {
        let mut depth = 0;
        let mut at = start;
        while let Some(p) = parent[at] {
            depth += 1;
            at = p;
            if depth > MAX_NODE_DEPTH.min(count) {
                return Err(invalid(format!(
                    "node {start}: the hierarchy is deeper than {MAX_NODE_DEPTH} levels or a cycle"
                )));
            }
        }
    }
    Ok(())
}

/// Skins name existing nodes as joints and bring one inverse bind matrix per joint; nodes name
/// existing skins.
fn check_skins(root: &Root) -> Result<(), MeshError> {
    let nodes = root.nodes.len();
    for (s, skin) in root.skins.iter().enumerate() {
        if let Some(j) = skin.joints.iter().map(|j| j.value()).find(|&j| j >= nodes) {
            return Err(invalid(format!("skin {s} lists joint node {j}, but there are {nodes} nodes")));
        }
        if skin.joints.is_empty() {
            return Err(invalid(format!("skin {s} has no joints")));
        }
        if let Some(ibm) = skin.inverse_bind_matrices {
            let user = format!("skin {s}");
            check_accessor(root, ibm.value(), "inverse bind matrices", &user)?;
            let count = root.accessors[ibm.value()].count.0;
            if count as usize != skin.joints.len() {
                return Err(invalid(format!(
                    "skin {s}: {count} inverse bind matrices for {} joints (one each, glTF 2.0 §3.8)",
                    skin.joints.len()
                )));
            }
        }
    }
    for (n, node) in root.nodes.iter().enumerate() {
        if let Some(s) = node.skin.map(|s| s.value()).filter(|&s| s >= root.skins.len()) {
            return Err(invalid(format!("node {n} uses skin {s}, but there are {}", root.skins.len())));
        }
    }
    Ok(())
}

/// Channels target existing nodes through existing samplers, whose accessors fit their property.
fn check_animations(root: &Root) -> Result<(), MeshError> {
    use gltf::json::animation::Property;
    for (a, animation) in root.animations.iter().enumerate() {
        for (c, channel) in animation.channels.iter().enumerate() {
            let user = format!("animation {a} channel {c}");
            let node = channel.target.node.value();
            if node >= root.nodes.len() {
                return Err(invalid(format!(
                    "{user} targets node {node}, but there are {}",
                    root.nodes.len()
                )));
            }
            let s = channel.sampler.value();
            let sampler = animation.samplers.get(s).ok_or_else(|| {
                invalid(format!(
                    "{user} uses sampler {s}, but the animation has {}",
                    animation.samplers.len()
                ))
            })?;
            let property = match channel.target.path {
                Checked::Valid(Property::Translation) => "translation",
                Checked::Valid(Property::Rotation) => "rotation",
                Checked::Valid(Property::Scale) => "scale",
                Checked::Valid(Property::MorphTargetWeights) => "weights",
                Checked::Invalid => return Err(invalid(format!("{user}: unknown target path"))),
            };
            if matches!(sampler.interpolation, Checked::Invalid) {
                return Err(invalid(format!("{user}: unknown interpolation")));
            }
            check_accessor(root, sampler.input.value(), "key times", &user)?;
            check_accessor(root, sampler.output.value(), property, &user)?;
        }
    }
    Ok(())
}

/// Everything above, on the document's JSON.
pub fn check_json(root: &Root) -> Result<(), MeshError> {
    check_meshes(root)?;
    check_nodes(root)?;
    check_skins(root)?;
    check_animations(root)?;
    super::budget::check_gltf(root)
}
