//! `pelage animate`: a scenario (object motion, wind, gravity) and a glTF clip rendered to numbered
//! PNGs at fixed time steps, optionally piped to ffmpeg as a video. The same inputs give identical
//! frames, and a frame range gives the same frames as the full run.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use clap::Args;
use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::fur::scenario::{Event, Scenario};
use pelage::core::input::files::PathPolicy;
use pelage::core::output::write_png;
use pelage::{Config, GpuContext, OffscreenRenderer};

use crate::frames::{existing_frames, frame_path, FrameSpec, MAX_FRAMES};
use crate::progress::Progress;
use crate::scene::SceneArgs;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct AnimateArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// How many frames (120), or an inclusive range of frame numbers (120-179) to render exactly
    /// as the full run would: the simulation replays from frame 0, so chunks rendered on several
    /// machines match [default: the clip × --loops, else the scenario plus half a second, else 120].
    #[arg(long, value_name = "N|FIRST-LAST", allow_hyphen_values = true)]
    pub frames: Option<String>,
    /// With a clip playing and no --frames: how many times to play it through.
    #[arg(long, default_value_t = 1)]
    pub loops: u32,
    /// Frames per second of scenario time (the simulation steps at dynamics.substep regardless).
    #[arg(long, default_value_t = 30.0)]
    pub fps: f32,
    /// Folder for frame_00000.png, frame_00001.png, …; created if missing. A folder that holds
    /// frames of an earlier run is refused unless --overwrite is given.
    #[arg(long, default_value = "frames")]
    pub output_dir: PathBuf,
    /// Replace the frames an earlier run left in --output-dir: without a range all of them are
    /// removed first, so no stale frame stays beside the new ones; with a range only its own.
    #[arg(long, conflicts_with = "skip_existing")]
    pub overwrite: bool,
    /// Leave frames already in --output-dir alone and render only the missing ones (a restarted
    /// render-farm task); the simulation still runs through them.
    #[arg(long)]
    pub skip_existing: bool,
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

/// The preset's scenario, or the built-in demo when it has none and no clip plays; `--spin` and
/// `--static` adjust it. Returns the run's natural length in frames, and whether the demo plays.
fn scenario(
    args: &AnimateArgs,
    spec: Option<FrameSpec>,
    config: &mut Config,
    clip_seconds: Option<f32>,
) -> (u32, bool) {
    let demo =
        !args.still && config.scenario.events.is_empty() && args.spin.is_none() && clip_seconds.is_none();
    if args.still {
        config.scenario = Scenario::default();
    } else if demo {
        config.scenario = Scenario::demo();
    }
    let scripted = config.scenario.end();
    let natural = match clip_seconds {
        Some(seconds) => (seconds * args.loops as f32 * args.fps).round().max(1.0) as u32,
        None if scripted > 0.0 => ((scripted + 0.5) * args.fps).ceil() as u32,
        None => 120,
    };
    let frames = match spec {
        Some(FrameSpec::Count(n)) => n,
        Some(FrameSpec::Range(_, last)) => last + 1,
        None => natural,
    };
    if let Some(speed) = args.spin.filter(|_| !args.still) {
        let end = frames as f32 / args.fps + 1.0;
        config.scenario.events.push(Event::Spin { start: 0.0, end, speed, ramp: 0.5 });
    }
    (natural.clamp(1, MAX_FRAMES), demo)
}

