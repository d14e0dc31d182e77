//! The fur: all layers in one instanced draw (instance n = layer n, so innermost first), depth test
//! on, depth writes off, alpha blending. Both faces are drawn: a shell seen edge-on at the
//! silhouette is what makes the fur reach past the skin's outline.

use super::{Instances, PipelineDesc};

pub const SHELL_PASS: PipelineDesc = PipelineDesc {
    label: "pelage shells",
    wgsl: include_str!("shells.wgsl"),
    entry: ("vs_shell", "fs_shell"),
    cull_mode: None,
    depth_write: false,
    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
    instances: Instances::PerLayer,
};
