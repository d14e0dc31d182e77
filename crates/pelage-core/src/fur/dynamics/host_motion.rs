//! Motion a host engine drives: the furry object's placement is the host's (a Bevy entity's
//! `GlobalTransform`, an engine's scene node), reported once a step, and the strands feel the
//! rates that placement implies — in place of the scenario's closed-form motion, which a host's
//! object does not follow.

use glam::{Mat3, Quat, Vec3};

use crate::fur::scenario::Motion;

/// Turns the transforms a host reports each step into the [`Motion`] the strands feel, by finite
/// differences: ω from the rotation between two reports (model frame), α and the linear
/// acceleration from the change of ω and of the velocity. The first report is at rest; call
/// [`TransformTracker::reset`] after a teleport, or the fur whips as if thrown.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TransformTracker {
    last: Option<Sample>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Sample {
    rotation: Quat,
    translation: Vec3,
    /// Model frame, rad/s.
    angular_velocity: Vec3,
    /// World, host units/s.
    velocity: Vec3,
}

impl TransformTracker {
    /// The motion over the `dt` seconds since the last report, for an object now at `rotation`
    /// and `translation` (world, host units) drawn at `scale` host units a mesh unit (a uniform
    /// scale; the mean of a non-uniform one). A `dt` that is not positive changes nothing and
    /// reads as at rest; a report with a non-finite rotation or translation is ignored.
    pub fn observe(&mut self, rotation: Quat, translation: Vec3, scale: f32, dt: f32) -> Motion {
        let good = rotation.is_finite() && rotation.length_squared() > 0.0 && translation.is_finite();
        let rotation = match self.last {
            _ if good => rotation.normalize(),
            Some(last) => last.rotation,
            None => Quat::IDENTITY,
        };
        let at_rest = Motion {
            rotation: Mat3::from_quat(rotation),
            angular_velocity: Vec3::ZERO,
            angular_acceleration: Vec3::ZERO,
            linear_acceleration: Vec3::ZERO,
        };
        let last = match self.last {
            _ if !good => return at_rest,
            None => {
                let (angular_velocity, velocity) = (Vec3::ZERO, Vec3::ZERO);
                self.last = Some(Sample { rotation, translation, angular_velocity, velocity });
                return at_rest;
            }
            Some(_) if !(dt > 0.0 && dt.is_finite()) => return at_rest,
            Some(last) => last,
        };
        // q_last⁻¹·q_now is the step's rotation in the model frame; the shorter way round.
        let mut delta = last.rotation.inverse() * rotation;
        if delta.w < 0.0 {
            delta = -delta;
        }
        let (axis, angle) = delta.to_axis_angle();
        let angular_velocity = if angle.abs() > 1e-7 { axis * (angle / dt) } else { Vec3::ZERO };
        let velocity = (translation - last.translation) / dt;
        let acceleration = (velocity - last.velocity) / dt;
        self.last = Some(Sample { rotation, translation, angular_velocity, velocity });
        let scale = if scale.is_finite() && scale > 0.0 { scale } else { 1.0 };
        Motion {
            angular_acceleration: (angular_velocity - last.angular_velocity) / dt,
            angular_velocity,
            // World host units/s² → the model frame's mesh units/s².
            linear_acceleration: at_rest.rotation.transpose() * acceleration / scale,
            ..at_rest
        }
    }

    /// Forgets the reports so far (the object was placed, not moved): the next one is at rest.
    pub fn reset(&mut self) {
        self.last = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f32 = 1.0 / 60.0;

    #[test]
    fn a_steady_spin_reads_as_its_angular_velocity_and_no_acceleration() {
        let mut tracker = TransformTracker::default();
        let spin = |i: i32| Quat::from_rotation_z(2.0 * DT * i as f32);
        let last = (0..5).map(|i| tracker.observe(spin(i), Vec3::ZERO, 1.0, DT)).last().unwrap();
        assert!((last.angular_velocity - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-3, "{last:?}");
        assert!(last.angular_acceleration.length() < 1e-2, "{last:?}");
        assert!(last.linear_acceleration.length() < 1e-4, "{last:?}");
    }

    #[test]
    fn angular_velocity_is_in_the_model_frame() {
        // Tipped 90° about x, then spun about the world's y: in the model that is about −z.
        let tip = Quat::from_rotation_x(std::f32::consts::FRAC_PI_2);
        let mut tracker = TransformTracker::default();
        tracker.observe(tip, Vec3::ZERO, 1.0, DT);
        let m = tracker.observe(Quat::from_rotation_y(3.0 * DT) * tip, Vec3::ZERO, 1.0, DT);
        assert!((m.angular_velocity - Vec3::new(0.0, 0.0, -3.0)).length() < 1e-2, "{m:?}");
    }

    #[test]
    fn a_uniform_push_reads_as_its_acceleration_in_mesh_units_and_the_model_frame() {
        // x = ½·a·t² along world x with a = 6 host units/s², the object turned 90° about y and
        // drawn twice its mesh size: 3 mesh units/s² along the model's z.
        let turn = Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let mut tracker = TransformTracker::default();
        let at = |i: i32| Vec3::new(3.0 * (DT * i as f32).powi(2), 0.0, 0.0);
        let m = (0..4).map(|i| tracker.observe(turn, at(i), 2.0, DT)).last().unwrap();
        assert!((m.linear_acceleration - Vec3::new(0.0, 0.0, 3.0)).length() < 1e-2, "{m:?}");
        assert!(m.angular_velocity.length() < 1e-5);
    }

    #[test]
    fn the_first_report_a_reset_and_a_bad_step_are_at_rest() {
        let mut tracker = TransformTracker::default();
        let first = tracker.observe(Quat::from_rotation_y(1.0), Vec3::X * 5.0, 1.0, DT);
        assert_eq!(first.linear_acceleration, Vec3::ZERO);
        assert!((first.rotation * Vec3::X - Quat::from_rotation_y(1.0) * Vec3::X).length() < 1e-6);
        tracker.reset();
        // A teleport after a reset does not throw the fur.
        let placed = tracker.observe(Quat::IDENTITY, Vec3::X * 500.0, 1.0, DT);
        assert_eq!((placed.angular_velocity, placed.linear_acceleration), (Vec3::ZERO, Vec3::ZERO));
        for dt in [0.0, -1.0, f32::NAN] {
            let m = tracker.observe(Quat::IDENTITY, Vec3::ZERO, 1.0, dt);
            assert_eq!(m.linear_acceleration, Vec3::ZERO, "dt {dt}");
        }
        let nan = tracker.observe(Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0), Vec3::X * 500.0, f32::NAN, DT);
        assert!(nan.rotation.is_finite() && nan.linear_acceleration.is_finite(), "{nan:?}");
        // A bad first report is not remembered: the good ones after it read finite, from rest.
        let mut fresh = TransformTracker::default();
        fresh.observe(Quat::IDENTITY, Vec3::NAN, 1.0, DT);
        let after = (0..3).map(|_| fresh.observe(Quat::IDENTITY, Vec3::X, 1.0, DT)).last().unwrap();
        assert_eq!(after.linear_acceleration, Vec3::ZERO, "{after:?}");
    }
}
