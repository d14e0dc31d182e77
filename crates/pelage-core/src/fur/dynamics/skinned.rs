//! A clip playing on a skinned or morphing mesh: the surface deformed once per frame (what the
//! renderer draws), and each strand's root motion taken from it (`RootMotion`).

use std::sync::Arc;

use glam::Vec3;

use super::root_motion::RootMotion;
use super::StrandSystem;
use crate::input::animation::{clip_time, AnimationConfig, Deformer, Pose, Rig, Surface};
use crate::input::mesh::Mesh;

/// A clip playing on a skinned mesh: its pose over time, the surface it deforms, and each strand root's motion.
pub struct SkinnedMotion {
    deformer: Deformer,
    clip: usize,
    /// Playback: clip seconds per scenario second, whether the clip moves on, and the clip clock
    /// (unwrapped; the pose loops it over the clip's duration).
    pub speed: f32,
    /// (See `speed`.)
    pub playing: bool,
    clock: f32,
    /// Render-vertex positions in the latest pose (the strands' roots and the droplets' target),
    /// and the whole surface with its frames, made only when asked for: where the GPU deforms, the
    /// CPU does not carry frames it would throw away.
    positions: Vec<Vec3>,
    surface: std::sync::OnceLock<Surface>,
    /// Set once the whole surface was asked for (the CPU path): from then on each frame deforms it
    /// once, into the same buffers, and takes the positions from it instead of skinning twice.
    frames_wanted: std::sync::atomic::AtomicBool,
    /// The pose the surface is in (what a GPU deformation pass is given).
    pose: Pose,
    /// The strands' roots on the surface, frame by frame.
    root: RootMotion,
}

impl SkinnedMotion {
    /// The motion `config.clip` asks for on `mesh`, strands combed by `leans`
    /// (`groom::Groom::face_leans`); none when it asks for no clip.
    pub fn new(
        mesh: &Mesh,
        config: &AnimationConfig,
        fur_length: f32,
        leans: Vec<glam::Vec2>,
    ) -> Result<Option<SkinnedMotion>, String> {
        let rig: Option<&Arc<Rig>> = mesh.rig.as_ref();
        let (Some(clip), Some(rig)) = (config.clip_index(rig.map(|r| &**r))?, rig.cloned()) else {
            return Ok(None);
        };
        let pose = rig.pose(Some(clip), clip_time(&rig.clips[clip], 0.0, 1.0));
        let deformer = Deformer::new(rig, mesh);
        let mut positions = Vec::new();
        deformer.deform_positions(&pose, &mut positions);
        Ok(Some(SkinnedMotion {
            root: RootMotion::new(mesh, fur_length, leans, 0.0, &positions),
            deformer,
            clip,
            speed: config.speed,
            playing: true,
            clock: 0.0,
            positions,
            surface: std::sync::OnceLock::new(),
            frames_wanted: false.into(),
            pose,
        }))
    }

    /// The surface at the latest frame, positions and frames (the CPU reference; made on first use).
    pub fn surface(&self) -> &Surface {
        self.frames_wanted.store(true, std::sync::atomic::Ordering::Relaxed);
        self.surface.get_or_init(|| {
            let mut surface = Surface::default();
            self.deformer.deform(&self.pose, &mut surface);
            surface
        })
    }

    /// The render-vertex positions at the latest frame.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// The pose of the latest frame, and the rig it poses.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// The rig it plays.
    pub fn rig(&self) -> &Rig {
        self.deformer.rig()
    }

    /// Seconds into the clip now (looped over its duration).
    pub fn clip_seconds(&self) -> f32 {
        clip_time(&self.deformer.rig().clips[self.clip], self.clock, 1.0)
    }

    /// The clip's length, seconds.
    pub fn duration(&self) -> f32 {
        self.deformer.rig().clips[self.clip].duration
    }

    /// The clip's name.
    pub fn clip_name(&self) -> &str {
        &self.deformer.rig().clips[self.clip].name
    }

    /// The comb per triangle from now on (a brush changed the direction map).
    pub fn set_leans(&mut self, leans: Vec<glam::Vec2>) {
        self.root.set_leans(leans);
    }

    /// Jumps the clip to `seconds` (a scrubbed timeline); the fur feels the jump at the next step.
    pub fn seek(&mut self, seconds: f32) {
        self.clock = seconds;
    }

    /// Deforms the surface to clip clock `clock`.
    fn pose_at(&mut self, clock: f32) {
        let rig = self.deformer.rig();
        self.pose = rig.pose(Some(self.clip), clip_time(&rig.clips[self.clip], clock, 1.0));
        match self.surface.take() {
            Some(mut surface) if *self.frames_wanted.get_mut() => {
                self.deformer.deform(&self.pose, &mut surface);
                self.positions.clone_from(&surface.positions);
                self.surface = surface.into();
            }
            _ => self.deformer.deform_positions(&self.pose, &mut self.positions),
        }
    }

    /// Rest tips p0 at clip clock `clock` without changing the state.
    fn tips_at(&self, clock: f32) -> Vec<Vec3> {
        let rig = self.deformer.rig();
        let mut positions = Vec::new();
        self.deformer.deform_positions(
            &rig.pose(Some(self.clip), clip_time(&rig.clips[self.clip], clock, 1.0)),
            &mut positions,
        );
        self.root.tips(&positions)
    }

    /// The strands at the first frame: standing on the surface as it is at t = 0.
    pub fn start(&self, strands: &mut StrandSystem, centre: Vec3) {
        self.root.start(strands, centre);
    }

    /// Moves the surface on to scenario time `t` and hands every strand its new normal, rest tip and
    /// root acceleration, measured over the last three frames.
    pub fn advance_to(&mut self, t: f32, strands: &mut StrandSystem, centre: Vec3) {
        let dt = t - self.root.time();
        if !(dt > 0.0) {
            return;
        }
        let step = if self.playing { dt * self.speed } else { 0.0 };
        // The first frame extrapolates one frame back from the first step (zero root acceleration):
        // the fur settled moving with the skin, and a non-looping clip's end is not its past.
        if self.root.first_step() {
            let ahead = self.tips_at(self.clock + step);
            self.root.extrapolate_back(dt, &ahead);
        }
        self.clock += step;
        self.pose_at(self.clock);
        self.root.follow(t, &self.positions, strands, centre);
    }
}

#[cfg(test)]
#[path = "skinned_tests.rs"]
mod tests;
