//! `pelage figures`: the paper's figures, one command. Each panel is a preset in
//! `presets/figures/` (usable alone with `pelage render --preset`); `index.toml` there gives
//! each figure's caption and panels. Writes every panel's PNG, a labelled contact sheet per
//! figure and `index.md` with the command behind every panel.

mod sheet;

use std::path::{Path, PathBuf};

use clap::Args;
use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::fur::wetness::mask_visualization;
use pelage::core::input::files::PathPolicy;
use pelage::core::output::{write_atomic, write_png};
use pelage::{Config, FurAssets, GpuContext};
use serde::Deserialize;

use crate::progress::Progress;
use sheet::Panel;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct FiguresArgs {
    /// Folder for the panels (one subfolder per figure), the contact sheets and index.md;
    /// created if missing. Files of the same names are replaced.
    #[arg(long, default_value = "figures")]
    pub output_dir: PathBuf,
    /// Only these figures, comma-separated (e.g. 7,9) [default: all: 1,3,4,6,7,8,9,10,11,12,13 and
    /// characters, a sheet of the shipped characters dry, after rain and soaked].
    #[arg(long, value_delimiter = ',', value_name = "IDS")]
    pub only: Vec<String>,
    /// Width of each panel in pixels.
    #[arg(long, default_value_t = 400)]
    pub width: u32,
    /// Height of each panel in pixels.
    #[arg(long, default_value_t = 300)]
    pub height: u32,
    /// The figures' index [default: presets/figures/index.toml here, else in the source tree].
    #[arg(long, value_name = "FILE")]
    pub index: Option<PathBuf>,
    /// Folder of the shared test meshes, for the panels whose mesh the repository cannot ship
    /// (Stanford's bunny): a preset's mesh that is not where it says is looked up there by its
    /// file name. Without it such panels are skipped, each named.
    #[arg(long, env = "PELAGE_MODELS", value_name = "DIR")]
    pub models: Option<PathBuf>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Index {
    figure: Vec<Figure>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Figure {
    id: String,
    caption: String,
    /// Panels per row of the contact sheet (4 without).
    columns: Option<u32>,
    panels: Vec<PanelSpec>,
}

/// A panel: a preset's render, or (`mask_of`) the wetness mask a preset starts from.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PanelSpec {
    label: String,
    preset: Option<PathBuf>,
    mask_of: Option<PathBuf>,
}

fn index_path(given: Option<&Path>) -> Result<PathBuf, String> {
    if let Some(path) = given {
        return Ok(path.to_path_buf());
    }
    let here = PathBuf::from("presets/figures/index.toml");
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/figures/index.toml");
    [here, source].into_iter().find(|p| p.is_file()).ok_or_else(|| {
        "presets/figures/index.toml not found: run from the repository root or pass --index FILE".into()
    })
}

fn load_index(path: &Path) -> Result<Vec<Figure>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let index: Index = toml::from_str(&text).map_err(|e| format!("{}: {}", path.display(), e.message()))?;
    for figure in &index.figure {
        for panel in &figure.panels {
            if panel.preset.is_some() == panel.mask_of.is_some() {
                return Err(format!(
                    "{}: figure {} panel {:?} needs exactly one of preset and mask_of",
                    path.display(),
                    figure.id,
                    panel.label
                ));
            }
        }
    }
    Ok(index.figure)
}

/// The figures `--only` names, in the index's order; an unknown id lists the known ones.
fn selected(figures: Vec<Figure>, only: &[String]) -> Result<Vec<Figure>, String> {
    let ids: Vec<&str> = figures.iter().map(|f| f.id.as_str()).collect();
    if let Some(unknown) = only.iter().find(|o| !ids.contains(&o.trim())) {
        return Err(format!("--only {unknown}: no such figure (there are {})", ids.join(", ")));
    }
    Ok(figures.into_iter().filter(|f| only.is_empty() || only.iter().any(|o| o.trim() == f.id)).collect())
}

