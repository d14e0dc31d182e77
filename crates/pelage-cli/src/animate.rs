//! `pelage animate`: a scenario (object motion, wind, gravity) rendered to numbered PNGs at fixed
//! time steps, optionally piped to ffmpeg as a video. The same inputs give identical frames.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use clap::Args;
use pelage::core::dynamics::FurSimulation;
use pelage::core::output::write_png;
use pelage::core::scenario::{Event, Scenario};
use pelage::{Config, FurAssets, GpuContext, OffscreenRenderer};

use crate::progress::Progress;
use crate::scene::SceneArgs;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct AnimateArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Number of frames to render [default: the whole scenario plus half a second, or 120 frames
    /// for a scene with no timed events].
    #[arg(long)]
    pub frames: Option<u32>,
    /// Frames per second of scenario time (the simulation steps at dynamics.substep regardless).
    #[arg(long, default_value_t = 30.0)]
    pub fps: f32,
    /// Folder for frame_00000.png, frame_00001.png, …; created if missing. A folder that holds
    /// frames of an earlier run is refused unless --overwrite is given.
    #[arg(long, default_value = "frames")]
    pub output_dir: PathBuf,
    /// Remove the frames an earlier run left in --output-dir first, so no stale frame stays beside
    /// the new ones.
    #[arg(long)]
    pub overwrite: bool,
    /// Also encode the frames as a video (e.g. out.mp4) with ffmpeg, which must be on PATH.
    #[arg(long, value_name = "FILE")]
    pub video: Option<PathBuf>,
    /// Turntable spin over the whole animation, degrees per second, added to the scenario.
    #[arg(long, allow_hyphen_values = true)]
    pub spin: Option<f32>,
    /// No scripted motion or wind: ignore the preset's scenario and the built-in demo.
    #[arg(long = "static")]
    pub still: bool,
}

/// The preset's scenario, or the built-in demo when it has none; `--spin` and `--static` adjust it.
/// Returns how many frames to render.
fn scenario(args: &AnimateArgs, config: &mut Config) -> u32 {
    if args.still {
        config.scenario = Scenario::default();
    } else if config.scenario.events.is_empty() && args.spin.is_none() {
        eprintln!("note: the preset has no [[scenario.events]]; playing the built-in demo (spin, shake, wind). --static for none.");
        config.scenario = Scenario::demo();
    }
    let scripted = config.scenario.end();
    let frames =
        args.frames.unwrap_or(if scripted > 0.0 { ((scripted + 0.5) * args.fps).ceil() as u32 } else { 120 });
    if let Some(speed) = args.spin.filter(|_| !args.still) {
        let end = frames as f32 / args.fps + 1.0;
        config.scenario.events.push(Event::Spin { start: 0.0, end, speed, ramp: 0.5 });
    }
    frames.clamp(1, 100_000)
}

fn find_on_path(program: &str) -> Option<PathBuf> {
    std::env::split_paths(&std::env::var_os("PATH")?).map(|dir| dir.join(program)).find(|p| p.is_file())
}

/// Starts ffmpeg reading raw RGBA frames on stdin and writing `temporary`.
fn start_ffmpeg(ffmpeg: &Path, config: &Config, fps: f32, temporary: &Path) -> Result<Child, String> {
    Command::new(ffmpeg)
        .args(["-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pixel_format", "rgba"])
        .args([
            "-video_size",
            &format!("{}x{}", config.output.width, config.output.height),
            "-framerate",
            &fps.to_string(),
        ])
        .args(["-i", "-", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
        .arg(temporary)
        .stdin(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", ffmpeg.display()))
}

fn check(args: &AnimateArgs) -> Result<Option<PathBuf>, String> {
    if let Some(frames) = args.frames.filter(|f| !(1..=100_000).contains(f)) {
        return Err(format!("--frames {frames} is out of range (allowed: 1 to 100000)"));
    }
    if !(1.0..=1000.0).contains(&args.fps) {
        return Err(format!("--fps {} is out of range (allowed: 1 to 1000)", args.fps));
    }
    if args.output_dir.exists() && !args.output_dir.is_dir() {
        return Err(format!("{}: exists and is not a folder", args.output_dir.display()));
    }
    let earlier = earlier_frames(&args.output_dir);
    if !earlier.is_empty() && !args.overwrite {
        return Err(format!(
            "{}: holds {} frames of an earlier run; pass --overwrite to replace them (they are removed first) or choose another --output-dir",
            args.output_dir.display(),
            earlier.len()
        ));
    }
    if args.output_dir.is_dir() {
        crate::render::check_writable(&args.output_dir)
            .map_err(|e| format!("{}: cannot write in it: {e}", args.output_dir.display()))?;
    }
    if let Some(video) = &args.video {
        crate::render::check_output(video, video.extension().and_then(|e| e.to_str()).unwrap_or("mp4"))?;
    }
    match &args.video {
        None => Ok(None),
        Some(video) => find_on_path("ffmpeg").map(Some).ok_or_else(|| {
            format!("--video {}: ffmpeg is not on PATH (Debian/Ubuntu: apt-get install ffmpeg); without --video the PNG frames need no ffmpeg", video.display())
        }),
    }
}

/// The `frame_NNNNN.png` files in `folder` (none when it does not exist).
fn earlier_frames(folder: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(folder) else { return Vec::new() };
    entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
                n.len() == 15
                    && n.starts_with("frame_")
                    && n.ends_with(".png")
                    && n[6..11].bytes().all(|b| b.is_ascii_digit())
            })
        })
        .collect()
}

