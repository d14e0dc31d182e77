//! Gusts: smooth, seeded noise over space and time, as a sum of a few travelling waves. Each strand
//! keeps sin and cos of its wave phases, so a step costs a few multiplies instead of sines:
//! the mean of sin(k·x + ωt + φ) = sin(k·x)cos(ωt + φ) + cos(k·x)sin(ωt + φ).

use glam::Vec3;

use super::settings::WindConfig;
use crate::rng::Rng;

pub(super) const WAVES: usize = 3;

/// The wind's gusts: a few seeded travelling waves over the surface.
pub struct Gusts {
    /// Wave vector of each wave, per fur length.
    vectors: [Vec3; WAVES],
    /// Angular frequency and phase offset of each wave.
    waves: [(f32, f32); WAVES],
}

impl Gusts {
    /// `radius` (the mesh's bounding radius) in fur lengths.
    pub fn new(wind: &WindConfig, radius: f32) -> Gusts {
        let mut rng = Rng::new(wind.seed);
        let wavelength = (wind.gust_scale.max(1e-3) * radius).max(1e-6);
        let mut vectors = [Vec3::ZERO; WAVES];
        let mut waves = [(0.0, 0.0); WAVES];
        for i in 0..WAVES {
            let dir = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
                .normalize_or(Vec3::X);
            vectors[i] = dir * (std::f32::consts::TAU / (wavelength * rng.range(0.7, 1.3)));
            waves[i] = (
                std::f32::consts::TAU * wind.gust_frequency * rng.range(0.7, 1.3),
                rng.range(0.0, std::f32::consts::TAU),
            );
        }
        Gusts { vectors, waves }
    }

    /// sin and cos of k_i·x for each wave, at a rest tip x (fur lengths): stored per strand.
    pub fn coefficients_at(&self, x: Vec3) -> [f32; 2 * WAVES] {
        let mut c = [0.0; 2 * WAVES];
        for (i, k) in self.vectors.iter().enumerate() {
            let (s, co) = k.dot(x).sin_cos();
            c[2 * i] = s;
            c[2 * i + 1] = co;
        }
        c
    }

    /// cos and sin of each wave's temporal phase at time t.
    pub fn phase(&self, t: f32) -> [f32; 2 * WAVES] {
        let mut p = [0.0; 2 * WAVES];
        for (i, &(omega, offset)) in self.waves.iter().enumerate() {
            let (s, c) = (omega * t + offset).sin_cos();
            p[2 * i] = c;
            p[2 * i + 1] = s;
        }
        p
    }
}
