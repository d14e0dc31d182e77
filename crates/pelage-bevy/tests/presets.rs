//! Presets as Bevy assets (every file of `presets/` and `presets/figures/`) and the fur's life without a renderer (a headless simulation): every
//! preset loads as the CLI reads it, a bad one fails with the CLI's message, an edited preset
//! rebuilds the fur, and the water messages wet and dry it.

use std::path::Path;
use std::time::Duration;

use bevy::asset::LoadState;
use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use pelage_bevy::{Config, Dry, Fur, FurPreset, FurState, PelagePlugin, Rain, Soak, Wetness};

fn app(assets: &Path) -> App {
    let mut app = App::new();
    app.add_plugins((
        MinimalPlugins,
        AssetPlugin { file_path: assets.display().to_string(), ..default() },
        TransformPlugin,
        PelagePlugin,
    ))
    .init_asset::<Mesh>()
    .insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_secs_f32(1.0 / 30.0)));
    app.finish();
    app.cleanup();
    app
}

fn presets_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets").canonicalize().unwrap()
}

/// Loads `name` and runs the app until it loaded or failed (the failure's message).
fn load(app: &mut App, name: &str) -> Result<Handle<FurPreset>, String> {
    let handle: Handle<FurPreset> = app.world().resource::<AssetServer>().load(name.to_string());
    for _ in 0..2000 {
        app.update();
        match app.world().resource::<AssetServer>().load_state(&handle) {
            LoadState::Loaded => return Ok(handle),
            LoadState::Failed(e) => return Err(e.to_string()),
            _ => std::thread::sleep(Duration::from_millis(2)),
        }
    }
    panic!("{name} neither loaded nor failed in 2000 frames");
}

