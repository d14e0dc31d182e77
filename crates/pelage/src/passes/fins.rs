//! Fins at the silhouette (beyond the paper): one instanced draw of every mesh edge (instance = edge), a
//! triangle strip per fin, no vertex buffers — the fin's vertex stage reads the mesh, strand and
//! groom buffers as storage (`fins.wgsl`), so deformed meshes, moving strands and brush strokes
//! reach the fins with no copy. Depth tested against the skin, not written; alpha blended after
//! the shells; both faces drawn.
//!
//! Silhouette edges are picked in the vertex stage from the precomputed edge list rather than
//! compacted by a compute pass: it needs no compute (which WebGL2 lacks) and no indirect draw,
//! and the fins cost 1.02–1.15× the frame on lavapipe with it (BENCHMARKS.md, "fins"), about half
//! of that the test over every edge.

use super::{create_pipelines, Attachments, Features, PipelineDesc, TargetDesc, Variants};
use crate::resources::FurResources;
use pelage_core::shader_interface::*;

/// The fins: strips standing on the silhouette's edges, where the shells thin out.
pub const FIN_PASS: PipelineDesc = PipelineDesc {
    label: "pelage fins",
    topology: wgpu::PrimitiveTopology::TriangleStrip,
    wgsl: include_str!("fins.wgsl"),
    entry: ("vs_fin", "fs_fin"),
    cull_mode: None,
    depth_write: false,
    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
    reversed: false,
    variants: &[Features::NONE, Features::SHADOWS, Features::NONE.groomed(), Features::SHADOWS.groomed()],
};

pub(crate) struct FinPass {
    pipelines: Variants,
    group: wgpu::BindGroup,
    edges: u32,
}

fn storage(binding: u32) -> wgpu::BindGroupLayoutEntry {
    let read_only = wgpu::BufferBindingType::Storage { read_only: true };
    crate::resources::buffer_entry(binding, wgpu::ShaderStages::VERTEX, read_only)
}

fn buffer(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry { binding, resource: buffer.as_entire_binding() }
}

impl FinPass {
    /// Whether the device can read storage buffers in the vertex stage (WebGL2 cannot: no fins).
    pub fn supported(device: &wgpu::Device) -> bool {
        device.limits().max_storage_buffers_per_shader_stage >= 4
    }

    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        resources: &FurResources,
        assets: &pelage_core::FurAssets,
        target: TargetDesc,
    ) -> FinPass {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("pelage fins"),
            entries: &[
                storage(FIN_BINDING_EDGES),
                storage(FIN_BINDING_VERTICES),
                storage(FIN_BINDING_STRANDS),
                storage(FIN_BINDING_GROOM),
                wgpu::BindGroupLayoutEntry {
                    binding: FIN_BINDING_TEXTURE,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        // An empty list still binds: one unused edge.
        let edges: &[[u32; 4]] = if assets.fin_edges.is_empty() { &[[0; 4]] } else { &assets.fin_edges };
        let edge_buffer = crate::buffer_upload::buffer_with(
            device,
            queue,
            "pelage fin edges",
            bytemuck::cast_slice(edges),
            wgpu::BufferUsages::STORAGE,
        );
        let fin = &assets.fin_texture;
        let texture = crate::texture_upload::upload_texture(
            device,
            queue,
            "pelage fin texture",
            wgpu::Extent3d { width: fin.width, height: fin.height, depth_or_array_layers: 1 },
            wgpu::TextureFormat::R8Unorm,
            (1, &fin.texels),
        );
        let view = texture.create_view(&Default::default());
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage fins"),
            layout: &layout,
            entries: &[
                buffer(FIN_BINDING_EDGES, &edge_buffer),
                buffer(FIN_BINDING_VERTICES, &resources.vertex_buffer),
                buffer(FIN_BINDING_STRANDS, &resources.strand_buffer),
                buffer(FIN_BINDING_GROOM, &resources.groom.vertex_buffer),
                wgpu::BindGroupEntry {
                    binding: FIN_BINDING_TEXTURE,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
            ],
        });
        let groups = [&resources.bind_group_layout, &resources.shadow.sample_layout, &layout];
        let pipelines = create_pipelines(device, &groups, Attachments::from(target), &FIN_PASS, &[], None);
        FinPass { pipelines, group, edges: assets.fin_edges.len() as u32 }
    }

    /// Every edge's fin, `segments` quads tall (the collapsed ones cost their vertices only).
    pub fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        resources: &FurResources,
        (segments, features): (u32, Features),
    ) {
        pass.set_pipeline(self.pipelines.get(features));
        let [fur, shadow] = resources.main_groups();
        pass.set_bind_group(0, fur, &[]);
        pass.set_bind_group(1, shadow, &[]);
        pass.set_bind_group(2, &self.group, &[]);
        pass.draw(0..2 * (segments + 1), 0..self.edges);
    }
}
