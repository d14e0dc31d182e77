//! A scenario: what happens to the object over time (turntable spins, shakes) and to the air around
//! it (wind). Events are data, so presets can script a shot; later issues add rain and drying.

use glam::{Mat3, Mat4, Vec3};
use serde::{Deserialize, Serialize};

/// One timed event. `start` and `end` are seconds; every event eases in and out over `ramp`
/// seconds so the motion has no infinite accelerations (the fur would snap, not swing).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Event {
    /// Turntable: rotation about the vertical axis through the mesh centre, degrees per second.
    Spin {
        /// Seconds from the start when it begins.
        start: f32,
        /// Seconds when it ends.
        end: f32,
        /// Degrees per second.
        speed: f32,
        /// Seconds it eases in and out over.
        #[serde(default = "default_ramp")]
        ramp: f32,
    },
    /// Side-to-side shake: sinusoidal translation, amplitude in mesh bounding radii, frequency in Hz.
    Shake {
        /// Seconds from the start when it begins.
        start: f32,
        /// Seconds when it ends.
        end: f32,
        /// Along x, y and z, mesh bounding radii.
        amplitude: [f32; 3],
        /// Hz.
        frequency: f32,
        /// Seconds it eases in and out over.
        #[serde(default = "default_ramp")]
        ramp: f32,
    },
    /// Extra wind on top of `dynamics.wind`: direction (world), strength (force per strand) and gustiness.
    Wind {
        /// Seconds from the start when it begins.
        start: f32,
        /// Seconds when it ends.
        end: f32,
        /// Where it blows, world space.
        direction: [f32; 3],
        /// Force per strand.
        strength: f32,
        /// How much it gusts, 0 (steady) to 1.
        #[serde(default)]
        gusts: f32,
        /// Seconds it eases in and out over.
        #[serde(default = "default_ramp")]
        ramp: f32,
    },
    /// Rain over the whole surface; `rate` droplets per second (absent: `wetness.rain.rate`).
    Rain {
        /// Seconds from the start when it begins.
        start: f32,
        /// Seconds when it ends.
        end: f32,
        /// Droplets a second; absent: `wetness.rain.rate`.
        #[serde(default)]
        rate: Option<f32>,
    },
    /// One splash where the ray from `origin` through `toward` (world space, the mesh file's units)
    /// hits the mesh;
    /// drop_radius in fur lengths (as the rain's drops; it was `radius`, in R), wetness is ρ_drop.
    Splash {
        /// Seconds from the start.
        at: f32,
        /// The ray's origin.
        origin: [f32; 3],
        /// A point the ray passes through.
        toward: [f32; 3],
        /// Fur lengths L0.
        drop_radius: f32,
        /// ρ_drop, 0 to 1.
        wetness: f32,
    },
    /// Soak the whole surface at once (clumps of `wetness.clump_size` or `clump_radius`).
    Soak {
        /// Seconds from the start.
        at: f32,
        /// ρ everywhere, 0 to 1.
        wetness: f32,
    },
    /// Extra drying (a hair dryer, the sun): ρ lost per second on top of `wetness.evaporation`.
    Dry {
        /// Seconds from the start when it begins.
        start: f32,
        /// Seconds when it ends.
        end: f32,
        /// ρ lost a second.
        rate: f32,
    },
}

impl Event {
    /// When the event acts: [start, end], or an instant.
    pub fn span(&self) -> (f32, f32) {
        match *self {
            Event::Spin { start, end, .. }
            | Event::Shake { start, end, .. }
            | Event::Wind { start, end, .. } => (start, end),
            Event::Rain { start, end, .. } | Event::Dry { start, end, .. } => (start, end),
            Event::Splash { at, .. } | Event::Soak { at, .. } => (at, at),
        }
    }

    fn numbers(&self) -> Vec<f32> {
        match self {
            Event::Spin { speed, ramp, .. } => vec![*speed, *ramp],
            Event::Shake { amplitude, frequency, ramp, .. } => {
                [&amplitude[..], &[*frequency, *ramp]].concat()
            }
            Event::Wind { direction, strength, gusts, ramp, .. } => {
                [&direction[..], &[*strength, *gusts, *ramp]].concat()
            }
            Event::Rain { rate, .. } => vec![rate.unwrap_or(0.0)],
            Event::Splash { origin, toward, drop_radius, wetness, .. } => {
                [&origin[..], &toward[..], &[*drop_radius, *wetness]].concat()
            }
            Event::Soak { wetness, .. } => vec![*wetness],
            Event::Dry { rate, .. } => vec![*rate],
        }
    }
}

