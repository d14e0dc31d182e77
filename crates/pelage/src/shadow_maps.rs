//! The light's deep opacity map on the GPU (beyond the paper): the skin's depth, z0 (depth of the fur's
//! outer envelope), the four-channel optical depth behind z0, their uniforms, and the bind groups
//! that read them — group 1 of the main passes (all of it) and of the opacity pass (uniforms and
//! z0 only).

use pelage_core::shader_interface::*;

pub struct ShadowMaps {
    pub uniforms: wgpu::Buffer,
    pub depth_view: wgpu::TextureView,
    pub skin_depth_view: wgpu::TextureView,
    pub opacity_view: wgpu::TextureView,
    pub sample_layout: wgpu::BindGroupLayout,
    pub sample_group: wgpu::BindGroup,
    pub opacity_layout: wgpu::BindGroupLayout,
    pub opacity_group: wgpu::BindGroup,
}

/// The optical depth's format: filterable and blendable, so taps filter and fragments add up.
pub const OPACITY_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

fn map(device: &wgpu::Device, label: &str, size: u32, format: wgpu::TextureFormat) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        })
        .create_view(&Default::default())
}

// The shells' vertices read the map too (`ShadowReceivers::Vertex`).
fn entry(binding: u32, ty: wgpu::BindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry { binding, visibility: wgpu::ShaderStages::VERTEX_FRAGMENT, ty, count: None }
}

impl ShadowMaps {
    /// Maps `resolution` texels a side (at least 1).
    pub fn new(device: &wgpu::Device, resolution: u32) -> ShadowMaps {
        let size = resolution.max(1);
        let depth_view = map(device, "pelage shadow depth", size, crate::formats::DEPTH_FORMAT);
        let skin_depth_view = map(device, "pelage shadow skin depth", size, crate::formats::DEPTH_FORMAT);
        let opacity_view = map(device, "pelage shadow opacity", size, OPACITY_FORMAT);
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("pelage shadow"),
            size: std::mem::size_of::<ShadowUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("pelage shadow"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let uniform = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        };
        let depth = wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Depth,
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        };
        let opacity = wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        };
        let filtering = wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering);
        let comparison = wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison);
        let compare = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("pelage shadow compare"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let layout = |label, entries: &[wgpu::BindGroupLayoutEntry]| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(label), entries })
        };
        let sample_layout = layout(
            "pelage shadow sampling",
            &[
                entry(SHADOW_BINDING_UNIFORMS, uniform),
                entry(SHADOW_BINDING_DEPTH, depth),
                entry(SHADOW_BINDING_OPACITY, opacity),
                entry(SHADOW_BINDING_SAMPLER, filtering),
                entry(SHADOW_BINDING_SKIN_DEPTH, depth),
                entry(SHADOW_BINDING_COMPARE, comparison),
            ],
        );
        let opacity_layout = layout(
            "pelage shadow opacity",
            &[entry(SHADOW_BINDING_UNIFORMS, uniform), entry(SHADOW_BINDING_DEPTH, depth)],
        );
        let buffer =
            wgpu::BindGroupEntry { binding: SHADOW_BINDING_UNIFORMS, resource: uniforms.as_entire_binding() };
        let z0 = wgpu::BindGroupEntry {
            binding: SHADOW_BINDING_DEPTH,
            resource: wgpu::BindingResource::TextureView(&depth_view),
        };
        let sample_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage shadow sampling"),
            layout: &sample_layout,
            entries: &[
                buffer.clone(),
                z0.clone(),
                wgpu::BindGroupEntry {
                    binding: SHADOW_BINDING_OPACITY,
                    resource: wgpu::BindingResource::TextureView(&opacity_view),
                },
                wgpu::BindGroupEntry {
                    binding: SHADOW_BINDING_SAMPLER,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
                wgpu::BindGroupEntry {
                    binding: SHADOW_BINDING_SKIN_DEPTH,
                    resource: wgpu::BindingResource::TextureView(&skin_depth_view),
                },
                wgpu::BindGroupEntry {
                    binding: SHADOW_BINDING_COMPARE,
                    resource: wgpu::BindingResource::Sampler(&compare),
                },
            ],
        });
        let opacity_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pelage shadow opacity"),
            layout: &opacity_layout,
            entries: &[buffer, z0],
        });
        ShadowMaps {
            uniforms,
            depth_view,
            skin_depth_view,
            opacity_view,
            sample_layout,
            sample_group,
            opacity_layout,
            opacity_group,
        }
    }
}
