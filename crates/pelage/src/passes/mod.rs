//! The render passes. Each owns its pipeline; all share `FurResources`' bind group.

mod base;
mod deform;
mod fins;
mod front_to_back;
mod picture_copy;
mod shadow;
mod shells;
mod strands;

pub use base::BASE_PASS;
pub(crate) use deform::DeformPass;
pub use deform::DEFORM_WGSL;
pub(crate) use fins::FinPass;
pub use fins::FIN_PASS;
pub(crate) use front_to_back::{FrontToBack, ShellDraws};
pub use front_to_back::{ACCUMULATION_FORMAT, FRONT_TO_BACK_WGSL};
pub(crate) use picture_copy::PictureCopy;
pub use picture_copy::{cleared_colour_pass, PICTURE_COPY_WGSL};
pub(crate) use shadow::ShadowPass;
pub use shadow::SHADOW_WGSL;
pub use shells::{SHELL_FRONT_TO_BACK_PASS, SHELL_PASS};
pub(crate) use strands::StrandLinesPass;
pub use strands::{STRANDS_SHOWN, STRAND_LINES_PASS};

use std::sync::OnceLock;

use crate::resources::FurResources;
use crate::vertex_layouts::{groom_vertex_layout, mesh_vertex_layout, strand_vertex_layout};
use pelage_core::shader_interface::ShellShading;

/// Every pass' own WGSL, by name (the shader-interface test parses each).
pub const PASS_SHADERS: [(&str, &str); 6] = [
    ("base", BASE_PASS.wgsl),
    ("shells", SHELL_PASS.wgsl),
    ("strands", STRAND_LINES_PASS.wgsl),
    ("shadow", SHADOW_WGSL),
    ("fins", FIN_PASS.wgsl),
    ("front_to_back", FRONT_TO_BACK_WGSL),
];

/// A pass' full shader: the constants from `uniforms`, `common.wgsl` and `shadow_sample.wgsl`
/// (how a fragment reads the light's opacity map), then the pass itself.
pub fn shader_source(pass_wgsl: &str) -> String {
    source_with_light(pass_wgsl, include_str!("shadow_sample.wgsl"))
}

/// `shader_source` without the light's opacity map: fully lit, nothing bound at group 1 (what
/// `pelage export-shaders` writes for other engines).
pub fn unshadowed_source(pass_wgsl: &str) -> String {
    source_with_light(pass_wgsl, include_str!("unshadowed.wgsl"))
}

fn source_with_light(pass_wgsl: &str, light: &str) -> String {
    pelage_core::shader_interface::assemble_shader(include_str!("common.wgsl"), light, pass_wgsl)
}

/// What a pipeline needs to know about the target it draws into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TargetDesc {
    /// The colour target's format.
    pub format: wgpu::TextureFormat,
    /// Samples per pixel (1, or 4 with MSAA).
    pub sample_count: u32,
    /// The depth buffer holds 1 nearest and 0 farthest (Bevy's reversed Z) rather than wgpu's
    /// 0 nearest: the passes' depth test turns round with it.
    pub reversed_z: bool,
}

impl TargetDesc {
    /// A target of `format` with `sample_count` samples per pixel and wgpu's depth convention.
    pub fn new(format: wgpu::TextureFormat, sample_count: u32) -> TargetDesc {
        TargetDesc { format, sample_count, reversed_z: false }
    }
}

/// The attachments a pipeline draws into: a colour target (none for a depth-only pass), a depth
/// buffer of `DEPTH_FORMAT` or none (reversed Z or not), and the samples per pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Attachments {
    /// The colour target's format, none for a depth-only pass.
    pub color: Option<wgpu::TextureFormat>,
    /// A `DEPTH_FORMAT` depth buffer is attached.
    pub depth: bool,
    /// It holds reversed Z (`TargetDesc::reversed_z`).
    pub reversed_z: bool,
    /// Samples per pixel.
    pub sample_count: u32,
}