fn default_ramp() -> f32 {
    0.3
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
/// What happens to the furry object over time (`[scenario]`): motion, wind and water, as events.
pub struct Scenario {
    /// The events, in any order.
    pub events: Vec<Event>,
}

/// The object's rigid placement at one instant: rotation about y through `centre`, then translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Radians about y.
    pub angle: f32,
    /// Mesh units.
    pub translation: Vec3,
}

impl Placement {
    /// The rotation alone.
    pub fn rotation(&self) -> Mat3 {
        Mat3::from_rotation_y(self.angle)
    }

    /// Model → world.
    pub fn matrix(&self, centre: Vec3) -> Mat4 {
        Mat4::from_translation(centre + self.translation)
            * Mat4::from_rotation_y(self.angle)
            * Mat4::from_translation(-centre)
    }
}

/// 0 → 1 → 0 over [start, end], easing in and out over `ramp` seconds with smoothstep, with its
/// derivatives and integral in closed form: the strands feel the motion's exact rates, however
/// long the animation (numerical differences in f32 lose them once the angle grows).
#[derive(Debug, Clone, Copy)]
struct Envelope {
    start: f32,
    end: f32,
    ramp: f32,
}

/// smoothstep s(x) = 3x² − 2x³ on [0, 1], s′, s″ and ∫₀ˣ s = x³ − x⁴/2.
fn smooth(x: f32) -> [f32; 4] {
    let x = x.clamp(0.0, 1.0);
    [x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x), 6.0 - 12.0 * x, x * x * x * (1.0 - 0.5 * x)]
}

impl Envelope {
    fn new(start: f32, end: f32, ramp: f32) -> Envelope {
        Envelope { start, end, ramp: ramp.max(1e-4).min((end - start) * 0.5) }
    }

    /// (e, e′, e″) at t.
    fn at(&self, t: f32) -> [f32; 3] {
        let r = self.ramp;
        if t <= self.start || t >= self.end {
            [0.0; 3]
        } else if t < self.start + r {
            let [v, d, dd, _] = smooth((t - self.start) / r);
            [v, d / r, dd / (r * r)]
        } else if t > self.end - r {
            let [v, d, dd, _] = smooth((self.end - t) / r);
            [v, -d / r, dd / (r * r)]
        } else {
            [1.0, 0.0, 0.0]
        }
    }

    /// ∫ e from `start` to t.
    fn integral(&self, t: f32) -> f32 {
        let (r, t) = (self.ramp, t.clamp(self.start, self.end));
        let rising = r * smooth(((t - self.start) / r).min(1.0))[3];
        let plateau = (t.min(self.end - r) - (self.start + r)).max(0.0);
        let falling = if t > self.end - r { r * (0.5 - smooth((self.end - t) / r)[3]) } else { 0.0 };
        rising + plateau + falling
    }
}

impl Scenario {
    /// A 4-second showcase: spin up and stop, a shake, then a gusty wind.
    pub fn demo() -> Scenario {
        Scenario {
            events: vec![
                Event::Spin { start: 0.0, end: 1.6, speed: 180.0, ramp: 0.4 },
                Event::Shake {
                    start: 1.8,
                    end: 2.6,
                    amplitude: [0.05, 0.0, 0.0],
                    frequency: 3.0,
                    ramp: 0.15,
                },
                Event::Wind {
                    start: 2.6,
                    end: 4.0,
                    direction: [1.0, 0.0, 0.4],
                    strength: 35.0,
                    gusts: 0.6,
                    ramp: 0.3,
                },
            ],
        }
    }

    /// Where the object is at time t; `radius` scales shake amplitudes.
    pub fn placement(&self, t: f32, radius: f32) -> Placement {
        let mut pose = Placement { angle: 0.0, translation: Vec3::ZERO };
        for event in &self.events {
            match *event {
                Event::Spin { start, end, speed, ramp } => {
                    pose.angle += speed.to_radians() * Envelope::new(start, end, ramp).integral(t)
                }
                Event::Shake { start, end, amplitude, frequency, ramp } => {
                    let phase = std::f32::consts::TAU * frequency * (t - start);
                    let [e, ..] = Envelope::new(start, end, ramp).at(t);
                    pose.translation += Vec3::from_array(amplitude) * radius * phase.sin() * e;
                }
                _ => {}
            }
        }
        pose
    }

