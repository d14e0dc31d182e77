//! Rendering to an image with no window: the path the CLI, the tests and the benchmark share.

use std::time::Duration;

use pelage_core::fur::dynamics::FurSimulation;
use pelage_core::{Camera, Config, FurAssets, Instant};

use crate::context::{supports_msaa4, GpuContext};
use crate::error::RenderError;
use crate::formats::OUTPUT_FORMAT;
use crate::gpu_timer::GpuTimer;
use crate::passes::DeformPass;
use crate::renderer::FurRenderer;
use pelage_core::shader_interface::ShellShading;

pub use crate::offscreen_target::{supports_view_formats, OffscreenTarget, FLOAT_FORMAT, PICTURE_FORMAT};

/// A rendered picture and where the time went.
pub struct RenderedImage {
    /// Pixels across.
    pub width: u32,
    /// Pixels down.
    pub height: u32,
    /// `width × height` RGBA8 pixels, sRGB, top row first.
    pub rgba: Vec<u8>,
    /// Samples per pixel it was drawn with (4 with MSAA).
    pub sample_count: u32,
    /// Where the time went.
    pub timings: RenderTimings,
}

#[derive(Debug, Clone, Copy, Default)]
/// The time a picture took, by stage.
pub struct RenderTimings {
    /// Uploading assets and building pipelines.
    pub setup: Duration,
    /// Settling or stepping the strand dynamics.
    pub simulate: Duration,
    /// Submitting the first frame and waiting for the GPU to finish it; the pipelines it draws
    /// with are made on first use, so this includes building them.
    pub frame: Duration,
    /// The same frame drawn again, its pipelines made: what each further frame costs
    /// (`StillFrames::TimedTwice` only).
    pub steady_frame: Option<Duration>,
    /// Copying the picture back to memory.
    pub readback: Duration,
    /// The shells drawn (fewer than the layers where the LOD drops some).
    pub layers: u32,
}

/// What drawing one frame took: wall time with the queue drained, the pass' GPU time where the
/// device has timestamps, and the shells drawn.
#[derive(Debug, Clone, Copy)]
pub struct DrawnFrame {
    /// From recording to the picture back on the CPU.
    pub wall: Duration,
    /// The GPU's own time for the passes, where the device has timestamp queries.
    pub gpu: Option<Duration>,
    /// The shells drawn (the LOD's ⌈n⌉).
    pub layers: u32,
    /// The fragments the shells drew (passed the depth test, not discarded), where counted
    /// (`count_shell_fragments`).
    pub shell_fragments: Option<u64>,
}

/// Refuses a frame the device cannot hold before anything is created (`plan::check`).
pub fn check_limits(device: &wgpu::Device, assets: &FurAssets, config: &Config) -> Result<(), RenderError> {
    crate::plan::check(&device.limits(), assets, config, crate::passes::FinPass::supported(device))
}

/// A fur renderer bound to an offscreen target and a framed camera: made once, reused for every
/// frame of an animation or benchmark.
pub struct OffscreenRenderer {
    /// The textures it draws into and reads back from.
    pub target: OffscreenTarget,
    /// The passes.
    pub renderer: FurRenderer,
    /// The camera the next `draw` uses (the framing `new` chose until set).
    pub camera: Camera,
    /// GPU pass time, where the device has timestamp queries.
    timer: Option<GpuTimer>,
}

impl OffscreenRenderer {
    /// The renderer, its target of `output.width` × `output.height` and the camera framing the
    /// furry mesh; refused up front where the device's limits cannot hold it.
    pub fn new(
        ctx: &GpuContext,
        assets: &FurAssets,
        config: &Config,
    ) -> Result<OffscreenRenderer, RenderError> {
        OffscreenRenderer::with_shading(ctx, assets, config, ShellShading::Full)
    }

