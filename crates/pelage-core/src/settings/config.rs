//! Every tunable in one serde tree with defaults: the CLI flags, TOML presets and (later) the viewer
//! all read and write this. Unknown keys and out-of-range values are errors that name the key.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::drawing::camera::CameraConfig;
use crate::drawing::shell_order::ShellOrder;
use crate::fur::dynamics::DynamicsConfig;
use crate::fur::fur_texture::FurTextureParams;
use crate::fur::scenario::Scenario;
use crate::fur::shells::{ControlPoint, CurlUnits};
use crate::fur::wetness::WetnessConfig;
use crate::input::animation::AnimationConfig;
use crate::input::mesh::{TorusParams, UnwrapConfig};

/// A preset opened from bytes (`Config::from_preset_bytes`): the configuration, and the keys
/// that named files, cleared.
#[derive(Debug)]
pub struct OpenedPreset {
    /// The settings.
    pub config: Config,
    /// The keys that named files.
    pub dropped_files: Vec<&'static str>,
}

/// Every setting of a render, as presets, flags and the viewer set them (`tunables::TABLE` lists them).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// The mesh to render when the command line names none (relative to the preset's folder);
    /// absent: the embedded torus.
    pub mesh: Option<PathBuf>,
    /// `[fur]`: the shells and the strands' look.
    pub fur: FurConfig,
    /// `[shading]`: Kajiya-Kay and the skin.
    pub shading: ShadingConfig,
    /// `[camera]`.
    pub camera: CameraConfig,
    /// `[output]`: the picture.
    pub output: OutputConfig,
    /// The embedded default mesh, used when no mesh file is given.
    pub torus: TorusParams,
    /// `[dynamics]`: the strands' motion.
    pub dynamics: DynamicsConfig,
    /// `[wetness]`: the mask, droplets, clumping and drying.
    pub wetness: WetnessConfig,
    /// What happens over time in `pelage animate`.
    pub scenario: Scenario,
    /// How meshes without UVs are unwrapped on load.
    pub unwrap: UnwrapConfig,
    /// The clip a skinned or morphing glTF plays.
    pub animation: AnimationConfig,
    /// Style maps: where the fur is long, thin, combed, curly, clumpy or tipped in another colour.
    pub groom: crate::fur::groom::GroomConfig,
    /// Layer LOD: fewer shells where the fur is few pixels tall.
    pub lod: crate::drawing::lod::LodConfig,
    /// Self-shadowing through a deep opacity map from the light.
    pub shadows: crate::drawing::shadow::ShadowConfig,
    /// Fins at the silhouette (Lengyel 2001).
    pub fins: crate::drawing::fins::FinConfig,
}

/// `[fur]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FurConfig {
    /// Number of shells N.
    pub layers: u32,
    /// Fur length L0 as a fraction of R, the mesh's bounding radius (half its bounding box's
    /// diagonal), so one value suits any mesh scale; absent: `DEFAULT_LENGTH`, shortened to
    /// `thickness_share` of the mesh's thin parts where they are thinner (`FurAssets::fur_length`),
    /// so a new mesh looks like fur on its first render.
    pub length: Option<f32>,
    /// How many times the geometry tile repeats over the UV square.
    pub tiling: f32,
    /// Stretch the tile along U or V so strands stay round where the UV map is anisotropic.
    pub isotropic_tiling: bool,
    /// Mipmap the geometry texture: distant fur fades instead of shimmering in motion, at the cost
    /// of softer strands at the silhouette.
    pub mipmaps: bool,
    /// Strand scattering and shape inside one tile.
    pub texture: FurTextureParams,
    /// Colour texture (PNG or JPEG); absent = the procedural two-tone coat.
    pub color_texture: Option<PathBuf>,
    /// Curl radius Kα, in units of R (the bounding radius: half the bounding box's diagonal), as
    /// the paper's Figure 7 gives it (docs/METHOD.md, "Curls").
    pub curl_radius: f32,
    /// What `curl_radius` is measured in: `bounding-radius` (docs/METHOD.md) or `fur-length` (the
    /// first reading, kept to compare).
    pub curl_units: CurlUnits,
    /// Curl frequency ω, radians over the strand length.
    pub curl_frequency: f32,
    /// Middle control point of the strand Bézier (docs/METHOD.md, "Strand dynamics").
    pub control_point: ControlPoint,
    /// Without a `length`: the fur at most this share of the mesh's thin parts' thickness
    /// (`mesh::thin_thickness`), so limbs, ears and tails stay themselves. 0: no limit. One, by
    /// eye on the shipped characters: Wuson comes to 0.032 R (at a half, 0.016 R read as velvet;
    /// 0.06 thickens its legs), the cat 0.082 R (0.041), the teddy bear 0.111 R (0.091); Spot
    /// and the torus keep 0.12 R (the torus' tube is 0.36 R thick).
    pub thickness_share: f32,
}

/// The fur length a configuration without one starts from, in R (`FurConfig::length`).
pub const DEFAULT_LENGTH: f32 = 0.12;

impl Default for FurConfig {
    fn default() -> Self {
        FurConfig {
            layers: 16,
            length: None,
            tiling: 5.0,
            isotropic_tiling: true,
            mipmaps: false,
            texture: FurTextureParams::default(),
            color_texture: None,
            curl_radius: 0.0,
            curl_units: CurlUnits::BoundingRadius,
            curl_frequency: 0.0,
            control_point: ControlPoint::Midpoint,
            thickness_share: 1.0,
        }
    }
}