/// The preset at `path`, at the panel size, exactly as `pelage render --preset --width --height`;
/// its mesh found in `--models` when it is not where the preset says, or Err(Missing) naming it.
fn panel_config(path: &Path, args: &FiguresArgs) -> Result<Config, PanelError> {
    let mut config = Config::load_with(path, FIGURE_PATHS).map_err(|e| PanelError::Refused(e.to_string()))?;
    (config.output.width, config.output.height) = (args.width, args.height);
    config.validate().map_err(|e| PanelError::Refused(e.to_string()))?;
    if let Some(mesh) = config.mesh.clone().filter(|m| !m.exists()) {
        let name = mesh.file_name().map(PathBuf::from).unwrap_or_default();
        match args.models.as_ref().map(|d| d.join(&name)).filter(|m| m.is_file()) {
            Some(found) => config.mesh = Some(found),
            None => return Err(PanelError::Missing(name.display().to_string())),
        }
    }
    Ok(config)
}

enum PanelError {
    /// The preset's mesh is neither where it says nor in `--models`: the panel is skipped.
    Missing(String),
    Refused(String),
}

impl From<PanelError> for String {
    fn from(e: PanelError) -> String {
        match e {
            PanelError::Missing(mesh) => format!("{mesh} is missing"),
            PanelError::Refused(message) => message,
        }
    }
}

/// The note for a panel skipped for want of its mesh.
fn missing_note(figure: &Figure, spec: &PanelSpec, mesh: &str) -> String {
    format!(
        "note: figure {} {}: skipped, {mesh} is not shipped with the repository (its licence does not allow it); --models DIR or PELAGE_MODELS names a folder that has it",
        figure.id, spec.label
    )
}

/// Renders one panel: the preset's picture, or its starting wetness mask as a picture.
/// Meshes already loaded by earlier panels: the bunny and the cat serve several (their notes print once).
type Meshes = std::collections::HashMap<String, pelage::Mesh>;

fn render_panel(
    ctx: &GpuContext,
    meshes: &mut Meshes,
    preset: &Path,
    mask: bool,
    args: &FiguresArgs,
) -> Result<Panel, String> {
    let config = panel_config(preset, args)?;
    // What decides the mesh: the file, or the torus, and the unwrap settings.
    let key = format!("{:?} {:?} {:?}", config.mesh, config.torus, config.unwrap);
    let mesh = match meshes.get(&key) {
        Some(mesh) => mesh.clone(),
        None => {
            let mesh = crate::scene::load_mesh(None, &config, FIGURE_PATHS)
                .map_err(|e| format!("{}: {e}", preset.display()))?;
            meshes.entry(key).or_insert(mesh).clone()
        }
    };
    let assets = FurAssets::prepare(mesh, &config).map_err(|e| format!("{}: {e}", preset.display()))?;
    let mut simulation = FurSimulation::new(&assets, &config)?;
    if mask {
        let m = simulation.weather().mask();
        return Ok(Panel { width: m.size(), height: m.size(), rgba: mask_visualization(m) });
    }
    let image = pelage::render_still(ctx, &assets, &config, &mut simulation)?;
    Ok(Panel { width: image.width, height: image.height, rgba: image.rgba })
}

/// The figures' presets name the shared test models beside the repository (../shared/models),
/// outside their own folder: this command is the one place that trusts them to.
const FIGURE_PATHS: PathPolicy = PathPolicy::Anywhere;

fn stem(path: &Path) -> String {
    path.file_stem().map_or_else(|| "panel".into(), |s| s.to_string_lossy().into_owned())
}