    /// Like `new`, with the shells shaded as `shading` says (the benchmark's variants).
    pub fn with_shading(
        ctx: &GpuContext,
        assets: &FurAssets,
        config: &Config,
        shading: ShellShading,
    ) -> Result<OffscreenRenderer, RenderError> {
        check_limits(&ctx.device, assets, config)?;
        crate::plan::check_memory(&ctx.adapter, assets, config)?;
        let (width, height) = (config.output.width, config.output.height);
        let format = if config.output.float_blending { FLOAT_FORMAT } else { OUTPUT_FORMAT };
        let msaa = config.output.msaa == 4 && supports_msaa4(&ctx.adapter, format);
        // A frame too big for the device's memory becomes an error here, not a panic later.
        let (target, renderer) = within_scopes(ctx, (width, height), || {
            let samples = if msaa { 4 } else { 1 };
            let target = OffscreenTarget::with_format(
                &ctx.device,
                [width, height, samples],
                format,
                supports_view_formats(&ctx.adapter),
            );
            let mut renderer =
                FurRenderer::with_shading(&ctx.device, &ctx.queue, assets, target.target_desc(), shading);
            // PELAGE_CPU_DEFORM=1 keeps the CPU reference (uploaded each frame) where compute exists.
            let gpu_deforms = DeformPass::supported(&ctx.adapter)
                && crate::plan::deformation_fits(&ctx.device.limits(), assets);
            if let Some(rig) = assets.mesh.rig.clone().filter(|_| gpu_deforms) {
                if std::env::var_os("PELAGE_CPU_DEFORM").is_none() {
                    renderer.enable_gpu_deformation(
                        &ctx.device,
                        &pelage_core::input::animation::Deformer::new(rig, &assets.mesh),
                    );
                }
            }
            (target, renderer)
        })?;
        let camera = framing(&assets.mesh.positions, assets, config, width as f32 / height as f32);
        let timer = GpuTimer::new(&ctx.device, &ctx.queue);
        Ok(OffscreenRenderer { target, renderer, camera, timer })
    }

    /// Frames the mesh as `points` place it (a posed skin) the way `new` frames its rest pose.
    pub fn frame(&mut self, points: &[glam::Vec3], assets: &FurAssets, config: &Config) {
        self.camera = framing(points, assets, config, self.target.width as f32 / self.target.height as f32);
    }

    /// A new target of `width` × `height` (the pipelines stay); the camera is the caller's to set.
    /// Past the device's texture limit or its memory the old target stays and the error says so.
    pub fn resize(&mut self, ctx: &GpuContext, width: u32, height: u32) -> Result<(), RenderError> {
        let (width, height) = (width.max(1), height.max(1));
        let most = ctx.device.limits().max_texture_dimension_2d;
        if width.max(height) > most {
            return Err(RenderError::Limits(format!(
                "a {width}×{height} frame is larger than this device's textures ({most} texels a side, max_texture_dimension_2d); make it smaller"
            )));
        }
        let samples = self.target.sample_count;
        self.target = within_scopes(ctx, (width, height), || {
            OffscreenTarget::with_views(
                &ctx.device,
                width,
                height,
                samples,
                supports_view_formats(&ctx.adapter),
            )
        })?;
        Ok(())
    }