/// Kajiya-Kay shading with the shadow factor γ (docs/METHOD.md, "Rendering").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ShadingConfig {
    /// Direction towards the light, world space (normalized on use).
    pub light_direction: [f32; 3],
    /// Specular strength K_s.
    pub specular_strength: f32,
    /// Phong exponent p of the specular term.
    pub specular_exponent: f32,
    /// The paper's K_shadow ≥ 1: γ = (K_shadow − 1 + h)/K_shadow darkens the inner layers (was
    /// `shadow`, still read).
    #[serde(alias = "shadow")]
    pub k_shadow: f32,
    /// Skin brightness: the base mesh is the colour texture times this.
    pub skin_brightness: f32,
    /// Background colour, sRGB in [0, 1].
    pub background: [f32; 3],
}

impl Default for ShadingConfig {
    fn default() -> Self {
        ShadingConfig {
            light_direction: [0.4, 0.8, 0.45],
            specular_strength: 0.25,
            specular_exponent: 30.0,
            k_shadow: 2.0,
            skin_brightness: 0.35,
            background: [0.10, 0.11, 0.13],
        }
    }
}

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputConfig {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// Samples per pixel: 1 or 4 (4 falls back to 1 where the adapter cannot). 1 by measurement:
    /// on lavapipe 4 costs 1.8–2.0× the frame and changes 0.5–0.8 % of the default
    /// torus's pixels by more than 6/255, since the fur's own alpha already softens its edges; 4
    /// smooths the skin's silhouette where the fur is sparse.
    pub msaa: u32,
    /// Draw the virtual mass-spring strands (root → tip, one per triangle) as lines over the fur,
    /// as the paper's Figure 4 does.
    pub show_strands: bool,
    /// The shells' order: back to front (the reference) or front to back with early rejection
    /// (`shell_order`); auto picks by the fur's predicted saving.
    pub shell_order: ShellOrder,
    /// Front to back: a pixel this covered is opaque, and the layers under it are not shaded.
    pub opaque_alpha: f32,
    /// Front to back: the opaque pixels may be marked after every this many layers, and are
    /// where the fur's opacity profile says a mark pays (`OpacityProfile::marks`).
    pub layers_per_batch: u32,
    /// Blend the fur in 16-bit floats and encode the picture to 8-bit sRGB once at the end: exact
    /// where many thin layers each add a little (a reference draws hundreds, and an 8-bit target
    /// drops the smallest of their increments and shifts the colour).
    pub float_blending: bool,
}

impl Default for OutputConfig {
    fn default() -> Self {
        OutputConfig {
            width: 800,
            height: 600,
            msaa: 1,
            show_strands: false,
            shell_order: ShellOrder::Auto,
            opaque_alpha: 0.995,
            layers_per_batch: 8,
            float_blending: false,
        }
    }
}

/// Why a configuration was refused.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The TOML does not parse.
    #[error("{path}: line {line}: {message}")]
    Syntax {
        /// The preset.
        path: String,
        /// The line, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Anything else, in words.
    #[error("{0}")]
    Invalid(String),
    /// A value outside its range.
    #[error("{key} = {value} is out of range (allowed: {allowed})")]
    OutOfRange {
        /// The key.
        key: &'static str,
        /// The value given.
        value: String,
        /// What is allowed, in words.
        allowed: String,
    },
}

impl Config {
    /// This configuration as the paper draws it: no fins, no self-shadowing, every layer at every
    /// distance and each at its own height alone (the LOD off, and with it the samples within a
    /// shell's slab), the shells back to front. The
    /// benchmark's Table 1 rows and the visibility tests of the paper's effects use it.
    pub fn paper_method(mut self) -> Config {
        (self.fins.enabled, self.shadows.enabled, self.lod.enabled) = (false, false, false);
        self.output.shell_order = ShellOrder::BackToFront;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_round_trip() {
        let config = Config::default();
        config.validate().unwrap();
        assert_eq!(Config::from_toml(&config.to_toml(), "round-trip").unwrap(), config);
    }

    #[test]
    fn a_preset_overrides_only_what_it_names() {
        let config = Config::from_toml("[fur]\nlayers = 32\n[fur.texture]\nseed = 9\n", "p.toml").unwrap();
        assert_eq!(config.fur.layers, 32);
        assert_eq!(config.fur.texture.seed, 9);
        assert_eq!(config.fur.length, FurConfig::default().length);
    }

    #[test]
    fn errors_name_the_key() {
        let unknown = Config::from_toml("[fur]\nlayres = 3\n", "p.toml").unwrap_err().to_string();
        assert!(unknown.starts_with("p.toml: line 2:") && unknown.contains("layres"), "{unknown}");
        let range = Config::from_toml("[fur]\nlayers = 0\n", "p.toml").unwrap_err().to_string();
        assert_eq!(range, "fur.layers = 0 is out of range (allowed: 1 to 1024)");
        let msaa = Config::from_toml("[output]\nmsaa = 2\n", "p.toml").unwrap_err().to_string();
        assert!(msaa.contains("output.msaa"), "{msaa}");
        let nan = Config::from_toml("[fur]\nlength = nan\n", "p.toml").unwrap_err().to_string();
        assert!(nan.contains("fur.length"), "{nan}");
    }
}
