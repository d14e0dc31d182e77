//! A surface a host engine poses with its own skeleton (a Bevy `SkinnedMesh`): each step the host
//! reports its nodes' matrices, the same `Deformer` a clip uses puts the mesh in that pose, and
//! the strands' roots follow it (`RootMotion`), so the fur swings with the character's limbs.

use glam::{Vec2, Vec3};

use super::root_motion::RootMotion;
use super::StrandSystem;
use crate::input::animation::{Deformer, Pose, Surface};
use crate::input::mesh::Mesh;

/// A skin the host poses (an engine's joints): the surface it deforms, and each strand root's motion.
pub struct HostSkin {
    deformer: Deformer,
    root: RootMotion,
    surface: Surface,
}

/// Why a host's pose does not fit the mesh's rig.
fn check(pose: &Pose, nodes: usize) -> Result<(), String> {
    if pose.globals.len() != nodes || pose.weights.len() != nodes {
        return Err(format!(
            "a pose of {} node matrices and {} weight lists for a rig of {nodes} nodes: give one of each per node",
            pose.globals.len(),
            pose.weights.len()
        ));
    }
    if !pose.globals.iter().all(|m| m.is_finite()) {
        return Err("a pose with a non-finite node matrix".into());
    }
    Ok(())
}

impl HostSkin {
    /// The mesh's rig (`Mesh::rig`) posed at `pose` at time `t`, where the strands start; None for
    /// a mesh without one, an error for a pose that does not fit it.
    pub fn new(
        mesh: &Mesh,
        fur_length: f32,
        leans: Vec<Vec2>,
        t: f32,
        pose: &Pose,
    ) -> Result<HostSkin, String> {
        let rig = mesh.rig.clone().ok_or("the mesh has no skeleton to pose (Mesh::rig)")?;
        check(pose, rig.nodes.len())?;
        let deformer = Deformer::new(rig, mesh);
        let mut surface = Surface::default();
        deformer.deform(pose, &mut surface);
        let root = RootMotion::new(mesh, fur_length, leans, t, &surface.positions);
        Ok(HostSkin { deformer, root, surface })
    }

    /// Whether `pose` fits the rig: one matrix and one weight list per node, all finite.
    pub fn fits(&self, pose: &Pose) -> Result<(), String> {
        check(pose, self.deformer.rig().nodes.len())
    }

    /// The surface in the latest pose, positions and frames (what the renderer draws).
    pub fn surface(&self) -> &Surface {
        &self.surface
    }

    /// The groom's leans, per face, for the roots.
    pub fn set_leans(&mut self, leans: Vec<Vec2>) {
        self.root.set_leans(leans);
    }

    /// The strands standing on the surface as it is now.
    pub fn start(&self, strands: &mut StrandSystem, centre: Vec3) {
        self.root.start(strands, centre);
    }

    /// The host's pose at time `t`: the surface deformed into it, and every strand's root motion
    /// from the last three poses. A pose that does not fit the rig changes nothing.
    pub fn follow(
        &mut self,
        t: f32,
        pose: &Pose,
        strands: &mut StrandSystem,
        centre: Vec3,
    ) -> Result<(), String> {
        self.fits(pose)?;
        if !(t > self.root.time()) {
            return Ok(());
        }
        self.deformer.deform(pose, &mut self.surface);
        self.root.follow(t, &self.surface.positions, strands, centre);
        Ok(())
    }
}
