//! The render passes. Each owns its pipeline; all share `FurResources`' bind group.

mod base;
mod shells;

pub use base::BasePass;
pub use shells::ShellPass;

use crate::uniforms::{mesh_vertex_layout, shader_source, strand_vertex_layout};

/// What a pipeline needs to know about the target it draws into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TargetDesc {
    pub format: wgpu::TextureFormat,
    pub sample_count: u32,
}

/// The settings that differ between the base and shell pipelines.
struct PipelineDesc<'a> {
    label: &'a str,
    wgsl: &'a str,
    entry: (&'a str, &'a str),
    cull_mode: Option<wgpu::Face>,
    depth_write: bool,
    blend: Option<wgpu::BlendState>,
}

fn create_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    target: TargetDesc,
    desc: PipelineDesc,
) -> wgpu::RenderPipeline {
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
            compilation_options: Default::default(),
            buffers: &[Some(mesh_vertex_layout()), Some(strand_vertex_layout())],
        },
        primitive: wgpu::PrimitiveState { cull_mode: desc.cull_mode, ..Default::default() },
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
            compilation_options: Default::default(),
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
