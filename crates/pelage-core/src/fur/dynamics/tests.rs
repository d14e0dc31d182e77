use glam::Vec3;
use proptest::prelude::*;

use super::*;
use crate::fur::scenario::{Event, Motion, Scenario};
use crate::input::mesh::{torus, TorusParams};

fn small_torus() -> Mesh {
    torus(&TorusParams { major_segments: 8, minor_segments: 6, ..Default::default() }).unwrap()
}

fn system(mesh: &Mesh) -> StrandSystem {
    StrandSystem::new(mesh, 0.2, mesh.bounds().center(), &WindConfig::default())
}

/// Fur length 0.2 and R = 0.2/0.12: the default fur length's ratio.
const SCALE: [f32; 2] = [0.2, 0.2 / 0.12];

fn still() -> Motion {
    Motion::at(&Scenario::default(), 0.0, 1.0)
}

fn assert_constrained(s: &StrandSystem) {
    for i in 0..s.len() {
        let (q, v, n) = (s.offset(i), s.velocity(i), s.normal(i));
        assert!(q.is_finite() && v.is_finite(), "non-finite state {q} {v}");
        let d = n + q;
        assert!(d.length() <= 1.0 + 1e-4, "strand stretched to {}", d.length());
        assert!(d.dot(n) >= -1e-4, "tip below the surface: {}", d.dot(n));
    }
}

fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn params() -> impl Strategy<Value = DynamicsConfig> {
    (0.1f32..5000.0, 0.01f32..10.0, 0.0f32..50.0, 0.0005f32..0.1).prop_map(
        |(stiffness, mass, damping, substep)| DynamicsConfig {
            stiffness,
            mass,
            damping,
            substep,
            ..Default::default()
        },
    )
}

/// Every strand of the small torus perturbed by `kick` (position) and `spin` (velocity).
fn perturbed(mesh: &Mesh, kick: Vec3, spin: Vec3) -> StrandSystem {
    let mut s = system(mesh);
    for i in 0..s.len() {
        s.set_state(i, kick, spin);
    }
    s.substep(&DynamicsConfig { stiffness: 0.0, damping: 0.0, ..Default::default() }, 0.0, &Forcing::NONE);
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn constraints_hold_and_state_stays_finite(config in params(), gravity in vec3(200.0), wind in vec3(500.0),
                                               omega in vec3(20.0), dts in prop::collection::vec(0.0001f32..5.0, 1..6)) {
        let mesh = small_torus();
        let mut s = system(&mesh);
        let forcing = Forcing {
            uniform: gravity, gust_wind: wind, gusts: 0.8,
            angular_velocity: omega, angular_acceleration: omega * 3.0, time: 0.0,
        };
        for dt in dts {
            s.step(&config, dt, &forcing);
            assert_constrained(&s);
        }
    }

    #[test]
    fn damped_energy_never_grows(config in params(), kick in vec3(1.0), spin in vec3(30.0),
                                 dts in prop::collection::vec(0.0001f32..1.0, 1..20)) {
        let mesh = small_torus();
        let mut s = perturbed(&mesh, kick, spin);
        let mut energy = s.energy(&config);
        for dt in dts {
            s.step(&config, dt, &Forcing::NONE);
            let now = s.energy(&config);
            prop_assert!(now <= energy * (1.0 + 1e-5) + 1e-9, "energy grew from {} to {}", energy, now);
            energy = now;
        }
    }

    #[test]
    fn a_strand_with_no_force_returns_to_rest(kick in vec3(1.0), spin in vec3(10.0)) {
        let mesh = small_torus();
        let mut s = perturbed(&mesh, kick, spin);
        let config = DynamicsConfig::default();
        s.step(&config, 2.0, &Forcing::NONE);
        for _ in 0..10 {
            s.step(&config, 1.0, &Forcing::NONE);
        }
        let worst = s.offsets().iter().map(|q| q.length()).fold(0.0, f32::max);
        prop_assert!(worst < 1e-3, "still {} fur lengths from rest", worst);
    }
}

#[test]
fn gravity_bends_tips_toward_gravity() {
    let mesh = small_torus();
    let mut s = system(&mesh);
    let config = DynamicsConfig { gravity: [0.0, 0.0, -1.18], ..Default::default() };
    let forcing = Forcing::new(&config, Vec3::ZERO, 0.0, &still(), SCALE, 0.0);
    s.step(&config, 3.0, &forcing);
    let along: Vec<f32> = s.offsets().iter().map(|q| q.dot(Vec3::NEG_Z)).collect();
    assert!(along.iter().all(|&a| a > -1e-5), "a tip moved against gravity");
    assert!(along.iter().sum::<f32>() / along.len() as f32 > 0.05, "gravity barely bends the fur");
}

