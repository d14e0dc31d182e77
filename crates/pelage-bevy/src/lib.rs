//! Pelage's fur in Bevy: wet, curly, clumping shells (Silva et al., *Curling and Clumping Fur
//! Represented by Texture Layers*) on any `Mesh3d` with UVs.
//!
//! ```no_run
//! use bevy::prelude::*;
//! use pelage_bevy::{Fur, PelagePlugin};
//!
//! fn main() {
//!     App::new().add_plugins((DefaultPlugins, PelagePlugin)).add_systems(Startup, setup).run();
//! }
//!
//! fn setup(mut commands: Commands, mut meshes: ResMut<Assets<Mesh>>) {
//!     commands.spawn((Mesh3d(meshes.add(pelage_bevy::torus())), Fur::default()));
//!     commands.spawn((Camera3d::default(), Transform::from_xyz(0.0, 1.0, 3.0).looking_at(Vec3::ZERO, Vec3::Y)));
//! }
//! ```
//!
//! The method is `pelage-core`'s (mesh processing, fur textures, strands, wetness mask, droplets),
//! and the fur is drawn by `pelage`'s own `FurRenderer` on Bevy's device (both are on wgpu 30):
//! what `pelage render` draws — the light's opacity maps, the shells with their LOD and sampling,
//! the fins — over each 3D view after Bevy's transparent pass, against its depth.

#![deny(missing_docs)]

mod convert;
mod fur;
mod render;
mod simulate;
mod skin;
mod water;

use bevy::app::{App, Plugin, PostUpdate};
use bevy::asset::AssetApp;
use bevy::core_pipeline::core_3d::main_transparent_pass_3d;
use bevy::core_pipeline::{Core3d, Core3dSystems};
use bevy::ecs::prelude::*;
use bevy::render::settings::{Backends, RenderCreation, WgpuSettings};
use bevy::render::{ExtractSchedule, Render, RenderApp, RenderPlugin, RenderSystems};
use bevy::transform::TransformSystems;

pub use convert::{bevy_mesh, coat_texture, fur_mesh, load_mesh, torus};
pub use fur::{Fur, FurPreset, FurPresetLoader, FurredScene, PresetError};
pub use pelage_core::Config;
pub use simulate::FurState;
pub use water::{Dry, Rain, Soak, Splash, Wetness};

/// Bevy's render plugin on the primary backends (Vulkan, Metal, DX12; `WGPU_BACKEND` overrides):
/// `DefaultPlugins.set(pelage_bevy::render_plugin())`. Pelage's wgpu brings its GL backend into
/// Bevy's, and where the only adapters are software ones (lavapipe and llvmpipe) Bevy then picks
/// GL, where Bevy 0.20's own shadow shader does not compile. On a GPU it changes nothing.
pub fn render_plugin() -> RenderPlugin {
    let backends = Backends::from_env().unwrap_or(Backends::PRIMARY);
    let settings = WgpuSettings { backends: Some(backends), ..Default::default() };
    RenderPlugin { render_creation: RenderCreation::Automatic(Box::new(settings)), ..Default::default() }
}

/// Adds fur to Bevy: the `Fur` component, `.toml` presets as `FurPreset` assets, the water
/// messages, the strand and drying systems and the shell pass. Add it after `DefaultPlugins` (or
/// after the asset, mesh and transform plugins, to simulate without drawing).
pub struct PelagePlugin;

/// The systems that build and step the fur, in `PostUpdate` after transforms propagate: put
/// systems that read `Wetness` after this set to see the frame's water.
#[derive(SystemSet, Debug, Clone, PartialEq, Eq, Hash)]
pub struct FurSystems;

impl Plugin for PelagePlugin {
    fn build(&self, app: &mut App) {
        app.init_asset::<FurPreset>()
            .init_asset_loader::<FurPresetLoader>()
            .add_message::<Splash>()
            .add_message::<Rain>()
            .add_message::<Soak>()
            .add_message::<Dry>()
            .configure_sets(PostUpdate, FurSystems.after(TransformSystems::Propagate))
            .add_systems(
                PostUpdate,
                (
                    simulate::fur_scene_meshes,
                    simulate::drop_removed_fur,
                    simulate::build_fur,
                    simulate::read_water.pipe(simulate::step_fur),
                )
                    .chain()
                    .in_set(FurSystems),
            );
    }

    /// Without Bevy's renderer (a server, a headless simulation) the fur still builds, steps and
    /// gets wet; it is drawn only where a render app is.
    fn finish(&self, app: &mut App) {
        if app.get_sub_app(RenderApp).is_none() {
            return;
        }
        let render_app = app.sub_app_mut(RenderApp);
        render_app
            .init_resource::<render::ExtractedFurs>()
            .init_resource::<render::FurRenderers>()
            .add_systems(ExtractSchedule, render::extract_fur)
            .add_systems(Render, render::prepare_fur.in_set(RenderSystems::PrepareResources))
            .add_systems(
                Core3d,
                render::draw_fur.after(main_transparent_pass_3d).in_set(Core3dSystems::MainPass),
            );
    }
}
