//! `pelage render`: one still frame to a PNG.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::fur::wetness::{encode_mask_png, load_mask_png, mask_visualization};
use pelage::core::input::files::PathPolicy;
use pelage::core::output::Outputs;
use pelage::{Config, FurAssets, GpuContext};

use crate::scene::SceneArgs;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output PNG file, written atomically.
    #[arg(short, long, default_value = "pelage.png")]
    pub output: PathBuf,
    /// Start from a wetness mask saved by --mask-out (16-bit RGBA PNG).
    #[arg(long, value_name = "FILE")]
    pub mask_in: Option<PathBuf>,
    /// Save the wetness mask as 16-bit RGBA PNG (clump centre u, v, radius, wetness).
    #[arg(long, value_name = "FILE")]
    pub mask_out: Option<PathBuf>,
    /// Save a picture of the wetness mask: dry black, wet blue, outside the UV charts grey.
    #[arg(long, value_name = "FILE")]
    pub mask_view: Option<PathBuf>,
    /// Render the pose at this scenario time, seconds: the fur settles at 0, then the clip
    /// (--clip) and the scenario run on to it in 1/30 s steps, so the fur lags as it would in
    /// `pelage animate` (the same as its frame 30·T) [default: 0].
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    pub time: Option<f32>,
    /// Print where the time went (mesh, fur texture, GPU setup, dynamics, frame, read-back). The
    /// frame is drawn twice: the first (which also builds the pipelines) and the steady one.
    #[arg(long)]
    pub timings: bool,
    /// Print the effective configuration as TOML (a starting point for a preset) and exit.
    #[arg(long)]
    pub print_config: bool,
    /// Draw the reference of this picture instead: the same fur sampled finely (shells doubled
    /// from 256 until the picture changes by less than FLIP 0.02, every one drawn at its own
    /// height, no fins, no LOD), supersampled. Judge a picture with `pelage compare`.
    #[arg(long)]
    pub reference: bool,
    /// With --reference: exactly this many shells (no doubling).
    #[arg(long, value_name = "N", requires = "reference", value_parser = clap::value_parser!(u32).range(1..=pelage::core::fur::shells::MAX_LAYERS as i64))]
    pub reference_layers: Option<u32>,
    /// With --reference: render at this many times the size and average down.
    #[arg(long, value_name = "K", default_value_t = pelage::core::drawing::reference::REFERENCE_SUPERSAMPLE, requires = "reference", value_parser = clap::value_parser!(u32).range(1..=4))]
    pub supersample: u32,
}

/// Refuses an output path that cannot be written as asked — another extension than `extension`,
/// an existing folder of that name, a folder that does not exist or cannot be written — before
/// any work is done, so a bad secondary output never fails after the main one was replaced.
pub fn check_output(path: &Path, extension: &str) -> Result<(), String> {
    if !path.extension().is_some_and(|e| e.eq_ignore_ascii_case(extension)) {
        return Err(format!("{}: the output must be a .{extension} file", path.display()));
    }
    if path.is_dir() {
        return Err(format!("{}: is a folder; name a .{extension} file", path.display()));
    }
    let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !folder.is_dir() {
        return Err(format!("{}: the folder {} does not exist", path.display(), folder.display()));
    }
    check_writable(folder)
        .map_err(|e| format!("{}: cannot write in {}: {e}", path.display(), folder.display()))
}

/// Whether a file can be created in `folder` (permissions, read-only mounts): a probe file,
/// created and removed at once.
pub fn check_writable(folder: &Path) -> std::io::Result<()> {
    let probe = folder.join(format!(".pelage-probe.{}", std::process::id()));
    std::fs::File::create(&probe)?;
    std::fs::remove_file(&probe)
}

/// The picture and the mask outputs asked for: all of them, or (a full disk, say) none replaced.
fn write_outputs(
    args: &RenderArgs,
    image: &pelage::RenderedImage,
    simulation: &FurSimulation,
) -> Result<(), String> {
    let mut outputs = Outputs::default();
    outputs.stage_png(&args.output, image.width, image.height, &image.rgba)?;
    let mask = simulation.weather().mask();
    if let Some(path) = &args.mask_out {
        outputs.stage(path, &encode_mask_png(mask)?)?;
    }
    if let Some(path) = &args.mask_view {
        outputs.stage_png(path, mask.size(), mask.size(), &mask_visualization(mask))?;
    }
    outputs.commit()
}