#[test]
fn gravity_and_the_objects_own_acceleration_share_a_unit() {
    // An object falling freely carries fur that feels nothing, whatever its length: gravity (R/s²)
    // and the frame's acceleration (mesh units/s²) become fur lengths/s² by the same division.
    let config = DynamicsConfig { gravity: [0.3, -1.0, 0.0], ..Default::default() };
    let radius = 2.5;
    let falling = Motion { linear_acceleration: Vec3::new(0.3, -1.0, 0.0) * radius, ..still() };
    for fur_length in [0.05, 0.3, 1.2] {
        let free_fall = Forcing::new(&config, Vec3::ZERO, 0.0, &falling, [fur_length, radius], 0.0);
        assert!(free_fall.uniform.length() < 1e-5, "L0 {fur_length}: {}", free_fall.uniform);
        let resting = Forcing::new(&config, Vec3::ZERO, 0.0, &still(), [fur_length, radius], 0.0);
        let expected = Vec3::new(0.3, -1.0, 0.0) * radius / fur_length;
        assert!((resting.uniform - expected).length() < 1e-4 * expected.length());
    }
}

#[test]
fn reversing_the_wind_reverses_the_bend() {
    let mesh = small_torus();
    let bend = |sign: f32| {
        let mut s = system(&mesh);
        let config = DynamicsConfig {
            gravity: [0.0; 3],
            wind: WindConfig {
                direction: [0.0, 0.0, sign],
                strength: 20.0,
                gusts: 0.0,
                ..Default::default()
            },
            ..Default::default()
        };
        s.step(&config, 3.0, &Forcing::new(&config, Vec3::ZERO, 0.0, &still(), SCALE, 0.0));
        s.offsets().to_vec()
    };
    let (forward, backward) = (bend(1.0), bend(-1.0));
    // On strands whose normal is perpendicular to the wind, the bends mirror exactly.
    let mut checked = 0;
    let reference = system(&mesh);
    for (i, (f, b)) in forward.iter().zip(&backward).enumerate() {
        let n = reference.normal(i);
        if n.z.abs() < 1e-3 {
            assert!((f.z + b.z).abs() < 1e-4 && (f.x - b.x).abs() < 1e-4 && f.z > 0.05, "{f} vs {b}");
            checked += 1;
        }
    }
    let total_forward: f32 = forward.iter().map(|q| q.z).sum();
    let total_backward: f32 = backward.iter().map(|q| q.z).sum();
    assert!(checked > 0 && total_forward > 0.0 && total_backward < 0.0);
}

#[test]
fn spinning_up_makes_the_fur_lag() {
    let mesh = small_torus();
    let mut s = system(&mesh);
    let config = DynamicsConfig { gravity: [0.0; 3], ..Default::default() };
    let spin = Scenario { events: vec![Event::Spin { start: 0.0, end: 5.0, speed: 360.0, ramp: 1.0 }] };
    let dt = 1.0 / 60.0;
    for frame in 0..30 {
        let motion = Motion::at(&spin, frame as f32 * dt, 1.0);
        s.step(&config, dt, &Forcing::new(&config, Vec3::ZERO, 0.0, &motion, SCALE, frame as f32 * dt));
    }
    // Tangential direction of the spin at each rest tip: ω × r. Lag means q points against it.
    let lag: f32 = (0..s.len())
        .map(|i| {
            let r = s.rest_tip(i);
            -s.offset(i).dot(Vec3::Y.cross(r).normalize_or_zero())
        })
        .sum();
    assert!(lag > 0.0, "fur leads the spin instead of lagging ({lag})");
}

