//! The fur: all layers in one instanced draw (instance n = layer n, so innermost first), depth test
//! on, depth writes off, alpha blending. Both faces are drawn: a shell seen edge-on at the
//! silhouette is what makes the fur reach past the skin's outline.

use super::{create_pipeline, PipelineDesc, TargetDesc};
use crate::resources::FurResources;

pub struct ShellPass {
    pipeline: wgpu::RenderPipeline,
}

impl ShellPass {
    pub fn new(device: &wgpu::Device, resources: &FurResources, target: TargetDesc) -> ShellPass {
        let pipeline = create_pipeline(
            device,
            &resources.bind_group_layout,
            target,
            PipelineDesc {
                label: "pelage shells",
                wgsl: include_str!("shells.wgsl"),
                entry: ("vs_shell", "fs_shell"),
                cull_mode: None,
                depth_write: false,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            },
        );
        ShellPass { pipeline }
    }

    pub fn draw<'a>(&'a self, pass: &mut wgpu::RenderPass<'a>, resources: &'a FurResources) {
        pass.set_pipeline(&self.pipeline);
        resources.bind(pass);
        pass.draw_indexed(0..resources.index_count, 0, 0..resources.layer_count);
    }
}
