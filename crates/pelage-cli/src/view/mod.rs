//! `pelage view`: a window on the same render path as the CLI, with a panel for every setting,
//! water under the mouse, and a script mode that replays input for tests.

mod script;
mod window;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use clap::Args;
use pelage::core::input::files::PathPolicy;
use pelage::glam::Vec2;
use pelage::Config;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::window::{Window, WindowId};

use pelage_viewer::{
    Action, Button, Host, MaskThumbnail, MeshSource, PanelRequests, PanelState, Pointer, ViewerScene,
    PANEL_WIDTH,
};
use script::Command;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct ViewArgs {
    /// Mesh to open: .obj, .obj.gz, .ply, .gltf or .glb (or drop one on the window). Default: the torus.
    pub mesh: Option<PathBuf>,
    /// TOML preset to start from (see presets/).
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// Replay timed input from FILE at a fixed 1/30 s per frame, then exit (for tests and demos).
    ///
    /// One command per line (`#` comments): `wait SECONDS`, `frames N`, `click X Y` and `rclick X Y`
    /// (window pixels; prefix `ctrl+` to dry), `drag X0 Y0 X1 Y1` (orbit; `shift+drag` pans,
    /// `alt+drag` swings the object) and `rdrag …` (spray), `scroll LINES`, `key NAME` (f, r, t, s,
    /// d, v, F12, Escape), `set KEY VALUE` (e.g. `set fur.layers 8`), `open MESH`, `resize W H`, `minimize`, `restore`,
    /// `screenshot FILE.png` (the window), `screenshot-scene FILE.png` (the 3D view), `exit`;
    /// grooming: `brush KIND [radius R] [strength S] [falloff F] [value V] [color R G B]
    /// [mirror off|x|y|z]` (kinds: comb, grow, cut, shave, density, curl, tint, smooth, erase; a
    /// `drag` then paints), `water` (brush off), `undo`, `redo`, `save-groom PRESET.toml`.
    #[arg(long, value_name = "FILE")]
    pub script: Option<PathBuf>,
    /// Window size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "1280x800", value_parser = parse_size)]
    pub size: [u32; 2],
    /// The glTF clip to play; none = the rest pose [default: the file's first clip].
    #[arg(long, value_name = "NAME")]
    pub clip: Option<String>,
    /// The style maps to start from (after the preset's), as `pelage render` takes them.
    #[command(flatten)]
    pub groom: crate::tunable_flags::TunableFlags<crate::tunable_flags::GroomKeys>,
}

fn parse_size(text: &str) -> Result<[u32; 2], String> {
    let (w, h) = text.split_once('x').ok_or("expected WIDTHxHEIGHT, e.g. 1280x800")?;
    let parse = |s: &str| s.parse::<u32>().ok().filter(|v| (64..=8192).contains(v));
    Ok([parse(w).ok_or("width: 64 to 8192")?, parse(h).ok_or("height: 64 to 8192")?])
}

/// A configuration with one value changed by its dotted key (`fur.layers`), the value in TOML.
fn with_value(config: &Config, key: &str, value: &str) -> Result<Config, String> {
    let mut changed = config.clone();
    changed.set_key(&format!("{key}={value}")).map_err(|e| e.replacen("--set", "set", 1))?;
    changed.validate().map_err(|e| format!("set {key}: {e}"))?;
    Ok(changed)
}

struct Running {
    window: Arc<Window>,
    gpu: window::Gpu,
    scene: ViewerScene,
    egui: egui::Context,
    egui_input: egui_winit::State,
    /// The egui texture showing the scene, and the picture it is bound to.
    scene_texture: Option<(egui::TextureId, wgpu::TextureView)>,
    mask: MaskThumbnail,
    panel: PanelState,
    pointer: Pointer,
    /// The 3D view's rectangle in window pixels.
    view: egui::Rect,
    last_frame: Instant,
    /// The last input or change: the fur settles for a few seconds after it, then a still scene
    /// stops being redrawn.
    last_activity: Instant,
    screenshot: Option<PathBuf>,
}

/// A terminal's viewer: files with a progress bar (reaching as far as `paths` lets them), notes
/// on stderr.
fn host(paths: PathPolicy) -> Host {
    Host { load_file: crate::scene::load_file, paths, note: |note| eprintln!("note: {note}") }
}

/// Seconds the viewer keeps drawing after the last input, for the fur to settle.
const SETTLE_SECONDS: f32 = 3.0;

struct Player {
    commands: std::collections::VecDeque<Command>,
    /// Frames or seconds still to wait.
    wait_frames: u32,
    wait_until: Option<Instant>,
}