#[test]
fn static_motion_settles_and_identical_runs_agree() {
    let mesh = small_torus();
    let config = DynamicsConfig::default();
    let run = || {
        let mut s = system(&mesh);
        let forcing = Forcing::new(&config, Vec3::ZERO, 0.0, &still(), SCALE, 0.0);
        for _ in 0..300 {
            s.step(&config, 1.0 / 60.0, &forcing);
        }
        s.offsets().to_vec()
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
}

#[test]
fn carried_tips_are_area_weighted_and_shared_across_seams() {
    let mesh = torus(&TorusParams { major_segments: 6, minor_segments: 4, ..Default::default() }).unwrap();
    let carry = VertexCarry::new(&mesh);
    let count = mesh.triangle_count();
    let uniform = vec![Vec3::new(0.1, 0.2, -0.3); count];
    let mut out = vec![[0.0; 3]; mesh.positions.len()];
    carry.carry(|f| uniform[f], 2.0, &mut out);
    for o in &out {
        assert!((Vec3::from_array(*o) - Vec3::new(0.2, 0.4, -0.6)).length() < 1e-5);
    }
    let varied: Vec<Vec3> = (0..count).map(|i| Vec3::splat(i as f32)).collect();
    carry.carry(|f| varied[f], 1.0, &mut out);
    for a in 0..mesh.positions.len() {
        for b in 0..mesh.positions.len() {
            if mesh.source_position[a] == mesh.source_position[b] {
                assert_eq!(out[a], out[b], "seam copies {a} and {b} differ");
            }
        }
    }
}

/// 10⁵ random configurations within the declared ranges (`tunables::TABLE`), each
/// advanced through `FurSimulation::advance` with a spin, a shake and gusty wind: no panic, no
/// NaN in any strand, both constraints hold.
#[test]
fn random_configurations_within_their_ranges_stay_finite_and_constrained() {
    use crate::rng::Rng;
    let mut config = crate::Config::default();
    (config.fur.texture.size, config.fur.layers, config.wetness.mask_size) = (8, 2, 16);
    let assets = crate::FurAssets::prepare(small_torus(), &config).unwrap();
    let mut rng = Rng::new(2026);
    // Log-uniform in [lo, hi] (lo > 0), or uniform in [−m, m].
    let log = |rng: &mut Rng, lo: f32, hi: f32| (lo.ln() + rng.next_f32() * (hi.ln() - lo.ln())).exp();
    let signed = |rng: &mut Rng, m: f32| (rng.next_f32() * 2.0 - 1.0) * m;
    for case in 0..100_000 {
        let mut c = config.clone();
        // Every dynamics tunable, drawn within the range the table declares for it.
        for t in crate::settings::tunables::TABLE.iter().filter(|t| t.key.starts_with("dynamics.")) {
            let crate::settings::tunables::Rule::Range { min, max, .. } = t.rule else { continue };
            let (min, max) = (min as f32, max as f32);
            let mut draw = || match () {
                _ if min < 0.0 => signed(&mut rng, max.min(-min)),
                _ if min == 0.0 && rng.next_f32() < 0.05 => 0.0,
                _ => log(&mut rng, min.max(max * 1e-9), max),
            };
            match (t.field)(&mut c) {
                crate::settings::tunables::Slot::Float(v) => *v = draw(),
                crate::settings::tunables::Slot::Vector(v) => *v = [draw(), draw(), draw()],
                _ => unreachable!("{}: dynamics ranges are numbers", t.key),
            }
        }
        c.scenario = Scenario {
            events: vec![
                Event::Spin { start: 0.0, end: 1.0, speed: signed(&mut rng, 3600.0), ramp: rng.next_f32() },
                Event::Shake {
                    start: 0.0,
                    end: 1.0,
                    amplitude: [signed(&mut rng, 1.0), 0.0, signed(&mut rng, 1.0)],
                    frequency: log(&mut rng, 0.01, 50.0),
                    ramp: rng.next_f32(),
                },
            ],
        };
        c.validate().unwrap_or_else(|e| panic!("case {case}: {e}"));
        let mut simulation = FurSimulation::new(&assets, &c).unwrap();
        // Two substeps a case keeps 10⁵ cases quick; the substep itself spans its whole range.
        simulation.advance(&assets, &c, 2.0 * c.dynamics.substep);
        let s = simulation.strands();
        for i in 0..s.len() {
            let (q, v, n) = (s.offset(i), s.velocity(i), s.normal(i));
            assert!(
                q.is_finite() && v.is_finite(),
                "case {case}: non-finite strand {q} {v}: {:?}",
                c.dynamics
            );
            let tip = n + q;
            assert!(
                tip.length() <= 1.0 + 1e-3,
                "case {case}: stretched to {}: {:?}",
                tip.length(),
                c.dynamics
            );
            assert!(tip.dot(n) >= -1e-3, "case {case}: below the surface {}: {:?}", tip.dot(n), c.dynamics);
        }
        assert!(simulation.tips().iter().flatten().all(|t| t.is_finite()), "case {case}: vertex tips");
    }
}
