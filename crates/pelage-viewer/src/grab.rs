//! The spring a grabbed object swings on (alt+drag in the viewer).

use pelage::glam::Vec3;

/// Spring that pulls a grabbed object towards the pointer and back home when let go: the object
/// accelerates smoothly, so the fur feels a swing rather than a jump.
#[derive(Default)]
pub struct Grab {
    pub target: Vec3,
    pub position: Vec3,
    pub velocity: Vec3,
}

impl Grab {
    /// Angular frequency of the spring: the object follows the pointer within about a quarter
    /// second, with no overshoot.
    const OMEGA: f32 = std::f32::consts::TAU * 2.0;

    /// Advances the critically damped spring towards the target in closed form (stable for any
    /// frame time, even a CPU renderer's half second) and returns the mean acceleration over the
    /// step, which the strands feel.
    pub fn follow(&mut self, dt: f32) -> Vec3 {
        if dt <= 0.0 {
            return Vec3::ZERO;
        }
        let w = Self::OMEGA;
        let (e0, v0) = (self.position - self.target, self.velocity);
        let b = v0 + e0 * w;
        let decay = (-w * dt).exp();
        self.position = self.target + (e0 + b * dt) * decay;
        self.velocity = (v0 - b * w * dt) * decay;
        (self.velocity - v0) / dt
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grab_spring_returns_home_without_overshoot_at_any_frame_time() {
        for dt in [1.0 / 60.0, 1.0 / 30.0, 0.5] {
            let mut grab = Grab { position: Vec3::X, ..Default::default() };
            let mut closest = f32::MAX;
            for _ in 0..(3.0 / dt) as usize {
                grab.follow(dt);
                assert!(grab.position.x >= -1e-6, "overshoot at dt {dt}: {}", grab.position.x);
                closest = closest.min(grab.position.x);
            }
            assert!(closest < 1e-3, "dt {dt}: still {closest} away after 3 s");
        }
    }
}
