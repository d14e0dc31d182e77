//! The fur: all layers in one instanced draw (instance n = layer n, so innermost first), depth test
//! on, depth writes off, alpha blending. Back faces are culled, decided by measurement: on the
//! default torus (32 layers, 800×600, one sample, lavapipe) culling cut the frame from 510 to
//! 330 ms while fur coverage fell by 3% (front-facing shells still reach past the silhouette).

use super::{Features, Instances, PipelineDesc};

pub const SHELL_PASS: PipelineDesc = PipelineDesc {
    label: "pelage shells",
    topology: wgpu::PrimitiveTopology::TriangleList,
    wgsl: include_str!("shells.wgsl"),
    entry: ("vs_shell", "fs_shell"),
    cull_mode: Some(wgpu::Face::Back),
    depth_write: false,
    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
    instances: Instances::PerLayer,
    variants: &[
        Features::NONE,
        Features::SHADOWS,
        Features::LOD,
        Features::BOTH,
        Features::VERTEX_SHADOWS,
        Features::BOTH_VERTEX_SHADOWS,
    ],
};
