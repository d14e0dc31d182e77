//! The default camera frames a mesh the way a person would look at it: from the widest side of
//! its bounds (an animal's flank), for a skinned glTF at the pose its clip has at the chosen time.
//! Spot (shipped) and Wuson running (the shared meshes; skipped without them) each fill more of
//! the frame than under the fixed yaw of earlier releases (20°), which saw them end-on.

mod common;

use common::*;
use pelage::core::fur::dynamics::FurSimulation;
use pelage::{Config, FurAssets, Mesh};

/// A small, quick picture: few layers, no MSAA.
fn small(mut config: Config) -> Config {
    (config.output.width, config.output.height, config.output.msaa) = (160, 120, 1);
    config.fur.layers = 8;
    config
}

/// The share of the frame the furry mesh covers, at `time` into its clip.
fn cover(ctx: &pelage::GpuContext, assets: &FurAssets, config: &Config, time: f32) -> f64 {
    let mut simulation = FurSimulation::new(assets, config).unwrap();
    let image = pelage::render_still_at(ctx, assets, config, &mut simulation, time, pelage::StillFrames::One)
        .unwrap();
    coverage(&image, config)
}

/// The mesh under the automatic camera against the fixed 20° of before; returns both covers.
fn against_fixed_yaw(ctx: &pelage::GpuContext, mesh: Mesh, config: &Config, time: f32) -> (f64, f64) {
    let assets = FurAssets::prepare(mesh, config).unwrap();
    let mut fixed = config.clone();
    fixed.camera.yaw = Some(pelage::core::drawing::camera::AUTO_TURN);
    (cover(ctx, &assets, config, time), cover(ctx, &assets, &fixed, time))
}

#[test]
fn spot_is_seen_from_its_flank() {
    let (Some(ctx), Some(path)) = (gpu(), shared_model("spot_triangulated.obj")) else { return };
    let config = small(Config::default());
    let (auto, fixed) = against_fixed_yaw(ctx, Mesh::load(&path).unwrap(), &config, 0.0);
    eprintln!("Spot covers {:.1} % of the frame by default, {:.1} % at yaw 20°", auto * 100.0, fixed * 100.0);
    assert!(auto > fixed * 1.1, "Spot: {auto:.3} of the frame by default against {fixed:.3} at yaw 20°");
}

#[test]
fn wuson_running_is_seen_from_its_flank_at_its_pose() {
    let (Some(ctx), Some(path)) = (gpu(), shared_model("wuson_skinned.glb")) else { return };
    let mut config = small(Config::default());
    config.animation.clip = Some("Wuson_Run".into());
    let (auto, fixed) = against_fixed_yaw(ctx, Mesh::load(&path).unwrap(), &config, 0.4);
    eprintln!("Wuson at 0.4 s covers {:.1} % by default, {:.1} % at yaw 20°", auto * 100.0, fixed * 100.0);
    assert!(auto > fixed * 1.1, "Wuson: {auto:.3} of the frame by default against {fixed:.3} at yaw 20°");
}
