//! The viewer as an eframe app: egui's input turned into the viewer's pointer and keys, the scene
//! drawn offscreen on the library's render path and shown as a texture, files from the page.

use std::collections::VecDeque;
use std::sync::Arc;

use eframe::egui_wgpu::RenderState;
use pelage::core::Instant;
use pelage::glam::Vec2;
use pelage::{Config, GpuContext};
use pelage_viewer::{
    Action, Button, Host, MaskThumbnail, MeshSource, Mods, PanelRequests, PanelState, Pointer, ViewerScene,
};

use crate::page;

/// A page has no files by path: only the torus and the bytes the user hands over load.
const HOST: Host = Host {
    load_file: |path, _, _| {
        Err(format!("{}: a web page cannot read files by path; open it with the picker", path.display()))
    },
    paths: pelage::core::input::files::PathPolicy::BesideOnly,
    note: |note| log::warn!("{note}"),
};

/// Seconds, and at least frames, the page keeps drawing after the last input, for the fur to
/// settle (a software rasterizer may draw only a few frames a second).
const SETTLE_SECONDS: f32 = 3.0;
const SETTLE_FRAMES: u32 = 40;
/// Frames the strand-step average covers (since the mesh was opened).
const STEP_FRAMES: usize = 60;

pub struct WebViewer {
    render: RenderState,
    ctx: GpuContext,
    scene: ViewerScene,
    panel: PanelState,
    mask: MaskThumbnail,
    pointer: Pointer,
    /// The egui texture showing the scene, and the picture it is bound to.
    texture: Option<(egui::TextureId, wgpu::TextureView)>,
    /// The 3D view's rectangle, points.
    view: egui::Rect,
    last_activity: Instant,
    /// Frames still to draw after the last input (`SETTLE_FRAMES`).
    settle_frames: u32,
    frames: u64,
    first_frame_ms: Option<f64>,
    /// Recent strand-step (simulation) and draw times, milliseconds.
    step_ms: VecDeque<f64>,
    draw_ms: VecDeque<f64>,
    /// The mask's wet share at a mask revision: recounted only when the mask changed.
    wet: (Option<u64>, f32),
    /// The backend's and the adapter's names, asked once (on WebGPU the adapter's info is a call
    /// into the browser).
    adapter: (&'static str, String),
}

fn backend_name(backend: wgpu::Backend) -> &'static str {
    match backend {
        wgpu::Backend::BrowserWebGpu => "WebGPU",
        wgpu::Backend::Gl => "WebGL2",
        _ => "native",
    }
}

impl WebViewer {
    pub fn new(cc: &eframe::CreationContext) -> Result<WebViewer, String> {
        let render = cc.wgpu_render_state.clone().ok_or("eframe started without wgpu")?;
        let ctx = GpuContext::from_parts(
            render.instance.clone(),
            render.adapter.clone(),
            render.device.clone(),
            render.queue.clone(),
        );
        // The first frame sizes the view to the canvas (before it egui knows no screen size).
        let scene = ViewerScene::new(&ctx, HOST, MeshSource::Torus, Config::default(), [640, 480])?;
        let mut panel = PanelState::new(String::new(), false);
        let info = ctx.adapter.get_info();
        let adapter = (backend_name(info.backend), info.name);
        panel.message = Some(format!("{} · {}", adapter.0, adapter.1));
        Ok(WebViewer {
            render,
            ctx,
            scene,
            panel,
            mask: MaskThumbnail::default(),
            pointer: Pointer::default(),
            texture: None,
            view: egui::Rect::NOTHING,
            last_activity: Instant::now(),
            settle_frames: SETTLE_FRAMES,
            frames: 0,
            first_frame_ms: None,
            step_ms: VecDeque::new(),
            draw_ms: VecDeque::new(),
            wet: (None, 0.0),
            adapter,
        })
    }

    /// Something changed: draw on for the fur to settle.
    fn touch(&mut self) {
        self.last_activity = Instant::now();
        self.settle_frames = SETTLE_FRAMES;
    }

