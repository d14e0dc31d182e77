//! `pelage`: render furry meshes from the command line. Every failure is one line on stderr and
//! exit code 2; nothing panics on bad input. The binary is `run_cli`; `check_command_line` runs a
//! command line's GPU-free checks alone (the argv fuzzer's way in).

mod animate;
mod bench;
mod compare;
mod export_shaders;
#[cfg(feature = "plot")]
mod figures;
mod frames;
mod info;
mod progress;
mod reference;
mod render;
mod scene;
mod tunable_flags;
mod unwrap;
#[cfg(feature = "viewer")]
mod view;

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use pelage::core::input::files::PathPolicy;

#[derive(Parser)]
#[command(
    name = "pelage",
    version,
    about = "Real-time shell fur that curls, gets wet, clumps and dries (Silva et al., CGI 2010).",
    long_about = "Real-time shell fur that curls, gets wet, clumps and dries, drawn as texture layers \
                  (shells) on wgpu, after Silva, Bando, Chen and Nishita, \"Curling and Clumping Fur \
                  Represented by Texture Layers\" (CGI 2010).\n\n\
                  Run `pelage render` with no arguments to render the furry default torus to pelage.png.\n\
                  The GPU adapter is picked from WGPU_BACKEND (vulkan, gl, ...) and WGPU_ADAPTER_NAME; \
                  with neither set, any adapter is used, CPU ones (lavapipe, llvmpipe) included."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Let mesh files and presets refer to files outside their own folder (glTF buffer and image
    /// URIs, OBJ mtllib and map_Kd, a preset's mesh, color_texture and wetness image that are
    /// absolute or climb out with ..). Off: such a model or preset is refused.
    #[arg(long, global = true, display_order = 1000)]
    allow_outside_paths: bool,
}

impl Cli {
    /// Where the files a model or preset names may lie: whoever opens a file decides, and this
    /// flag is passed down to every loader.
    fn paths(&self) -> PathPolicy {
        PathPolicy::allowing_outside(self.allow_outside_paths)
    }
}

#[derive(Subcommand)]
enum Command {
    /// Render one frame of a furry mesh to a PNG file.
    Render(render::RenderArgs),
    /// Render a scenario (object motion, wind, gravity) to numbered PNGs, optionally a video.
    Animate(animate::AnimateArgs),
    /// Measure the paper's Table 1 here (models × layers × resolutions) and the overhead ratios.
    Bench(bench::BenchArgs),
    /// Render the paper's figures from presets/figures/: every panel, a labelled contact sheet
    /// per figure and index.md with the command behind every panel.
    #[cfg(feature = "plot")]
    Figures(figures::FiguresArgs),
    /// Open the interactive viewer: orbit, tune every setting, splash water, rain, dry, watch it.
    ///
    /// Mouse over the view: left drag orbits, shift+left or middle drag pans, the wheel zooms,
    /// alt+left drag grabs the object and swings it (the fur lags and settles); a click drops water
    /// where it lands, a right drag sprays, ctrl+click or ctrl+right drag dries. Keys: F frame all,
    /// R rain, T turntable, S soak all, D dry all, V vsync, F12 screenshot (pelage-TIME.png), Esc
    /// quit. The panel holds every setting (hover for units and the paper's symbols), presets and
    /// the Figure 7 curls; drop a mesh file on the window to open it.
    #[cfg(feature = "viewer")]
    View(view::ViewArgs),
    /// Give a mesh without UVs a parameterization and save it as OBJ (loading does this
    /// automatically, every time; this does it once).
    Unwrap(unwrap::UnwrapArgs),
    /// Write the skin and shell shaders as WGSL, GLSL, SPIR-V, HLSL or MSL (naga's back ends) with
    /// BINDINGS.md: every binding, layout, vertex input and uniform an engine must feed them.
    ExportShaders(export_shaders::ExportShadersArgs),
    /// How far a picture is from its reference: FLIP and the fur-scale structure kept.
    ///
    /// Make the reference with `pelage render --reference` and the same flags as the picture:
    /// the same fur sampled finely. FLIP is NVIDIA's perceptual difference (0 = identical; below
    /// about 0.05 a difference is hard to see side by side); structure is the fur-scale detail the
    /// picture keeps (1 = all of it; below 1 strands merged into felt, above 1 noise or dotted
    /// slices the reference does not have).
    Compare(compare::CompareArgs),
    /// Print what a mesh file holds (triangles, UVs, material, skins, joints, morph targets,
    /// clips), or without one the GPU adapter, backend, driver and limits Pelage would use.
    Info(info::InfoArgs),
}