    /// The wind events' force and gustiness at time t (world space), eased in and out.
    pub fn wind(&self, t: f32) -> (Vec3, f32) {
        let (mut force, mut gusts) = (Vec3::ZERO, 0.0f32);
        for event in &self.events {
            if let Event::Wind { start, end, direction, strength, gusts: g, ramp } = *event {
                let [e, ..] = Envelope::new(start, end, ramp).at(t);
                force += Vec3::from_array(direction).normalize_or_zero() * strength * e;
                gusts = gusts.max(g * e);
            }
        }
        (force, gusts)
    }

    /// The last instant any event is active (0 for a static scenario).
    pub fn end(&self) -> f32 {
        self.events.iter().map(|e| e.span().1).fold(0.0, f32::max)
    }

    /// Every event finite, in time order within itself, ramps ≥ 0; else which one and why.
    pub fn validate(&self) -> Result<(), String> {
        for (i, event) in self.events.iter().enumerate() {
            let (start, end) = event.span();
            let instant = start == end && matches!(event, Event::Splash { .. } | Event::Soak { .. });
            let finite = [start, end].iter().chain(&event.numbers()).all(|v| v.is_finite());
            if !finite
                || start < 0.0
                || !(end > start || instant)
                || event.numbers().iter().any(|v| v.abs() > 1e6)
            {
                return Err(format!(
                    "scenario.events[{i}]: needs finite values, 0 ≤ start < end (at ≥ 0 for an instant)"
                ));
            }
            if let Event::Spin { ramp, .. } | Event::Shake { ramp, .. } | Event::Wind { ramp, .. } = event {
                if *ramp < 0.0 {
                    return Err(format!("scenario.events[{i}]: ramp must be ≥ 0"));
                }
            }
        }
        Ok(())
    }
}

/// The rigid motion's derivatives at t, in the model frame: what the strands feel as inertial forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Model → world rotation.
    pub rotation: Mat3,
    /// Angular velocity and acceleration, model frame (rad/s, rad/s²).
    pub angular_velocity: Vec3,
    /// (See `angular_velocity`.)
    pub angular_acceleration: Vec3,
    /// Linear acceleration of the centre, model frame (mesh units/s²).
    pub linear_acceleration: Vec3,
}