/// The clip `animate` plays: the one asked for, else the file's first; its length in scenario
/// seconds (at the configured speed).
fn choose_clip(mesh: &pelage::Mesh, config: &mut Config) -> Result<Option<f32>, String> {
    let Some(rig) = mesh.rig.as_deref() else {
        return config.animation.clip_index(None).map(|_| None);
    };
    if config.animation.clip.is_none() {
        if let Some(first) = rig.clips.first() {
            eprintln!(
                "note: playing clip {:?} ({:.2} s) of {}; --clip NAME picks another, --clip none keeps the rest pose",
                first.name,
                first.duration,
                rig.clips.iter().map(|c| c.name.escape_debug().to_string()).collect::<Vec<_>>().join(", ")
            );
            config.animation.clip = Some(first.name.clone());
        }
    }
    let clip = config.animation.clip_index(Some(rig))?;
    let speed = config.animation.speed.abs().max(1e-3);
    Ok(clip.map(|c| rig.clips[c].duration / speed))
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

impl AnimateArgs {
    /// The configuration, the frames asked for and the flags' ranges: every check that needs no
    /// mesh, folder or device.
    pub fn checked(&self, paths: PathPolicy) -> Result<(Config, Option<FrameSpec>), String> {
        let config = self.scene.config(paths)?;
        let spec = self.frames.as_deref().map(crate::frames::parse_frames).transpose()?;
        if !(1.0..=1000.0).contains(&self.fps) {
            return Err(format!("--fps {} is out of range (allowed: 1 to 1000)", self.fps));
        }
        if !(1..=1000).contains(&self.loops) {
            return Err(format!("--loops {} is out of range (allowed: 1 to 1000)", self.loops));
        }
        Ok((config, spec))
    }
}

/// The outputs: the folder writable, the video's path and ffmpeg.
fn check(args: &AnimateArgs, spec: Option<FrameSpec>) -> Result<Option<PathBuf>, String> {
    if args.output_dir.exists() && !args.output_dir.is_dir() {
        return Err(format!("{}: exists and is not a folder", args.output_dir.display()));
    }
    if args.output_dir.is_dir() {
        crate::render::check_writable(&args.output_dir)
            .map_err(|e| format!("{}: cannot write in it: {e}", args.output_dir.display()))?;
    }
    if let Some(video) = &args.video {
        if matches!(spec, Some(FrameSpec::Range(..))) {
            return Err(format!(
                "--video {}: a video is made from a whole run, not from a frame range",
                video.display()
            ));
        }
        crate::render::check_output(video, video.extension().and_then(|e| e.to_str()).unwrap_or("mp4"))?;
    }
    match &args.video {
        None => Ok(None),
        Some(video) => find_on_path("ffmpeg").map(Some).ok_or_else(|| {
            format!("--video {}: ffmpeg is not on PATH (Debian/Ubuntu: apt-get install ffmpeg); without --video the PNG frames need no ffmpeg", video.display())
        }),
    }
}

/// Frames of an earlier run in the way: refused unless --overwrite (they are replaced; without a
/// range all are removed first) or --skip-existing (they stay, and are not rendered again).
fn earlier_frames(
    args: &AnimateArgs,
    spec: Option<FrameSpec>,
    numbers: &std::ops::RangeInclusive<u32>,
) -> Result<Vec<u32>, String> {
    let ranged = matches!(spec, Some(FrameSpec::Range(..)));
    let existing = existing_frames(&args.output_dir);
    let in_the_way: Vec<&(u32, PathBuf)> =
        existing.iter().filter(|(n, _)| !ranged || numbers.contains(n)).collect();
    if in_the_way.is_empty() || args.skip_existing {
        return Ok(in_the_way.iter().map(|(n, _)| *n).collect());
    }
    if !args.overwrite {
        return Err(format!(
            "{}: holds {} frames of an earlier run{}; pass --overwrite to replace them, --skip-existing to keep them, or choose another --output-dir",
            args.output_dir.display(),
            in_the_way.len(),
            if ranged { " in that range" } else { "" }
        ));
    }
    if !ranged {
        for (_, stale) in &existing {
            std::fs::remove_file(stale).map_err(|e| format!("{}: cannot remove: {e}", stale.display()))?;
        }
    }
    Ok(Vec::new())
}

pub fn run(args: AnimateArgs, paths: PathPolicy) -> Result<(), String> {
    let (mut config, spec) = args.checked(paths)?;
    let ffmpeg = check(&args, spec)?;
    let mesh = crate::scene::load_mesh(args.scene.mesh.as_deref(), &config, paths)?;
    let clip_seconds = choose_clip(&mesh, &mut config)?;
    let (natural, demo) = scenario(&args, spec, &mut config, clip_seconds);
    let numbers = crate::frames::frame_numbers(spec, natural);
    config.validate().map_err(|e| e.to_string())?;
    let skip = earlier_frames(&args, spec, &numbers)?;
    if demo {
        eprintln!("note: the preset has no [[scenario.events]]; playing the built-in demo (spin, shake, wind). --static for none.");
    }
    let assets = crate::scene::prepare_assets(mesh, &config)?;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let mut offscreen = OffscreenRenderer::new(&ctx, &assets, &config)?;
    std::fs::create_dir_all(&args.output_dir)
        .map_err(|e| format!("{}: cannot create: {e}", args.output_dir.display()))?;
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
    let to_draw = numbers.clone().filter(|n| !skip.contains(n)).count();
    if !skip.is_empty() {
        eprintln!("note: {} frames are there already and stay (--skip-existing)", skip.len());
    }
    let mut progress = Progress::new("frames", to_draw);
    let (mut simulate, mut draw, mut drawn) = (Duration::ZERO, Duration::ZERO, 0usize);
    let start = Instant::now();
    for frame in 0..=*numbers.end() {
        if frame > 0 {
            let t = Instant::now();
            simulation.advance(&assets, &config, 1.0 / args.fps);
            simulate += t.elapsed();
        }
        if frame < *numbers.start() || skip.contains(&frame) {
            continue;
        }
        let (rgba, timings) = offscreen.render(&ctx, &assets, &config, &mut simulation)?;
        draw += timings.frame;
        write_png(&frame_path(&args.output_dir, frame), config.output.width, config.output.height, &rgba)?;
        if let Some(child) = encoder.as_mut() {
            let stdin = child.stdin.as_mut().ok_or("ffmpeg has no input pipe")?;
            stdin.write_all(&rgba).map_err(|e| format!("ffmpeg stopped reading frames: {e}"))?;
        }
        drawn += 1;
        progress.update(drawn);
    }
    let frames = numbers.end() + 1;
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
    let n = drawn.max(1) as f64;
    println!(
        "wrote {} frames ({}×{}, numbers {}-{}) to {} in {:.1} s: {:.1} frames/s; dynamics {:.2} ms/frame, GPU {:.1} ms/frame",
        drawn, config.output.width, config.output.height, numbers.start(), numbers.end(), args.output_dir.display(),
        start.elapsed().as_secs_f64(), n / start.elapsed().as_secs_f64(),
        simulate.as_secs_f64() * 1e3 / (frames as f64 - 1.0).max(1.0), draw.as_secs_f64() * 1e3 / n
    );
    Ok(())
}