impl Attachments {
    /// A pass of Pelage's own (the light's maps, the front-to-back accumulation).
    pub fn own(color: Option<wgpu::TextureFormat>, depth: bool) -> Attachments {
        Attachments { color, depth, reversed_z: false, sample_count: 1 }
    }

    fn depth_compare(self) -> wgpu::CompareFunction {
        if self.reversed_z {
            wgpu::CompareFunction::GreaterEqual
        } else {
            wgpu::CompareFunction::LessEqual
        }
    }
}

impl From<TargetDesc> for Attachments {
    fn from(target: TargetDesc) -> Attachments {
        let TargetDesc { format, sample_count, reversed_z } = target;
        Attachments { color: Some(format), depth: true, reversed_z, sample_count }
    }
}

/// The costly paths a pipeline is built with, as pipeline-overridable constants (`SHADOWED`,
/// `SHADOW_VERTEX`, `SAMPLED`): a feature switched off costs nothing then. Measured on lavapipe,
/// which runs both sides of a uniform branch: with the shadow taps behind a uniform alone the
/// paper's frame took 2.8× as long (1655 against 592 ms, the torus, 16 layers, 800×600).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Features {
    /// Fragments read the light's opacity map.
    pub shadows: bool,
    /// With `shadows`: the shells read it per vertex instead (`ShadowReceivers`); passes that
    /// have no such variant read it per fragment.
    pub vertex_shadows: bool,
    /// The shells' fragments sample their slab of the fur (`lod.sub_samples` above 1).
    pub sampled: bool,
    /// The fur's fragments read the groom's length, density and clumpiness maps (where it has
    /// them): without, the tap of its 1 × 1 stand-in cost 5 % of a 64-layer frame on lavapipe.
    pub groomed: bool,
}

impl Features {
    /// Nothing costly: the paper's shells.
    pub const NONE: Features =
        Features { shadows: false, vertex_shadows: false, sampled: false, groomed: false };
    /// The light's opacity map, read per fragment.
    pub const SHADOWS: Features = Features { shadows: true, ..Features::NONE };
    /// The light's opacity map, read per vertex by the shells.
    pub const VERTEX_SHADOWS: Features = Features { vertex_shadows: true, ..Features::SHADOWS };
    /// Each shell fragment samples its slab of the fur.
    pub const SAMPLED: Features = Features { sampled: true, ..Features::NONE };
    /// `SAMPLED` and `SHADOWS`.
    pub const SAMPLED_SHADOWS: Features = Features { sampled: true, ..Features::SHADOWS };
    /// `SAMPLED` and `VERTEX_SHADOWS`.
    pub const SAMPLED_VERTEX_SHADOWS: Features = Features { sampled: true, ..Features::VERTEX_SHADOWS };

    /// These features with the groom's maps read.
    pub const fn groomed(self) -> Features {
        Features { groomed: true, ..self }
    }

    /// Every feature either has.
    fn union(self, other: Features) -> Features {
        Features {
            shadows: self.shadows || other.shadows,
            vertex_shadows: self.vertex_shadows || other.vertex_shadows,
            sampled: self.sampled || other.sampled,
            groomed: self.groomed || other.groomed,
        }
    }

    /// These features, less those not `offered` (per-vertex shadows only with shadows).
    fn within(self, offered: Features) -> Features {
        Features {
            shadows: self.shadows && offered.shadows,
            vertex_shadows: self.vertex_shadows && self.shadows && offered.vertex_shadows,
            sampled: self.sampled && offered.sampled,
            groomed: self.groomed && offered.groomed,
        }
    }

