//! The plugin in a headless Bevy app on lavapipe: the default torus with fur, framed as
//! `pelage render` frames it. One app, one test (Bevy's shaders compile once): the fur reaches
//! past the skin's silhouette, a `Splash` changes the picture where it hit and not elsewhere, a
//! cube in front hides the fur behind it, the picture matches `pelage render`'s, and on a skinned
//! torus the fur goes where its joint takes the skin.

mod common;

use bevy::prelude::*;
use common::*;
use pelage_bevy::{Config, Fur, FurState, Splash, Wetness};

const BACKGROUND: [f32; 3] = [0.10, 0.11, 0.13];

fn v(p: pelage_core::glam::Vec3) -> Vec3 {
    Vec3::from_array(p.to_array())
}

/// Everything `pelage render` can draw on: fins, the light's opacity maps (self-shadowing), the
/// layer LOD and its sampling. One renderer draws it in both hosts.
fn config() -> Config {
    let mut config = Config::default();
    (config.fins.enabled, config.shadows.enabled, config.lod.enabled) = (true, true, true);
    config
}

/// `pelage render`'s camera for the default torus at the tests' size.
fn pelage_camera(config: &Config) -> pelage_core::Camera {
    let assets =
        pelage_core::FurAssets::prepare(pelage_core::input::mesh::torus(&config.torus).unwrap(), config)
            .unwrap();
    let (mesh, fur_length) = (&assets.mesh, assets.fur_length(config));
    pelage_core::Camera::framing(&mesh.positions, fur_length, &config.camera, WIDTH as f32 / HEIGHT as f32)
}

/// The skin as `pelage render` shades it, roughly: the coat × skin brightness, half lit.
fn skin(config: &Config, images: &mut Assets<Image>) -> StandardMaterial {
    let k = config.shading.skin_brightness * (0.35 + 0.65 * 0.5);
    StandardMaterial {
        base_color: Color::linear_rgb(k, k, k),
        base_color_texture: Some(images.add(pelage_bevy::coat_texture(config).unwrap())),
        unlit: true,
        ..default()
    }
}

fn pelage_render(config: &Config) -> image::RgbaImage {
    let mut config = config.clone();
    (config.output.width, config.output.height) = (WIDTH, HEIGHT);
    let ctx = pelage::GpuContext::headless().expect("an adapter for `pelage render`");
    let assets =
        pelage::FurAssets::prepare(pelage_core::input::mesh::torus(&config.torus).unwrap(), &config).unwrap();
    let picture = pelage::render_image(&ctx, &assets, &config).unwrap();
    image::RgbaImage::from_raw(picture.width, picture.height, picture.rgba).unwrap()
}

fn background_u8() -> [u8; 3] {
    BACKGROUND.map(|c| (c * 255.0).round() as u8)
}

/// The screen position of a world point.
fn project(camera: &pelage_core::Camera, p: Vec3) -> (u32, u32) {
    let clip = camera.view_projection() * pelage_core::glam::Vec4::new(p.x, p.y, p.z, 1.0);
    let (x, y) = (clip.x / clip.w, clip.y / clip.w);
    (((x * 0.5 + 0.5) * WIDTH as f32) as u32, ((0.5 - y * 0.5) * HEIGHT as f32) as u32)
}

