//! Keyframe curves (glTF 2.0 §3.11, Appendix C): STEP, LINEAR (rotations by spherical linear
//! interpolation along the shorter arc) and CUBICSPLINE (Hermite, tangents scaled by the key gap).

use glam::{Quat, Vec4};

/// How a curve passes between its keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// The value holds until the next key.
    Step,
    /// Straight lines between keys (rotations: spherical).
    Linear,
    /// glTF's cubic Hermite spline, with in and out tangents.
    CubicSpline,
}

/// One curve: key times (strictly increasing, seconds) and `width` floats per key (3 for a
/// translation or scale, 4 for a rotation quaternion xyzw, the target count for morph weights).
/// For CUBICSPLINE each key holds in-tangent, value and out-tangent, in that order.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Key times, seconds, increasing.
    pub times: Vec<f32>,
    /// The keys' values, `width` floats a key (three a key for a spline).
    pub values: Vec<f32>,
    /// Floats per value.
    pub width: usize,
    /// How values between keys are made.
    pub interpolation: Interpolation,
    /// Rotations interpolate on the unit sphere and come out normalized.
    pub rotation: bool,
}

impl Curve {
    /// Checks what sampling relies on; the message says what is wrong (the caller names the curve).
    pub fn new(
        times: Vec<f32>,
        values: Vec<f32>,
        width: usize,
        interpolation: Interpolation,
        rotation: bool,
    ) -> Result<Curve, String> {
        if times.is_empty() || width == 0 {
            return Err("has no keys".into());
        }
        let per_key = if interpolation == Interpolation::CubicSpline { 3 * width } else { width };
        if values.len() != times.len() * per_key {
            let per_time = per_key / width;
            return Err(format!(
                "its sampler has {} key times but {} output values of {width} numbers (expected {}{})",
                times.len(),
                values.len() as f32 / width as f32,
                times.len() * per_time,
                if per_time == 3 {
                    ": CUBICSPLINE keys hold in-tangent, value, out-tangent"
                } else {
                    ": one per key time"
                }
            ));
        }
        if let Some(i) = times.iter().position(|t| !t.is_finite()) {
            return Err(format!("key time {i} is not a finite number"));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!("output value {i} is not a finite number"));
        }
        if let Some(i) = times.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!(
                "key times must increase, but key {} ({}) follows {}",
                i + 1,
                times[i + 1],
                times[i]
            ));
        }
        Ok(Curve { times, values, width, interpolation, rotation })
    }

    /// The last key's time.
    pub fn end(&self) -> f32 {
        *self.times.last().unwrap_or(&0.0)
    }

    /// The value of key `k` (the middle third of a CUBICSPLINE key).
    fn value(&self, k: usize) -> &[f32] {
        match self.interpolation {
            Interpolation::CubicSpline => &self.values[(3 * k + 1) * self.width..(3 * k + 2) * self.width],
            _ => &self.values[k * self.width..(k + 1) * self.width],
        }
    }

    fn tangent(&self, k: usize, out: bool) -> &[f32] {
        let third = if out { 2 } else { 0 };
        &self.values[(3 * k + third) * self.width..(3 * k + third + 1) * self.width]
    }

    /// The curve at time `t`, clamped to its first and last keys, into `out` (`width` floats).
    pub fn sample(&self, t: f32, out: &mut [f32]) {
        let last = self.times.len() - 1;
        let next = self.times.partition_point(|&k| k <= t);
        if next == 0 || last == 0 {
            out.copy_from_slice(self.value(0));
        } else if next > last {
            out.copy_from_slice(self.value(last));
        } else {
            let k = next - 1;
            let gap = self.times[next] - self.times[k];
            let s = (t - self.times[k]) / gap;
            match self.interpolation {
                Interpolation::Step => out.copy_from_slice(self.value(k)),
                Interpolation::Linear if self.rotation => {
                    let q = slerp(quat(self.value(k)), quat(self.value(next)), s);
                    out.copy_from_slice(&q.to_array());
                }
                Interpolation::Linear => {
                    for (o, (a, b)) in out.iter_mut().zip(self.value(k).iter().zip(self.value(next))) {
                        *o = a + (b - a) * s;
                    }
                }
                Interpolation::CubicSpline => self.hermite(k, next, s, gap, out),
            }
        }
        if self.rotation {
            let q = quat(out).normalize();
            out.copy_from_slice(&q.to_array());
        }
    }

    /// glTF Appendix C: p(s) = (2s³−3s²+1)v_k + (s³−2s²+s)·gap·b_k + (−2s³+3s²)v_k+1 + (s³−s²)·gap·a_k+1.
    fn hermite(&self, k: usize, next: usize, s: f32, gap: f32, out: &mut [f32]) {
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h10, h01, h11) =
            (2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2);
        let (v0, b0, v1, a1) =
            (self.value(k), self.tangent(k, true), self.value(next), self.tangent(next, false));
        for i in 0..self.width {
            out[i] = h00 * v0[i] + h10 * gap * b0[i] + h01 * v1[i] + h11 * gap * a1[i];
        }
    }
}

fn quat(v: &[f32]) -> Quat {
    Quat::from_vec4(Vec4::new(v[0], v[1], v[2], v[3]))
}

/// Spherical linear interpolation along the shorter arc (q and −q are one rotation).
pub fn slerp(a: Quat, b: Quat, s: f32) -> Quat {
    let (a, mut b) = (a.normalize(), b.normalize());
    let mut cos = a.dot(b);
    if cos < 0.0 {
        b = -b;
        cos = -cos;
    }
    if cos > 0.9995 {
        // Nearly parallel: the chord is the arc, and the division below would lose precision.
        return (a * (1.0 - s) + b * s).normalize();
    }
    let angle = cos.acos();
    let (wa, wb) = (((1.0 - s) * angle).sin(), (s * angle).sin());
    (a * wa + b * wb) * (1.0 / angle.sin())
}