    /// Draws the simulation's current state (object pose, strand tips, wetness) and waits for the
    /// GPU.
    pub fn draw(
        &mut self,
        ctx: &GpuContext,
        assets: &FurAssets,
        config: &Config,
        simulation: &mut FurSimulation,
    ) -> Result<DrawnFrame, RenderError> {
        let start = Instant::now();
        let model = simulation.model_matrix(config);
        let layers =
            self.renderer.update(&ctx.queue, assets, config, &self.camera, model, self.target.height);
        self.renderer.set_strands(&ctx.queue, simulation.tips());
        if let Some(motion) = simulation.skinned() {
            if self.renderer.deforms_on_gpu() {
                self.renderer.set_pose(&ctx.queue, motion.rig(), motion.pose());
            } else {
                self.renderer.set_surface(&ctx.queue, motion.surface());
            }
        }
        if config.output.show_strands {
            self.renderer.set_strand_lines(
                &ctx.queue,
                &simulation.strand_lines(&assets.mesh, crate::passes::STRANDS_SHOWN),
            );
        }
        self.renderer.upload_wetness(&ctx.queue, simulation.weather_mut().mask_mut());
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        self.target.draw(&mut encoder, &self.renderer, config, self.timer.as_ref().map(GpuTimer::writes));
        if let Some(timer) = &self.timer {
            timer.resolve(&mut encoder);
        }
        ctx.queue.submit([encoder.finish()]);
        // A page cannot block its only thread; its queue puts the frame before the UI showing it.
        if !cfg!(target_arch = "wasm32") {
            ctx.device
                .poll(wgpu::PollType::wait_indefinitely())
                .map_err(|e| RenderError::DeviceLost { doing: "rendering", detail: e.to_string() })?;
        }
        // What the device could not do this frame outside a scope (staging memory for the uploads).
        if let Some(error) = ctx.take_error() {
            return Err(device_error(error, (self.target.width, self.target.height)));
        }
        let wall = start.elapsed();
        Ok(DrawnFrame {
            wall,
            gpu: self.timer.as_ref().and_then(|t| t.read(&ctx.device)),
            layers,
            shell_fragments: self.renderer.shell_fragments(&ctx.device),
        })
    }

    /// Counts the shells' fragments in every frame from now on (`DrawnFrame::shell_fragments`).
    pub fn count_shell_fragments(&mut self, ctx: &GpuContext) {
        self.renderer.count_shell_fragments(&ctx.device)
    }

    /// The share of the shells' fragments front to back is predicted to skip with `config`
    /// (after a frame; `FurRenderer::predicted_saving`).
    pub fn predicted_saving(&self, config: &Config) -> Option<f64> {
        self.renderer.predicted_saving(config)
    }

    /// Whether the shells are drawn front to back with `config` (`output.shell_order`).
    pub fn draws_front_to_back(&self, config: &Config) -> bool {
        self.renderer.draws_front_to_back(config)
    }

