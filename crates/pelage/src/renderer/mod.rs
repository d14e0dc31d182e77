//! `FurRenderer`: what another wgpu program embeds. It takes a device, a queue and the target's
//! format, and records the base and shell passes into the caller's encoder and views.

use glam::Mat4;
use pelage_core::{Camera, Config, FrameView, FurAssets};

use crate::fragment_count::{counted, FragmentCounter};
use crate::passes::{
    DeformPass, Features, FinPass, FrontToBack, MeshPass, ShadowPass, ShellDraws, StrandLinesPass,
    TargetDesc, BASE_PASS, SHELL_PASS,
};
use crate::resources::FurResources;
mod upload;

use pelage_core::shader_interface::{
    fur_uniforms, lod_layers, shadow_layers, shadow_uniforms, view_uniforms,
};
use pelage_core::shader_interface::{FurUniforms, ShellShading, ViewUniforms};

/// The fur's passes on a host's device: what another wgpu program embeds (see the crate's
/// example). It owns its pipelines and GPU resources; the host owns the device, queue and target.
pub struct FurRenderer {
    resources: FurResources,
    base: MeshPass,
    shells: MeshPass,
    /// The shells front to back (`output.shell_order`); None with more than one sample per pixel.
    front_to_back: Option<FrontToBack>,
    strand_lines: StrandLinesPass,
    /// The light's maps; none where shaders cannot read them (`reads_depth_textures`).
    shadow: Option<ShadowPass>,
    /// None where the device cannot read storage buffers in the vertex stage.
    fins: Option<FinPass>,
    /// Skins and morphs the mesh on the GPU when its rig plays and compute is there
    /// (`enable_gpu_deformation`); whether a pose was set, so `encode` runs it.
    deform: Option<DeformPass>,
    posed: bool,
    /// n, the layers the LOD asks for this frame (set by `update`, read by `encode`:
    /// ⌈n⌉ shells are drawn, with the LOD's pipelines where n < N).
    lod_layers: f32,
    target: TargetDesc,
    /// A CPU rasterizer: `ShadowReceivers::Auto` reads the map per vertex there.
    cpu_adapter: bool,
    /// Counts the shells' fragments (`count_shell_fragments`); off by default.
    fragments: Option<FragmentCounter>,
}

/// Where one frame is drawn: the colour view (multisampled when the target is), its resolve
/// target when multisampled, and a depth view of `DEPTH_FORMAT` with the same sample count.
pub struct FrameTarget<'a> {
    /// The colour attachment (multisampled with MSAA).
    pub color: &'a wgpu::TextureView,
    /// Where a multisampled colour resolves to; none without MSAA.
    pub resolve: Option<&'a wgpu::TextureView>,
    /// The depth attachment.
    pub depth: &'a wgpu::TextureView,
}

