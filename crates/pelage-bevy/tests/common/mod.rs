//! A headless Bevy app (no window) drawing into an image on the environment's adapter (lavapipe
//! here and on CI), stepped at a fixed 1/30 s, and the pictures it reads back.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use bevy::app::PluginsState;
use bevy::asset::RenderAssetUsages;
use bevy::camera::RenderTarget;
use bevy::core_pipeline::tonemapping::Tonemapping;
use bevy::prelude::*;
use bevy::render::gpu_readback::{Readback, ReadbackComplete};
use bevy::render::render_resource::{Extent3d, TextureDimension, TextureFormat, TextureUsages};
use bevy::time::TimeUpdateStrategy;
use bevy::window::ExitCondition;
use bevy::winit::WinitPlugin;
use pelage_bevy::PelagePlugin;

/// A multiple of 64 wide, so the readback's rows carry no padding.
pub const WIDTH: u32 = 320;
pub const HEIGHT: u32 = 240;
pub const FRAME: f32 = 1.0 / 30.0;

/// `PELAGE_SKIP_GPU_TESTS=1` skips the picture tests on purpose (as in the other crates).
pub fn skip() -> bool {
    let skip = std::env::var_os("PELAGE_SKIP_GPU_TESTS").is_some_and(|v| v == "1");
    if skip {
        eprintln!("PELAGE_SKIP_GPU_TESTS=1: skipped");
    }
    skip
}

/// The app with Bevy's default plugins but no window, Pelage's plugin, assets read from `assets`.
pub fn app(assets: &Path) -> App {
    let mut app = App::new();
    app.add_plugins((
        DefaultPlugins
            .set(WindowPlugin { primary_window: None, exit_condition: ExitCondition::DontExit, ..default() })
            .set(AssetPlugin { file_path: assets.display().to_string(), ..default() })
            .set(pelage_bevy::render_plugin())
            .disable::<WinitPlugin>(),
        PelagePlugin,
    ))
    .insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_secs_f32(FRAME)));
    while app.plugins_state() == PluginsState::Adding {
        bevy::tasks::tick_global_task_pools_on_main_thread();
    }
    app.finish();
    app.cleanup();
    app
}

/// The scene the picture tests share: a camera drawing into an image, a directional light.
pub struct Scene {
    pub app: App,
    pub target: Handle<Image>,
    pub light: Entity,
}

/// `light`: towards the directional light (its forward axis points the other way).
pub fn scene(camera: Transform, projection: PerspectiveProjection, background: Color, light: Vec3) -> Scene {
    scene_reading(&repository().join("presets"), camera, projection, background, light)
}

/// `scene`, its assets read from `folder`.
pub fn scene_reading(
    folder: &Path,
    camera: Transform,
    projection: PerspectiveProjection,
    background: Color,
    light: Vec3,
) -> Scene {
    let mut app = app(folder);
    let world = app.world_mut();
    let mut image = Image::new_fill(
        Extent3d { width: WIDTH, height: HEIGHT, depth_or_array_layers: 1 },
        TextureDimension::D2,
        &[0; 4],
        TextureFormat::Rgba8UnormSrgb,
        RenderAssetUsages::default(),
    );
    image.texture_descriptor.usage |= TextureUsages::RENDER_ATTACHMENT | TextureUsages::COPY_SRC;
    let target = world.resource_mut::<Assets<Image>>().add(image);
    world.insert_resource(ClearColor(background));
    world.spawn((
        Camera3d::default(),
        RenderTarget::Image(target.clone().into()),
        Projection::Perspective(projection),
        // Pelage's shells write linear light into an sRGB target, as `pelage render` does.
        Tonemapping::None,
        camera,
    ));
    let light = world
        .spawn((
            DirectionalLight::default(),
            Transform::from_translation(light).looking_at(Vec3::ZERO, Vec3::Y),
        ))
        .id();
    Scene { app, target, light }
}

impl Scene {
    pub fn frames(&mut self, n: usize) {
        for _ in 0..n {
            self.app.update();
        }
    }

    /// The target's pixels after the frames so far (a few more run while the copy comes back).
    pub fn capture(&mut self) -> image::RgbaImage {
        let slot: Arc<Mutex<Option<Vec<u8>>>> = Arc::default();
        let sink = slot.clone();
        let reader = self
            .app
            .world_mut()
            .spawn(Readback::texture(self.target.clone()))
            .observe(move |done: On<ReadbackComplete>| {
                sink.lock().unwrap().get_or_insert_with(|| done.data.clone());
            })
            .id();
        for _ in 0..60 {
            self.app.update();
            if slot.lock().unwrap().is_some() {
                break;
            }
        }
        self.app.world_mut().despawn(reader);
        let data = slot.lock().unwrap().take().expect("the picture came back from the GPU within 60 frames");
        image::RgbaImage::from_raw(WIDTH, HEIGHT, data).expect("a whole picture")
    }
}

pub fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Where the tests leave their pictures (a failure's, and the README's screenshot).
pub fn artifacts() -> PathBuf {
    let dir = repository().join("target/bevy-test");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn save(picture: &image::RgbaImage, name: &str) -> PathBuf {
    let path = artifacts().join(name);
    picture.save(&path).unwrap();
    path
}

/// Pixels that differ from `background` by more than a few levels.
pub fn covered(picture: &image::RgbaImage, background: [u8; 3]) -> Vec<bool> {
    picture.pixels().map(|p| (0..3).any(|c| (p.0[c] as i32 - background[c] as i32).abs() > 6)).collect()
}

/// Mean absolute difference per channel, 0–255, over the pixels `inside` picks.
pub fn mean_difference(a: &image::RgbaImage, b: &image::RgbaImage, inside: impl Fn(u32, u32) -> bool) -> f64 {
    let (mut sum, mut count) = (0.0f64, 0.0f64);
    for (x, y, p) in a.enumerate_pixels() {
        if inside(x, y) {
            let q = b.get_pixel(x, y);
            sum += (0..3).map(|c| (p.0[c] as f64 - q.0[c] as f64).abs()).sum::<f64>();
            count += 3.0;
        }
    }
    sum / count.max(1.0)
}

/// `a` and `b` next to each other (the README's before-and-after picture).
pub fn side_by_side(a: &image::RgbaImage, b: &image::RgbaImage) -> image::RgbaImage {
    let mut out = image::RgbaImage::new(a.width() + b.width(), a.height().max(b.height()));
    image::imageops::replace(&mut out, a, 0, 0);
    image::imageops::replace(&mut out, b, a.width() as i64, 0);
    out
}
