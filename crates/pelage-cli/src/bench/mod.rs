//! `pelage bench`: the paper's Table 1 (models × layers × resolutions) on real meshes with the full
//! method on, plus the ratios that say how close we are to the floor. A benchmark: it prints numbers
//! and never fails on speed.

mod beyond;
mod case;
mod front_to_back;
mod measure;
#[cfg(feature = "plot")]
mod plot;
mod quality;
#[cfg(feature = "plot")]
mod quality_plot;
mod report;
mod settings;
mod skinned;
mod stats;
mod table;

use std::path::{Path, PathBuf};

use clap::Args;
use pelage::core::input::files::{read_regular, PathPolicy, MAX_TEXT_BYTES};
use pelage::core::input::mesh::{torus, TorusParams};
use pelage::{Config, GpuContext, Mesh};

use crate::progress::Progress;
use settings::{BenchConfig, BenchModel};

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct BenchArgs {
    /// Benchmark configuration (TOML: models, layers, resolutions, budgets, fur preset).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// A small subset (torus and spot_cc1, 800×600) that runs in under two minutes on a CPU renderer.
    #[arg(long)]
    pub quick: bool,
    /// Where results.md, results.csv, results.json and fps_vs_triangles.png go.
    #[arg(long, default_value = "bench-results")]
    pub output_dir: PathBuf,
    /// Folder of the test meshes (falls back to procedural tori of the same size where absent).
    #[arg(long, env = "PELAGE_MODELS", default_value = "../shared/models")]
    pub models: PathBuf,
    /// Only the sampling table: dry, soaked and curly fur from the default camera and close up,
    /// against fixed shell counts and the default sampler — FLIP, structure and ms against each
    /// scene's reference (kept in OUTPUT_DIR/references/ for the next run) → quality.md.
    #[arg(long)]
    pub quality: bool,
    /// With --quality: the shells of each reference.
    #[arg(long, value_name = "N", default_value_t = 512, requires = "quality")]
    pub reference_layers: u32,
}

/// A procedural torus with about `triangles` triangles, 78:60 segments like the paper's.
fn torus_of(triangles: u32) -> Result<Mesh, String> {
    let major = ((triangles as f32 / 2.0 * 78.0 / 60.0).sqrt()).round().max(3.0) as u32;
    let minor = ((triangles as f32 / 2.0) / major as f32).round().max(3.0) as u32;
    torus(&TorusParams { major_segments: major, minor_segments: minor, ..Default::default() })
        .map_err(|e| e.to_string())
}

/// The mesh for a model, and what was used: the file, or a torus stand-in and why. The files a
/// mesh names may lie where `paths` says.
pub fn load_model(
    model: &BenchModel,
    folder: &Path,
    base: &Config,
    paths: PathPolicy,
) -> Result<(Mesh, String), String> {
    let Some(file) = &model.file else {
        return Ok((torus_of(model.paper_triangles)?, "procedural torus".into()));
    };
    let path = folder.join(file);
    if !path.exists() {
        return Ok((torus_of(model.paper_triangles)?, format!("torus stand-in ({file} not found)")));
    }
    // Meshes without UVs are unwrapped on load, as `pelage render` does; the row says so.
    let bar = crate::progress::StepBar::new();
    let mesh =
        Mesh::load_with(&path, &base.unwrap, paths, &|step| bar.report(step)).map_err(|e| e.to_string())?;
    let source =
        if mesh.unwrap_report.is_some() { format!("{file} (unwrapped on load)") } else { file.clone() };
    Ok((mesh, source))
}

/// `--quality`: the sampling table alone.
fn run_quality(args: &BenchArgs) -> Result<(), String> {
    let base = Config::default();
    std::fs::create_dir_all(&args.output_dir).map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let frames = if args.quick { 3 } else { 7 };
    let cells =
        quality::table(&ctx, &base, (args.reference_layers, frames), &args.output_dir.join("references"))?;
    let table = quality::markdown(&cells, &ctx.adapter_summary(), args.reference_layers);
    print!("{table}");
    let json = serde_json::to_string_pretty(&cells).map_err(|e| e.to_string())?;
    pelage::core::output::write_atomic(&args.output_dir.join("quality.json"), json.as_bytes())
        .and_then(|_| {
            pelage::core::output::write_atomic(&args.output_dir.join("quality.md"), table.as_bytes())
        })
        .map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    #[cfg(feature = "plot")]
    quality_plot::write(&args.output_dir.join("quality_pareto.png"), &cells, &ctx.adapter_summary())?;
    let plot = if cfg!(feature = "plot") { ", quality_pareto.png" } else { "" };
    println!("wrote quality.md, quality.json{plot} to {}", args.output_dir.display());
    Ok(())
}