impl FurRenderer {
    /// Uploads the assets and builds the pipelines for `target`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        target: TargetDesc,
    ) -> FurRenderer {
        FurRenderer::with_shading(device, queue, assets, target, ShellShading::Full)
    }

    /// Like `new`, with the shells shaded as `shading` says (the benchmark's plain and floor variants).
    pub fn with_shading(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        target: TargetDesc,
        shading: ShellShading,
    ) -> FurRenderer {
        let resources = FurResources::new(device, queue, assets);
        let base = MeshPass::new(device, &resources, target, &BASE_PASS, None);
        let shells = MeshPass::new(device, &resources, target, &SHELL_PASS, Some(shading));
        let front_to_back = (target.sample_count == 1).then(|| FrontToBack::new(device, target));
        let strand_lines = StrandLinesPass::new(device, &resources, target);
        let shadow =
            crate::context::reads_depth_textures(device).then(|| ShadowPass::new(device, &resources));
        // A mesh too big for the fins' storage bindings draws none (`plan::check` refuses fins on).
        let fins = (FinPass::supported(device) && crate::plan::fins_fit(&device.limits(), assets))
            .then(|| FinPass::new(device, queue, &resources, assets, target));
        let lod_layers = 0.0;
        FurRenderer {
            resources,
            base,
            shells,
            front_to_back,
            strand_lines,
            shadow,
            fins,
            deform: None,
            posed: false,
            lod_layers,
            target,
            cpu_adapter: crate::context::is_cpu_rasterizer(device),
            fragments: None,
        }
    }

    /// Counts the fragments the shells draw from now on (`shell_fragments`).
    pub fn count_shell_fragments(&mut self, device: &wgpu::Device) {
        self.fragments = Some(FragmentCounter::new(device));
    }

    /// The fragments the shells of the last submitted frame drew (passed the depth test and were
    /// not discarded), once it has finished; None unless counting.
    pub fn shell_fragments(&self, device: &wgpu::Device) -> Option<u64> {
        self.fragments.as_ref()?.read(device)
    }

    /// The target it was built for.
    pub fn target(&self) -> TargetDesc {
        self.target
    }

    /// Writes the uniforms for this frame's configuration and camera, into a viewport
    /// `viewport_height` pixels tall (the LOD's measure). `model` places the mesh in the world
    /// (identity for a still object). Returns the layers the frame draws.
    pub fn update(
        &mut self,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        config: &Config,
        camera: &Camera,
        model: Mat4,
        viewport_height: u32,
    ) -> u32 {
        self.update_view(queue, assets, config, &camera.frame_view(viewport_height), model)
    }

    /// `update` from a host's own view (its matrices: the Bevy plugin's camera).
    pub fn update_view(
        &mut self,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        config: &Config,
        frame_view: &FrameView,
        model: Mat4,
    ) -> u32 {
        let lod_layers = lod_layers(assets, config, frame_view, model);
        let fur = FurUniforms { lod_layers, ..fur_uniforms(assets, config) };
        self.lod_layers = lod_layers;
        queue.write_buffer(&self.resources.fur_buffer, 0, bytemuck::bytes_of(&fur));
        let view = view_uniforms(frame_view, model, config);
        queue.write_buffer(&self.resources.view_buffer, 0, bytemuck::bytes_of(&view));
        self.update_light(queue, assets, config, (fur, view), model);
        if let Some(front_to_back) = &mut self.front_to_back {
            front_to_back.update(queue, assets, config.output.opaque_alpha);
        }
        pelage_core::drawing::lod::drawn(lod_layers)
    }

    /// The light's uniforms for the shadow pass: its view, its fur (spaced over
    /// `shadows.layers` layers) and the map's; or no shadow pass at all.
    fn update_light(
        &self,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        config: &Config,
        (fur, view): (FurUniforms, ViewUniforms),
        model: Mat4,
    ) {
        let (light, shadow) = shadow_uniforms(assets, config, model);
        queue.write_buffer(&self.resources.shadow.uniforms, 0, bytemuck::bytes_of(&shadow));
        let Some(layers) = shadow_layers(config, fur.layer_count) else {
            return;
        };
        // The shells fade by the camera's view, not the light's.
        let light_fur = FurUniforms { lod_layers: layers as f32, edge_fade: 0.0, ..fur };
        let light_view = ViewUniforms { view_proj: light.view_projection.to_cols_array_2d(), ..view };
        queue.write_buffer(&self.resources.light_fur_buffer, 0, bytemuck::bytes_of(&light_fur));
        queue.write_buffer(&self.resources.light_view_buffer, 0, bytemuck::bytes_of(&light_view));
    }

    /// Records one frame: clear, skin, every shell (back to front, or front to back through the
    /// accumulation passes first: `output.shell_order`), the fins, then the strands if shown;
    /// `timestamps` times the passes on the GPU, the first to the last.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        frame: &FrameTarget,
        config: &Config,
        timestamps: Option<wgpu::RenderPassTimestampWrites>,
    ) {
        self.encode_frame(encoder, frame, config, (timestamps, Canvas::Cleared));
    }

    /// Records the fur over the scene the target holds (a host's: the Bevy plugin's view after
    /// its transparent pass), testing and keeping its depth: the light's maps, every shell back
    /// to front, the fins and the strands if shown. No skin: the host draws the mesh with its own
    /// material. Front to back is never taken here, since its accumulation would not see the
    /// host's scene.
    pub fn encode_over(&self, encoder: &mut wgpu::CommandEncoder, frame: &FrameTarget, config: &Config) {
        self.encode_frame(encoder, frame, config, (None, Canvas::Scene));
    }

    fn encode_frame(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        frame: &FrameTarget,
        config: &Config,
        (timestamps, canvas): (Option<wgpu::RenderPassTimestampWrites>, Canvas),
    ) {
        if let Some(deform) = self.deform.as_ref().filter(|_| self.posed) {
            deform.encode(encoder);
        }
        let shadow_layers = self.shadow.as_ref().and(shadow_layers(config, config.fur.layers));
        if let (Some(shadow), Some(layers)) = (&self.shadow, shadow_layers) {
            shadow.encode(encoder, &self.resources, layers);
        }
        let lod_layers = self.lod_layers;
        let features = Features {
            shadows: shadow_layers.is_some(),
            vertex_shadows: config.shadows.receivers.per_vertex(self.cpu_adapter),
            sampled: config.lod.sub_samples() > 1,
            groomed: self.resources.groom.maps,
        };
        let layers = pelage_core::drawing::lod::drawn(lod_layers);
        let front_to_back = self.front_to_back_plan(config, layers).filter(|_| canvas == Canvas::Cleared);
        let counter = self.fragments.as_ref();
        if let Some(counter) = counter {
            counter.start();
        }
        let (first, last) = match front_to_back {
            Some(_) => split_timestamps(timestamps),
            None => (None, timestamps),
        };
        let accumulated = front_to_back.map(|(f, marks)| {
            let shells = ShellDraws { features, layers, marks, counter };
            (f, f.accumulate(encoder, &self.resources, (frame.color.texture().size(), &shells), first))
        });
        let [r, g, b] = config
            .shading
            .background
            .map(|c| f64::from(pelage_core::input::color_texture::srgb_to_linear(c)));
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("pelage fur"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: frame.color,
                depth_slice: None,
                resolve_target: frame.resolve,
                ops: wgpu::Operations {
                    load: canvas.load(wgpu::Color { r, g, b, a: 1.0 }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: frame.depth,
                depth_ops: Some(wgpu::Operations { load: canvas.load(1.0), store: canvas.depth_store() }),
                stencil_ops: None,
            }),
            timestamp_writes: last,
            occlusion_query_set: counter.map(FragmentCounter::query_set),
            multiview_mask: None,
        });
        if canvas == Canvas::Cleared {
            self.base.draw(&mut pass, &self.resources, features);
        }
        match &accumulated {
            Some((front_to_back, a)) => front_to_back.composite(&mut pass, &self.resources, a),
            None => counted(counter, &mut pass, |pass| {
                let groups = self.resources.main_groups();
                self.shells.draw_range(pass, &self.resources, (&groups, features), 0..layers)
            }),
        }
        if let Some(fins) = self.fins.as_ref().filter(|_| config.fins.enabled) {
            fins.draw(&mut pass, &self.resources, (config.fins.segments.max(1), features));
        }
        if config.output.show_strands {
            self.strand_lines.draw(&mut pass, &self.resources);
        }
        drop(pass);
        if let Some(counter) = counter {
            counter.resolve(encoder);
        }
    }

    /// Whether `encode` draws the shells front to back with this configuration (after `update`).
    pub fn draws_front_to_back(&self, config: &Config) -> bool {
        self.front_to_back_plan(config, self.drawn_layers()).is_some()
    }

    /// The share of the shells' fragments front to back is predicted to skip with this
    /// configuration (`OpacityProfile`); None before `update`, or with more than one sample.
    pub fn predicted_saving(&self, config: &Config) -> Option<f64> {
        self.front_to_back.as_ref()?.plan(self.drawn_layers(), &config.output).1
    }

    /// The front-to-back pass and where it marks the opaque pixels, `drawn` layers drawn, where
    /// this configuration draws front to back (`ShellOrder::front_to_back`).
    fn front_to_back_plan(&self, config: &Config, drawn: u32) -> Option<(&FrontToBack, Vec<u32>)> {
        let front_to_back = self.front_to_back.as_ref()?;
        let (marks, saving) = front_to_back.plan(drawn, &config.output);
        let order = config.output.shell_order;
        order.front_to_back(self.target.sample_count, saving.unwrap_or(0.0)).then_some((front_to_back, marks))
    }

    /// The shells this frame draws: ⌈n⌉ of the LOD's n.
    fn drawn_layers(&self) -> u32 {
        pelage_core::drawing::lod::drawn(self.lod_layers)
    }
}

