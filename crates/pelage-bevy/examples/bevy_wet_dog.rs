//! A furry mesh on a turntable: click to splash it, `R` for rain (again to stop), `S` to soak it
//! through, `D` to dry it; the window title says how wet it is. The strands swing with the turn.
//!
//! `cargo +1.97.1 run -p pelage-bevy --release --example bevy_wet_dog [MESH] [PRESET]`
//!
//! MESH is any mesh Pelage reads (OBJ, OBJ.GZ, PLY, glTF; without UVs Pelage unwraps it) — the
//! default torus without one, or the shipped `assets/models/spot_cc1.obj`; PRESET a file of the
//! repository's `presets/` (`fig7-wavy.toml`),
//! which hot-reloads with `--features bevy/file_watcher`.

use bevy::core_pipeline::tonemapping::Tonemapping;
use bevy::prelude::*;
use bevy::window::PrimaryWindow;
use pelage_bevy::{Dry, Fur, PelagePlugin, Rain, Soak, Splash, Wetness};

#[derive(Component)]
struct Turntable;

#[derive(Resource, Default)]
struct Raining(bool);

fn main() {
    App::new()
        // The repository's presets are the example's assets, wherever it is started from.
        .add_plugins((
            DefaultPlugins
                .set(AssetPlugin {
                    file_path: concat!(env!("CARGO_MANIFEST_DIR"), "/../../presets").into(),
                    ..default()
                })
                .set(pelage_bevy::render_plugin()),
            PelagePlugin,
        ))
        .init_resource::<Raining>()
        .add_systems(Startup, setup)
        .add_systems(Update, (turn, water, show_wetness))
        .run();
}

/// The default torus, or a mesh file through Pelage's own readers (UVs unwrapped where it has
/// none); a file that cannot be read ends the example with its message.
fn load_mesh(path: Option<&String>) -> Mesh {
    let Some(path) = path else {
        return pelage_bevy::torus();
    };
    pelage_bevy::load_mesh(std::path::Path::new(path)).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    })
}

fn setup(
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
    assets: Res<AssetServer>,
) {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh = load_mesh(args.first());
    let radius = half_diagonal(&mesh).unwrap_or(1.0);
    let fur = match args.get(1) {
        Some(preset) => Fur::from_preset(assets.load(preset.clone())),
        None => Fur::default(),
    };
    commands.spawn((
        Mesh3d(meshes.add(mesh)),
        MeshMaterial3d(
            materials.add(StandardMaterial { base_color: Color::srgb(0.3, 0.2, 0.12), ..default() }),
        ),
        Transform::from_scale(Vec3::splat(1.0 / radius)),
        fur,
        Turntable,
    ));
    commands.spawn((
        Camera3d::default(),
        // The fur is lit as `pelage render` lights it; Bevy's default tonemapper also needs its
        // `tonemapping_luts` feature.
        Tonemapping::None,
        Transform::from_xyz(0.0, 1.2, 3.0).looking_at(Vec3::ZERO, Vec3::Y),
    ));
    commands.spawn((
        DirectionalLight { illuminance: 8000.0, ..default() },
        Transform::from_xyz(1.0, 2.0, 1.5).looking_at(Vec3::ZERO, Vec3::Y),
    ));
    info!("click: splash · R: rain on/off · S: soak · D: dry");
}

fn turn(time: Res<Time>, mut turntables: Query<&mut Transform, With<Turntable>>) {
    for mut transform in &mut turntables {
        transform.rotate_y(0.6 * time.delta_secs());
    }
}

fn water(
    mouse: Res<ButtonInput<MouseButton>>,
    keys: Res<ButtonInput<KeyCode>>,
    window: Query<&Window, With<PrimaryWindow>>,
    camera: Query<(&Camera, &GlobalTransform)>,
    mut raining: ResMut<Raining>,
    (mut splash, mut rain, mut soak, mut dry): (
        MessageWriter<Splash>,
        MessageWriter<Rain>,
        MessageWriter<Soak>,
        MessageWriter<Dry>,
    ),
) {
    if mouse.just_pressed(MouseButton::Left) {
        let cursor = window.single().ok().and_then(Window::cursor_position);
        if let (Some(cursor), Ok((camera, at))) = (cursor, camera.single()) {
            if let Ok(ray) = camera.viewport_to_world(at, cursor) {
                splash.write(Splash { ray, radius: 1.25, wetness: 1.0 });
            }
        }
    }
    if keys.just_pressed(KeyCode::KeyR) {
        raining.0 = !raining.0;
        rain.write(Rain { target: None, rate: if raining.0 { 60.0 } else { 0.0 } });
    }
    if keys.just_pressed(KeyCode::KeyS) {
        soak.write(Soak { target: None, wetness: 1.0 });
    }
    if keys.just_pressed(KeyCode::KeyD) {
        dry.write(Dry { target: None });
    }
}

fn show_wetness(wetness: Query<&Wetness>, mut window: Query<&mut Window, With<PrimaryWindow>>) {
    if let (Ok(w), Ok(mut window)) = (wetness.single(), window.single_mut()) {
        window.title = format!("Pelage wet dog — {:.0} % wet, mean ρ {:.2}", w.wet_fraction * 100.0, w.mean);
    }
}

/// Half the diagonal of the mesh's bounding box.
fn half_diagonal(mesh: &Mesh) -> Option<f32> {
    let Some(bevy::mesh::VertexAttributeValues::Float32x3(positions)) =
        mesh.attribute(Mesh::ATTRIBUTE_POSITION)
    else {
        return None;
    };
    let (min, max) = positions
        .iter()
        .map(|&p| Vec3::from_array(p))
        .fold((Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)), |(lo, hi), p| (lo.min(p), hi.max(p)));
    (min.x <= max.x).then(|| (max - min).length() * 0.5)
}
