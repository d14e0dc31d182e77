//! The fur: all layers in one instanced draw (instance n = layer n, so innermost first), depth test
//! on, depth writes off, alpha blending. Back faces are culled, decided by measurement: on the
//! default torus (32 layers, 800×600, one sample, lavapipe) culling cut the frame from 510 to
//! 330 ms while fur coverage fell by 3% (front-facing shells still reach past the silhouette).
//! Front to back, the same shells go outermost first under what is there, into the
//! premultiplied accumulation target of `front_to_back`.

use super::{Features, PipelineDesc};

/// The shells, back to front: every layer of the fur in one instanced draw, blended.
pub const SHELL_PASS: PipelineDesc = PipelineDesc {
    label: "pelage shells",
    topology: wgpu::PrimitiveTopology::TriangleList,
    wgsl: include_str!("shells.wgsl"),
    entry: ("vs_shell", "fs_shell"),
    cull_mode: Some(wgpu::Face::Back),
    depth_write: false,
    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
    reversed: false,
    variants: &[
        Features::NONE,
        Features::SHADOWS,
        Features::VERTEX_SHADOWS,
        Features::SAMPLED,
        Features::SAMPLED_SHADOWS,
        Features::SAMPLED_VERTEX_SHADOWS,
        Features::NONE.groomed(),
        Features::SHADOWS.groomed(),
        Features::VERTEX_SHADOWS.groomed(),
        Features::SAMPLED.groomed(),
        Features::SAMPLED_SHADOWS.groomed(),
        Features::SAMPLED_VERTEX_SHADOWS.groomed(),
    ],
};

/// The under operator on premultiplied colour: C += (1 − A)·c, A += (1 − A)·α.
const UNDER: wgpu::BlendComponent = wgpu::BlendComponent {
    src_factor: wgpu::BlendFactor::OneMinusDstAlpha,
    dst_factor: wgpu::BlendFactor::One,
    operation: wgpu::BlendOperation::Add,
};

/// The shells front to back: outermost layer first, last triangle first, under the accumulated
/// fur (`FRONT_TO_BACK` premultiplies the fragments' colour).
pub const SHELL_FRONT_TO_BACK_PASS: PipelineDesc = PipelineDesc {
    label: "pelage shells front to back",
    blend: Some(wgpu::BlendState { color: UNDER, alpha: UNDER }),
    reversed: true,
    ..SHELL_PASS
};