/// `--reference`: the picture's continuum limit, and how converged it is.
fn run_reference(
    args: &RenderArgs,
    scene: (&pelage::Mesh, &Config),
    ctx: &GpuContext,
    time: f32,
) -> Result<(), String> {
    let options =
        crate::reference::ReferenceArgs { layers: args.reference_layers, supersample: args.supersample };
    let simulate = |assets: &FurAssets, config: &Config| wet_simulation(args, assets, config);
    let reference = crate::reference::render_reference(ctx, scene, &options, &simulate, time)?;
    write_outputs(args, &reference.image, &reference.simulation)?;
    let converged = match reference.change {
        Some(change) if change < pelage::core::drawing::reference::CONVERGED_FLIP => {
            format!("FLIP {change:.4} against half the shells: converged")
        }
        Some(change) => format!(
            "FLIP {change:.4} against half the shells: not converged at the most shells a reference takes"
        ),
        None => "a fixed count: convergence not checked".into(),
    };
    let (w, h) = (reference.image.width, reference.image.height);
    println!(
        "wrote {} (the reference: {w}×{h}, {} shells, {}× supersampled; {converged}) on {}",
        args.output.display(),
        reference.layers,
        args.supersample,
        ctx.adapter_summary()
    );
    Ok(())
}

/// The simulation with this frame's water; an imported mask replaces the configured start.
fn wet_simulation(args: &RenderArgs, assets: &FurAssets, config: &Config) -> Result<FurSimulation, String> {
    let mut simulation = FurSimulation::new(assets, config)?;
    if let Some(path) = &args.mask_in {
        load_mask_png(simulation.weather_mut().mask_mut(), path)?;
    }
    Ok(simulation)
}

impl RenderArgs {
    /// The configuration the flags and presets make, and the flags' own ranges: every check that
    /// needs no mesh, file output or device.
    pub fn checked_config(&self, paths: PathPolicy) -> Result<Config, String> {
        let config = self.scene.config(paths)?;
        if let Some(time) = self.time.filter(|t| !(0.0..=3600.0).contains(t)) {
            return Err(format!("--time {time} is out of range (allowed: 0 to 3600 seconds)"));
        }
        Ok(config)
    }
}

pub fn run(args: RenderArgs, paths: PathPolicy) -> Result<(), String> {
    let config = args.checked_config(paths)?;
    if args.print_config {
        print!("{}", config.to_toml());
        return Ok(());
    }
    for path in [Some(&args.output), args.mask_out.as_ref(), args.mask_view.as_ref()].into_iter().flatten() {
        check_output(path, "png")?;
    }
    let start = Instant::now();
    let mesh = crate::scene::load_mesh(args.scene.mesh.as_deref(), &config, paths)?;
    let loaded = start.elapsed();
    let triangles = mesh.triangle_count();
    let assets = crate::scene::prepare_assets(mesh, &config)?;
    let prepared = start.elapsed() - loaded;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let time = args.time.unwrap_or(0.0);
    if args.reference {
        return run_reference(&args, (&assets.mesh, &config), &ctx, time);
    }
    let mut simulation = wet_simulation(&args, &assets, &config)?;
    // --timings draws the frame twice: the first builds the pipelines it uses.
    let frames = if args.timings { pelage::StillFrames::TimedTwice } else { pelage::StillFrames::One };
    let image = pelage::render_still_at(&ctx, &assets, &config, &mut simulation, time, frames)?;
    write_outputs(&args, &image, &simulation)?;
    println!(
        "wrote {} ({}×{}, {} layers, {} triangles, {}× MSAA) on {}",
        args.output.display(),
        image.width,
        image.height,
        config.fur.layers,
        triangles,
        image.sample_count,
        ctx.adapter_summary()
    );
    if args.timings {
        let t = image.timings;
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        println!(
            "timings: mesh {:.1} ms, fur texture {:.1} ms, GPU setup {:.1} ms, dynamics {:.1} ms, first frame {:.1} ms (pipelines built), steady frame {:.1} ms ({} of {} layers drawn), read-back {:.1} ms, total {:.1} ms",
            ms(loaded), ms(prepared), ms(t.setup), ms(t.simulate), ms(t.frame),
            ms(t.steady_frame.unwrap_or(t.frame)), t.layers, config.fur.layers, ms(t.readback), ms(start.elapsed())
        );
    }
    Ok(())
}
