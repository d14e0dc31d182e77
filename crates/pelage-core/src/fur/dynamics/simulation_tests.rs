//! FurSimulation: the scenario, manual and host motion, water.
use super::*;
use crate::fur::scenario::{Event, Scenario};
use crate::input::mesh::{torus, TorusParams};

fn assets(config: &Config) -> FurAssets {
    let mesh = torus(&TorusParams { major_segments: 12, minor_segments: 8, ..Default::default() }).unwrap();
    FurAssets::prepare(mesh, config).unwrap()
}

#[test]
fn gravity_settles_and_a_static_scenario_stays_put() {
    let mut config = Config::default();
    config.fur.texture.size = 16;
    let assets = assets(&config);
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    sim.settle(&config);
    let settled = sim.tips().to_vec();
    assert!(settled.iter().any(|t| t[1] < -1e-3), "gravity must pull some tips down");
    sim.advance(&assets, &config, 0.5);
    let drift = sim
        .tips()
        .iter()
        .zip(&settled)
        .map(|(a, b)| (Vec3::from_array(*a) - Vec3::from_array(*b)).length())
        .fold(0.0, f32::max);
    assert!(drift < 1e-3 * assets.fur_length(&config), "a settled static scene drifted by {drift}");
}

#[test]
fn a_spin_moves_the_model_and_the_fur() {
    let mut config = Config::default();
    config.fur.texture.size = 16;
    config.scenario =
        Scenario { events: vec![Event::Spin { start: 0.0, end: 2.0, speed: 180.0, ramp: 0.5 }] };
    let assets = assets(&config);
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    sim.settle(&config);
    let before = sim.tips().to_vec();
    assert_eq!(sim.model_matrix(&config), Mat4::IDENTITY);
    for _ in 0..20 {
        sim.advance(&assets, &config, 1.0 / 30.0);
    }
    assert_ne!(sim.model_matrix(&config), Mat4::IDENTITY);
    assert_ne!(sim.tips(), &before[..]);
}

#[test]
fn a_grabbed_object_pushed_sideways_leaves_its_fur_behind() {
    let mut config = Config::default();
    config.fur.texture.size = 16;
    config.dynamics.gravity = [0.0; 3];
    let assets = assets(&config);
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    sim.settle(&config);
    sim.manual = ManualMotion { translation: Vec3::X, acceleration: Vec3::X * 2.0, ..Default::default() };
    for _ in 0..6 {
        sim.advance(&assets, &config, 1.0 / 30.0);
    }
    // The model moved; the tips lag towards −x (the object accelerates away under them).
    assert_eq!(sim.model_matrix(&config).transform_point3(Vec3::ZERO), Vec3::X);
    let mean_x = sim.tips().iter().map(|t| t[0]).sum::<f32>() / sim.tips().len() as f32;
    assert!(mean_x < -1e-3 * assets.fur_length(&config), "{mean_x}");
}

#[test]
fn droplets_land_on_the_posed_skin() {
    crate::needs_shared_models!("wuson_skinned.glb");
    let mut config = Config::default();
    config.fur.texture.size = 16;
    config.animation.clip = Some("Wuson_Run".into());
    let path = crate::input::test_models::shared("wuson_skinned.glb");
    let assets = FurAssets::prepare(crate::Mesh::load(&path).unwrap(), &config).unwrap();
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    sim.settle(&config);
    sim.advance_to(&assets, &config, 0.3, 1.0 / 30.0);
    let surface = sim.surface().expect("a clip plays").clone();
    // The vertex the run carries farthest from where it rests.
    let moved = |v: usize| (surface.positions[v] - assets.mesh.positions[v]).length();
    let v = (0..surface.positions.len()).max_by(|&a, &b| moved(a).total_cmp(&moved(b))).unwrap();
    let radius = assets.bounds.radius();
    assert!(moved(v) > 0.1 * radius, "{}", moved(v));
    let origin = surface.positions[v] + surface.normals[v] * 0.5 * radius;
    let uv = sim.splash(&assets, origin, -surface.normals[v], 0.6, 1.0).expect("the ray hits the posed foot");
    assert!((uv - assets.mesh.uvs[v]).length() < 0.05, "hit {uv}, vertex at {}", assets.mesh.uvs[v]);
    assert!(sim.weather().mask().is_wet());
    // The rest pose is not where the foot is now: the same ray finds other fur, or none.
    let rest = crate::input::mesh::raycast::Raycaster::new(&assets.mesh).cast(origin, -surface.normals[v]);
    assert!(rest.is_none_or(|hit| (hit.uv - assets.mesh.uvs[v]).length() > 0.05));
}