    fn constants(self) -> [(&'static str, f64); 4] {
        let flag = |on: bool| f64::from(u8::from(on));
        [
            ("SHADOWED", flag(self.shadows)),
            ("SHADOW_VERTEX", flag(self.shadows && self.vertex_shadows)),
            ("SAMPLED", flag(self.sampled)),
            ("GROOMED", flag(self.groomed)),
        ]
    }
}

/// What differs between the passes: shader, primitives, culling, depth writes, blending.
#[derive(Debug, Clone, Copy)]
pub struct PipelineDesc {
    /// The pipeline's name in wgpu's messages and captures.
    pub label: &'static str,
    /// Triangles, or lines for the strands.
    pub topology: wgpu::PrimitiveTopology,
    /// The pass' own WGSL (`shader_source` adds the shared part).
    pub wgsl: &'static str,
    /// Vertex and fragment entry points; no fragment entry ("") writes depth alone.
    pub entry: (&'static str, &'static str),
    /// The faces culled: the skin's back faces, none for the shells.
    pub cull_mode: Option<wgpu::Face>,
    /// It writes depth (the skin) or only tests it (the fur).
    pub depth_write: bool,
    /// How it blends into the target; none replaces.
    pub blend: Option<wgpu::BlendState>,
    /// Front to back (`pelage_core::drawing::shell_order`): instance 0 is the outermost layer
    /// (`FRONT_TO_BACK` in `shells.wgsl`) and the triangles are drawn last first, so the under
    /// operator meets exactly the reverse of the reference's fragments.
    pub reversed: bool,
    /// The variants built (`Features`); a draw takes the one that matches.
    pub variants: &'static [Features],
}

/// A pass over the fur mesh: its pipelines (one per variant), drawn with the shared resources.
pub(crate) struct MeshPass {
    pipelines: Variants,
    reversed: bool,
}

/// A pass' pipelines, one per variant it declares (`PipelineDesc::variants`), each made on its
/// first draw: a renderer uses few of them, and made up front they were most of `pelage
/// render`'s GPU setup on lavapipe (150 ms; 45 ms made lazily). A pipeline that fails to build is
/// reported through the device's uncaptured errors, which a frame returns (`GpuContext::take_error`).
pub(crate) struct Variants {
    recipe: Recipe,
    pipelines: Vec<(Features, OnceLock<wgpu::RenderPipeline>)>,
    /// Every feature some variant has.
    offered: Features,
}

/// What a pass' pipelines are made from.
struct Recipe {
    device: wgpu::Device,
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    target: Attachments,
    desc: PipelineDesc,
    buffers: Vec<Option<wgpu::VertexBufferLayout<'static>>>,
    shading: Option<ShellShading>,
}

impl Variants {
    /// The pipeline for `features`, less those the pass has no variant for (the skin has no
    /// per-vertex shadows, the light's passes no shadows at all).
    pub fn get(&self, features: Features) -> &wgpu::RenderPipeline {
        let wanted = features.within(self.offered);
        let (variant, pipeline) =
            self.pipelines.iter().find(|(v, _)| *v == wanted).unwrap_or(&self.pipelines[0]);
        pipeline.get_or_init(|| create_pipeline(&self.recipe, *variant))
    }
}

impl MeshPass {
    /// `shading` sets the shell shader's `SHADING_MODE` override (None for shaders without it).
    pub fn new(
        device: &wgpu::Device,
        resources: &FurResources,
        target: TargetDesc,
        desc: &PipelineDesc,
        shading: Option<ShellShading>,
    ) -> MeshPass {
        let groups = [&resources.bind_group_layout, &resources.shadow.sample_layout];
        MeshPass::with_groups(device, &groups, target.into(), desc, shading)
    }

    /// A pass over the mesh drawing into `attachments` with these bind group layouts (the light's
    /// passes bind other maps at group 1, or none).
    pub fn with_groups(
        device: &wgpu::Device,
        groups: &[&wgpu::BindGroupLayout],
        attachments: Attachments,
        desc: &PipelineDesc,
        shading: Option<ShellShading>,
    ) -> MeshPass {
        let buffers = [Some(mesh_vertex_layout()), Some(strand_vertex_layout()), Some(groom_vertex_layout())];
        let pipelines = create_pipelines(device, groups, attachments, desc, &buffers, shading);
        MeshPass { pipelines, reversed: desc.reversed }
    }

    /// Draws the mesh once (the skin) with the main view's bind groups.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, resources: &FurResources, features: Features) {
        self.draw_range(pass, resources, (&resources.main_groups(), features), 0..1);
    }

