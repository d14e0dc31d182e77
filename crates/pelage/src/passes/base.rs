//! The skin: the base mesh once, opaque, back faces culled, depth writes on.

use super::{Features, PipelineDesc};

/// The skin: the mesh drawn opaque under the fur, writing depth.
pub const BASE_PASS: PipelineDesc = PipelineDesc {
    label: "pelage base",
    topology: wgpu::PrimitiveTopology::TriangleList,
    wgsl: include_str!("base.wgsl"),
    entry: ("vs_base", "fs_base"),
    cull_mode: Some(wgpu::Face::Back),
    depth_write: true,
    blend: None,
    reversed: false,
    variants: &[Features::NONE, Features::SHADOWS],
};
