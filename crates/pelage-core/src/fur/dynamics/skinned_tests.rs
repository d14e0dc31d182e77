//! Strands on a skinned strip whose bone swings: tips trail their roots and settle, and no tip
//! breaks either constraint against the deformed normal.

use std::sync::Arc;

use glam::{Quat, Vec3};

use super::*;
use crate::fur::dynamics::rest_tips;
use crate::fur::dynamics::{DynamicsConfig, Forcing};
use crate::input::animation::{AnimationConfig, Channel, Clip, Curve, Interpolation, Property};

const DT: f32 = 1.0 / 60.0;

/// simple_skin's strip with its clip replaced: joint 2 (at y = 1) turns about `axis` with constant
/// angular acceleration `alpha` for `swing` seconds, then stops dead and holds.
fn swinging_strip(axis: Vec3, alpha: f32, swing: f32) -> Mesh {
    let mut mesh = Mesh::load(&crate::input::test_models::shared("gltf/simple_skin.gltf")).unwrap();
    let mut rig = (**mesh.rig.as_ref().unwrap()).clone();
    let mut times: Vec<f32> = (0..=(swing / DT).round() as usize).map(|k| k as f32 * DT).collect();
    times.push(30.0);
    let values: Vec<f32> = times
        .iter()
        .flat_map(|&t| Quat::from_axis_angle(axis, 0.5 * alpha * t.min(swing).powi(2)).to_array())
        .collect();
    let curve = Curve::new(times, values, 4, Interpolation::Linear, true).unwrap();
    rig.clips = vec![Clip {
        name: "swing".into(),
        duration: 30.0,
        channels: vec![Channel { node: 2, property: Property::Rotation, curve }],
    }];
    mesh.rig = Some(Arc::new(rig));
    mesh
}

struct Run {
    mesh: Mesh,
    strands: StrandSystem,
    motion: SkinnedMotion,
    config: DynamicsConfig,
    fur_length: f32,
    centre: Vec3,
}

impl Run {
    fn new(mesh: Mesh) -> Run {
        let config = DynamicsConfig { gravity: [0.0; 3], ..Default::default() };
        let fur_length = 0.12 * mesh.bounds().radius();
        let centre = mesh.bounds().center();
        let mut strands = StrandSystem::new(&mesh, fur_length, centre, &config.wind);
        let clip = AnimationConfig { clip: Some("swing".into()), speed: 1.0 };
        let motion = SkinnedMotion::new(&mesh, &clip, fur_length, Vec::new()).unwrap().unwrap();
        motion.start(&mut strands, centre);
        Run { mesh, strands, motion, config, fur_length, centre }
    }

    /// One frame: the surface moves on, then the strands step; returns the strands' rest tips.
    fn frame(&mut self, t: f32) -> Vec<Vec3> {
        self.motion.advance_to(t, &mut self.strands, self.centre);
        self.strands.step(&self.config, DT, &Forcing::NONE);
        let (tips, frames) = rest_tips(self.motion.positions(), &self.mesh.indices, self.fur_length, &[]);
        for (i, (n, _)) in frames.iter().enumerate() {
            let (q, strand_normal) = (self.strands.offset(i), self.strands.normal(i));
            assert!(
                (strand_normal - *n).length() < 1e-5,
                "strand {i} stands on the deformed normal at t = {t}"
            );
            let d = *n + q;
            assert!(d.length() <= 1.0 + 1e-4, "t = {t}: strand {i} stretched to {}", d.length());
            assert!(
                d.dot(*n) >= -1e-4,
                "t = {t}: strand {i}'s tip went {} fur lengths into the skin",
                -d.dot(*n)
            );
        }
        tips
    }
}

#[test]
fn tips_trail_their_roots_and_settle_after_the_bone_stops() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    let mut run = Run::new(swinging_strip(Vec3::Z, 0.5, 1.0));
    let mut history: Vec<Vec<Vec3>> = vec![run.frame(DT)];
    let (mut cosines, mut gains) = (Vec::new(), Vec::new());
    let mut peak = 0.0f32;
    for frame in 2..=240 {
        let t = frame as f32 * DT;
        history.push(run.frame(t));
        let n = history.len();
        // The rest tips' acceleration over the last frames, measured here from the surface alone.
        if n >= 3 && (0.6..0.95).contains(&t) {
            for i in 0..run.strands.len() {
                let a = (history[n - 1][i] - 2.0 * history[n - 2][i] + history[n - 3][i])
                    / (DT * DT)
                    / run.fur_length;
                let q = run.strands.offset(i);
                if a.length() > 1.0 {
                    cosines.push(q.dot(a) / (q.length() * a.length()).max(1e-12));
                    gains.push(q.length() * run.config.stiffness / run.config.mass / a.length());
                }
            }
        }
        peak = peak.max((0..run.strands.len()).map(|i| run.strands.offset(i).length()).fold(0.0, f32::max));
    }
    assert!(cosines.len() > 20, "the upper strands accelerate: {} samples", cosines.len());
    let mean_cos = cosines.iter().sum::<f32>() / cosines.len() as f32;
    let mean_gain = gains.iter().sum::<f32>() / gains.len() as f32;
    assert!(mean_cos < -0.9, "tips point against their roots' acceleration: mean cos {mean_cos}");
    assert!((0.5..1.5).contains(&mean_gain), "and lag by about a/ω² ({mean_gain})");
    assert!(peak > 0.02, "the lag is visible: {peak} fur lengths");
    let after = (0..run.strands.len()).map(|i| run.strands.offset(i).length()).fold(0.0, f32::max);
    assert!(
        after < 0.01 * peak,
        "three seconds after the bone stopped the fur is still moving ({after} of {peak})"
    );
}

#[test]
fn a_fast_swing_never_pushes_fur_through_the_skin() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    // About x the upper strip turns its normals too: 100 rad/s², then a dead stop at 25 rad/s.
    let mut run = Run::new(swinging_strip(Vec3::X, 100.0, 0.25));
    let mut moved = 0.0f32;
    for frame in 1..=90 {
        run.frame(frame as f32 * DT);
        moved = moved.max((0..run.strands.len()).map(|i| run.strands.offset(i).length()).fold(0.0, f32::max));
    }
    assert!(moved > 0.3, "the swing throws the fur about ({moved} fur lengths)");
}

#[test]
fn the_whole_surface_follows_each_frame_once_asked_for() {
    crate::needs_shared_models!("gltf/simple_skin.gltf");
    // Once the CPU path asks for frames, each frame deforms once into the same buffers: the
    // surface is the current pose's, and its positions are the strands' roots.
    let mut run = Run::new(swinging_strip(Vec3::Z, 4.0, 1.0));
    run.frame(DT);
    let first = run.motion.surface().positions.clone();
    let mut fresh = crate::input::animation::Surface::default();
    for k in 2..30 {
        run.frame(k as f32 * DT);
    }
    let deformer = crate::input::animation::Deformer::new(run.mesh.rig.clone().unwrap(), &run.mesh);
    deformer.deform(run.motion.pose(), &mut fresh);
    let surface = run.motion.surface();
    assert_ne!(surface.positions, first, "the surface stayed at the first frame");
    assert_eq!(surface.positions, fresh.positions);
    assert_eq!(surface.normals, fresh.normals);
    assert_eq!(run.motion.positions(), &surface.positions[..]);
}
