//! The flags every command that renders shares: the mesh, a preset, and the main fur, shading and
//! camera parameters. Flags override the preset, which overrides the defaults.

use std::path::{Path, PathBuf};

use clap::Args;
use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::torus;
use pelage::{Config, Mesh};

use crate::tunable_flags::TunableFlags;

/// Flags override the preset, which overrides the defaults.
#[derive(Args)]
pub struct SceneArgs {
    /// Mesh to render: .obj, .obj.gz, .ply, .gltf or .glb (one without UVs is unwrapped). Default: the preset's `mesh`, else the procedural torus (9,360 triangles).
    pub mesh: Option<PathBuf>,
    /// TOML preset (see presets/); keys it leaves out keep their defaults.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// Set any tunable by its preset key, after the preset and before the other flags (repeat it):
    /// --set fur.layers=32 --set shading.light_direction=[1,1,0]. `--print-config` lists the keys.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Steady wind force per strand, world space, as X,Y,Z: direction × strength, in mass·L0/s²
    /// (sets dynamics.wind.direction and dynamics.wind.strength) [default: none].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub wind: Option<[f32; 3]>,
    /// Every tunable with a flag of its own, from its declaration (`tunables::TABLE`).
    #[command(flatten)]
    pub tunables: TunableFlags,
}

/// X,Y,Z, as every vector flag takes it.
fn parse_vec3(text: &str) -> Result<[f32; 3], String> {
    let mut vector = [0.0; 3];
    pelage::core::settings::tunables::Slot::Vector(&mut vector).parse(text)?;
    Ok(vector)
}

impl SceneArgs {
    /// Defaults, then the preset (the files it names allowed where `paths` says), then the
    /// flags; validated once at the end.
    pub fn config(&self, paths: PathPolicy) -> Result<Config, String> {
        let mut c = match &self.preset {
            Some(path) => Config::load_with(path, paths).map_err(|e| e.to_string())?,
            None => Config::default(),
        };
        for assignment in &self.set {
            c.set_key(assignment)?;
        }
        if let Some(wind) = self.wind {
            let strength = (wind[0] * wind[0] + wind[1] * wind[1] + wind[2] * wind[2]).sqrt();
            c.dynamics.wind.strength = strength;
            if strength > 0.0 {
                c.dynamics.wind.direction = wind.map(|v| v / strength);
            }
        }
        self.tunables.apply(&mut c)?;
        let wind = self.wind.map(|_| ("wind", "dynamics.wind.strength"));
        c.validate().map_err(|e| self.tunables.flag_terms(e, wind))?;
        for (what, seconds) in pelage::core::settings::work::estimates(&c) {
            if seconds > 10.0 {
                eprintln!(
                    "note: {what} will take about {} (Ctrl+C stops it)",
                    pelage::core::settings::work::duration(seconds)
                );
            }
        }
        Ok(c)
    }
}

/// Prepares what the renderer uploads, saying what the groom's maps needed (resampling).
pub fn prepare_assets(mesh: Mesh, config: &Config) -> Result<pelage::FurAssets, String> {
    let triangles = mesh.triangle_count() as u64;
    let what = format!("a mesh of {:.2} M triangles", triangles as f64 / 1e6);
    fits_in_memory(config, triangles, &what, "use a mesh of fewer triangles")?;
    let assets = pelage::FurAssets::prepare(mesh, config).map_err(|e| e.to_string())?;
    let notes = assets.groom.notes.iter().cloned().chain(assets.length_note(config));
    for note in notes.chain(assets.style_map_note(config)) {
        eprintln!("note: {note}");
    }
    Ok(assets)
}

/// Loads the mesh named on the command line, else the configuration's (saying what loading worked
/// around), or builds the default torus.
pub fn load_mesh(path: Option<&Path>, config: &Config, paths: PathPolicy) -> Result<Mesh, String> {
    match path.or(config.mesh.as_deref()) {
        Some(path) => {
            let mesh = load_file(path, config, paths)?;
            for note in &mesh.notes {
                eprintln!("note: {}: {note}", path.display());
            }
            Ok(mesh)
        }
        None => {
            let (nu, nv) = (config.torus.major_segments, config.torus.minor_segments);
            let what = format!("a {nu}×{nv}-segment torus");
            fits_in_memory(
                config,
                2 * nu as u64 * nv as u64,
                &what,
                "lower torus.major_segments/minor_segments",
            )?;
            torus(&config.torus).map_err(|e| format!("torus: {e}"))
        }
    }
}

/// Refuses, before anything is allocated, a render of `triangles` that this process has not the
/// memory for (`settings::memory`): the renderer is not started yet, so its start-up counts too.
fn fits_in_memory(config: &Config, triangles: u64, what: &str, fix: &str) -> Result<(), String> {
    use pelage::core::settings::memory::{check, Footprint, Headroom};
    check(Footprint::of(config, triangles), Headroom::now(), true, what, fix)
}

/// Reads a mesh file, an unwrap's stages on a progress bar; the files it names may lie where
/// `paths` says.
pub fn load_file(path: &Path, config: &Config, paths: PathPolicy) -> Result<Mesh, String> {
    let bar = crate::progress::StepBar::new();
    Mesh::load_with(path, &config.unwrap, paths, &|step| bar.report(step)).map_err(|e| e.to_string())
}
