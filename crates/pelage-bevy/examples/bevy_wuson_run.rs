//! Wuson running with fur: `wuson_skinned.glb` loaded by Bevy's glTF loader as a scene, its
//! `Wuson_Run` clip played by Bevy's animation player, and `FurredScene` putting fur on its
//! skinned mesh (the fur's surface follows the joints, and each strand feels its root's motion).
//!
//! `cargo +1.97.1 run -p pelage-bevy --release --example bevy_wuson_run [GLB [ANIMATION]]`: GLB defaults
//! to the repository's `assets/models/wuson_skinned.glb`, ANIMATION (the clip's index in the
//! file) to 0, Wuson_Run. `tests/gltf.rs` runs this example's systems headless.

use std::path::{Path, PathBuf};

use bevy::core_pipeline::tonemapping::Tonemapping;
use bevy::prelude::*;
use pelage_bevy::{Config, Fur, FurredScene, PelagePlugin};

/// The glTF file (in the asset folder) and the animation to play.
#[derive(Resource, Clone)]
pub struct Character {
    pub file: String,
    pub animation: usize,
}

/// The clip to play, kept on the scene's root until the scene's player exists.
#[derive(Component)]
pub struct Clip(AnimationNodeIndex);

/// The character's scene with fur on its meshes, and its clip in an animation graph.
pub fn spawn_character(
    mut commands: Commands,
    character: Res<Character>,
    assets: Res<AssetServer>,
    mut graphs: ResMut<Assets<AnimationGraph>>,
) {
    let clip = GltfAssetLabel::Animation(character.animation).from_asset(character.file.clone());
    let (graph, index) = AnimationGraph::from_clip(assets.load(clip));
    let mut config = Config::default();
    config.fur.layers = 12;
    commands.spawn((
        WorldAssetRoot(assets.load(GltfAssetLabel::Scene(0).from_asset(character.file.clone()))),
        FurredScene(Fur::new(config)),
        Clip(index),
        AnimationGraphHandle(graphs.add(graph)),
    ));
}

/// Starts the clip, looping, on the player the scene spawned, with the root's graph.
pub fn play(
    mut commands: Commands,
    roots: Query<(Entity, &Clip, &AnimationGraphHandle)>,
    children: Query<&Children>,
    mut players: Query<&mut AnimationPlayer, Without<AnimationGraphHandle>>,
) {
    for (root, clip, graph) in &roots {
        for entity in children.iter_descendants(root) {
            if let Ok(mut player) = players.get_mut(entity) {
                player.play(clip.0).repeat();
                commands.entity(entity).insert(graph.clone());
            }
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let glb = args.first().map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models/wuson_skinned.glb"),
        PathBuf::from,
    );
    let animation = match args.get(1).map(|a| a.parse::<usize>()) {
        None => 0,
        Some(Ok(index)) => index,
        Some(Err(_)) => {
            eprintln!("error: ANIMATION is the clip's index in the file (0, 1, …), not {:?}", args[1]);
            std::process::exit(2);
        }
    };
    let (Some(folder), Some(file)) = (glb.parent(), glb.file_name()) else {
        eprintln!("error: {} names no file", glb.display());
        std::process::exit(2);
    };
    if !glb.is_file() {
        eprintln!("error: {} is not there (give a .glb path)", glb.display());
        std::process::exit(2);
    }
    App::new()
        .add_plugins((
            DefaultPlugins
                .set(AssetPlugin { file_path: folder.display().to_string(), ..default() })
                .set(pelage_bevy::render_plugin()),
            PelagePlugin,
        ))
        .insert_resource(Character { file: file.to_string_lossy().into_owned(), animation })
        .add_systems(Startup, (spawn_character, camera_and_light))
        .add_systems(Update, play)
        .run();
}

/// Wuson is 3.2 long along z and 1.5 tall: seen from its flank, a little above.
fn camera_and_light(mut commands: Commands) {
    commands.spawn((
        Camera3d::default(),
        Tonemapping::None,
        Transform::from_xyz(5.2, 1.6, 0.0).looking_at(Vec3::new(0.0, 0.7, 0.0), Vec3::Y),
    ));
    commands.spawn((
        DirectionalLight::default(),
        Transform::from_xyz(1.0, 2.0, 1.0).looking_at(Vec3::ZERO, Vec3::Y),
    ));
}