pub fn run(args: BenchArgs, paths: PathPolicy) -> Result<(), String> {
    if args.quality {
        return run_quality(&args);
    }
    let bench = match (&args.config, args.quick) {
        (Some(path), _) => {
            let bytes =
                read_regular(path, MAX_TEXT_BYTES, "benchmark configuration").map_err(|e| e.to_string())?;
            let text = String::from_utf8(bytes).map_err(|e| {
                format!("{}: the benchmark configuration is not UTF-8 text: {e}", path.display())
            })?;
            toml::from_str::<BenchConfig>(&text)
                .map_err(|e| format!("{}: {}", path.display(), e.message()))?
        }
        (None, true) => BenchConfig::quick(),
        (None, false) => BenchConfig::default(),
    };
    if bench.models.is_empty()
        || bench.layers.is_empty()
        || bench.resolutions.is_empty()
        || bench.max_frames == 0
    {
        return Err("the benchmark needs at least one model, layer count, resolution and frame".into());
    }
    let base = match &bench.preset {
        Some(path) => Config::load_with(path, paths).map_err(|e| e.to_string())?,
        None => Config::default(),
    };
    bench.sweep.check(&base)?;
    std::fs::create_dir_all(&args.output_dir).map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let total = bench.models.len() * bench.layers.len() * bench.resolutions.len();
    println!("benchmarking {total} cases on {}", ctx.adapter_summary());
    let mut progress = Progress::new("cases", total);
    let mut results = Vec::new();
    for model in &bench.models {
        let (mesh, source) = load_model(model, &args.models, &base, paths)?;
        for &layers in &bench.layers {
            for &[width, height] in &bench.resolutions {
                let case = case::Case { model, source: &source, mesh: &mesh, layers, width, height };
                results.push(case::run_case(&ctx, &base, &bench, &case)?);
                progress.update(results.len());
            }
        }
    }
    let summary = report::Summary::new(&results, &ctx.adapter_summary());
    print!("{}", summary.ratios_table());
    report::write_all(&args.output_dir, &results, &summary)?;
    println!("LOD distance sweep (torus, {})…", bench.sweep.label());
    let sweep = beyond::lod_sweep(&ctx, &base, &bench)?;
    let cases: Vec<_> = results.iter().map(|r| (report::label(r), r.beyond)).collect();
    let auto = pelage::core::drawing::shadow::ShadowReceivers::Auto
        .per_vertex(pelage::context::is_cpu_rasterizer(&ctx.device));
    let auto = if auto { "vertex" } else { "fragment" };
    let mut table = beyond::table(&cases, (&sweep, &bench.sweep), (&ctx.adapter_summary(), auto));
    println!("front to back on a plush coat (torus, {})…", bench.sweep.label());
    let (plush, row) = front_to_back::plush_row(&ctx, &base, &bench)?;
    let mut cases: Vec<_> = results.iter().map(|r| (report::label(r), r.front_to_back, Some(r.p2))).collect();
    cases.push((plush, row, None));
    table.push_str(&front_to_back::table(&cases, &ctx.adapter_summary()));
    print!("{table}");
    pelage::core::output::write_atomic(&args.output_dir.join("beyond.md"), table.as_bytes())
        .map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    let mut rows = Vec::new();
    for model in &bench.skinned {
        if !args.models.join(&model.file).is_file() {
            eprintln!("note: skinned row {}: not found in {}; skipped", model.file, args.models.display());
            continue;
        }
        rows.push(skinned::run_row(&ctx, &base, &bench, model, &args.models)?);
    }
    if !rows.is_empty() {
        let table = skinned::table(&rows, &ctx.adapter_summary());
        print!("{table}");
        pelage::core::output::write_atomic(&args.output_dir.join("skinned.md"), table.as_bytes())
            .map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    }
    #[cfg(feature = "plot")]
    plot::write(&args.output_dir.join("fps_vs_triangles.png"), &results)?;
    let plot = if cfg!(feature = "plot") { " and fps_vs_triangles.png" } else { " (built without the plot)" };
    println!(
        "wrote results.md, results.csv, results.json, beyond.md, skinned.md{plot} to {}",
        args.output_dir.display()
    );
    Ok(())
}