fn run(cli: Cli) -> Result<(), String> {
    let paths = cli.paths();
    match cli.command {
        Command::Render(args) => render::run(args, paths),
        Command::Animate(args) => animate::run(args, paths),
        Command::Bench(args) => bench::run(args, paths),
        #[cfg(feature = "plot")]
        Command::Figures(args) => figures::run(args),
        Command::Unwrap(args) => unwrap::run(args, paths),
        #[cfg(feature = "viewer")]
        Command::View(args) => view::run(args, paths),
        Command::Info(args) => info::run(args, paths),
        Command::Compare(args) => compare::run(args),
        Command::ExportShaders(args) => export_shaders::run(args),
    }
}

/// Mesa's device-select layer probes Wayland on every Vulkan start and prints "XDG_RUNTIME_DIR is
/// invalid or not set" twice when there is none; headless commands never present, so they turn
/// the layer off unless the user chose otherwise. The viewer keeps it (it picks the GPU there).
fn quiet_headless_vulkan(command: &Command) {
    #[cfg(feature = "viewer")]
    if matches!(command, Command::View(_)) {
        return;
    }
    #[cfg(not(feature = "viewer"))]
    let _ = command;
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}

/// A command line clap refuses, as one line: its message and its tip, without the usage block
/// (help and the version print as clap has them).
fn parse_or_say() -> Result<Cli, ExitCode> {
    use clap::error::ErrorKind;
    match Cli::try_parse() {
        Ok(cli) => Ok(cli),
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => e.exit(),
        Err(e) if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => e.exit(),
        Err(e) => {
            eprintln!("{}", one_line_error(&e.render().to_string()));
            Err(ExitCode::from(2))
        }
    }
}

/// A refusal as one line whatever it quotes: control characters (a newline in an argument or a
/// file name) and the bidirectional overrides are shown escaped, so a message can neither span lines
/// nor reorder what follows it (found by the argv fuzzer: `--set` echoed a value with a newline).
fn printable(message: &str) -> String {
    message
        .chars()
        .map(|c| {
            let reorders = matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}');
            if c.is_control() || reorders {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// clap's message lines joined: "error: …; tip: …", the usage and the pointer to --help left out.
fn one_line_error(rendered: &str) -> String {
    let said: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .collect();
    said.join("; ")
}

/// A command line through clap and the checks its command makes before it loads a mesh or opens
/// a device (presets, `--set`, flags, ranges, work estimates): the message the program would
/// print, or nothing wrong found.
pub fn check_command_line<I, T>(argv: I) -> Result<(), String>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    use clap::error::ErrorKind;
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        // Help and the version are what was asked for.
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => return Ok(()),
        Err(e) if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => return Ok(()),
        Err(e) => return Err(one_line_error(&e.render().to_string())),
    };
    let paths = cli.paths();
    match cli.command {
        Command::Render(args) => args.checked_config(paths).map(drop),
        Command::Animate(args) => args.checked(paths).map(drop),
        _ => Ok(()),
    }
    .map_err(|message| printable(&message))
}

/// The subcommands the argv fuzzer picks from (its first byte).
const FUZZ_COMMANDS: [&str; 8] =
    ["render", "animate", "info", "compare", "unwrap", "export-shaders", "bench", "figures"];

/// A fuzzer's bytes as a command line: the first byte picks the subcommand, the rest split at NUL
/// into its arguments (the `cli_argv` target and its replay test read inputs the same way).
#[doc(hidden)]
pub fn argv_from_fuzz_bytes(data: &[u8]) -> Option<Vec<String>> {
    let (&pick, rest) = data.split_first()?;
    let mut argv = vec!["pelage".to_string(), FUZZ_COMMANDS[pick as usize % FUZZ_COMMANDS.len()].to_string()];
    argv.extend(rest.split(|&b| b == 0).map(|a| String::from_utf8_lossy(a).into_owned()));
    Some(argv)
}

/// The `pelage` program: parse, run, one line and exit code 2 on failure.
pub fn run_cli() -> ExitCode {
    let cli = match parse_or_say() {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    quiet_headless_vulkan(&cli.command);
    // Ctrl+C or SIGTERM mid-write leaves no `.NAME.PID.tmp` behind.
    pelage::core::output::remove_temporaries_on_signals();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {}", printable(&message));
            ExitCode::from(2)
        }
    }
}
