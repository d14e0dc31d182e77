//! The window's GPU side: the surface, egui's renderer, and one frame — the scene drawn offscreen
//! by the library's render path, shown as an image in the egui layout, then the panel over it.

use std::sync::Arc;

use pelage::core::output::write_png;
use pelage::readback::Readback;
use pelage::GpuContext;
use winit::window::Window;

pub struct Gpu {
    pub ctx: GpuContext,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    egui: egui_wgpu::Renderer,
}

impl Gpu {
    pub fn new(window: Arc<Window>, display: winit::event_loop::OwnedDisplayHandle) -> Result<Gpu, String> {
        let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        descriptor.display = Some(Box::new(display));
        let instance = wgpu::Instance::new(descriptor);
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| format!("cannot draw into the window: {e}"))?;
        let ctx = GpuContext::with_instance(instance, Some(&surface)).map_err(|e| e.to_string())?;
        let caps = surface.get_capabilities(&ctx.adapter);
        // egui blends in gamma space and wants a non-sRGB target; the scene picture is sRGB and
        // egui's shader encodes it for such a target.
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| !f.is_srgb())
            .or(caps.formats.first().copied())
            .ok_or("the window offers no pixel format")?;
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps.alpha_modes[0],
            view_formats: vec![],
            color_space: Default::default(),
        };
        surface.configure(&ctx.device, &config);
        let egui = egui_wgpu::Renderer::new(&ctx.device, format, egui_wgpu::RendererOptions::default());
        Ok(Gpu { ctx, surface, config, egui })
    }

    /// Follows the window's size; a minimized (zero-sized) window keeps the last configuration.
    pub fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 && (width, height) != (self.config.width, self.config.height) {
            (self.config.width, self.config.height) = (width, height);
            self.surface.configure(&self.ctx.device, &self.config);
        }
    }

    pub fn set_vsync(&mut self, on: bool) {
        self.config.present_mode =
            if on { wgpu::PresentMode::AutoVsync } else { wgpu::PresentMode::AutoNoVsync };
        self.surface.configure(&self.ctx.device, &self.config);
    }

    /// Shows the scene picture as an egui texture, bound again only when the picture is a new
    /// one (a resize or a rebuild makes a new target).
    pub fn show_picture(
        &mut self,
        picture: &wgpu::TextureView,
        shown: &mut Option<(egui::TextureId, wgpu::TextureView)>,
    ) {
        let filter = wgpu::FilterMode::Linear;
        match shown {
            Some((_, view)) if view == picture => {}
            Some((id, view)) => {
                self.egui.update_egui_texture_from_wgpu_texture(&self.ctx.device, picture, filter, *id);
                *view = picture.clone();
            }
            None => {
                *shown = Some((
                    self.egui.register_native_texture(&self.ctx.device, picture, filter),
                    picture.clone(),
                ))
            }
        }
    }

    /// Tessellates and draws egui's output into the window (and, for a screenshot, into a PNG).
    pub fn paint(
        &mut self,
        egui_ctx: &egui::Context,
        mut output: egui::FullOutput,
        shot: Option<&std::path::Path>,
    ) -> Result<(), String> {
        let mut textures = std::mem::take(&mut output.textures_delta);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.egui.update_texture(&self.ctx.device, &self.ctx.queue, *id, delta);
            }
        }
        let jobs = egui_ctx.tessellate(std::mem::take(&mut output.shapes), output.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [self.config.width, self.config.height],
            pixels_per_point: output.pixels_per_point,
        };
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        let extra = self.egui.update_buffers(&self.ctx.device, &self.ctx.queue, &mut encoder, &jobs, &screen);
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame) | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => {
                Some(frame)
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.ctx.device, &self.config);
                None
            }
            _ => None,
        };
        if let Some(frame) = &frame {
            let view = frame.texture.create_view(&Default::default());
            self.egui_pass(&mut encoder, &view, &jobs, &screen);
        }
        let capture = shot.map(|_| Capture::new(&self.ctx.device, &self.config));
        if let Some(capture) = &capture {
            self.egui_pass(&mut encoder, &capture.view, &jobs, &screen);
            capture.copy_out(&mut encoder);
        }
        self.ctx.queue.submit(extra.into_iter().chain([encoder.finish()]));
        if let Some(frame) = frame {
            self.ctx.queue.present(frame);
        }
        for id in &textures.free {
            self.egui.free_texture(id);
        }
        textures.clear();
        match (capture, shot) {
            (Some(capture), Some(path)) => capture.save(&self.ctx.device, path),
            _ => Ok(()),
        }
    }

    fn egui_pass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        jobs: &[egui::ClippedPrimitive],
        screen: &egui_wgpu::ScreenDescriptor,
    ) {
        let pass = pelage::passes::cleared_colour_pass(encoder, "pelage viewer ui", view);
        self.egui.render(&mut pass.forget_lifetime(), jobs, screen);
    }
}

/// A window-sized texture in the window's format that a screenshot frame is also drawn into.
struct Capture {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    readback: Readback,
}

impl Capture {
    fn new(device: &wgpu::Device, config: &wgpu::SurfaceConfiguration) -> Capture {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("pelage screenshot"),
            size: wgpu::Extent3d { width: config.width, height: config.height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        Capture { view, readback: Readback::new(device, config.width, config.height), texture }
    }

    fn copy_out(&self, encoder: &mut wgpu::CommandEncoder) {
        self.readback.copy_from(encoder, &self.texture);
    }

    /// Reads the picture back and writes it as an opaque RGBA PNG (BGRA windows swizzled).
    fn save(&self, device: &wgpu::Device, path: &std::path::Path) -> Result<(), String> {
        let bgra = matches!(
            self.texture.format(),
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        );
        let mut rgba = self.readback.read(device)?;
        for p in rgba.chunks_exact_mut(4) {
            if bgra {
                p.swap(0, 2);
            }
            p[3] = 255;
        }
        write_png(path, self.texture.width(), self.texture.height(), &rgba)
    }
}
