//! The shell pipeline in Bevy: Pelage's own WGSL (the same files `pelage render` compiles, so the
//! method has one source), its bind group 0 and vertex buffers, specialized per view for the
//! target's format and samples. Bevy's 3D pass is reverse-Z: depth tests Greater, writes nothing.

use bevy::asset::Handle;
use bevy::core_pipeline::core_3d::CORE_3D_DEPTH_FORMAT;
use bevy::ecs::resource::Resource;
use bevy::mesh::VertexBufferLayout;
use bevy::render::render_resource::*;
use bevy::shader::Shader;
use pelage_core::shader_interface as si;

const COMMON_WGSL: &str = include_str!("../../../pelage/src/passes/common.wgsl");
const UNSHADOWED_WGSL: &str = include_str!("../../../pelage/src/passes/unshadowed.wgsl");
const SHELLS_WGSL: &str = include_str!("../../../pelage/src/passes/shells.wgsl");

/// The shell shader as Bevy compiles it: Pelage's constants, `common.wgsl`, full light (no opacity
/// map: Bevy's shadows are its own) and `shells.wgsl`. Bevy's pipelines set no overridable
/// constants, so each `override` becomes a `const` at its default — the full method, back to
/// front, every layer (`LOD`'s path with n = N).
pub fn shell_source() -> String {
    si::assemble_shader(COMMON_WGSL, UNSHADOWED_WGSL, SHELLS_WGSL)
        .lines()
        .map(|line| match line.strip_prefix("override ") {
            Some(rest) => format!("const {rest}\n"),
            None => format!("{line}\n"),
        })
        .collect()
}

/// The layout of bind group 0 (`common.wgsl`'s bindings, by the shared binding numbers).
pub fn bind_group_layout() -> BindGroupLayoutDescriptor {
    let stages = ShaderStages::VERTEX_FRAGMENT;
    let uniform = |binding| BindGroupLayoutEntry {
        binding,
        visibility: stages,
        ty: BindingType::Buffer {
            ty: BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    };
    let texture = |binding, view_dimension, filterable| BindGroupLayoutEntry {
        binding,
        visibility: stages,
        ty: BindingType::Texture {
            sample_type: TextureSampleType::Float { filterable },
            view_dimension,
            multisampled: false,
        },
        count: None,
    };
    let (d2, array) = (TextureViewDimension::D2, TextureViewDimension::D2Array);
    BindGroupLayoutDescriptor::new(
        "pelage fur",
        &[
            uniform(si::BINDING_VIEW),
            uniform(si::BINDING_FUR),
            texture(si::BINDING_COLOR_TEXTURE, d2, true),
            texture(si::BINDING_GEOMETRY_TEXTURE, array, true),
            BindGroupLayoutEntry {
                binding: si::BINDING_SAMPLER,
                visibility: stages,
                ty: BindingType::Sampler(SamplerBindingType::Filtering),
                count: None,
            },
            // Read texel-exact with textureLoad: 32-bit floats are not filterable everywhere.
            texture(si::BINDING_WETNESS_MASK, d2, false),
            texture(si::BINDING_GROOM_TEXTURE, d2, true),
            texture(si::BINDING_TIP_TEXTURE, d2, true),
        ],
    )
}

/// Vertex buffers 0–2: the mesh, the strands' tip offsets, the groom (locations as in
/// `common.wgsl`'s `MeshVertex`, `StrandVertex` and `GroomVertex`).
pub fn vertex_buffers() -> Vec<VertexBufferLayout> {
    use VertexFormat::{Float32, Float32x2, Float32x3};
    let step = VertexStepMode::Vertex;
    vec![
        VertexBufferLayout::from_vertex_formats(
            step,
            [Float32x3, Float32x3, Float32x3, Float32x3, Float32x2, Float32x2],
        ),
        VertexBufferLayout::from_vertex_formats(step, [Float32x3]).offset_locations_by(6),
        VertexBufferLayout::from_vertex_formats(step, [Float32, Float32x2, Float32]).offset_locations_by(7),
    ]
}

#[derive(Resource, Clone)]
pub struct FurPipeline {
    pub shader: Handle<Shader>,
    pub layout: BindGroupLayoutDescriptor,
}

/// What a view's target asks of the pipeline.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct FurPipelineKey {
    pub format: TextureFormat,
    pub samples: u32,
}

impl SpecializedRenderPipeline for FurPipeline {
    type Key = FurPipelineKey;

    fn specialize(&self, key: FurPipelineKey) -> RenderPipelineDescriptor {
        RenderPipelineDescriptor {
            label: Some("pelage shells".into()),
            layout: vec![self.layout.clone()],
            vertex: VertexState {
                shader: self.shader.clone(),
                entry_point: Some("vs_shell".into()),
                buffers: vertex_buffers(),
                ..Default::default()
            },
            fragment: Some(FragmentState {
                shader: self.shader.clone(),
                entry_point: Some("fs_shell".into()),
                targets: vec![Some(ColorTargetState {
                    format: key.format,
                    blend: Some(BlendState::ALPHA_BLENDING),
                    write_mask: ColorWrites::ALL,
                })],
                ..Default::default()
            }),
            // As Pelage's shell pass: back faces culled (measured there), all layers instanced.
            primitive: PrimitiveState { cull_mode: Some(Face::Back), ..Default::default() },
            depth_stencil: Some(DepthStencilState {
                format: CORE_3D_DEPTH_FORMAT,
                depth_write_enabled: Some(false),
                depth_compare: Some(CompareFunction::GreaterEqual),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: MultisampleState { count: key.samples, ..Default::default() },
            ..Default::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vertex_buffers_match_the_shared_structs() {
        let sizes = [si::MESH_VERTEX_FLOATS, si::STRAND_VERTEX_FLOATS, si::GROOM_VERTEX_FLOATS];
        for (layout, floats) in vertex_buffers().iter().zip(sizes) {
            assert_eq!(layout.array_stride, floats as u64 * 4);
        }
    }

    #[test]
    fn the_shader_parses_with_bevy_s_naga_and_keeps_no_override() {
        let source = shell_source();
        assert!(!source.lines().any(|l| l.starts_with("override ")));
        let module =
            naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
        for entry in ["vs_shell", "fs_shell"] {
            assert!(module.entry_points.iter().any(|e| e.name == entry), "{entry}");
        }
    }
}
