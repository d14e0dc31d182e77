//! Each strand's root motion on a deforming surface (docs/METHOD.md, "Strand dynamics": every strand is pushed
//! by the motion of its own root): the rest tips p0 measured on each frame's positions, and the
//! root acceleration from their last three frames. A clip (`SkinnedMotion`) and a host engine's
//! skeleton (`HostSkin`) pose the surface; this follows it.

use glam::{Vec2, Vec3};

use super::StrandSystem;
use crate::input::mesh::{triangles, Mesh};

pub(crate) struct RootMotion {
    indices: Vec<u32>,
    fur_length: f32,
    /// The groom's comb per triangle, in the triangle's frame (empty: upright).
    leans: Vec<Vec2>,
    /// The rest tips at the two frames before the latest, with their times.
    previous: Option<(f32, Vec<Vec3>)>,
    /// The latest frame: its time, rest tips, and the face normals and rest directions.
    current: (f32, Vec<Vec3>),
    frames: Vec<(Vec3, Vec3)>,
}

impl RootMotion {
    /// Measured on `positions` (render vertices of `mesh`) at time `t`.
    pub fn new(mesh: &Mesh, fur_length: f32, leans: Vec<Vec2>, t: f32, positions: &[Vec3]) -> RootMotion {
        let mut root = RootMotion {
            indices: mesh.indices.clone(),
            fur_length,
            leans,
            previous: None,
            current: (t, Vec::new()),
            frames: Vec::new(),
        };
        root.measure(t, positions);
        root
    }

    pub fn set_leans(&mut self, leans: Vec<Vec2>) {
        self.leans = leans;
    }

    /// The latest frame's time.
    pub fn time(&self) -> f32 {
        self.current.0
    }

    /// Whether the next step has no earlier frame to measure against.
    pub fn first_step(&self) -> bool {
        self.previous.is_none()
    }

    /// Rest tips on `positions`, without changing the state.
    pub fn tips(&self, positions: &[Vec3]) -> Vec<Vec3> {
        rest_tips(positions, &self.indices, self.fur_length, &self.leans).0
    }

    /// The frame before the first, extrapolated from the one after it (`ahead`, one step of `dt`
    /// on): the fur moves with the skin from the start, with no root acceleration.
    pub fn extrapolate_back(&mut self, dt: f32, ahead: &[Vec3]) {
        let before = self.current.1.iter().zip(ahead).map(|(now, next)| *now * 2.0 - *next).collect();
        self.previous = Some((self.current.0 - dt, before));
    }

    fn measure(&mut self, t: f32, positions: &[Vec3]) {
        let (tips, frames) = rest_tips(positions, &self.indices, self.fur_length, &self.leans);
        self.current = (t, tips);
        self.frames = frames;
    }

    /// The strands standing on the surface as it is now.
    pub fn start(&self, strands: &mut StrandSystem, centre: Vec3) {
        let still = vec![Vec3::ZERO; self.frames.len()];
        strands.follow(&self.current.1, &self.frames, &still, self.fur_length, centre);
    }

    /// The surface stands at `positions` at time `t` (after the latest frame): every strand gets its
    /// new normal, rest tip and root acceleration, measured over the last three frames (at rest
    /// where there is no earlier frame).
    pub fn follow(&mut self, t: f32, positions: &[Vec3], strands: &mut StrandSystem, centre: Vec3) {
        let t0 = self.current.0;
        let dt = t - t0;
        if !(dt > 0.0) {
            return;
        }
        let previous = self.previous.take().unwrap_or_else(|| (t0 - dt, self.current.1.clone()));
        let p0 = std::mem::take(&mut self.current.1);
        self.measure(t, positions);
        let dt_before = (t0 - previous.0).max(1e-6);
        let accelerations: Vec<Vec3> = self
            .current
            .1
            .iter()
            .zip(&p0)
            .zip(&previous.1)
            .map(|((next, now), before)| {
                ((*next - *now) / dt - (*now - *before) / dt_before) * (2.0 / (dt + dt_before))
            })
            .collect();
        strands.follow(&self.current.1, &self.frames, &accelerations, self.fur_length, centre);
        self.previous = Some((t0, p0));
    }
}

/// Per triangle: p0 = centroid + L0·d, with the unit face normal n and rest direction d (n unless
/// `leans`, per triangle in its own frame, comb it; the comb follows the triangle's pose).
pub fn rest_tips(
    positions: &[Vec3],
    indices: &[u32],
    fur_length: f32,
    leans: &[Vec2],
) -> (Vec<Vec3>, Vec<(Vec3, Vec3)>) {
    triangles(indices)
        .enumerate()
        .map(|(f, tri)| {
            let p = tri.map(|i| positions[i as usize]);
            let (n, d) = crate::fur::groom::rest_direction(p, leans.get(f).copied().unwrap_or_default());
            ((p[0] + p[1] + p[2]) / 3.0 + d * fur_length, (n, d))
        })
        .unzip()
}