pub fn run(args: FiguresArgs) -> Result<(), String> {
    let index = index_path(args.index.as_deref())?;
    let folder = index.parent().unwrap_or(Path::new(""));
    let figures = selected(load_index(&index)?, &args.only)?;
    // Every preset is checked before anything is rendered: a typo fails in a second, not after
    // minutes. A panel whose mesh is missing is skipped, said once here.
    let mut missing = std::collections::HashSet::new();
    for figure in &figures {
        for panel in &figure.panels {
            let preset = folder.join(panel.preset.as_ref().or(panel.mask_of.as_ref()).expect("checked"));
            match panel_config(&preset, &args) {
                Ok(_) => {}
                Err(PanelError::Missing(mesh)) => {
                    eprintln!("{}", missing_note(figure, panel, &mesh));
                    missing.insert(preset);
                }
                Err(e) => return Err(e.into()),
            }
        }
    }
    std::fs::create_dir_all(&args.output_dir)
        .map_err(|e| format!("{}: cannot create the folder: {e}", args.output_dir.display()))?;
    let ctx = GpuContext::headless().map_err(|e| e.to_string())?;
    let total = figures.iter().map(|f| f.panels.len()).sum::<usize>() - missing.len();
    let mut progress = Progress::new("panels", total);
    let mut done = 0;
    let mut meshes = Meshes::new();
    let mut written = 0;
    let mut markdown = format!(
        "# The paper's figures, rendered by Pelage\n\nMade by `pelage figures --width {} --height {}` on {}.\n\
         Each panel below is one command; run it from the repository root.\n",
        args.width,
        args.height,
        ctx.adapter_summary()
    );
    for figure in &figures {
        // The paper's figures by number (fig07), the others by name.
        let name = match figure.id.parse::<u32>() {
            Ok(_) => format!("fig{:0>2}", figure.id),
            Err(_) => figure.id.clone(),
        };
        let subfolder = args.output_dir.join(&name);
        std::fs::create_dir_all(&subfolder).map_err(|e| format!("{}: {e}", subfolder.display()))?;
        markdown += &format!("\n## {}\n\n![{}]({name}.png)\n\n", figure.caption, figure.caption);
        let mut panels = Vec::new();
        for spec in &figure.panels {
            let (preset, mask) = match (&spec.preset, &spec.mask_of) {
                (Some(p), _) => (folder.join(p), false),
                (None, Some(p)) => (folder.join(p), true),
                (None, None) => unreachable!("load_index checks every panel"),
            };
            if missing.contains(&preset) {
                markdown += &format!("- {}: skipped (its mesh is not shipped; see `--models`)\n", spec.label);
                continue;
            }
            let panel = render_panel(&ctx, &mut meshes, &preset, mask, &args)?;
            let file = subfolder.join(format!("{}{}.png", stem(&preset), if mask { "-mask" } else { "" }));
            write_png(&file, panel.width, panel.height, &panel.rgba)?;
            markdown += &panel_line(&spec.label, &preset, &file, mask, &args);
            panels.push((spec.label.clone(), panel));
            done += 1;
            progress.update(done);
        }
        if panels.is_empty() {
            continue;
        }
        let columns = figure.columns.unwrap_or(sheet::PER_ROW).max(1);
        let contact = sheet::compose(&figure.caption, &panels, (args.width, args.height), columns)?;
        write_png(
            &args.output_dir.join(format!("{name}.png")),
            contact.width,
            contact.height,
            &contact.rgba,
        )?;
        written += 1;
    }
    let index_md = args.output_dir.join("index.md");
    write_atomic(&index_md, markdown.as_bytes()).map_err(|e| format!("{}: {e}", index_md.display()))?;
    let skipped = match missing.len() {
        0 => String::new(),
        n => format!("; {n} skipped for their meshes"),
    };
    println!("wrote {written} figures ({total} panels{skipped}) and {}", index_md.display());
    Ok(())
}

/// Whether the preset names a file outside its folder (the shared models), which `pelage render`
/// then needs `--allow-outside-paths` for.
fn reaches_outside(preset: &Path) -> bool {
    let text = std::fs::read_to_string(preset).unwrap_or_default();
    let Ok(config) = Config::from_toml(&text, &preset.display().to_string()) else { return false };
    [config.mesh, config.fur.color_texture, config.wetness.image]
        .iter()
        .flatten()
        .any(|p| pelage::core::input::files::lies_outside(&p.to_string_lossy()))
}

/// One index.md line: the label and the command that renders that panel on its own.
fn panel_line(label: &str, preset: &Path, file: &Path, mask: bool, args: &FiguresArgs) -> String {
    let size = format!("--width {} --height {}", args.width, args.height);
    let render =
        if reaches_outside(preset) { "pelage --allow-outside-paths render" } else { "pelage render" };
    let command = if mask {
        let picture = file.with_file_name(format!("{}.png", stem(preset)));
        format!(
            "{render} --preset {} {size} -o {} --mask-view {}",
            preset.display(),
            picture.display(),
            file.display()
        )
    } else {
        format!("{render} --preset {} {size} -o {}", preset.display(), file.display())
    };
    format!("- {label}: `{command}`\n")
}