struct App {
    start: Option<(Option<PathBuf>, Config, [u32; 2])>,
    /// Where the files a model or preset opened here names may lie.
    paths: PathPolicy,
    player: Option<Player>,
    running: Option<Running>,
    result: Result<(), String>,
}

pub fn run(args: ViewArgs, paths: PathPolicy) -> Result<(), String> {
    let mut config = match &args.preset {
        Some(path) => Config::load_with(path, paths).map_err(|e| e.to_string())?,
        None => Config::default(),
    };
    if args.clip.is_some() {
        config.animation.clip = args.clip.clone();
    }
    args.groom.apply(&mut config)?;
    config.validate().map_err(|e| args.groom.in_flag_terms(e))?;
    let player = match &args.script {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let commands = script::parse(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            Some(Player { commands: commands.into(), wait_frames: 0, wait_until: None })
        }
        None => None,
    };
    let event_loop = EventLoop::new()
        .map_err(|e| format!("cannot open a window: {e} (no display? set DISPLAY, or run under xvfb-run)"))?;
    let mut app =
        App { start: Some((args.mesh, config, args.size)), paths, player, running: None, result: Ok(()) };
    event_loop.run_app(&mut app).map_err(|e| format!("the window closed with an error: {e}"))?;
    app.result
}

impl App {
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<Running, String> {
        let (mesh, config, [w, h]) = self.start.take().ok_or("already open")?;
        let attributes = Window::default_attributes()
            .with_title("Pelage")
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window =
            Arc::new(event_loop.create_window(attributes).map_err(|e| format!("cannot open a window: {e}"))?);
        let gpu = window::Gpu::new(window.clone(), event_loop.owned_display_handle())?;
        let source = mesh.map_or(MeshSource::Torus, MeshSource::File);
        let mut panel = PanelState::new(source.name(), true);
        let shown = |p: &Option<PathBuf>| p.as_ref().map(|p| p.display().to_string()).unwrap_or_default();
        (panel.paths.color, panel.paths.image) =
            (shown(&config.fur.color_texture), shown(&config.wetness.image));
        let view = [w.saturating_sub(PANEL_WIDTH as u32).max(1), h];
        let scene = ViewerScene::new(&gpu.ctx, host(self.paths), source, config, view)?;
        let egui = egui::Context::default();
        let egui_input = egui_winit::State::new(
            egui.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            None,
        );
        Ok(Running {
            window,
            gpu,
            scene,
            egui,
            egui_input,
            scene_texture: None,
            mask: MaskThumbnail::default(),
            panel,
            pointer: Pointer::default(),
            view: egui::Rect::NOTHING,
            last_frame: Instant::now(),
            last_activity: Instant::now(),
            screenshot: None,
        })
    }
}

impl Running {
    /// Whether to draw another frame now: something moves, or input came in recently.
    fn wants_frame(&self) -> bool {
        self.scene.is_moving() || self.last_activity.elapsed().as_secs_f32() < SETTLE_SECONDS
    }

    fn pixels_per_point(&self) -> f32 {
        self.egui.pixels_per_point()
    }

    /// Window pixel → pixel of the 3D view (origin at its top-left corner).
    fn to_view(&self, pixel: Vec2) -> Vec2 {
        pixel - Vec2::new(self.view.min.x, self.view.min.y) * self.pixels_per_point()
    }

    /// Whether the pointer is over the 3D view, and not over the mask thumbnail in its corner.
    fn pointer_over_view(&self) -> bool {
        let p = self.pointer.position / self.pixels_per_point();
        pelage_viewer::over_view(self.view, self.view.min + egui::vec2(p.x, p.y))
    }

    fn pointer_moved(&mut self, pixel: Vec2) {
        let local = self.to_view(pixel);
        self.pointer.moved(local, &mut self.scene);
    }

    /// A press counts only over the view (the panel has its own); a release always ends a drag.
    fn button(&mut self, button: Button, pressed: bool) {
        if !pressed || self.pointer_over_view() {
            self.pointer.button(button, pressed, &mut self.scene);
        }
    }

    fn action(&mut self, action: Action, event_loop: &ActiveEventLoop) {
        match action {
            Action::FrameAll => self.scene.frame_all(),
            Action::Screenshot => self.screenshot = Some(format!("pelage-{}.png", chrono_stamp()).into()),
            Action::ToggleRain => self.scene.tools.raining ^= true,
            Action::ToggleTurntable => self.scene.turntable ^= true,
            Action::ToggleVsync => {
                self.panel.vsync ^= true;
                self.gpu.set_vsync(self.panel.vsync);
            }
            Action::SoakAll => self.scene.soak_all(),
            Action::DryAll => self.scene.dry_all(),
            Action::Undo => {
                self.scene.undo(false);
            }
            Action::Redo => {
                self.scene.undo(true);
            }
            Action::Quit => event_loop.exit(),
        }
    }