/// What a frame is drawn on: a target `encode` clears and draws the skin into, or a host's scene
/// (`encode_over`), loaded and kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Canvas {
    Cleared,
    Scene,
}

impl Canvas {
    fn load<V>(self, clear: V) -> wgpu::LoadOp<V> {
        match self {
            Canvas::Cleared => wgpu::LoadOp::Clear(clear),
            Canvas::Scene => wgpu::LoadOp::Load,
        }
    }

    /// Pelage's own depth is needed by no later pass; a host's scene may be.
    fn depth_store(self) -> wgpu::StoreOp {
        match self {
            Canvas::Cleared => wgpu::StoreOp::Discard,
            Canvas::Scene => wgpu::StoreOp::Store,
        }
    }
}

/// The timestamps of the first pass' start and of the last pass' end, apart.
fn split_timestamps<'a>(
    t: Option<wgpu::RenderPassTimestampWrites<'a>>,
) -> (Option<wgpu::RenderPassTimestampWrites<'a>>, Option<wgpu::RenderPassTimestampWrites<'a>>) {
    let Some(t) = t else { return (None, None) };
    let first = wgpu::RenderPassTimestampWrites { end_of_pass_write_index: None, ..t.clone() };
    (Some(first), Some(wgpu::RenderPassTimestampWrites { beginning_of_pass_write_index: None, ..t }))
}
