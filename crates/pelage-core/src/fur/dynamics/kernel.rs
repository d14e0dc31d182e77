//! The strand substep's inner loop: backward Euler for every strand of a block, lane-wise, then the
//! two constraints.

use glam::Vec3;

use super::blocks::{RestBlock, StateBlock, LANES};
use super::forcing::Forcing;
use super::settings::DynamicsConfig;
use super::wind::{self, Gusts};

/// Everything one substep needs, folded into per-substep constants: the acceleration of a strand is
/// a0 + gust·g + M·x + C·v, with M = −([α]× + [ω]×²) (Euler and centrifugal) and C = −2[ω]× (Coriolis).
pub(super) struct Kernel {
    h: f32,
    k_over_m: f32,
    denominator: f32,
    uniform: Vec3,
    gust_wind: Vec3,
    gust_phase: [f32; 2 * wind::WAVES],
    m: glam::Mat3,
    c: glam::Mat3,
    /// The CPU has AVX2 (asked once per substep, not once per block).
    #[cfg(target_arch = "x86_64")]
    avx2: bool,
}

fn skew(w: Vec3) -> glam::Mat3 {
    glam::Mat3::from_cols(Vec3::new(0.0, w.z, -w.y), Vec3::new(-w.z, 0.0, w.x), Vec3::new(w.y, -w.x, 0.0))
}

impl Kernel {
    pub(super) fn new(config: &DynamicsConfig, h: f32, f: &Forcing, gusts: &Gusts) -> Kernel {
        let (k, m, c) = (config.stiffness.max(0.0), config.mass.max(1e-6), config.damping.max(0.0));
        let (w, a) = (skew(f.angular_velocity), skew(f.angular_acceleration));
        Kernel {
            h,
            k_over_m: k / m,
            denominator: 1.0 / (1.0 + h * c / m + h * h * k / m),
            uniform: f.uniform,
            gust_wind: f.gust_wind * f.gusts,
            gust_phase: gusts.phase(f.time),
            m: -(a + w * w),
            c: w * -2.0,
            #[cfg(target_arch = "x86_64")]
            avx2: std::arch::is_x86_feature_detected!("avx2"),
        }
    }

    /// Lane-wise over one block, one quantity at a time across the lanes, with no branch: each
    /// loop is straight-line over `LANES` floats, so it vectorizes. Written strand by strand,
    /// with a short-circuiting `||` deciding whether the constraint moved the tip, it did not:
    /// 31 ns a strand on one thread (9× a copy of its state); 7 ns vectorized, 4 ns on AVX2.
    pub(super) fn run(&self, s: &mut StateBlock, r: &RestBlock) {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: this CPU has AVX2, checked just above.
            return unsafe { self.run_avx2(s, r) };
        }
        self.run_lanes(s, r)
    }

    /// `run_lanes` compiled for AVX2's eight lanes, where the CPU has it (the binary's baseline
    /// x86-64 has four). The same result to the bit: Rust never fuses a multiply and an add.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2(&self, s: &mut StateBlock, r: &RestBlock) {
        self.run_lanes(s, r)
    }

    #[inline(always)]
    fn run_lanes(&self, s: &mut StateBlock, r: &RestBlock) {
        let (m, c) = (self.m.to_cols_array(), self.c.to_cols_array());
        let mut gust = [0.0; LANES];
        for w in 0..wind::WAVES {
            let (cos, sin) = (self.gust_phase[2 * w], self.gust_phase[2 * w + 1]);
            for i in 0..LANES {
                gust[i] += r.gust[2 * w][i] * cos + r.gust[2 * w + 1][i] * sin;
            }
        }
        for g in &mut gust {
            *g *= 1.0 / wind::WAVES as f32;
        }
        let (uniform, gust_wind) = (self.uniform.to_array(), self.gust_wind.to_array());
        let mut q_next = [[0.0; LANES]; 3];
        let mut vel = [[0.0; LANES]; 3];
        for a in 0..3 {
            for i in 0..LANES {
                let acc = uniform[a]
                    + r.a[a][i]
                    + gust_wind[a] * gust[i]
                    + m[a] * r.x[0][i]
                    + m[3 + a] * r.x[1][i]
                    + m[6 + a] * r.x[2][i]
                    + c[a] * s.v[0][i]
                    + c[3 + a] * s.v[1][i]
                    + c[6 + a] * s.v[2][i];
                vel[a][i] = (s.v[a][i] + self.h * (acc - s.q[a][i] * self.k_over_m)) * self.denominator;
                q_next[a][i] = s.q[a][i] + self.h * vel[a][i];
            }
        }
        // Constrain d = rest + q (rest = n unless combed). Unconstrained, q stays as computed (it
        // keeps its precision: it is small next to n); constrained, q = d − rest exactly — adding
        // the correction to a huge q_next (forces of 10⁴ fur lengths/s²) cancelled away the
        // precision and let the strand stretch by 0.1 % (found by the random-configuration test).
        for i in 0..LANES {
            let rest = [r.d[0][i], r.d[1][i], r.d[2][i]];
            let before = [rest[0] + q_next[0][i], rest[1] + q_next[1][i], rest[2] + q_next[2][i]];
            let mut d = before;
            let mut v = [vel[0][i], vel[1][i], vel[2][i]];
            constrain(&mut d, &mut v, [r.n[0][i], r.n[1][i], r.n[2][i]]);
            let moved = (d[0] != before[0]) | (d[1] != before[1]) | (d[2] != before[2]);
            for a in 0..3 {
                s.q[a][i] = if moved { d[a] - rest[a] } else { q_next[a][i] };
                s.v[a][i] = v[a];
            }
        }
    }
}

