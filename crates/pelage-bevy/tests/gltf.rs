//! A glTF character through Bevy's own loader, by the `bevy_wuson_run` example's systems:
//! `wuson_skinned.glb` (shipped in `assets/models`) spawned as a scene, its `Wuson_Run` played by
//! Bevy's animation player, and `FurredScene` putting fur on its skinned mesh. The fur is built on the skin (its joints), follows the run
//! (the picture changes from one moment to the next) and reaches past the bare skin.

mod common;

use bevy::mesh::skinning::SkinnedMesh;
use bevy::prelude::*;
use common::*;
use pelage_bevy::{Fur, FurState, FurredScene};

#[path = "../examples/bevy_wuson_run.rs"]
#[allow(dead_code)]
mod example;

const BACKGROUND: Color = Color::srgb(0.10, 0.11, 0.13);

#[test]
fn wuson_loaded_by_bevy_runs_with_fur_on_its_skin() {
    if skip() {
        return;
    }
    let models = repository().join("assets/models");
    // Wuson is 3.2 long along z and 1.5 tall: seen from its flank, a little above.
    let eye = Transform::from_xyz(5.2, 1.6, 0.0).looking_at(Vec3::new(0.0, 0.7, 0.0), Vec3::Y);
    let projection = PerspectiveProjection { fov: 0.7, near: 0.1, ..default() };
    let mut scene = scene_reading(&models, eye, projection, BACKGROUND, Vec3::new(1.0, 2.0, 1.0));
    let wuson = example::Character { file: "wuson_skinned.glb".into(), animation: 0 };
    scene
        .app
        .insert_resource(wuson)
        .add_systems(Startup, example::spawn_character)
        .add_systems(Update, example::play);
    let mut built = None;
    for _ in 0..300 {
        scene.frames(1);
        let world = scene.app.world_mut();
        built = world.query::<(Entity, &FurState)>().iter(world).map(|(e, _)| e).next();
        if built.is_some() {
            break;
        }
    }
    let furry = built.expect("the fur was built on Wuson's mesh within 300 frames");
    assert!(scene.app.world().get::<SkinnedMesh>(furry).is_some(), "the fur is on the skinned mesh");
    scene.frames(10);
    let first = scene.capture();
    save(&first, "wuson-run-a.png");
    scene.frames(7);
    let later = scene.capture();
    save(&later, "wuson-run-b.png");
    let bg = BACKGROUND.to_srgba().to_u8_array_no_alpha();
    let running = mean_difference(&first, &later, |_, _| true);
    let cover = covered(&later, bg).iter().filter(|&&c| c).count();
    eprintln!("Wuson running: {running:.2} levels between two moments, {cover} pixels covered");
    assert!(running > 1.0, "the furry Wuson did not move: {running:.2} levels");
    // The fur reaches past the bare skin, at the same moment of the run.
    scene.app.world_mut().entity_mut(furry).remove::<Fur>();
    let world = scene.app.world_mut();
    let root = world.query_filtered::<Entity, With<FurredScene>>().single(world).unwrap();
    world.entity_mut(root).remove::<FurredScene>();
    scene.frames(2);
    let bare = scene.capture();
    save(&bare, "wuson-bare.png");
    let skin = covered(&bare, bg).iter().filter(|&&c| c).count();
    eprintln!("bare skin: {skin} pixels");
    assert!(skin > 2000, "Wuson is in the picture: {skin} pixels");
    assert!(cover as f64 > 1.03 * skin as f64, "fur {cover} pixels against a bare skin of {skin}");
    // And the coat, not the glTF's white material, is what shows on the body.
    let (with_fur, without) = (covered(&later, bg), covered(&bare, bg));
    let body = |x: u32, y: u32| {
        let i = (y * WIDTH + x) as usize;
        with_fur[i] && without[i]
    };
    let coat = mean_difference(&later, &bare, body);
    eprintln!("on the body the fur changes the picture by {coat:.1} levels");
    assert!(coat > 20.0, "the fur changed the body by {coat:.1} levels only");
}
