//! The deformation pass: a rig's pose skinned and morphed into the mesh vertex buffer on the GPU,
//! once per frame, before the base pass and the shells read it. A stateful pass: it owns the
//! tables (uploaded once), the per-frame matrix and weight buffers, and its pipeline.

use pelage_core::input::animation::{DeformTables, Deformer, Pose, Rig};
use wgpu::util::DeviceExt;

use pelage_core::shader_interface::{DeformParams, DeformPoint, MeshVertex};

/// The compute shader that skins and morphs the mesh on the GPU.
pub const DEFORM_WGSL: &str = include_str!("deform.wgsl");

pub(crate) struct DeformPass {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    matrices: wgpu::Buffer,
    weights: wgpu::Buffer,
    tables: DeformTables,
    vertex_count: u32,
}

fn storage_entry(binding: u32, read_only: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl DeformPass {
    /// Whether the adapter runs compute shaders (not every downlevel one does; the CPU
    /// reference deforms there instead).
    pub fn supported(adapter: &wgpu::Adapter) -> bool {
        adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::COMPUTE_SHADERS)
    }

    pub fn new(device: &wgpu::Device, deformer: &Deformer, vertex_buffer: &wgpu::Buffer) -> DeformPass {
        let tables = DeformTables::new(deformer);
        let points: Vec<DeformPoint> = tables
            .points
            .iter()
            .map(|e| DeformPoint {
                position: e.position,
                joints: e.joints,
                weights: e.weights,
                morph: e.morph,
            })
            .collect();
        let init = |label, contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        use wgpu::BufferUsages as U;
        // A binding may not be empty: a rig without morph targets gets one zero delta.
        let deltas = if tables.deltas.is_empty() { vec![[0.0; 4]] } else { tables.deltas.clone() };
        let vertex_count = (tables.rest_frames.len() / 2) as u32;
        let params = DeformParams {
            vertex_count,
            floats_per_vertex: (std::mem::size_of::<MeshVertex>() / 4) as u32,
            ..Default::default()
        };
        let buffers = [
            init("pelage deform points", bytemuck::cast_slice(&points), U::STORAGE),
            init("pelage deform deltas", bytemuck::cast_slice(&deltas), U::STORAGE),
            init("pelage deform rest frames", bytemuck::cast_slice(&tables.rest_frames), U::STORAGE),
            init(
                "pelage deform matrices",
                &vec![0u8; 64 * tables.slot_count.max(1)],
                U::STORAGE | U::COPY_DST,
            ),
            init(
                "pelage deform weights",
                &vec![0u8; 4 * tables.weight_count.max(1)],
                U::STORAGE | U::COPY_DST,
            ),
        ];
        let params = init("pelage deform params", bytemuck::bytes_of(&params), U::UNIFORM);
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("pelage deform"),
            entries: &[
                storage_entry(0, true),
                storage_entry(1, true),
                storage_entry(2, true),
                storage_entry(3, true),
                storage_entry(4, true),
                storage_entry(5, false),
                wgpu::BindGroupLayoutEntry {
                    binding: 6,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let mut entries: Vec<wgpu::BindGroupEntry> = buffers
            .iter()
            .enumerate()
            .map(|(i, b)| wgpu::BindGroupEntry { binding: i as u32, resource: b.as_entire_binding() })
            .collect();
        entries.push(wgpu::BindGroupEntry { binding: 5, resource: vertex_buffer.as_entire_binding() });
        entries.push(wgpu::BindGroupEntry { binding: 6, resource: params.as_entire_binding() });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage deform"),
            layout: &layout,
            entries: &entries,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("pelage deform"),
            source: wgpu::ShaderSource::Wgsl(DEFORM_WGSL.into()),
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("pelage deform"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("pelage deform"),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("deform"),
            compilation_options: Default::default(),
            cache: None,
        });
        let [_, _, _, matrices, weights] = buffers;
        DeformPass { pipeline, bind_group, matrices, weights, tables, vertex_count }
    }

    /// Writes the pose's joint matrices and morph weights for the next `encode`.
    pub fn set_pose(&self, queue: &wgpu::Queue, rig: &Rig, pose: &Pose) {
        let matrices: Vec<[[f32; 4]; 4]> =
            self.tables.joint_matrices(rig, pose).iter().map(|m| m.to_cols_array_2d()).collect();
        queue.write_buffer(&self.matrices, 0, bytemuck::cast_slice(&matrices));
        let weights = self.tables.morph_weights(rig, pose);
        if !weights.is_empty() {
            queue.write_buffer(&self.weights, 0, bytemuck::cast_slice(&weights));
        }
    }

    /// Records the compute pass that deforms every vertex.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("pelage deform"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.dispatch_workgroups(self.vertex_count.div_ceil(64), 1, 1);
    }
}