#[test]
fn a_scenario_splash_names_its_points_in_the_files_units() {
    // A torus in units of 1e19: loaded at R ≈ 1, while the splash's origin stays in the file's.
    let small = assets(&Config::default()).mesh;
    let scale = 1e19;
    let raw = crate::input::mesh::RawMesh {
        positions: small.positions.iter().map(|p| *p * scale).collect(),
        uvs: small.uvs.clone(),
        position_indices: small.indices.clone(),
        uv_indices: small.indices.clone(),
        ..Default::default()
    };
    let mesh = crate::Mesh::from_raw(raw).unwrap();
    assert!(!mesh.units.is_file() && mesh.bounds().radius() < 2.0);
    let mut config = Config::default();
    config.fur.texture.size = 16;
    let (origin, toward) = ([scale, 5.0 * scale, 0.02 * scale], [scale, 0.0, 0.02 * scale]);
    config.scenario =
        Scenario { events: vec![Event::Splash { at: 0.0, origin, toward, drop_radius: 0.4, wetness: 1.0 }] };
    let assets = FurAssets::prepare(mesh, &config).unwrap();
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    sim.advance(&assets, &config, 1.0 / 30.0);
    assert!(sim.weather().mask().is_wet(), "the splash missed the rescaled mesh");
}

/// Mean tip offset p − p0 over the mesh's vertices, model frame.
fn mean_tip(sim: &FurSimulation) -> Vec3 {
    sim.tips().iter().map(|t| Vec3::from_array(*t)).sum::<Vec3>() / sim.tips().len() as f32
}

fn host_config() -> Config {
    let mut config = Config::default();
    config.fur.texture.size = 16;
    config
}

#[test]
fn a_host_holding_still_steps_like_the_plain_scenario() {
    let config = host_config();
    let assets = assets(&config);
    let (mut plain, mut hosted) =
        (FurSimulation::new(&assets, &config).unwrap(), FurSimulation::new(&assets, &config).unwrap());
    let mut tracker = crate::fur::dynamics::TransformTracker::default();
    plain.settle(&config);
    hosted.host = Some(tracker.observe(glam::Quat::IDENTITY, Vec3::ZERO, 1.0, 0.0));
    hosted.settle(&config);
    for _ in 0..10 {
        hosted.host = Some(tracker.observe(glam::Quat::IDENTITY, Vec3::ZERO, 1.0, 1.0 / 30.0));
        hosted.advance(&assets, &config, 1.0 / 30.0);
        plain.advance(&assets, &config, 1.0 / 30.0);
    }
    assert_eq!(plain.tips(), hosted.tips());
}

#[test]
fn a_host_turning_the_object_over_turns_the_pull_of_gravity() {
    let config = host_config();
    let assets = assets(&config);
    let mut upright = FurSimulation::new(&assets, &config).unwrap();
    upright.settle(&config);
    let mut flipped = FurSimulation::new(&assets, &config).unwrap();
    let over = glam::Quat::from_rotation_x(std::f32::consts::PI);
    flipped.host =
        Some(crate::fur::dynamics::TransformTracker::default().observe(over, Vec3::ZERO, 1.0, 0.0));
    flipped.settle(&config);
    let (up, down) = (mean_tip(&upright), mean_tip(&flipped));
    assert!(up.y < -1e-3 && down.y > 1e-3, "gravity pulls the tips {up} upright, {down} upside down");
}