#[test]
fn every_preset_loads_as_the_cli_reads_it() {
    let dir = presets_dir();
    let mut app = app(&dir);
    // `presets/` and its `figures/`, as asset paths.
    let mut names: Vec<String> = ["", "figures/"]
        .iter()
        .flat_map(|sub| {
            std::fs::read_dir(dir.join(sub))
                .unwrap()
                .map(move |e| format!("{sub}{}", e.unwrap().file_name().into_string().unwrap()))
        })
        // `figures/index.toml` lists the figures for `pelage figures`; it is not a preset.
        .filter(|n| n.ends_with(".toml") && n != "figures/index.toml")
        .collect();
    names.sort();
    assert!(names.len() >= 30, "{names:?}");
    for name in names {
        let handle = load(&mut app, &name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let preset = app.world().resource::<Assets<FurPreset>>().get(&handle).unwrap().clone();
        // The figures' presets name meshes outside their folder, which the CLI reads only with
        // --allow-outside-paths: those are compared as parsed.
        let path = dir.join(&name);
        let mut cli = Config::load(&path)
            .or_else(|_| Config::from_toml(&std::fs::read_to_string(&path).unwrap(), &name))
            .unwrap();
        for key in &preset.dropped_files {
            if let pelage_core::settings::tunables::Slot::File(file) =
                (pelage_core::settings::tunables::find(key).unwrap().field)(&mut cli)
            {
                *file = None;
            }
        }
        assert_eq!(preset.config, cli, "{name}: the asset and `pelage --preset` disagree");
    }
}

#[test]
fn a_bad_preset_fails_with_the_clis_message() {
    let dir = std::env::temp_dir().join(format!("pelage-bevy-presets-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in [
        ("zero.toml", "[fur]\nlayers = 0\n"),
        ("syntax.toml", "[fur\nlayers = 3\n"),
        ("unknown.toml", "[fur]\nlayer = 3\n"),
    ] {
        std::fs::write(dir.join(name), text).unwrap();
        let cli = Config::load(&dir.join(name))
            .unwrap_err()
            .to_string()
            .replace(&dir.join(name).display().to_string(), name);
        let mut app = app(&dir);
        let asset = load(&mut app, name).unwrap_err();
        assert!(asset.contains(&cli), "{name}: the asset failed with {asset:?}, the CLI with {cli:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A torus with fur from `fur`, run until the fur is built.
fn furry(app: &mut App, fur: Fur) -> Entity {
    let mesh = app.world_mut().resource_mut::<Assets<Mesh>>().add(pelage_bevy::torus());
    let entity = app.world_mut().spawn((Mesh3d(mesh), fur)).id();
    for _ in 0..50 {
        app.update();
        if app.world().get::<FurState>(entity).is_some() {
            return entity;
        }
    }
    panic!("the fur was not built in 50 frames");
}

#[test]
fn an_edited_preset_rebuilds_the_fur_and_a_shading_change_does_not() {
    let mut app = app(&presets_dir());
    let handle = load(&mut app, "short-velvet.toml").unwrap();
    let torus = furry(&mut app, Fur::from_preset(handle.clone()));
    let state = |app: &App| {
        let s = app.world().get::<FurState>(torus).unwrap();
        (s.generation(), s.config().fur.length, s.config().shading.specular_strength)
    };
    let (first, length, _) = state(&app);
    let preset_length = app.world().resource::<Assets<FurPreset>>().get(&handle).unwrap().config.fur.length;
    assert_eq!(length, preset_length, "the preset's settings replaced the defaults");
    // What a file watcher does on save: the asset changes.
    app.world_mut().resource_mut::<Assets<FurPreset>>().get_mut(&handle).unwrap().config.fur.length =
        Some(0.3);
    app.update();
    let (second, length, _) = state(&app);
    assert_eq!((length, second > first), (Some(0.3), true), "a longer coat needs new strands");
    app.world_mut()
        .resource_mut::<Assets<FurPreset>>()
        .get_mut(&handle)
        .unwrap()
        .config
        .shading
        .specular_strength = 0.9;
    app.update();
    assert_eq!(state(&app), (second, Some(0.3), 0.9), "shading changes in place");
}

#[test]
fn water_messages_soak_rain_and_dry_the_fur_and_wetness_reports_it() {
    let mut app = app(&presets_dir());
    let torus = furry(&mut app, Fur::new(Config::default()));
    let wetness = |app: &App| *app.world().get::<Wetness>(torus).unwrap();
    assert_eq!(wetness(&app).wet_fraction, 0.0, "dry to start with");
    app.world_mut().write_message(Soak { target: Some(torus), wetness: 1.0 });
    app.update();
    let soaked = wetness(&app);
    assert!(soaked.wet_fraction > 0.9 && soaked.mean > 0.8, "{:?} {:?}", soaked.wet_fraction, soaked.mean);
    // ρ at a point of the coat, for gameplay: the UV of a vertex.
    let at_vertex = |app: &App| {
        let state = app.world().get::<FurState>(torus).unwrap();
        let uv = state.assets().mesh.uvs[100];
        state.wetness_at(Vec2::new(uv.x, uv.y))
    };
    assert!(at_vertex(&app) > 0.8, "soaked there: {}", at_vertex(&app));
    app.world_mut().write_message(Dry { target: None });
    app.update();
    assert_eq!(wetness(&app).wet_fraction, 0.0);
    assert_eq!(at_vertex(&app), 0.0, "dry there");
    app.world_mut().write_message(Rain { target: None, rate: 200.0 });
    app.update();
    let first = wetness(&app).wet_fraction;
    for _ in 0..10 {
        app.update();
    }
    let later = wetness(&app).wet_fraction;
    assert!(first > 0.0 && later > first, "rain keeps falling: {first} then {later}");
    app.world_mut().write_message(Rain { target: None, rate: 0.0 });
    app.world_mut().write_message(Soak { target: Some(Entity::PLACEHOLDER), wetness: 1.0 });
    app.update();
    assert!(wetness(&app).wet_fraction <= later + 1e-6, "a soak aimed elsewhere leaves this fur be");
}

#[test]
fn fur_on_a_skinned_mesh_follows_its_joint_and_trails_behind_it() {
    use bevy::mesh::skinning::{SkinnedMesh, SkinnedMeshInverseBindposes};
    use bevy::mesh::VertexAttributeValues;
    let mut app = app(&presets_dir());
    app.init_asset::<SkinnedMeshInverseBindposes>();
    let mut torus = pelage_bevy::torus();
    let count = torus.count_vertices();
    torus.insert_attribute(Mesh::ATTRIBUTE_JOINT_INDEX, VertexAttributeValues::Uint16x4(vec![[0; 4]; count]));
    torus.insert_attribute(Mesh::ATTRIBUTE_JOINT_WEIGHT, vec![[1.0f32, 0.0, 0.0, 0.0]; count]);
    let world = app.world_mut();
    let mesh = world.resource_mut::<Assets<Mesh>>().add(torus);
    let bindposes = world
        .resource_mut::<Assets<SkinnedMeshInverseBindposes>>()
        .add(SkinnedMeshInverseBindposes::from(vec![Mat4::IDENTITY]));
    let joint = world.spawn(Transform::default()).id();
    let skinned = SkinnedMesh { inverse_bindposes: bindposes, joints: vec![joint] };
    let furry = world.spawn((Mesh3d(mesh), skinned, Fur::new(Config::default()))).id();
    for _ in 0..5 {
        app.update();
    }
    let mean = |app: &App, f: &dyn Fn(&FurState) -> Vec<[f32; 3]>| {
        let points = f(app.world().get::<FurState>(furry).expect("the fur was built"));
        points.iter().fold(Vec3::ZERO, |a, p| a + Vec3::from_array(*p)) / points.len() as f32
    };
    let surface = |s: &FurState| {
        s.simulation().surface().expect("a skinned surface").positions.iter().map(|p| p.to_array()).collect()
    };
    let tips = |s: &FurState| s.simulation().tips().to_vec();
    let rest = |s: &FurState| s.assets().mesh.positions.iter().map(|p| p.to_array()).collect();
    let at_rest = mean(&app, &rest);
    assert!((mean(&app, &surface) - at_rest).length() < 1e-4, "the skin stands in its bind pose");
    // The joint moves off along +x (1.5 units in 0.3 s): the surface goes with it, the tips trail.
    for k in 1..=9 {
        app.world_mut().get_mut::<Transform>(joint).unwrap().translation.x = 1.5 * (k as f32 / 9.0).powi(2);
        app.update();
    }
    let moved = mean(&app, &surface) - at_rest;
    assert!((moved - Vec3::X * 1.5).length() < 1e-3, "the fur's surface follows the joint: {moved}");
    let trailing = mean(&app, &tips);
    assert!(trailing.x < -1e-3, "the tips lag behind an accelerating skin: {trailing}");
    for _ in 0..150 {
        app.update();
    }
    let settled = mean(&app, &tips);
    assert!(
        settled.x.abs() < 0.2 * trailing.x.abs(),
        "held still, the fur settles: {settled} after {trailing}"
    );
}
