//! `pelage unwrap`: give a mesh without UVs a parameterization once and save it, so later loads
//! skip the unwrap. The user's files are never overwritten unless `--force` says so, and never the
//! input itself.

use std::path::{Path, PathBuf};

use clap::Args;
use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::{read_raw, unwrap, write_obj, UnwrapConfig};
use pelage::core::input::raster::coverage_counts;
use pelage::core::output::Outputs;
use pelage::glam::Vec2;
use pelage::Config;

use crate::progress::StepBar;
use crate::tunable_flags::{TunableFlags, UnwrapKeys};

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct UnwrapArgs {
    /// Mesh to unwrap: .obj, .obj.gz, .ply, .gltf or .glb. UVs it has already are replaced.
    pub mesh: PathBuf,
    /// The OBJ file to write: the same vertices and triangles with `vt` coordinates.
    #[arg(short, long, value_name = "MESH_WITH_UV.obj")]
    pub output: PathBuf,
    /// Replace the output file if it exists.
    #[arg(long)]
    pub force: bool,
    /// Also draw the UV layout to this PNG: charts blue, texels covered twice (overlaps) red.
    #[arg(long, value_name = "FILE")]
    pub layout: Option<PathBuf>,
    /// Take the [unwrap] settings from this TOML preset; the flags below override it.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// The [unwrap] tunables, from their declarations (`tunables::TABLE`).
    #[command(flatten)]
    pub tunables: TunableFlags<UnwrapKeys>,
}

impl UnwrapArgs {
    fn config(&self, paths: PathPolicy) -> Result<UnwrapConfig, String> {
        let mut config = match &self.preset {
            Some(path) => Config::load_with(path, paths).map_err(|e| e.to_string())?,
            None => Config::default(),
        };
        self.tunables.apply(&mut config)?;
        config.validate().map_err(|e| self.tunables.in_flag_terms(e))?;
        Ok(config.unwrap)
    }
}

/// Refuses an output that would lose something: the input itself, an existing file without
/// `--force`, a missing folder or another format.
fn check_output(input: &Path, output: &Path, force: bool) -> Result<(), String> {
    crate::render::check_output(output, "obj")?;
    let shown = output.display();
    if let (Ok(a), Ok(b)) = (input.canonicalize(), output.canonicalize()) {
        if a == b {
            return Err(format!("{shown}: that is the input mesh; choose another output file"));
        }
    }
    if output.exists() && !force {
        return Err(format!("{shown} exists; pass --force to replace it"));
    }
    Ok(())
}

pub fn run(args: UnwrapArgs, paths: PathPolicy) -> Result<(), String> {
    let config = args.config(paths)?;
    check_output(&args.mesh, &args.output, args.force)?;
    if let Some(layout) = &args.layout {
        crate::render::check_output(layout, "png")?;
    }
    let mut file = read_raw(&args.mesh, paths).map_err(|e| e.to_string())?;
    for note in &file.notes {
        eprintln!("note: {}: {note}", args.mesh.display());
    }
    if !file.raw.uv_indices.is_empty() {
        eprintln!("note: {}: replacing the UVs the file has", args.mesh.display());
    }
    let triangles = file.raw.position_indices.len() / 3;
    let bar = StepBar::new();
    let report = unwrap(&mut file.raw, &config, &|step| bar.report(step))
        .map_err(|e| e.in_file(&args.mesh).to_string())?;
    let source = args.mesh.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let header = format!("{source} unwrapped by pelage {}\n{}", env!("CARGO_PKG_VERSION"), report.summary());
    // The mesh and its layout picture: both, or neither replaced.
    let mut outputs = Outputs::default();
    outputs.stage(&args.output, write_obj(&file.raw, &header).as_bytes())?;
    if let Some(layout) = &args.layout {
        stage_layout(&mut outputs, layout, &file.raw.uvs, &file.raw.uv_indices, config.page_size.min(2048))?;
    }
    outputs.commit()?;
    println!("{}: {triangles} triangles, {}", args.output.display(), report.summary());
    if let Some(peak) = peak_memory_mib() {
        println!("peak memory {peak} MiB");
    }
    Ok(())
}

/// The UV layout as a picture: background black, chart texels blue, overlapping texels red.
fn stage_layout(
    outputs: &mut Outputs,
    path: &Path,
    uvs: &[Vec2],
    indices: &[u32],
    size: u32,
) -> Result<(), String> {
    let rgba: Vec<u8> = coverage_counts(uvs, indices, size)
        .iter()
        .flat_map(|&c| match c {
            0 => [0, 0, 0, 255],
            1 => [40, 110, 230, 255],
            _ => [255, 40, 40, 255],
        })
        .collect();
    outputs.stage_png(path, size, size, &rgba)
}

/// This process's peak resident memory (Linux), to show large meshes stay within bounds.
pub fn peak_memory_mib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024)
}
