//! Front to back with early rejection (`pelage_core::drawing::shell_order`). Before the main
//! pass: the skin's depth alone, then the shells outermost first under what is there into a
//! premultiplied half-float accumulation target, in batches; between two batches (where the fur's
//! opacity profile says it pays) a full-screen pass writes depth 0 where the accumulated coverage
//! has passed `output.opaque_alpha`, so the layers still to come fail the depth test there
//! before they are shaded. The main pass then draws the skin as before and composites the
//! accumulated fur over it (`composite`).

use std::sync::{Mutex, OnceLock};

use pelage_core::drawing::shell_order::{batches, mark_candidates, OpacityProfile};

use super::{
    create_pipelines, Attachments, Features, MeshPass, PipelineDesc, TargetDesc, Variants, BASE_PASS,
    SHELL_FRONT_TO_BACK_PASS,
};
use crate::fragment_count::{counted, FragmentCounter};
use crate::resources::FurResources;
use pelage_core::shader_interface::{
    FrontToBackUniforms, FRONT_TO_BACK_BINDING_ACCUMULATED, FRONT_TO_BACK_BINDING_UNIFORMS,
};

/// The fur accumulated front to back: premultiplied, half floats (the under operator adds up many
/// small terms; 8 bits would drop the ones under 1/510).
pub const ACCUMULATION_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// The front-to-back passes' shader: the accumulation under the operator and its composite.
pub const FRONT_TO_BACK_WGSL: &str = include_str!("front_to_back.wgsl");

/// The skin's depth, for the shells' depth test.
const SKIN_DEPTH_PASS: PipelineDesc = PipelineDesc {
    label: "pelage skin depth",
    entry: ("vs_base", ""),
    variants: &[Features::NONE],
    ..BASE_PASS
};

const fn full_screen(label: &'static str, fragment: &'static str, depth_write: bool) -> PipelineDesc {
    PipelineDesc {
        label,
        topology: wgpu::PrimitiveTopology::TriangleList,
        wgsl: FRONT_TO_BACK_WGSL,
        entry: ("vs_full_screen", fragment),
        cull_mode: None,
        depth_write,
        blend: if depth_write { None } else { Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING) },
        reversed: false,
        variants: &[Features::NONE],
    }
}

/// The shells a frame draws front to back: with which features, how many, after how many of
/// them the opaque pixels are marked (`OpacityProfile::marks`), and what counts their fragments.
pub(crate) struct ShellDraws<'a> {
    pub features: Features,
    pub layers: u32,
    pub marks: Vec<u32>,
    pub counter: Option<&'a FragmentCounter>,
}

/// What the passes draw into, made for the target's size on first use.
#[derive(Clone)]
pub(crate) struct Accumulation {
    size: wgpu::Extent3d,
    color: wgpu::TextureView,
    depth: wgpu::TextureView,
    /// The colour as the mark and composite passes read it (group 2).
    group: wgpu::BindGroup,
}

/// The passes' pipelines, made on the first frame drawn front to back: on lavapipe they took
/// ~0.2 s of `pelage render`'s GPU setup (612 ms made up front, one run; 374–389 ms made
/// lazily, three runs), which a renderer that only draws back to front never pays.
struct Pipelines {
    skin_depth: MeshPass,
    shells: MeshPass,
    mark: Variants,
    composite: Variants,
}

impl Pipelines {
    fn new(
        device: &wgpu::Device,
        resources: &FurResources,
        layout: &wgpu::BindGroupLayout,
        target: TargetDesc,
    ) -> Pipelines {
        let main = [&resources.bind_group_layout, &resources.shadow.sample_layout];
        let with_accumulation = [main[0], main[1], layout];
        let depth_only = Attachments::own(None, true);
        let accumulate = Attachments::own(Some(ACCUMULATION_FORMAT), true);
        let full = |attachments, desc: &PipelineDesc| {
            create_pipelines(device, &with_accumulation, attachments, desc, &[], None)
        };
        let shading = Some(pelage_core::shader_interface::ShellShading::Full);
        Pipelines {
            skin_depth: MeshPass::with_groups(device, &main, depth_only, &SKIN_DEPTH_PASS, None),
            shells: MeshPass::with_groups(device, &main, accumulate, &SHELL_FRONT_TO_BACK_PASS, shading),
            mark: full(depth_only, &full_screen("pelage mark opaque", "fs_mark_opaque", true)),
            composite: full(target.into(), &full_screen("pelage composite", "fs_composite", false)),
        }
    }
}

pub(crate) struct FrontToBack {
    device: wgpu::Device,
    target: TargetDesc,
    pipelines: OnceLock<Pipelines>,
    layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    accumulation: Mutex<Option<Accumulation>>,
    /// When this fur turns opaque front to back, at the last `output.opaque_alpha` (`update`):
    /// where the marks go, and what `shell_order = "auto"` decides by.
    opacity: Option<OpacityProfile>,
}