    /// Copies the last frame back to memory: RGBA8, sRGB, top row first.
    pub fn read(&self, ctx: &GpuContext) -> Result<Vec<u8>, RenderError> {
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        self.target.copy_out(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
        self.target.read_rgba(&ctx.device)
    }

    /// `draw` then `read`.
    pub fn render(
        &mut self,
        ctx: &GpuContext,
        assets: &FurAssets,
        config: &Config,
        simulation: &mut FurSimulation,
    ) -> Result<(Vec<u8>, RenderTimings), RenderError> {
        let frame = self.draw(ctx, assets, config, simulation)?;
        let start = Instant::now();
        let rgba = self.read(ctx)?;
        Ok((
            rgba,
            RenderTimings {
                frame: frame.wall,
                readback: start.elapsed(),
                layers: frame.layers,
                ..Default::default()
            },
        ))
    }
}

/// A future's output if it is ready at once, else None. Native wgpu answers error scopes at
/// once; a browser's WebGPU answers later, and a page's only thread cannot block for it (its
/// errors then reach the console through the device's error handler).
/// A device error as the frame's error: out of memory, or refused.
fn device_error(error: crate::context::DeviceError, (width, height): (u32, u32)) -> RenderError {
    match error.out_of_memory {
        true => RenderError::OutOfMemory { width, height, detail: error.message },
        false => RenderError::Refused(error.message),
    }
}

/// Runs `make` inside out-of-memory and validation error scopes: what it asked the device for and
/// could not get comes back as `RenderError::OutOfMemory` or `Refused`, never as wgpu's panic.
fn within_scopes<T>(
    ctx: &GpuContext,
    (width, height): (u32, u32),
    make: impl FnOnce() -> T,
) -> Result<T, RenderError> {
    let out_of_memory = ctx.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let invalid = ctx.device.push_error_scope(wgpu::ErrorFilter::Validation);
    let made = make();
    let invalid = ready_now(invalid.pop()).flatten();
    let out_of_memory = ready_now(out_of_memory.pop()).flatten();
    if let Some(e) = invalid {
        return Err(RenderError::Refused(e.to_string()));
    }
    if let Some(e) = out_of_memory {
        return Err(RenderError::OutOfMemory { width, height, detail: e.to_string() });
    }
    Ok(made)
}

fn ready_now<T>(future: impl std::future::Future<Output = T>) -> Option<T> {
    let mut context = std::task::Context::from_waker(std::task::Waker::noop());
    match std::pin::pin!(future).poll(&mut context) {
        std::task::Poll::Ready(value) => Some(value),
        std::task::Poll::Pending => None,
    }
}

/// Renders one still frame of `assets` as `config` says: the configured wetness applied, the fur
/// settled under gravity and wind, the camera framed on the mesh.
pub fn render_image(
    ctx: &GpuContext,
    assets: &FurAssets,
    config: &Config,
) -> Result<RenderedImage, RenderError> {
    let mut simulation = FurSimulation::new(assets, config)?;
    render_still(ctx, assets, config, &mut simulation)
}

/// Like `render_image`, for a simulation the caller prepared (rain, an imported mask, …).
pub fn render_still(
    ctx: &GpuContext,
    assets: &FurAssets,
    config: &Config,
    simulation: &mut FurSimulation,
) -> Result<RenderedImage, RenderError> {
    render_still_at(ctx, assets, config, simulation, 0.0, StillFrames::One)
}

/// How often a still's frame is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StillFrames {
    /// Once.
    One,
    /// Twice, the second timed apart from the first (`RenderTimings::steady_frame`): the first
    /// also builds the pipelines (`pelage render --timings`).
    TimedTwice,
}

/// The frame rate `render_still_at` steps at: `pelage animate`'s default, so a still at time T is
/// frame 30·T of the default animation.
pub const STILL_FPS: f32 = 30.0;

/// Like `render_still`, at scenario time `time`: the fur settled at t = 0, then the scenario and
/// the clip run on to `time` in frames of 1/`STILL_FPS` s (the fur as the motion left it).
pub fn render_still_at(
    ctx: &GpuContext,
    assets: &FurAssets,
    config: &Config,
    simulation: &mut FurSimulation,
    time: f32,
    frames: StillFrames,
) -> Result<RenderedImage, RenderError> {
    let start = Instant::now();
    let mut offscreen = OffscreenRenderer::new(ctx, assets, config)?;
    let setup = start.elapsed();
    let start = Instant::now();
    simulation.settle(config);
    simulation.advance_to(assets, config, time, 1.0 / STILL_FPS);
    let simulate = start.elapsed();
    // A skin is framed as the clip posed it at `time`, not at rest.
    if let Some(surface) = simulation.surface() {
        offscreen.frame(&surface.positions, assets, config);
    }
    let (rgba, timings) = offscreen.render(ctx, assets, config, simulation)?;
    let steady_frame = match frames {
        StillFrames::TimedTwice => Some(offscreen.draw(ctx, assets, config, simulation)?.wall),
        StillFrames::One => None,
    };
    Ok(RenderedImage {
        width: offscreen.target.width,
        height: offscreen.target.height,
        rgba,
        sample_count: offscreen.target.sample_count,
        timings: RenderTimings { setup, simulate, steady_frame, ..timings },
    })
}

/// `config`'s camera framing `points` (mesh units) with the fur, into a target of `aspect`.
fn framing(points: &[glam::Vec3], assets: &FurAssets, config: &Config, aspect: f32) -> Camera {
    Camera::framing(points, assets.fur_length(config), &config.camera.in_units(&assets.mesh.units), aspect)
}
