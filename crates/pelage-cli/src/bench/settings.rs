//! What the benchmark runs: the models (Table 1's, each with the test mesh nearest its size), the
//! layers, resolutions and time budgets, the skinned rows and the LOD sweep's size — the
//! defaults, `--quick`'s subset, or a TOML file (`--config`).

use std::path::PathBuf;

use pelage::Config;
use serde::{Deserialize, Serialize};

/// One row of the paper's Table 1 and the mesh that stands in for it here.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BenchModel {
    /// The paper's model name.
    pub paper: String,
    pub paper_triangles: u32,
    /// File in the models folder; absent = the procedural torus.
    pub file: Option<String>,
    /// The paper's fps: 16 layers 800×600, 16 layers 1680×1050, 64 layers 800×600, 64 layers 1680×1050.
    pub paper_fps: [f32; 4],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BenchConfig {
    pub models: Vec<BenchModel>,
    pub layers: Vec<u32>,
    pub resolutions: Vec<[u32; 2]>,
    /// Frames drawn before timing starts.
    pub warmup_frames: u32,
    /// Timing stops after this many frames or `seconds` per variant, whichever comes first.
    pub max_frames: u32,
    pub seconds: f32,
    /// Fur preset for every case (the full method's curls, rain and wind are set on top).
    pub preset: Option<PathBuf>,
    /// Skinned rows: characters with their own clips, large meshes rigged here.
    pub skinned: Vec<SkinnedModel>,
    /// The LOD distance sweep's and the plush coat's size.
    pub sweep: SweepSize,
}

fn skinned_model(file: &str, clip: Option<&str>, bones: Option<u32>) -> SkinnedModel {
    SkinnedModel { file: file.into(), clip: clip.map(Into::into), bones }
}

fn model(paper: &str, paper_triangles: u32, file: Option<&str>, paper_fps: [f32; 4]) -> BenchModel {
    BenchModel { paper: paper.into(), paper_triangles, file: file.map(Into::into), paper_fps }
}

impl Default for BenchConfig {
    /// Table 1's models, each with the test mesh nearest its size.
    fn default() -> Self {
        BenchConfig {
            models: vec![
                model("Torus", 9_360, None, [267.0, 117.0, 90.0, 35.0]),
                model("Pear", 20_845, Some("spot_cc1.obj"), [256.0, 117.0, 84.0, 34.0]),
                model("Hippo", 44_452, Some("diplodocus_cgal.obj"), [154.0, 80.0, 51.0, 24.0]),
                model("Cow", 92_689, Some("spot_cc2.obj"), [78.0, 63.0, 28.0, 21.0]),
                model("Horse", 95_533, Some("horse.obj"), [66.0, 52.0, 23.0, 17.0]),
                model("Bunny", 142_307, Some("stanford_bunny.obj"), [24.0, 22.0, 8.0, 8.0]),
                model("Elephant", 154_789, Some("elephant_refined_cgal.obj"), [25.0, 21.0, 7.0, 7.0]),
                model("Lion", 365_118, Some("dragon_365k.obj.gz"), [3.0, 3.0, 0.5, 0.5]),
            ],
            layers: vec![16, 64],
            resolutions: vec![[800, 600], [1680, 1050]],
            warmup_frames: 2,
            max_frames: 30,
            seconds: 3.0,
            preset: None,
            skinned: vec![
                skinned_model("wuson_skinned.glb", Some("Wuson_Run"), None),
                skinned_model("spot_cc3.obj.gz", None, Some(4)),
            ],
            sweep: SweepSize::default(),
        }
    }
}

impl BenchConfig {
    pub fn quick() -> BenchConfig {
        let full = BenchConfig::default();
        BenchConfig {
            models: full.models.into_iter().take(2).collect(),
            resolutions: vec![[800, 600]],
            warmup_frames: 1,
            max_frames: 6,
            seconds: 1.0,
            skinned: vec![
                skinned_model("wuson_skinned.glb", Some("Wuson_Run"), None),
                skinned_model("spot_cc1.obj", None, Some(4)),
            ],
            ..BenchConfig::default()
        }
    }
}

/// A skinned row: a file with its own clip, or (with `bones`) one rigged here.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkinnedModel {
    pub file: String,
    /// The file's clip to play; absent with `bones` set.
    pub clip: Option<String>,
    /// Rig the mesh with this many bones along its longest axis and play their swing.
    pub bones: Option<u32>,
}

/// The size of the LOD sweep and the plush coat (`[sweep]`): the targets are set at 64 layers,
/// 800×600; a small configuration (a test) makes them small too.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepSize {
    pub layers: u32,
    pub width: u32,
    pub height: u32,
}

impl Default for SweepSize {
    fn default() -> Self {
        SweepSize { layers: 64, width: 800, height: 600 }
    }
}

impl SweepSize {
    /// `config` at this size, one sample a pixel.
    pub fn apply(&self, config: &mut Config) {
        (config.fur.layers, config.output.width, config.output.height, config.output.msaa) =
            (self.layers, self.width, self.height, 1);
    }

    /// "64L 800×600", as the cases are named.
    pub fn label(&self) -> String {
        format!("{}L {}×{}", self.layers, self.width, self.height)
    }

    /// Refuses a size the renderer would (`Config::validate`'s ranges), naming `[sweep]`.
    pub fn check(&self, base: &Config) -> Result<(), String> {
        let mut config = base.clone().paper_method();
        self.apply(&mut config);
        config.validate().map_err(|e| format!("[sweep] ({}): {e}", self.label()))
    }
}