    fn apply(&mut self, requests: PanelRequests) {
        let ctx = &self.gpu.ctx;
        if let Some(path) = requests.open_mesh {
            let mesh = (!path.trim().is_empty()).then(|| PathBuf::from(path.trim()));
            self.scene.open(ctx, mesh.map_or(MeshSource::Torus, MeshSource::File), self.scene.config.clone());
        }
        if let Some(path) = requests.load_preset {
            match Config::load_with(std::path::Path::new(&path), self.scene.paths()) {
                Ok(config) => self.scene.config = config,
                Err(e) => self.scene.error = Some(e.to_string()),
            }
        }
        if let Some(path) = requests.save_preset {
            let written = pelage::core::output::write_atomic(
                std::path::Path::new(&path),
                self.scene.config.to_toml().as_bytes(),
            );
            self.panel.message = Some(match written {
                Ok(()) => format!("saved {path}"),
                Err(e) => format!("{path}: cannot write: {e}"),
            });
        }
        if let Some(name) = requests.figure7 {
            self.scene.figure7(name);
        }
        if requests.screenshot {
            self.screenshot = Some(format!("pelage-{}.png", chrono_stamp()).into());
        }
        if let Some(on) = requests.vsync {
            self.gpu.set_vsync(on);
        }
    }

    /// One frame: time, the panel, the scene offscreen, then everything into the window.
    fn frame(&mut self, fixed_dt: Option<f32>) -> Result<(), String> {
        let now = Instant::now();
        let dt = fixed_dt.unwrap_or((now - self.last_frame).as_secs_f32());
        self.last_frame = now;
        self.scene.step(&self.gpu.ctx, dt);
        let input = self.egui_input.take_egui_input(&self.window);
        let mut requests = PanelRequests::default();
        let mut view = self.view;
        let texture = self.scene_texture.as_ref().map(|(id, _)| *id);
        let (scene, panel, mask) = (&mut self.scene, &mut self.panel, &mut self.mask);
        let mut output = self
            .egui
            .run_ui(input, |ui| (requests, view) = pelage_viewer::layout(ui, scene, panel, mask, texture));
        self.view = view;
        // egui asks for an immediate repaint while it animates (a tooltip, a collapsing header).
        if output.viewport_output.get(&egui::ViewportId::ROOT).is_some_and(|v| v.repaint_delay.is_zero()) {
            self.last_activity = Instant::now();
        }
        self.apply(requests);
        let ppp = self.pixels_per_point();
        let size = [
            (self.view.width() * ppp).round().max(1.0) as u32,
            (self.view.height() * ppp).round().max(1.0) as u32,
        ];
        if let Err(e) = self.scene.resize(&self.gpu.ctx, size) {
            self.panel.message = Some(e.to_string());
        }
        let drawn = Instant::now();
        self.scene.draw(&self.gpu.ctx)?;
        self.panel.record_frame(drawn.elapsed().as_secs_f32() * 1000.0);
        self.gpu.show_picture(self.scene.picture(), &mut self.scene_texture);
        self.egui_input.handle_platform_output(&self.window, std::mem::take(&mut output.platform_output));
        let shot = self.screenshot.take();
        self.gpu.paint(&self.egui, output, shot.as_deref())?;
        if let Some(path) = shot {
            self.panel.message = Some(format!("wrote {}", path.display()));
        }
        Ok(())
    }
}

/// Seconds since the epoch, for screenshot names that never overwrite an earlier one.
fn chrono_stamp() -> String {
    let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
    format!("{}-{:03}", now.as_secs(), now.subsec_millis())
}

mod events;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_changes_one_value_and_refuses_bad_ones() {
        let config = with_value(&Config::default(), "fur.layers", "8").unwrap();
        assert_eq!(config.fur.layers, 8);
        assert_eq!(with_value(&config, "dynamics.wind.strength", "3.5").unwrap().dynamics.wind.strength, 3.5);
        assert!(with_value(&config, "fur.layres", "8")
            .unwrap_err()
            .contains("set fur.layres=8: `fur.layres` is not a tunable (did you mean `fur.layers`?)"));
        assert!(with_value(&config, "fur.layers", "0").unwrap_err().contains("fur.layers"));
        assert!(with_value(&config, "fur.layers", "eight")
            .unwrap_err()
            .contains("set fur.layers=eight: `eight` is not a whole number"));
    }
}