pub fn run(args: AnimateArgs) -> Result<(), String> {
    let mut config = args.scene.config()?;
    let ffmpeg = check(&args)?;
    let frames = scenario(&args, &mut config);
    config.validate().map_err(|e| e.to_string())?;
    let mesh = crate::scene::load_mesh(args.scene.mesh.as_deref(), &config)?;
    let assets = FurAssets::prepare(mesh, &config).map_err(|e| e.to_string())?;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let offscreen = OffscreenRenderer::new(&ctx, &assets, &config)?;
    std::fs::create_dir_all(&args.output_dir)
        .map_err(|e| format!("{}: cannot create: {e}", args.output_dir.display()))?;
    for stale in earlier_frames(&args.output_dir) {
        std::fs::remove_file(&stale).map_err(|e| format!("{}: cannot remove: {e}", stale.display()))?;
    }
    let temporary_video = args.video.as_ref().map(|v| {
        v.with_file_name(format!(
            ".{}.partial.{}",
            v.file_name().unwrap_or_default().to_string_lossy(),
            v.extension().and_then(|e| e.to_str()).unwrap_or("mp4")
        ))
    });
    let mut encoder = match (&ffmpeg, &temporary_video) {
        (Some(ffmpeg), Some(temporary)) => Some(start_ffmpeg(ffmpeg, &config, args.fps, temporary)?),
        _ => None,
    };

    let mut simulation = FurSimulation::new(&assets, &config)?;
    simulation.settle(&config);
    let mut progress = Progress::new("frames", frames as usize);
    let (mut simulate, mut draw) = (Duration::ZERO, Duration::ZERO);
    let start = Instant::now();
    for frame in 0..frames {
        if frame > 0 {
            let t = Instant::now();
            simulation.advance(&assets, &config, 1.0 / args.fps);
            simulate += t.elapsed();
        }
        let (rgba, timings) = offscreen.render(&ctx, &assets, &config, &mut simulation)?;
        draw += timings.frame;
        let path = args.output_dir.join(format!("frame_{frame:05}.png"));
        write_png(&path, config.output.width, config.output.height, &rgba)?;
        if let Some(child) = encoder.as_mut() {
            let stdin = child.stdin.as_mut().ok_or("ffmpeg has no input pipe")?;
            stdin.write_all(&rgba).map_err(|e| format!("ffmpeg stopped reading frames: {e}"))?;
        }
        progress.update(frame as usize + 1);
    }
    if let (Some(mut child), Some(temporary), Some(video)) = (encoder, temporary_video, &args.video) {
        drop(child.stdin.take());
        let status = child.wait().map_err(|e| format!("ffmpeg: {e}"))?;
        if !status.success() {
            let _ = std::fs::remove_file(&temporary);
            return Err(format!("ffmpeg failed ({status}) encoding {}", video.display()));
        }
        std::fs::rename(&temporary, video).map_err(|e| format!("{}: cannot write: {e}", video.display()))?;
        println!("wrote {}", video.display());
    }
    let n = frames as f64;
    println!(
        "wrote {} frames ({}×{}) to {} in {:.1} s: {:.1} frames/s; dynamics {:.2} ms/frame, GPU {:.1} ms/frame",
        frames, config.output.width, config.output.height, args.output_dir.display(), start.elapsed().as_secs_f64(),
        n / start.elapsed().as_secs_f64(), simulate.as_secs_f64() * 1e3 / (n - 1.0).max(1.0), draw.as_secs_f64() * 1e3 / n
    );
    Ok(())
}
