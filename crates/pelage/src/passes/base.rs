//! The skin: the base mesh once, opaque, back faces culled, depth writes on.

use super::{create_pipeline, PipelineDesc, TargetDesc};
use crate::resources::FurResources;

pub struct BasePass {
    pipeline: wgpu::RenderPipeline,
}

impl BasePass {
    pub fn new(device: &wgpu::Device, resources: &FurResources, target: TargetDesc) -> BasePass {
        let pipeline = create_pipeline(
            device,
            &resources.bind_group_layout,
            target,
            PipelineDesc {
                label: "pelage base",
                wgsl: include_str!("base.wgsl"),
                entry: ("vs_base", "fs_base"),
                cull_mode: Some(wgpu::Face::Back),
                depth_write: true,
                blend: None,
            },
        );
        BasePass { pipeline }
    }

    pub fn draw<'a>(&'a self, pass: &mut wgpu::RenderPass<'a>, resources: &'a FurResources) {
        pass.set_pipeline(&self.pipeline);
        resources.bind(pass);
        pass.draw_indexed(0..resources.index_count, 0, 0..1);
    }
}
