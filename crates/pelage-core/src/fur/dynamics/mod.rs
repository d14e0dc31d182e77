//! Strand dynamics (docs/METHOD.md, "Strand dynamics (β)"): one mass-spring strand per triangle, its tip p pulled
//! toward the rest tip p0 = p_root + L0·n (L0·d where a groom combs the rest direction d), pushed by gravity, wind and the inertial forces of the
//! object's own motion, and constrained after every step to ‖p − p_root‖ ≤ L0 and (p − p_root)·n ≥ 0.
//!
//! State lives in the model frame as q = (p − p0)/L0 (fur lengths) and its velocity, in flat arrays.
//! Each substep integrates the linear spring-damper implicitly (backward Euler, closed form per
//! strand): unconditionally stable, and it never adds energy.

mod blocks;
mod carry;
mod forcing;
mod host_motion;
mod host_skin;
mod kernel;
mod root_motion;
mod settings;
mod simulation;
mod skinned;
mod wind;

pub use carry::VertexCarry;
pub use forcing::Forcing;
pub use host_motion::TransformTracker;
pub use host_skin::HostSkin;
pub use root_motion::rest_tips;
pub use settings::{DynamicsConfig, WindConfig};
pub use simulation::{FurSimulation, ManualMotion, SimulationError};
pub use skinned::SkinnedMotion;
pub use wind::Gusts;

use blocks::{get, put, RestBlock, StateBlock, LANES};
use kernel::Kernel;

use glam::Vec3;
use rayon::prelude::*;

use crate::input::mesh::{triangles, Mesh};

/// How a step of `dt` seconds is split: equal substeps no longer than `substep`, at most 240 of
/// them (backward Euler stays stable at any length). Nothing for a dt that is not positive.
pub fn substeps(dt: f32, substep: f32) -> (usize, f32) {
    if !(dt > 0.0) || !dt.is_finite() {
        return (0, 0.0);
    }
    let count = (dt / substep.max(1e-5)).ceil().clamp(1.0, 240.0) as usize;
    (count, dt / count as f32)
}

/// All strands of a mesh, one per triangle.
pub struct StrandSystem {
    state: Vec<StateBlock>,
    rest: Vec<RestBlock>,
    count: usize,
    gusts: Gusts,
    time: f32,
}

/// Per triangle of the rest mesh, its strand at rest: the face normal n, the rest direction d
/// (combed by `leans`, `groom::rest_direction`) and the rest tip x = (root − centre)/L0 + d.
fn rest_frames<'a>(
    mesh: &'a Mesh,
    leans: &'a [glam::Vec2],
    centre: Vec3,
    l0: f32,
) -> impl Iterator<Item = (Vec3, Vec3, Vec3)> + 'a {
    triangles(&mesh.indices).enumerate().map(move |(f, tri)| {
        let p = tri.map(|i| mesh.positions[i as usize]);
        let (n, d) = crate::fur::groom::rest_direction(p, leans.get(f).copied().unwrap_or_default());
        let root = (p[0] + p[1] + p[2]) / 3.0;
        (n, d, (root - centre) / l0 + d)
    })
}

impl StrandSystem {
    /// Strands at rest on every triangle, along the normals; `centre` is where the object rotates
    /// about.
    pub fn new(mesh: &Mesh, fur_length: f32, centre: Vec3, wind: &WindConfig) -> StrandSystem {
        StrandSystem::combed(mesh, fur_length, centre, wind, &[])
    }

    /// Strands at rest on every triangle, leaning as `leans` says (per triangle, in its own frame:
    /// `groom::face_leans`; empty = upright): p0 = p_root + L0·d, d = `groom::rest_direction`.
    pub fn combed(
        mesh: &Mesh,
        fur_length: f32,
        centre: Vec3,
        wind: &WindConfig,
        leans: &[glam::Vec2],
    ) -> StrandSystem {
        let l0 = fur_length.max(1e-12);
        let frames: Vec<(Vec3, Vec3, Vec3)> = rest_frames(mesh, leans, centre, l0).collect();
        let count = frames.len();
        let radius = mesh.bounds().radius().max(1e-12) / l0;
        let gusts = Gusts::new(wind, radius);
        let blocks = count.div_ceil(LANES);
        let zero = [[0.0; LANES]; 3];
        let mut rest =
            vec![
                RestBlock { n: zero, d: zero, x: zero, a: zero, gust: [[0.0; LANES]; 2 * wind::WAVES] };
                blocks
            ];
        for (i, &(n, d, x)) in frames.iter().enumerate() {
            let block = &mut rest[i / LANES];
            put(&mut block.n, i % LANES, n);
            put(&mut block.d, i % LANES, d);
            put(&mut block.x, i % LANES, x);
            for (k, c) in gusts.coefficients_at(x).into_iter().enumerate() {
                block.gust[k][i % LANES] = c;
            }
        }
        // Padding lanes get a valid normal so the constraints stay finite there.
        for i in count..blocks * LANES {
            put(&mut rest[i / LANES].n, i % LANES, Vec3::Y);
            put(&mut rest[i / LANES].d, i % LANES, Vec3::Y);
        }
        StrandSystem { state: vec![StateBlock { q: zero, v: zero }; blocks], rest, count, gusts, time: 0.0 }
    }

