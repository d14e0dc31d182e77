//! The `Fur` component and Pelage presets as Bevy assets.

use bevy::asset::{io::Reader, Asset, AssetLoader, Handle, LoadContext};
use bevy::ecs::component::Component;
use bevy::reflect::TypePath;
use pelage_core::Config;

use bevy::render::sync_world::SyncToRenderWorld;

use crate::water::Wetness;

/// Fur on the entity's `Mesh3d`: shells bent by the strands, curled, clumped where wet, drawn
/// after Bevy's transparent 3D pass (the mesh's own material draws the skin under it).
///
/// The settings are a Pelage configuration, so a preset file means here what it means to
/// `pelage render`: `[fur]` (length, layers, curls), `[dynamics]`, `[wetness]`, `[shading]` and
/// `[groom]` apply. The scene is Bevy's: `[camera]`, `[output]`, `[torus]` and `[scenario]` are not
/// read, and the light is the scene's first `DirectionalLight` (`shading.light_direction` without
/// one). `[fins]`, `[shadows]` (the light's opacity maps) and `[lod]` apply as they do to
/// `pelage render`: the fur is drawn by the same renderer.
///
/// The strands feel the entity's motion (its `GlobalTransform`); on a `SkinnedMesh` the fur is
/// posed by the joints and each strand feels its own root's motion.
#[derive(Component, Clone, Debug, Default)]
#[require(Wetness, SyncToRenderWorld)]
pub struct Fur {
    /// The settings in use until `preset` has loaded (and without one).
    pub config: Config,
    /// A preset file (`assets/….toml`): once loaded its configuration replaces `config`, and
    /// again whenever the file changes (with Bevy's `file_watcher` feature, edits show live).
    pub preset: Option<Handle<FurPreset>>,
}

impl Fur {
    /// Fur with these settings.
    pub fn new(config: Config) -> Fur {
        Fur { config, preset: None }
    }

    /// Fur with a preset's settings (`asset_server.load("wet-dog.toml")`).
    pub fn from_preset(preset: Handle<FurPreset>) -> Fur {
        Fur { config: Config::default(), preset: Some(preset) }
    }
}

/// Fur on every mesh below this entity: a glTF character (`WorldAssetRoot` of a
/// `GltfAssetLabel::Scene`), whose meshes appear only once its scene has spawned. Each `Mesh3d`
/// descendant that has no `Fur` of its own gets a copy of this one.
#[derive(Component, Clone, Debug, Default)]
pub struct FurredScene(pub Fur);

/// A Pelage preset file as an asset: the configuration `pelage --preset` reads from it.
#[derive(Asset, TypePath, Clone, Debug)]
pub struct FurPreset {
    /// The settings the file holds, as the CLI reads them.
    pub config: Config,
    /// Keys that named files (a mesh, textures, style maps), cleared: the plugin takes only what
    /// Bevy's asset sources hand it.
    pub dropped_files: Vec<&'static str>,
}

/// Why a preset did not load: the message the CLI gives for the same file.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct PresetError(pub String);

/// Loads `.toml` presets with the CLI's parser and checks.
#[derive(Default, TypePath)]
pub struct FurPresetLoader;

impl AssetLoader for FurPresetLoader {
    type Asset = FurPreset;
    type Settings = ();
    type Error = PresetError;

    async fn load(
        &self,
        reader: &mut dyn Reader,
        _settings: &(),
        load_context: &mut LoadContext<'_>,
    ) -> Result<FurPreset, PresetError> {
        let name = load_context.path().to_string();
        let mut bytes = Vec::new();
        reader.read_to_end(&mut bytes).await.map_err(|e| PresetError(format!("{name}: {e}")))?;
        let opened = Config::from_preset_bytes(&name, &bytes).map_err(PresetError)?;
        if !opened.dropped_files.is_empty() {
            bevy::log::warn!(
                "{name}: {} name files, which the Bevy plugin does not read: give the mesh its texture through Bevy",
                opened.dropped_files.join(", ")
            );
        }
        Ok(FurPreset { config: opened.config, dropped_files: opened.dropped_files })
    }

    fn extensions(&self) -> &[&str] {
        &["toml"]
    }
}
