//! What one mesh file may hold: one budget per kind of thing a loader allocates for,
//! checked against the counts a file declares (glTF accessors, PLY element counts) before anything
//! is read, or as an OBJ's lines arrive. The sums use checked arithmetic: a count that overflows
//! is over budget. The largest shared models (190 k vertices, 375 k triangles) are far inside.

use super::MeshError;

/// Vertex positions, over all of a file's primitives.
pub const MAX_VERTICES: u64 = 1 << 25;
/// Triangles (or face corners / 3), over all primitives.
pub const MAX_TRIANGLES: u64 = 1 << 25;
/// Joints, over all skins.
pub const MAX_JOINTS: u64 = 1 << 16;
/// Morph targets of one mesh.
pub const MAX_MORPH_TARGETS: u64 = 256;
/// Morph deltas (targets × vertices), over all meshes.
pub const MAX_MORPH_DELTAS: u64 = 1 << 26;
/// Key frames (key times plus their values), over all animation channels.
pub const MAX_KEYFRAMES: u64 = 1 << 26;

/// A running sum of one kind of thing against its budget.
pub struct Tally {
    what: &'static str,
    cap: u64,
    total: u64,
}

impl Tally {
    pub fn new(what: &'static str, cap: u64) -> Tally {
        Tally { what, cap, total: 0 }
    }

    /// Adds `count` (`times` over); refused once over the budget, naming it.
    pub fn add(&mut self, count: u64, times: u64) -> Result<(), MeshError> {
        let total = count.checked_mul(times).and_then(|n| n.checked_add(self.total));
        match total.filter(|&n| n <= self.cap) {
            Some(n) => {
                self.total = n;
                Ok(())
            }
            None => Err(MeshError::Invalid(format!(
                "more than {} {} (at least {}): more than a mesh file may hold",
                self.cap,
                self.what,
                total.map_or_else(|| "an overflowing count".to_string(), |n| n.to_string())
            ))),
        }
    }
}

/// A glTF document's declared counts against every budget, before any buffer is read.
pub fn check_gltf(root: &gltf::json::Root) -> Result<(), MeshError> {
    use gltf::json::validation::Checked;
    use gltf::json::{accessor::Accessor, mesh::Semantic, Index};
    let count = |a: &Index<Accessor>| root.accessors.get(a.value()).map_or(0, |a| a.count.0);
    let (mut vertices, mut triangles) =
        (Tally::new("vertices", MAX_VERTICES), Tally::new("triangles", MAX_TRIANGLES));
    let mut deltas = Tally::new("morph deltas (targets × vertices)", MAX_MORPH_DELTAS);
    for mesh in &root.meshes {
        let mut targets = Tally::new("morph targets in one mesh", MAX_MORPH_TARGETS);
        targets.add(
            mesh.primitives.iter().map(|p| p.targets.as_ref().map_or(0, Vec::len)).max().unwrap_or(0) as u64,
            1,
        )?;
        for primitive in &mesh.primitives {
            let n = primitive.attributes.get(&Checked::Valid(Semantic::Positions)).map_or(0, count);
            vertices.add(n, 1)?;
            triangles.add(primitive.indices.as_ref().map_or(n, count) / 3, 1)?;
            deltas.add(n, primitive.targets.as_ref().map_or(0, Vec::len) as u64)?;
        }
    }
    let mut joints = Tally::new("joints", MAX_JOINTS);
    for skin in &root.skins {
        joints.add(skin.joints.len() as u64, 1)?;
    }
    let mut keys = Tally::new("key frames (times and values)", MAX_KEYFRAMES);
    for sampler in root.animations.iter().flat_map(|a| &a.samplers) {
        keys.add(count(&sampler.input), 1)?;
        keys.add(count(&sampler.output), 1)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tally_refuses_past_its_budget_and_on_overflow() {
        let mut vertices = Tally::new("vertices", 10);
        vertices.add(4, 2).unwrap();
        vertices.add(2, 1).unwrap();
        let over = vertices.add(1, 1).unwrap_err().to_string();
        assert!(over.contains("more than 10 vertices (at least 11)"), "{over}");
        let overflow = Tally::new("joints", u64::MAX).add(u64::MAX, 2).unwrap_err().to_string();
        assert!(overflow.contains("an overflowing count"), "{overflow}");
    }
}
