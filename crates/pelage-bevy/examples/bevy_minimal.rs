//! The least a Bevy app needs for fur: the plugin, a `Fur` on a mesh with UVs, a camera.
//!
//! `cargo +1.97.1 run -p pelage-bevy --example bevy_minimal`

use bevy::core_pipeline::tonemapping::Tonemapping;
use bevy::prelude::*;
use pelage_bevy::{Fur, PelagePlugin};

fn main() {
    App::new().add_plugins((DefaultPlugins, PelagePlugin)).add_systems(Startup, setup).run();
}

fn setup(mut commands: Commands, mut meshes: ResMut<Assets<Mesh>>) {
    // The three lines: a mesh, and fur on it.
    commands.spawn((Mesh3d(meshes.add(pelage_bevy::torus())), Fur::default()));
    commands.spawn((
        Camera3d::default(),
        // The fur is lit as `pelage render` lights it; Bevy's default tonemapper also needs its
        // `tonemapping_luts` feature.
        Tonemapping::None,
        Transform::from_xyz(0.0, 1.6, 2.6).looking_at(Vec3::ZERO, Vec3::Y),
    ));
    commands.spawn((
        DirectionalLight::default(),
        Transform::from_xyz(1.0, 2.0, 1.5).looking_at(Vec3::ZERO, Vec3::Y),
    ));
}
