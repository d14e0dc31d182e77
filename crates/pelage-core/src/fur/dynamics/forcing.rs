//! What pushes the strands in one step: gravity, wind and the inertial terms of the object's rigid
//! motion, brought into the model frame in fur lengths (a deforming surface adds its per-strand
//! root accelerations through `StrandSystem::follow`).
//!
//! Gravity and the object's own accelerations are the same kind of thing (a strand cannot tell
//! them apart), so they share a unit: gravity is given in R/s² (bounding radii per second²) and
//! the motion arrives in mesh units/s²; both become fur lengths/s² by the same division, so a
//! longer or shorter fur keeps the balance between them. Wind stays a force in mass·L0/s².

use glam::Vec3;

use super::settings::DynamicsConfig;
use crate::fur::scenario::Motion;

/// What pushes the strands during one step, already in the model frame and in fur lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forcing {
    /// Uniform acceleration: gravity, steady wind / m, minus the frame's linear acceleration.
    pub uniform: Vec3,
    /// Wind force direction × strength / m that gusts modulate.
    pub gust_wind: Vec3,
    /// Gust amplitude (0 = none).
    pub gusts: f32,
    /// The frame's angular velocity, rad/s.
    pub angular_velocity: Vec3,
    /// The frame's angular acceleration, rad/s².
    pub angular_acceleration: Vec3,
    /// Seconds, for the gusts' phase.
    pub time: f32,
}

impl Forcing {
    /// No force at all.
    pub const NONE: Forcing = Forcing {
        uniform: Vec3::ZERO,
        gust_wind: Vec3::ZERO,
        gusts: 0.0,
        angular_velocity: Vec3::ZERO,
        angular_acceleration: Vec3::ZERO,
        time: 0.0,
    };

    /// Every force on — gravity, gusty wind, spin and spin-up: the load the benchmarks time.
    pub fn benchmark() -> Forcing {
        Forcing {
            uniform: Vec3::new(0.0, -9.81, 0.0),
            gust_wind: Vec3::new(20.0, 0.0, 0.0),
            gusts: 0.5,
            angular_velocity: Vec3::new(0.0, 3.0, 0.0),
            angular_acceleration: Vec3::new(0.0, 1.0, 0.0),
            time: 0.0,
        }
    }

    /// Gravity, wind (world, force) and the motion's inertial terms, brought into the model frame;
    /// `fur_length` L0 and `radius` R in mesh units.
    pub fn new(
        config: &DynamicsConfig,
        extra_wind: Vec3,
        extra_gusts: f32,
        motion: &Motion,
        [fur_length, radius]: [f32; 2],
        time: f32,
    ) -> Forcing {
        let to_model = motion.rotation.transpose();
        let wind =
            Vec3::from_array(config.wind.direction).normalize_or_zero() * config.wind.strength + extra_wind;
        let wind_model = to_model * wind / config.mass;
        let per_fur_length = 1.0 / fur_length.max(1e-12);
        let gravity = Vec3::from_array(config.gravity) * radius * per_fur_length;
        let frame = motion.linear_acceleration * per_fur_length;
        Forcing {
            uniform: to_model * gravity + wind_model - frame,
            gust_wind: wind_model,
            gusts: config.wind.gusts.max(extra_gusts),
            angular_velocity: motion.angular_velocity,
            angular_acceleration: motion.angular_acceleration,
            time,
        }
    }
}