impl FrontToBack {
    /// The passes (their pipelines made on first use); `target` is the main pass' (the composite
    /// draws into it), one sample per pixel.
    pub fn new(device: &wgpu::Device, target: TargetDesc) -> FrontToBack {
        use wgpu::ShaderStages as S;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("pelage front to back"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: FRONT_TO_BACK_BINDING_ACCUMULATED,
                    visibility: S::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: FRONT_TO_BACK_BINDING_UNIFORMS,
                    visibility: S::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        FrontToBack {
            device: device.clone(),
            target,
            pipelines: Default::default(),
            uniforms: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("pelage front to back"),
                size: std::mem::size_of::<FrontToBackUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            layout,
            accumulation: Mutex::new(None),
            opacity: None,
        }
    }

    /// This frame's threshold (`output.opaque_alpha`), and the fur's opacity profile at it (made
    /// again only when the threshold moves: the renderer's geometry texture stays).
    pub fn update(&mut self, queue: &wgpu::Queue, assets: &pelage_core::FurAssets, opaque_alpha: f32) {
        let uniforms = FrontToBackUniforms { opaque_alpha, ..Default::default() };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
        if self.opacity.as_ref().is_none_or(|o| o.opaque_alpha != opaque_alpha) {
            self.opacity = Some(OpacityProfile::of(&assets.geometry_texture, opaque_alpha));
        }
    }

    /// Where the opaque pixels are marked, `drawn` layers drawn (after how many of them), and
    /// the share of the fragments front to back is predicted to skip so: where the profile says
    /// marks pay, or after every `layers_per_batch` without a profile for this threshold.
    pub fn plan(
        &self,
        drawn: u32,
        output: &pelage_core::settings::config::OutputConfig,
    ) -> (Vec<u32>, Option<f64>) {
        match self.opacity.as_ref().filter(|o| o.opaque_alpha == output.opaque_alpha) {
            Some(profile) => {
                let marks = profile.marks(drawn, output.layers_per_batch);
                let saving = profile.saving(drawn, &marks);
                (marks, Some(saving))
            }
            None => (mark_candidates(drawn, output.layers_per_batch).collect(), None),
        }
    }

    fn pipelines(&self, resources: &FurResources) -> &Pipelines {
        self.pipelines.get_or_init(|| Pipelines::new(&self.device, resources, &self.layout, self.target))
    }

    /// The targets for a frame of `size`, kept while the size stays.
    fn accumulation(&self, size: wgpu::Extent3d) -> Accumulation {
        let mut kept = self.accumulation.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(a) = kept.as_ref().filter(|a| a.size == size) {
            return a.clone();
        }
        let texture = |label, format, usage| {
            self.device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | usage,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        let color =
            texture("pelage accumulated fur", ACCUMULATION_FORMAT, wgpu::TextureUsages::TEXTURE_BINDING);
        let group = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage front to back"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: FRONT_TO_BACK_BINDING_ACCUMULATED,
                    resource: wgpu::BindingResource::TextureView(&color),
                },
                wgpu::BindGroupEntry {
                    binding: FRONT_TO_BACK_BINDING_UNIFORMS,
                    resource: self.uniforms.as_entire_binding(),
                },
            ],
        });
        let depth =
            texture("pelage front to back depth", crate::formats::DEPTH_FORMAT, wgpu::TextureUsages::empty());
        *kept = Some(Accumulation { size, color, depth, group });
        kept.clone().expect("just made")
    }

    /// Records the skin's depth and the shells, in batches with the opaque pixels marked
    /// between, for a target of `size`; `timestamps` opens the first pass. Returns what
    /// `composite` draws.
    pub fn accumulate(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        resources: &FurResources,
        (size, shells): (wgpu::Extent3d, &ShellDraws),
        timestamps: Option<wgpu::RenderPassTimestampWrites>,
    ) -> Accumulation {
        let (a, p) = (self.accumulation(size), self.pipelines(resources));
        let depth = |load| wgpu::RenderPassDepthStencilAttachment {
            view: &a.depth,
            depth_ops: Some(wgpu::Operations { load, store: wgpu::StoreOp::Store }),
            stencil_ops: None,
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("pelage skin depth"),
            depth_stencil_attachment: Some(depth(wgpu::LoadOp::Clear(1.0))),
            timestamp_writes: timestamps,
            ..Default::default()
        });
        p.skin_depth.draw_range(&mut pass, resources, (&resources.main_groups(), Features::NONE), 0..1);
        drop(pass);
        let groups = resources.main_groups();
        for (i, batch) in batches(shells.layers, &shells.marks).enumerate() {
            if i > 0 {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("pelage mark opaque"),
                    depth_stencil_attachment: Some(depth(wgpu::LoadOp::Load)),
                    ..Default::default()
                });
                draw_full_screen(&mut pass, resources, (&p.mark, &a));
            }
            let load =
                if i == 0 { wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT) } else { wgpu::LoadOp::Load };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("pelage shells front to back"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &a.color,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load, store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(depth(wgpu::LoadOp::Load)),
                occlusion_query_set: shells.counter.map(FragmentCounter::query_set),
                ..Default::default()
            });
            counted(shells.counter, &mut pass, |pass| {
                p.shells.draw_range(pass, resources, (&groups, shells.features), batch)
            });
        }
        a
    }

    /// Draws the accumulated fur over what the main pass holds (the skin and the background).
    pub fn composite(&self, pass: &mut wgpu::RenderPass<'_>, resources: &FurResources, a: &Accumulation) {
        draw_full_screen(pass, resources, (&self.pipelines(resources).composite, a));
    }
}

fn draw_full_screen(
    pass: &mut wgpu::RenderPass<'_>,
    resources: &FurResources,
    (pipelines, a): (&Variants, &Accumulation),
) {
    pass.set_pipeline(pipelines.get(Features::NONE));
    for (i, group) in resources.main_groups().into_iter().enumerate() {
        pass.set_bind_group(i as u32, group, &[]);
    }
    pass.set_bind_group(2, &a.group, &[]);
    pass.draw(0..3, 0..1);
}