/// docs/METHOD.md's two constraints on d = p − p_root = rest + q (in fur lengths): the tip stays in the upper
/// hemisphere, and the strand never stretches. Projection onto this convex set never moves the tip
/// away from p0, and only outward velocity is removed, so neither adds energy. Branch-free.
#[inline(always)]
fn constrain(d: &mut [f32; 3], v: &mut [f32; 3], n: [f32; 3]) {
    let dot = |a: &[f32; 3], b: &[f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let below = dot(d, &n).min(0.0);
    let sinking = if below < 0.0 { dot(v, &n).min(0.0) } else { 0.0 };
    for a in 0..3 {
        d[a] -= n[a] * below;
        v[a] -= n[a] * sinking;
    }
    let length = dot(d, d).sqrt();
    let scale = if length > 1.0 { 1.0 / length } else { 1.0 };
    let mut radial = 0.0;
    for a in 0..3 {
        d[a] *= scale;
        radial += v[a] * d[a];
    }
    let stretching = if length > 1.0 { radial.max(0.0) } else { 0.0 };
    for a in 0..3 {
        v[a] -= d[a] * stretching;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::hash2;

    /// AVX2 or not, a block steps to the same bits: the vector width must not change the fur.
    #[test]
    fn every_code_path_steps_a_block_to_the_same_bits() {
        let config = DynamicsConfig::default();
        let gusts = Gusts::new(&config.wind, 1.0);
        let kernel = Kernel::new(&config, config.substep, &Forcing::benchmark(), &gusts);
        let value = |k: i32, i: usize| 2.0 * hash2(k, i as i32, 7) - 1.0;
        let lanes = |k: i32| std::array::from_fn(|i| value(k, i));
        let lanes3 = |k: i32| [lanes(3 * k), lanes(3 * k + 1), lanes(3 * k + 2)];
        let rest = RestBlock {
            n: lanes3(0),
            d: lanes3(1),
            x: lanes3(2),
            a: lanes3(3),
            gust: std::array::from_fn(|w| lanes(20 + w as i32)),
        };
        let state = StateBlock { q: lanes3(4), v: lanes3(5) };
        let (mut dispatched, mut baseline) = (state, state);
        for _ in 0..10 {
            kernel.run(&mut dispatched, &rest);
            kernel.run_lanes(&mut baseline, &rest);
        }
        let bits = |s: &StateBlock| s.q.iter().chain(&s.v).flatten().map(|f| f.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&dispatched), bits(&baseline));
        assert_ne!(bits(&dispatched), bits(&state), "the block did not move");
    }
}