    /// Draws these instances of the mesh (the shells: the layers the LOD keeps) with these bind
    /// groups, group 0 first (the light's passes bind the light's).
    pub fn draw_range(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        resources: &FurResources,
        (groups, features): (&[&wgpu::BindGroup], Features),
        instances: std::ops::Range<u32>,
    ) {
        pass.set_pipeline(self.pipelines.get(features));
        for (i, group) in groups.iter().enumerate() {
            pass.set_bind_group(i as u32, *group, &[]);
        }
        resources.bind_buffers(pass, self.reversed);
        pass.draw_indexed(0..resources.index_count, 0, instances);
    }
}

/// Every variant of `desc` (`PipelineDesc::variants`): one shader module and one layout, one
/// pipeline per set of pipeline-overridable constants, each made when first drawn with.
fn create_pipelines(
    device: &wgpu::Device,
    groups: &[&wgpu::BindGroupLayout],
    target: Attachments,
    desc: &PipelineDesc,
    buffers: &[Option<wgpu::VertexBufferLayout<'static>>],
    shading: Option<ShellShading>,
) -> Variants {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(desc.label),
        source: wgpu::ShaderSource::Wgsl(
            if crate::context::reads_depth_textures(device) {
                shader_source(desc.wgsl)
            } else {
                unshadowed_source(desc.wgsl)
            }
            .into(),
        ),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(desc.label),
        bind_group_layouts: &groups.iter().map(|&g| Some(g)).collect::<Vec<_>>(),
        immediate_size: 0,
    });
    let offered = desc.variants.iter().fold(Features::NONE, |a, &v| a.union(v));
    let recipe = Recipe {
        device: device.clone(),
        module,
        layout,
        target,
        desc: *desc,
        buffers: buffers.to_vec(),
        shading,
    };
    Variants { recipe, pipelines: desc.variants.iter().map(|&v| (v, OnceLock::new())).collect(), offered }
}

/// The pipeline-overridable constants of one variant of `desc`: the shells' shading mode (where
/// the pass has one), the features, and front to back. `pelage export-shaders` resolves the same.
pub fn pipeline_constants(
    desc: &PipelineDesc,
    shading: Option<ShellShading>,
    features: Features,
) -> Vec<(&'static str, f64)> {
    let mut constants: Vec<(&str, f64)> =
        shading.map(|m| ("SHADING_MODE", m as u32 as f64)).into_iter().collect();
    constants.extend(features.constants());
    if desc.reversed {
        constants.push(("FRONT_TO_BACK", 1.0));
    }
    constants
}

fn create_pipeline(recipe: &Recipe, features: Features) -> wgpu::RenderPipeline {
    let Recipe { device, module, layout, target, desc, buffers, shading } = recipe;
    let constants = pipeline_constants(desc, *shading, features);
    let options = || wgpu::PipelineCompilationOptions { constants: &constants, ..Default::default() };
    // A pass without a fragment entry writes depth alone; one without colour may still discard.
    let color_targets: Vec<_> = target
        .color
        .map(|format| wgpu::ColorTargetState {
            format,
            blend: desc.blend,
            write_mask: wgpu::ColorWrites::ALL,
        })
        .into_iter()
        .map(Some)
        .collect();
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(desc.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(desc.entry.0),
            compilation_options: options(),
            buffers,
        },
        primitive: wgpu::PrimitiveState {
            topology: desc.topology,
            cull_mode: desc.cull_mode,
            ..Default::default()
        },
        depth_stencil: target.depth.then_some(wgpu::DepthStencilState {
            format: crate::formats::DEPTH_FORMAT,
            depth_write_enabled: Some(desc.depth_write),
            depth_compare: Some(target.depth_compare()),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState { count: target.sample_count, ..Default::default() },
        fragment: (!desc.entry.1.is_empty()).then(|| wgpu::FragmentState {
            module,
            entry_point: Some(desc.entry.1),
            compilation_options: options(),
            targets: &color_targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}