    /// Combs the strands anew (a brush changed the direction map): each keeps its offset q from
    /// the new rest tip, so the comb takes over smoothly at the next steps.
    pub fn recomb(&mut self, mesh: &Mesh, fur_length: f32, centre: Vec3, leans: &[glam::Vec2]) {
        for (f, (_, d, x)) in
            rest_frames(mesh, leans, centre, fur_length.max(1e-12)).enumerate().take(self.count)
        {
            let block = &mut self.rest[f / LANES];
            put(&mut block.d, f % LANES, d);
            put(&mut block.x, f % LANES, x);
        }
    }

    /// Strands.
    pub fn len(&self) -> usize {
        self.count
    }

    /// No strands.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// q = (p − p0)/L0 of one strand.
    pub fn offset(&self, strand: usize) -> Vec3 {
        get(&self.state[strand / LANES].q, strand % LANES)
    }

    /// A strand's tip velocity.
    pub fn velocity(&self, strand: usize) -> Vec3 {
        get(&self.state[strand / LANES].v, strand % LANES)
    }

    /// A strand's rest normal.
    pub fn normal(&self, strand: usize) -> Vec3 {
        get(&self.rest[strand / LANES].n, strand % LANES)
    }

    /// The unit rest direction d: p0 = p_root + L0·d (the normal unless combed).
    pub fn direction(&self, strand: usize) -> Vec3 {
        get(&self.rest[strand / LANES].d, strand % LANES)
    }

    /// Rest tip relative to the rotation centre, in fur lengths.
    pub fn rest_tip(&self, strand: usize) -> Vec3 {
        get(&self.rest[strand / LANES].x, strand % LANES)
    }

    /// Every strand's tip offset from rest.
    pub fn offsets(&self) -> Vec<Vec3> {
        (0..self.count).map(|i| self.offset(i)).collect()
    }

    /// Seconds simulated.
    pub fn time(&self) -> f32 {
        self.time
    }

    /// Per-strand root motion from a deforming surface (a skinned or morphing mesh): each strand's
    /// rest tip p0 (mesh units), its face normal and rest direction, and p0's acceleration (mesh
    /// units/s²), all in the model frame. q stays the offset from the moving p0, so the strand feels −p̈0 as an inertial
    /// force, and both constraints hold against the new normal from the next substep on. The
    /// gusts keep the coefficients of the rest positions (wind varies over metres, limbs move less).
    pub fn follow(
        &mut self,
        rest_tips: &[Vec3],
        frames: &[(Vec3, Vec3)],
        accelerations: &[Vec3],
        fur_length: f32,
        centre: Vec3,
    ) {
        let l0 = fur_length.max(1e-12);
        for i in 0..self.count.min(rest_tips.len()).min(frames.len()).min(accelerations.len()) {
            let block = &mut self.rest[i / LANES];
            put(&mut block.n, i % LANES, frames[i].0);
            put(&mut block.d, i % LANES, frames[i].1);
            put(&mut block.x, i % LANES, (rest_tips[i] - centre) / l0);
            put(&mut block.a, i % LANES, -accelerations[i] / l0);
        }
    }

    /// Sets one strand's state (tests and interactive tools); the constraints apply at the next step.
    pub fn set_state(&mut self, strand: usize, offset: Vec3, velocity: Vec3) {
        let block = &mut self.state[strand / LANES];
        put(&mut block.q, strand % LANES, offset);
        put(&mut block.v, strand % LANES, velocity);
    }

    /// Advances by `dt` seconds in equal substeps no longer than `config.substep`; a very long dt is
    /// capped at 240 substeps (backward Euler stays stable at any substep length).
    pub fn step(&mut self, config: &DynamicsConfig, dt: f32, forcing: &Forcing) {
        let (count, h) = substeps(dt, config.substep);
        for _ in 0..count {
            self.time += h;
            self.substep(config, h, &Forcing { time: self.time, ..*forcing });
        }
    }

    /// One backward-Euler substep of every strand, then the constraints (blocks in parallel).
    pub fn substep(&mut self, config: &DynamicsConfig, h: f32, f: &Forcing) {
        let kernel = Kernel::new(config, h, f, &self.gusts);
        self.state
            .par_iter_mut()
            .with_min_len(64)
            .zip(self.rest.par_iter())
            .for_each(|(s, r)| kernel.run(s, r));
    }

    /// ½m‖v‖² + ½k‖q‖² summed over strands (fur-length units): what damping may only take away.
    pub fn energy(&self, config: &DynamicsConfig) -> f64 {
        (0..self.count)
            .map(|i| {
                0.5 * (config.mass * self.velocity(i).length_squared()
                    + config.stiffness * self.offset(i).length_squared()) as f64
            })
            .sum()
    }
}

#[cfg(test)]
mod tests;
