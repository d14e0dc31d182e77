//! The render passes. Each owns its pipeline; all share `FurResources`' bind group.

mod base;
mod deform;
mod shells;
mod strands;

pub use base::BASE_PASS;
pub use deform::{DeformPass, DEFORM_WGSL};
pub use shells::SHELL_PASS;
pub use strands::{StrandLinesPass, STRANDS_SHOWN, STRAND_LINES_PASS};

use crate::resources::FurResources;
use crate::uniforms::{
    groom_vertex_layout, mesh_vertex_layout, strand_vertex_layout, wgsl_constants, ShellShading,
};

/// Every pass' own WGSL, by name (the shader-interface test parses each).
pub const PASS_SHADERS: [(&str, &str); 3] =
    [("base", BASE_PASS.wgsl), ("shells", SHELL_PASS.wgsl), ("strands", STRAND_LINES_PASS.wgsl)];

/// A pass' full shader: the constants from `uniforms`, `common.wgsl`, then the pass itself.
pub fn shader_source(pass_wgsl: &str) -> String {
    format!("{}\n{}\n{}", wgsl_constants(), include_str!("common.wgsl"), pass_wgsl)
}

/// What a pipeline needs to know about the target it draws into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TargetDesc {
    pub format: wgpu::TextureFormat,
    pub sample_count: u32,
}

/// How many instances a pass draws of the mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Instances {
    One,
    /// One per layer: instance n is layer n.
    PerLayer,
}

/// What differs between the passes: shader, primitives, culling, depth writes, blending, instances.
pub struct PipelineDesc {
    pub label: &'static str,
    pub topology: wgpu::PrimitiveTopology,
    pub wgsl: &'static str,
    pub entry: (&'static str, &'static str),
    pub cull_mode: Option<wgpu::Face>,
    pub depth_write: bool,
    pub blend: Option<wgpu::BlendState>,
    pub instances: Instances,
}

/// A pass over the fur mesh: its pipeline, drawn with the shared resources.
pub struct MeshPass {
    pipeline: wgpu::RenderPipeline,
    instances: Instances,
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
        let buffers = [Some(mesh_vertex_layout()), Some(strand_vertex_layout()), Some(groom_vertex_layout())];
        let pipeline = create_pipeline(device, &resources.bind_group_layout, target, desc, &buffers, shading);
        MeshPass { pipeline, instances: desc.instances }
    }

    pub fn draw<'a>(&'a self, pass: &mut wgpu::RenderPass<'a>, resources: &'a FurResources) {
        let instances = match self.instances {
            Instances::One => 1,
            Instances::PerLayer => resources.layer_count,
        };
        self.draw_instances(pass, resources, instances);
    }

    /// Draws `instances` of the mesh (the shells: the layers the LOD keeps).
    pub fn draw_instances<'a>(
        &'a self,
        pass: &mut wgpu::RenderPass<'a>,
        resources: &'a FurResources,
        instances: u32,
    ) {
        pass.set_pipeline(&self.pipeline);
        resources.bind(pass);
        pass.draw_indexed(0..resources.index_count, 0, 0..instances);
    }
}

fn create_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    target: TargetDesc,
    desc: &PipelineDesc,
    buffers: &[Option<wgpu::VertexBufferLayout>],
    shading: Option<ShellShading>,
) -> wgpu::RenderPipeline {
    let constants: Vec<(&str, f64)> =
        shading.map(|m| ("SHADING_MODE", m as u32 as f64)).into_iter().collect();
    let options = || wgpu::PipelineCompilationOptions { constants: &constants, ..Default::default() };
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(desc.label),
        source: wgpu::ShaderSource::Wgsl(shader_source(desc.wgsl).into()),
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(desc.label),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(desc.label),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some(desc.entry.0),
            compilation_options: options(),
            buffers,
        },
        primitive: wgpu::PrimitiveState {
            topology: desc.topology,
            cull_mode: desc.cull_mode,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: crate::DEPTH_FORMAT,
            depth_write_enabled: Some(desc.depth_write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState { count: target.sample_count, ..Default::default() },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some(desc.entry.1),
            compilation_options: options(),
            targets: &[Some(wgpu::ColorTargetState {
                format: target.format,
                blend: desc.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