    /// Files from the page: presets by their `.toml`, anything else as a mesh.
    fn take_files(&mut self) {
        for (name, bytes) in page::take_files() {
            if name.to_ascii_lowercase().ends_with(".toml") {
                match pelage::Config::from_preset_bytes(&name, &bytes) {
                    Ok(opened) => {
                        self.scene.config = opened.config;
                        self.panel.preset_field = name.clone();
                        self.panel.message = Some(if opened.dropped_files.is_empty() {
                            format!("opened {name}")
                        } else {
                            format!(
                                "opened {name}; a page cannot read the files it names ({})",
                                opened.dropped_files.join(", ")
                            )
                        });
                    }
                    Err(e) => self.scene.error = Some(e),
                }
            } else {
                if self.open_mesh(MeshSource::Bytes { name: name.clone(), bytes: Arc::from(bytes) }) {
                    self.panel.mesh_field = name;
                    self.scene.error = None;
                }
            }
            self.touch();
        }
    }

    /// Opens a mesh with the current settings; the frame times restart, so they are the new mesh's.
    fn open_mesh(&mut self, source: MeshSource) -> bool {
        let opened = self.scene.open(&self.ctx, source, self.scene.config.clone());
        if opened {
            self.step_ms.clear();
            self.draw_ms.clear();
        }
        opened
    }

    /// egui's input over the 3D view, to the viewer's pointer and keys.
    fn input(&mut self, ctx: &egui::Context) {
        let (events, modifiers, ppp) = ctx.input(|i| (i.events.clone(), i.modifiers, i.pixels_per_point));
        self.pointer.mods =
            Mods { shift: modifiers.shift, ctrl: modifiers.ctrl || modifiers.mac_cmd, alt: modifiers.alt };
        if !events.is_empty() {
            self.touch();
        }
        let to_view = |pos: egui::Pos2| Vec2::new(pos.x - self.view.min.x, pos.y - self.view.min.y) * ppp;
        let over = |pos: egui::Pos2| pelage_viewer::over_view(self.view, pos) && !ctx.egui_is_using_pointer();
        for event in events {
            match event {
                egui::Event::PointerMoved(pos) => self.pointer.moved(to_view(pos), &mut self.scene),
                egui::Event::PointerButton { pos, button, pressed, .. } if !pressed || over(pos) => {
                    let button = match button {
                        egui::PointerButton::Primary => Button::Left,
                        egui::PointerButton::Middle => Button::Middle,
                        egui::PointerButton::Secondary => Button::Right,
                        _ => continue,
                    };
                    self.pointer.moved(to_view(pos), &mut self.scene);
                    self.pointer.button(button, pressed, &mut self.scene);
                }
                egui::Event::MouseWheel { unit, delta, .. } if ctx.pointer_hover_pos().is_some_and(over) => {
                    let lines = match unit {
                        egui::MouseWheelUnit::Point => delta.y / 40.0,
                        _ => delta.y,
                    };
                    self.pointer.wheel(lines, &mut self.scene);
                }
                egui::Event::Key { key, pressed: true, .. } if !ctx.egui_wants_keyboard_input() => {
                    match Action::from_key_with(key.name(), self.pointer.mods) {
                        // A page is closed by its tab; the browser takes screenshots and vsync.
                        Some(Action::Quit | Action::Screenshot | Action::ToggleVsync) | None => {}
                        Some(Action::FrameAll) => self.scene.frame_all(),
                        Some(Action::ToggleRain) => self.scene.tools.raining ^= true,
                        Some(Action::ToggleTurntable) => self.scene.turntable ^= true,
                        Some(Action::SoakAll) => self.scene.soak_all(),
                        Some(Action::DryAll) => self.scene.dry_all(),
                        Some(Action::Undo) => drop(self.scene.undo(false)),
                        Some(Action::Redo) => drop(self.scene.undo(true)),
                    }
                }
                _ => {}
            }
        }
    }

    fn apply(&mut self, requests: PanelRequests) {
        if requests.open_mesh.is_some() {
            // Without a file system the only typed-in mesh is the torus.
            self.open_mesh(MeshSource::Torus);
            self.panel.mesh_field.clear();
        }
        if requests.pick_mesh {
            page::pick("pick-mesh");
        }
        if requests.pick_preset {
            page::pick("pick-preset");
        }
        if let Some(field) = requests.save_preset {
            let name = crate::preset::download_name(&field);
            self.panel.message =
                Some(match page::download(&name, &crate::preset::save(&self.scene.config)) {
                    Ok(()) => format!("saved {name} (a download)"),
                    Err(e) => e,
                });
        }
        if let Some(name) = requests.figure7 {
            self.scene.figure7(name);
        }
    }

