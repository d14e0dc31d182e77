//! The wgpu vertex layouts of the shader interface's vertex structs
//! (`pelage_core::shader_interface`, which holds the uniforms, constants and their WGSL). A CPU
//! test parses every shader with naga and checks these layouts against it.

use pelage_core::shader_interface::{GroomVertex, MeshVertex, StrandVertex};

/// `MeshVertex`'s attributes: position, normal, tangent, bitangent, the fur's UV, the wetness UV
/// (locations 0–5) and the colour UV (10).
pub const MESH_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 7] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32x3, 4 => Float32x2, 5 => Float32x2,
    10 => Float32x2
];
/// `StrandVertex`'s attribute: the strand's tip (location 6).
pub const STRAND_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![6 => Float32x3];
/// `GroomVertex`'s attributes: length, lean, curl (locations 7–9).
pub const GROOM_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![7 => Float32, 8 => Float32x2, 9 => Float32];

/// The mesh's vertex buffer, one `MeshVertex` a vertex.
pub fn mesh_vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<MeshVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &MESH_VERTEX_ATTRIBUTES,
    }
}

/// The strands' vertex buffer, one `StrandVertex` a vertex.
pub fn strand_vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<StrandVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &STRAND_VERTEX_ATTRIBUTES,
    }
}

/// The groom's vertex buffer, one `GroomVertex` a vertex.
pub fn groom_vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<GroomVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &GROOM_VERTEX_ATTRIBUTES,
    }
}