impl Motion {
    /// The scenario's rates at t, in closed form: a spin's ω = speed·e and α = speed·e′; a shake's
    /// x = A·sin(φ)·e has x″ = A(−ω²·sin φ·e + 2ω·cos φ·e′ + sin φ·e″).
    pub fn at(scenario: &Scenario, t: f32, radius: f32) -> Motion {
        let (mut omega, mut alpha, mut accel_world) = (0.0, 0.0, Vec3::ZERO);
        for event in &scenario.events {
            match *event {
                Event::Spin { start, end, speed, ramp } => {
                    let [e, de, _] = Envelope::new(start, end, ramp).at(t);
                    omega += speed.to_radians() * e;
                    alpha += speed.to_radians() * de;
                }
                Event::Shake { start, end, amplitude, frequency, ramp } => {
                    let [e, de, dde] = Envelope::new(start, end, ramp).at(t);
                    let w = std::f32::consts::TAU * frequency;
                    let (sin, cos) = (w * (t - start)).sin_cos();
                    let a = -w * w * sin * e + 2.0 * w * cos * de + sin * dde;
                    accel_world += Vec3::from_array(amplitude) * radius * a;
                }
                _ => {}
            }
        }
        let rotation = scenario.placement(t, radius).rotation();
        // Rotation about y only: the y axis is the same in both frames.
        Motion {
            rotation,
            angular_velocity: Vec3::Y * omega,
            angular_acceleration: Vec3::Y * alpha,
            linear_acceleration: rotation.transpose() * accel_world,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spin() -> Scenario {
        Scenario { events: vec![Event::Spin { start: 0.0, end: 2.0, speed: 90.0, ramp: 0.2 }] }
    }

    #[test]
    fn spin_turns_at_its_speed_and_stops() {
        let s = spin();
        let mid = Motion::at(&s, 1.0, 1.0);
        assert!((mid.angular_velocity.y - 90f32.to_radians()).abs() < 1e-2, "{mid:?}");
        // Total angle: full speed for 2 s minus the two half-ramps.
        let total = s.placement(3.0, 1.0).angle.to_degrees();
        assert!((total - 90.0 * 1.8).abs() < 0.5, "{total}");
        assert_eq!(Motion::at(&s, 2.5, 1.0).angular_velocity, Vec3::ZERO);
        assert!(Motion::at(&s, 0.1, 1.0).angular_acceleration.y > 0.0);
    }

    #[test]
    fn shake_accelerates_and_static_is_still() {
        let s = Scenario {
            events: vec![Event::Shake {
                start: 0.0,
                end: 4.0,
                amplitude: [0.1, 0.0, 0.0],
                frequency: 2.0,
                ramp: 0.1,
            }],
        };
        let peak = Motion::at(&s, 1.125, 1.0); // sin at its maximum: acceleration −(2πf)²·A
        let expected = -(std::f32::consts::TAU * 2.0).powi(2) * 0.1;
        assert!((peak.linear_acceleration.x - expected).abs() < 0.05 * expected.abs(), "{peak:?}");
        let still = Motion::at(&Scenario::default(), 1.0, 1.0);
        assert_eq!((still.angular_velocity, still.linear_acceleration), (Vec3::ZERO, Vec3::ZERO));
    }

    #[test]
    fn events_parse_from_toml_and_are_checked() {
        let s: Scenario = toml::from_str(
            "[[events]]\nkind = \"wind\"\nstart = 1.0\nend = 3.0\ndirection = [1, 0, 0]\nstrength = 5.0\n",
        )
        .unwrap();
        assert!(s.validate().is_ok());
        assert_eq!(s.wind(2.0).0, Vec3::new(5.0, 0.0, 0.0));
        assert_eq!(s.end(), 3.0);
        let bad: Scenario =
            toml::from_str("[[events]]\nkind = \"spin\"\nstart = 2.0\nend = 1.0\nspeed = 10.0\n").unwrap();
        assert!(bad.validate().unwrap_err().contains("events[0]"));
        assert!(toml::from_str::<Scenario>(
            "[[events]]\nkind = \"spin\"\nstart = 0.0\nend = 1.0\nsped = 1.0\n"
        )
        .is_err());
    }
}

#[cfg(test)]
mod long_run_tests {
    use super::*;

    #[test]
    fn a_long_spin_keeps_exact_rates() {
        // Minutes into a steady spin the angle is large; the rates the strands feel must not drift.
        let s = Scenario { events: vec![Event::Spin { start: 0.0, end: 1000.0, speed: 180.0, ramp: 0.5 }] };
        for t in [1.0f32, 60.0, 500.0] {
            let m = Motion::at(&s, t, 1.0);
            assert!(
                (m.angular_velocity.y - std::f32::consts::PI).abs() < 1e-4,
                "t = {t}: ω = {}",
                m.angular_velocity.y
            );
            assert!(m.angular_acceleration.y.abs() < 1e-3, "t = {t}: α = {}", m.angular_acceleration.y);
        }
    }

    #[test]
    fn closed_form_rates_match_differences_of_the_pose_while_easing() {
        let s = Scenario {
            events: vec![
                Event::Spin { start: 0.0, end: 2.0, speed: 90.0, ramp: 0.4 },
                Event::Shake { start: 0.0, end: 2.0, amplitude: [0.1, 0.0, 0.0], frequency: 2.0, ramp: 0.3 },
            ],
        };
        // h large enough that f32 rounding of the angle stays below the tolerance.
        let h = 4e-3;
        for t in [0.1f32, 0.25, 1.8] {
            let (a, b, c) = (s.placement(t - h, 1.0), s.placement(t, 1.0), s.placement(t + h, 1.0));
            let m = Motion::at(&s, t, 1.0);
            let omega = (c.angle - a.angle) / (2.0 * h);
            let alpha = (c.angle - 2.0 * b.angle + a.angle) / (h * h);
            let accel = (c.translation.x - 2.0 * b.translation.x + a.translation.x) / (h * h);
            let model = m.rotation * m.linear_acceleration;
            assert!(
                (m.angular_velocity.y - omega).abs() < 1e-3,
                "t {t}: ω {} vs {omega}",
                m.angular_velocity.y
            );
            assert!(
                (m.angular_acceleration.y - alpha).abs() < 0.05,
                "t {t}: α {} vs {alpha}",
                m.angular_acceleration.y
            );
            assert!(
                (model.x - accel).abs() < 0.05 * accel.abs().max(1.0),
                "t {t}: x″ {} vs {accel}",
                model.x
            );
        }
    }
}