    /// Shows the scene picture as an egui texture, bound again only when it is a new one.
    fn show_picture(&mut self) {
        let picture = self.scene.picture().clone();
        let mut renderer = self.render.renderer.write();
        let filter = wgpu::FilterMode::Linear;
        match &mut self.texture {
            Some((_, view)) if *view == picture => {}
            Some((id, view)) => {
                renderer.update_egui_texture_from_wgpu_texture(&self.ctx.device, &picture, filter, *id);
                *view = picture;
            }
            None => {
                self.texture =
                    Some((renderer.register_native_texture(&self.ctx.device, &picture, filter), picture))
            }
        }
    }

    fn record(&mut self, step_ms: f64, draw_ms: f64) {
        for (list, ms) in [(&mut self.step_ms, step_ms), (&mut self.draw_ms, draw_ms)] {
            if list.len() == STEP_FRAMES {
                list.pop_front();
            }
            list.push_back(ms);
        }
        self.frames += 1;
        self.first_frame_ms.get_or_insert_with(page::now_ms);
        let mean = |list: &VecDeque<f64>| list.iter().sum::<f64>() / list.len().max(1) as f64;
        let mask = self.scene.simulation.weather().mask();
        if self.wet.0 != Some(mask.revision()) {
            self.wet = (Some(mask.revision()), mask.wet_fraction());
        }
        let status = serde_json::json!({
            "state": "running",
            "backend": self.adapter.0,
            "adapter": self.adapter.1,
            "frames": self.frames,
            "first_frame_ms": self.first_frame_ms,
            "step_ms": mean(&self.step_ms),
            "draw_ms": mean(&self.draw_ms),
            "wet_fraction": self.wet.1,
            "mesh": self.scene.source.name(),
            "triangles": self.scene.triangles(),
            "layers": self.scene.layers_drawn,
            "view": [self.view.min.x, self.view.min.y, self.view.width(), self.view.height()],
            "error": self.scene.error,
        });
        page::set_status(status.to_string());
    }
}

impl eframe::App for WebViewer {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.take_files();
        self.input(&ctx);
        // A still scene is not drawn again; the page looks for files from its script a few times
        // a second.
        let active = self.scene.is_moving()
            || self.settle_frames > 0
            || self.last_activity.elapsed().as_secs_f32() < SETTLE_SECONDS;
        // The browser's frame interval; the strands step at most 0.1 s so a background tab does
        // not jolt them, the graph shows it as it was.
        let interval = ctx.input(|i| i.unstable_dt).max(0.0);
        let dt = interval.min(0.1);
        let start = Instant::now();
        if active {
            self.scene.step(&self.ctx, dt);
        }
        let step_ms = start.elapsed().as_secs_f64() * 1000.0;
        let texture = self.texture.as_ref().map(|(id, _)| *id);
        let (requests, view) =
            pelage_viewer::layout(ui, &mut self.scene, &mut self.panel, &mut self.mask, texture);
        self.view = view;
        self.apply(requests);
        let ppp = ctx.pixels_per_point();
        let size =
            [(view.width() * ppp).round().max(1.0) as u32, (view.height() * ppp).round().max(1.0) as u32];
        if size != self.scene.size() {
            self.touch();
        }
        if let Err(e) = self.scene.resize(&self.ctx, size) {
            self.panel.message = Some(e.to_string());
        }
        if !active && self.texture.is_some() {
            ctx.request_repaint_after(std::time::Duration::from_millis(250));
            return;
        }
        ctx.request_repaint();
        let start = Instant::now();
        if let Err(e) = self.scene.draw(&self.ctx) {
            self.scene.error = Some(e);
        }
        let draw_ms = start.elapsed().as_secs_f64() * 1000.0;
        // The graph shows the browser's frame interval: submitting is all the page can time.
        self.panel.record_frame(interval * 1000.0);
        self.show_picture();
        self.record(step_ms, draw_ms);
        self.settle_frames = self.settle_frames.saturating_sub(1);
    }
}