#[test]
fn a_host_shaking_the_object_swings_the_fur_against_the_push() {
    let config = host_config();
    let assets = assets(&config);
    let mut sim = FurSimulation::new(&assets, &config).unwrap();
    let mut tracker = crate::fur::dynamics::TransformTracker::default();
    sim.host = Some(tracker.observe(glam::Quat::IDENTITY, Vec3::ZERO, 1.0, 0.0));
    sim.settle(&config);
    let rest = mean_tip(&sim);
    // Pushed along +x, harder and harder: x = k·t³ (acceleration 6·k·t).
    let dt = 1.0 / 60.0;
    for i in 1..=12 {
        let t = dt * i as f32;
        sim.host = Some(tracker.observe(glam::Quat::IDENTITY, Vec3::X * 0.5 * t * t * t, 1.0, dt));
        sim.advance(&assets, &config, dt);
    }
    let swing = mean_tip(&sim) - rest;
    assert!(swing.x < -1e-3, "the fur trails the push (mean tip moved {swing})");
}

#[test]
fn a_host_posing_the_skeleton_moves_the_fur_as_the_clip_does() {
    crate::needs_shared_models!("wuson_skinned.glb");
    // The same run twice: Wuson's clip played by Pelage, and its poses handed over by a host.
    let mut config = Config::default();
    config.fur.texture.size = 16;
    config.fur.length = Some(0.12);
    let path = crate::input::test_models::shared("wuson_skinned.glb");
    let assets = FurAssets::prepare(crate::Mesh::load(&path).unwrap(), &config).unwrap();
    let rig = assets.mesh.rig.clone().unwrap();
    let clip = rig.clip_index("Wuson_Run").unwrap();
    let mut played_config = config.clone();
    played_config.animation.clip = Some("Wuson_Run".into());
    let mut played = FurSimulation::new(&assets, &played_config).unwrap();
    let mut hosted = FurSimulation::new(&assets, &config).unwrap();
    let pose = |t: f32| rig.pose(Some(clip), crate::input::animation::clip_time(&rig.clips[clip], t, 1.0));
    hosted.pose_skin(&assets, pose(0.0)).unwrap();
    let frame = 1.0 / 30.0;
    for k in 1..=60 {
        hosted.pose_skin(&assets, pose(k as f32 * frame)).unwrap();
        hosted.advance(&assets, &config, frame);
        played.advance(&assets, &played_config, frame);
    }
    let (a, b) = (played.surface().unwrap(), hosted.surface().unwrap());
    let apart = a.positions.iter().zip(&b.positions).map(|(p, q)| (*p - *q).length()).fold(0.0, f32::max);
    assert!(apart < 1e-5 * assets.bounds.radius(), "the host's pose deforms as the clip's: {apart}");
    // Only the first step differs (the clip knows where it goes next); two seconds damp it out.
    let lag = played
        .tips()
        .iter()
        .zip(hosted.tips())
        .map(|(p, q)| (Vec3::from(*p) - Vec3::from(*q)).length())
        .sum::<f32>()
        / played.tips().len() as f32;
    let swing =
        played.tips().iter().map(|p| Vec3::from(*p).length()).sum::<f32>() / played.tips().len() as f32;
    assert!(swing > 0.05 * assets.fur_length(&config), "the run swings the fur: {swing}");
    assert!(lag < 0.1 * swing, "the hosted fur follows the clip's: {lag} against a swing of {swing}");
    // A pose that does not fit is refused and changes nothing.
    let bad = crate::input::animation::Pose { globals: vec![], weights: vec![] };
    assert!(hosted.pose_skin(&assets, bad).unwrap_err().contains("nodes"));
    let plain = FurAssets::prepare(torus(&TorusParams::default()).unwrap(), &config).unwrap();
    let mut rigid = FurSimulation::new(&plain, &config).unwrap();
    assert!(rigid.pose_skin(&plain, pose(0.0)).unwrap_err().contains("no skeleton"));
}