#[test]
fn fur_in_a_bevy_scene_grows_past_the_skin_gets_wet_where_splashed_hides_behind_a_cube_and_matches_pelage() {
    if skip() {
        return;
    }
    let config = config();
    let camera = pelage_camera(&config);
    let projection = PerspectiveProjection {
        fov: camera.fov_y,
        aspect_ratio: camera.aspect,
        near: camera.near,
        ..default()
    };
    let eye = Transform::from_translation(v(camera.eye)).looking_at(v(camera.target), Vec3::Y);
    let light = Vec3::from_array(config.shading.light_direction);
    let mut scene = scene(eye, projection, Color::srgb(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2]), light);
    let world = scene.app.world_mut();
    let mesh = world.resource_mut::<Assets<Mesh>>().add(pelage_bevy::torus());
    let material = skin(&config, &mut world.resource_mut::<Assets<Image>>());
    let material = world.resource_mut::<Assets<StandardMaterial>>().add(material);
    let torus = world.spawn((Mesh3d(mesh), MeshMaterial3d(material), Fur::new(config.clone()))).id();
    scene.frames(3);
    assert!(scene.app.world().get::<FurState>(torus).is_some(), "the fur was built");
    let furry = scene.capture();
    save(&furry, "furry.png");

    // One method, two hosts: the plugin's torus against `pelage render`'s.
    let reference = pelage_render(&config);
    save(&reference, "pelage-render.png");
    let everywhere = mean_difference(&furry, &reference, |_, _| true);
    let bg = background_u8();
    let (ours, theirs) = (covered(&furry, bg), covered(&reference, bg));
    let overlap = ours.iter().zip(&theirs).filter(|(a, b)| **a && **b).count() as f64;
    let union = ours.iter().zip(&theirs).filter(|(a, b)| **a || **b).count() as f64;
    eprintln!(
        "against pelage render: mean difference {everywhere:.2} levels, coverage IoU {:.3}",
        overlap / union
    );
    assert!(
        overlap / union > 0.95,
        "the fur covers another region than `pelage render`'s: IoU {:.3}",
        overlap / union
    );
    assert!(
        everywhere < 3.0,
        "mean difference {everywhere:.2} levels from `pelage render` (see target/bevy-test)"
    );
    // Each feature shows in the plugin's picture: it is nearer `pelage render` with the feature
    // than without it.
    let features: [(&str, fn(&mut Config)); 3] = [
        ("fins", |c| c.fins.enabled = false),
        ("self-shadowing", |c| c.shadows.enabled = false),
        ("the LOD", |c| c.lod.enabled = false),
    ];
    for (feature, switch_off) in features {
        let mut without = config.clone();
        switch_off(&mut without);
        let other = mean_difference(&furry, &pelage_render(&without), |_, _| true);
        eprintln!("against pelage render without {feature}: {other:.2} levels");
        assert!(other > everywhere, "without {feature} `pelage render` is as near ({other:.2} levels)");
    }

    // The scene's directional light lights it: from the other side the coat looks otherwise.
    let set_light = |scene: &mut Scene, towards: Vec3| {
        let light = scene.light;
        *scene.app.world_mut().get_mut::<Transform>(light).unwrap() =
            Transform::from_translation(towards).looking_at(Vec3::ZERO, Vec3::Y);
    };
    set_light(&mut scene, -light);
    scene.frames(2);
    let relit = scene.capture();
    let change = mean_difference(&furry, &relit, |_, _| true);
    eprintln!("the light from the other side: {change:.2} levels");
    assert!(change > 3.0, "moving the directional light changed the fur by {change:.2} levels only");
    set_light(&mut scene, light);

    // The fur reaches past the skin: the same view with the fur taken off.
    scene.app.world_mut().entity_mut(torus).remove::<Fur>();
    scene.frames(2);
    let bare = scene.capture();
    save(&bare, "bare.png");
    let skin_only = covered(&bare, bg);
    let beyond = ours.iter().zip(&skin_only).filter(|(f, s)| **f && !**s).count();
    let skin_pixels = skin_only.iter().filter(|&&s| s).count();
    eprintln!("fur beyond the skin's silhouette: {beyond} pixels (skin {skin_pixels})");
    assert!(beyond as f64 > 0.08 * skin_pixels as f64, "{beyond} pixels of fur past a skin of {skin_pixels}");

    // A splash where the ray from the eye meets the tube nearest the camera, right of centre.
    scene.app.world_mut().entity_mut(torus).insert(Fur::new(config.clone()));
    scene.frames(3);
    let before = scene.capture();
    let aim = Vec3::new(0.8, 0.0, 0.55).normalize() * 1.0;
    let (hx, hy) = project(&camera, aim);
    let ray = Ray3d::new(eye.translation, Dir3::new(aim - eye.translation).unwrap());
    scene.app.world_mut().write_message(Splash { ray, radius: 1.0, wetness: 1.0 });
    scene.frames(4);
    let wet = scene.capture();
    save(&wet, "splashed.png");
    let wetness = *scene.app.world().get::<Wetness>(torus).unwrap();
    assert!(wetness.wet_fraction > 0.002 && wetness.wet_fraction < 0.2, "{:?}", wetness.wet_fraction);
    let near = |x: u32, y: u32| x.abs_diff(hx) < 20 && y.abs_diff(hy) < 20;
    let (at_hit, far) = (
        mean_difference(&before, &wet, near),
        mean_difference(&before, &wet, |x, y| x.abs_diff(hx) > 60 || y.abs_diff(hy) > 60),
    );
    eprintln!("splash at ({hx}, {hy}): {at_hit:.2} levels there, {far:.2} elsewhere");
    assert!(
        at_hit > 4.0 && at_hit > 8.0 * far,
        "the splash changed {at_hit:.2} levels at the hit, {far:.2} elsewhere"
    );

    // Depth against the scene: a cube between the camera and the left of the ring.
    let world = scene.app.world_mut();
    let cube = world.resource_mut::<Assets<Mesh>>().add(Cuboid::new(0.5, 0.5, 0.5));
    let grey = world.resource_mut::<Assets<StandardMaterial>>().add(StandardMaterial {
        base_color: Color::srgb(0.2, 0.6, 0.3),
        unlit: true,
        ..default()
    });
    let in_front = eye.translation.lerp(Vec3::new(-0.9, 0.0, 0.3), 0.55);
    world.spawn((Mesh3d(cube), MeshMaterial3d(grey), Transform::from_translation(in_front)));
    scene.frames(3);
    let hidden = scene.capture();
    save(&hidden, "cube.png");
    // The README's picture: dry, then splashed with the cube in front.
    save(&side_by_side(&before, &hidden), "readme.png");
    let (cx, cy) = project(&camera, in_front);
    let green = |p: &image::Rgba<u8>| p.0[1] > p.0[0] + 40 && p.0[1] > p.0[2] + 40;
    let square = |x: u32, y: u32| x.abs_diff(cx) < 10 && y.abs_diff(cy) < 10;
    let cube_pixels: Vec<_> = hidden.enumerate_pixels().filter(|(x, y, _)| square(*x, *y)).collect();
    assert_eq!(cube_pixels.len(), 19 * 19, "the cube's square lies in the picture");
    assert!(cube_pixels.iter().all(|(_, _, p)| green(p)), "fur drew over the cube in front of it");
    assert!(ours[(cy * WIDTH + cx) as usize], "the cube's centre hides fur (the test's premise)");
    let right_half = |cover: &[bool]| {
        cover.iter().enumerate().filter(|(i, c)| **c && *i as u32 % WIDTH > WIDTH / 2).count()
    };
    let (with_cube, without) = (right_half(&covered(&hidden, bg)), right_half(&ours));
    assert!(
        with_cube * 10 > without * 9,
        "fur away from the cube went missing: {with_cube} pixels of {without}"
    );

    // A skinned torus: its one joint moves it right, and the fur is drawn where the skin went.
    let world = scene.app.world_mut();
    let cube_entities: Vec<Entity> = world.query_filtered::<Entity, With<Mesh3d>>().iter(world).collect();
    for entity in cube_entities {
        world.despawn(entity);
    }
    let (joint, skinned) = skinned_torus(world, &config);
    scene.frames(3);
    assert!(scene.app.world().get::<FurState>(skinned).is_some(), "the skinned fur was built");
    let left = scene.capture();
    scene.app.world_mut().get_mut::<Transform>(joint).unwrap().translation.x = 0.4;
    // The jump whips the fur flat; a second and a half later it stands again.
    scene.frames(45);
    let right = scene.capture();
    save(&right, "skinned.png");
    // The same torus placed there rigidly, for comparison.
    scene.app.world_mut().despawn(skinned);
    let rigid = rigid_torus(scene.app.world_mut(), &config, Vec3::X * 0.4);
    scene.frames(3);
    assert!(scene.app.world().get::<FurState>(rigid).is_some());
    let placed = scene.capture();
    let centroid = |picture: &image::RgbaImage| {
        let cover = covered(picture, bg);
        let xs: Vec<f64> =
            cover.iter().enumerate().filter(|(_, c)| **c).map(|(i, _)| (i as u32 % WIDTH) as f64).collect();
        (xs.iter().sum::<f64>() / xs.len() as f64, xs.len() as f64)
    };
    let ((x0, _), (x1, n1), (x2, n2)) = (centroid(&left), centroid(&right), centroid(&placed));
    let apart = mean_difference(&right, &placed, |_, _| true);
    eprintln!(
        "skinned: coverage centroid {x0:.1} → {x1:.1} px, placed rigidly {x2:.1}; {n1} against {n2} pixels, mean difference {apart:.2}"
    );
    assert!(x1 - x0 > 20.0, "the fur did not move with its joint: {x0:.1} → {x1:.1}");
    assert!(
        (x1 - x2).abs() < 2.0 && (n1 - n2).abs() < 0.05 * n2,
        "the skinned fur is not where the skin went"
    );
}

