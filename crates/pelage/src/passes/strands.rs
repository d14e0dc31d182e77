//! The virtual strands drawn as lines over the fur (the paper's Figure 4): one segment per
//! triangle from its root to its simulated tip, depth tested against the skin, not written.

use super::{create_pipelines, Features, PipelineDesc, TargetDesc, Variants};
use crate::resources::FurResources;

/// The strands shown as lines (`output.show_strands`), a few hundred of them.
pub const STRAND_LINES_PASS: PipelineDesc = PipelineDesc {
    label: "pelage strand lines",
    topology: wgpu::PrimitiveTopology::LineList,
    wgsl: include_str!("strands.wgsl"),
    entry: ("vs_strand_line", "fs_strand_line"),
    cull_mode: None,
    depth_write: false,
    blend: None,
    reversed: false,
    variants: &[Features::NONE],
};

/// How many strands the overlay draws at most, spread evenly over the triangles.
pub const STRANDS_SHOWN: usize = 700;

const LINE_POINT: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x3];

/// Owns the pipeline and the line buffer (two points per shown strand, rewritten each frame).
pub(crate) struct StrandLinesPass {
    pipeline: Variants,
    lines: wgpu::Buffer,
    capacity: u32,
    /// Points uploaded by the last `set_lines`.
    count: u32,
}

impl StrandLinesPass {
    pub fn new(device: &wgpu::Device, resources: &FurResources, target: TargetDesc) -> StrandLinesPass {
        let layout = wgpu::VertexBufferLayout {
            array_stride: 12,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &LINE_POINT,
        };
        let pipeline = create_pipelines(
            device,
            &[&resources.bind_group_layout],
            target.into(),
            &STRAND_LINES_PASS,
            &[Some(layout)],
            None,
        );
        let capacity = (resources.index_count / 3).min(STRANDS_SHOWN as u32 + 1) * 2;
        let lines = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("pelage strand lines"),
            size: (capacity.max(2) as u64) * 12,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        StrandLinesPass { pipeline, lines, capacity, count: 0 }
    }

    /// Uploads the segments (`FurSimulation::strand_lines`: root, tip, … in mesh space).
    pub fn set_lines(&mut self, queue: &wgpu::Queue, points: &[[f32; 3]]) {
        let points = &points[..points.len().min(self.capacity as usize)];
        queue.write_buffer(&self.lines, 0, bytemuck::cast_slice(points));
        self.count = points.len() as u32;
    }

    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, resources: &FurResources) {
        pass.set_pipeline(self.pipeline.get(Features::NONE));
        pass.set_bind_group(0, &resources.bind_group, &[]);
        pass.set_vertex_buffer(0, self.lines.slice(..));
        pass.draw(0..self.count, 0..1);
    }
}