fn rigid_torus(world: &mut World, config: &Config, at: Vec3) -> Entity {
    let mesh = world.resource_mut::<Assets<Mesh>>().add(pelage_bevy::torus());
    let material = skin(config, &mut world.resource_mut::<Assets<Image>>());
    let material = world.resource_mut::<Assets<StandardMaterial>>().add(material);
    world
        .spawn((
            Mesh3d(mesh),
            MeshMaterial3d(material),
            Transform::from_translation(at),
            Fur::new(config.clone()),
        ))
        .id()
}

/// The default torus bound wholly to one joint at the origin, with fur.
fn skinned_torus(world: &mut World, config: &Config) -> (Entity, Entity) {
    use bevy::mesh::skinning::{SkinnedMesh, SkinnedMeshInverseBindposes};
    use bevy::mesh::VertexAttributeValues;
    let mut torus = pelage_bevy::torus();
    let count = torus.count_vertices();
    torus.insert_attribute(Mesh::ATTRIBUTE_JOINT_INDEX, VertexAttributeValues::Uint16x4(vec![[0; 4]; count]));
    torus.insert_attribute(Mesh::ATTRIBUTE_JOINT_WEIGHT, vec![[1.0f32, 0.0, 0.0, 0.0]; count]);
    let mesh = world.resource_mut::<Assets<Mesh>>().add(torus);
    let bindposes = world
        .resource_mut::<Assets<SkinnedMeshInverseBindposes>>()
        .add(SkinnedMeshInverseBindposes::from(vec![Mat4::IDENTITY]));
    let material = skin(config, &mut world.resource_mut::<Assets<Image>>());
    let material = world.resource_mut::<Assets<StandardMaterial>>().add(material);
    let joint = world.spawn(Transform::default()).id();
    let skinned = SkinnedMesh { inverse_bindposes: bindposes, joints: vec![joint] };
    let torus = world.spawn((Mesh3d(mesh), MeshMaterial3d(material), skinned, Fur::new(config.clone()))).id();
    (joint, torus)
}
