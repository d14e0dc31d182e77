//! GPU copies of the fur assets: mesh buffers, textures, uniforms and the bind group all passes share.

use pelage_core::FurAssets;

use crate::groom_upload::GroomTextures;
use crate::shadow_maps::ShadowMaps;
use crate::texture_upload::{upload_texture, write_whole};
use pelage_core::shader_interface::*;

pub struct FurResources {
    pub vertex_buffer: wgpu::Buffer,
    /// The rest-pose vertices, kept to rewrite with a deformed surface (`write_surface`).
    rest_vertices: Vec<MeshVertex>,
    pub strand_buffer: wgpu::Buffer,
    pub index_buffer: wgpu::Buffer,
    /// The triangles last first (each keeps its winding): front to back draws every fragment in
    /// exactly the reverse of the reference's order.
    reversed_index_buffer: wgpu::Buffer,
    pub index_count: u32,
    pub vertex_count: usize,
    pub view_buffer: wgpu::Buffer,
    pub fur_buffer: wgpu::Buffer,
    pub wetness_mask: wgpu::Texture,
    pub color_texture: wgpu::Texture,
    geometry: wgpu::Texture,
    sampler: wgpu::Sampler,
    pub groom: GroomTextures,
    pub bind_group_layout: wgpu::BindGroupLayout,
    pub bind_group: wgpu::BindGroup,
    /// The light's view and fur uniforms, and group 0 with them: the shadow pass draws the fur
    /// from the light with the main vertex stages.
    pub light_view_buffer: wgpu::Buffer,
    pub light_fur_buffer: wgpu::Buffer,
    pub light_bind_group: wgpu::BindGroup,
    pub shadow: ShadowMaps,
}

fn texture_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    view_dimension: wgpu::TextureViewDimension,
    filterable: bool,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension,
            multisampled: false,
        },
        count: None,
    }
}

/// A buffer binding of this type, seen by these stages (the fins read storage from the vertex stage).
pub(crate) fn buffer_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    ty: wgpu::BufferBindingType,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer { ty, has_dynamic_offset: false, min_binding_size: None },
        count: None,
    }
}

fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    buffer_entry(binding, wgpu::ShaderStages::VERTEX_FRAGMENT, wgpu::BufferBindingType::Uniform)
}

pub fn bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    use wgpu::{ShaderStages as S, TextureViewDimension as D};
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("pelage fur"),
        entries: &[
            uniform_entry(BINDING_VIEW),
            uniform_entry(BINDING_FUR),
            texture_entry(BINDING_COLOR_TEXTURE, S::FRAGMENT, D::D2, true),
            texture_entry(BINDING_GEOMETRY_TEXTURE, S::FRAGMENT, D::D2Array, true),
            wgpu::BindGroupLayoutEntry {
                binding: BINDING_SAMPLER,
                visibility: S::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
            texture_entry(BINDING_WETNESS_MASK, S::VERTEX_FRAGMENT, D::D2, false),
            texture_entry(BINDING_GROOM_TEXTURE, S::FRAGMENT, D::D2, true),
            texture_entry(BINDING_TIP_TEXTURE, S::FRAGMENT, D::D2, true),
        ],
    })
}

impl FurResources {
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, assets: &FurAssets) -> FurResources {
        let mesh = &assets.mesh;
        let buffer = |label, contents: &[u8], usage| {
            crate::buffer_upload::buffer_with(device, queue, label, contents, usage)
        };
        use wgpu::BufferUsages as U;
        let rest_vertices = mesh_vertices(mesh);
        let vertex_buffer = buffer(
            "pelage mesh",
            bytemuck::cast_slice(&rest_vertices),
            U::VERTEX | U::COPY_DST | U::COPY_SRC | U::STORAGE,
        );
        let strands = vec![StrandVertex::default(); mesh.positions.len()];
        // Storage too: the fins read the strands and the groom from their vertex stage.
        let strand_buffer =
            buffer("pelage strands", bytemuck::cast_slice(&strands), U::VERTEX | U::COPY_DST | U::STORAGE);
        let index_buffer = buffer("pelage indices", bytemuck::cast_slice(&mesh.indices), U::INDEX);
        let reversed: Vec<u32> = mesh.indices.chunks(3).rev().flatten().copied().collect();
        let reversed_index_buffer =
            buffer("pelage indices reversed", bytemuck::cast_slice(&reversed), U::INDEX);
        let view_buffer =
            buffer("pelage view", bytemuck::bytes_of(&ViewUniforms::default()), U::UNIFORM | U::COPY_DST);
        let fur_buffer =
            buffer("pelage fur", bytemuck::bytes_of(&FurUniforms::default()), U::UNIFORM | U::COPY_DST);
        let light_view_buffer = buffer(
            "pelage light view",
            bytemuck::bytes_of(&ViewUniforms::default()),
            U::UNIFORM | U::COPY_DST,
        );
        let light_fur_buffer =
            buffer("pelage light fur", bytemuck::bytes_of(&FurUniforms::default()), U::UNIFORM | U::COPY_DST);

        let geo = &assets.geometry_texture;
        // R: coverage, G: the strands' ranks (what a density map thins by).
        let (levels, alpha_rank) = geo.alpha_rank_levels();
        let geometry = upload_texture(
            device,
            queue,
            "pelage fur geometry",
            wgpu::Extent3d { width: geo.size, height: geo.size, depth_or_array_layers: geo.layers },
            wgpu::TextureFormat::Rg8Unorm,
            (levels, &alpha_rank),
        );
        let color = &assets.color_texture;
        let color_texture = upload_texture(
            device,
            queue,
            "pelage fur colour",
            wgpu::Extent3d { width: color.width, height: color.height, depth_or_array_layers: 1 },
            wgpu::TextureFormat::Rgba8UnormSrgb,
            (1, &color.rgba),
        );
        let dry = vec![0u8; (assets.mask_size * assets.mask_size * 16) as usize];
        let wetness_mask = upload_texture(
            device,
            queue,
            "pelage wetness mask",
            wgpu::Extent3d { width: assets.mask_size, height: assets.mask_size, depth_or_array_layers: 1 },
            wgpu::TextureFormat::Rgba32Float,
            (1, &dry),
        );
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("pelage repeat"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });

        let bind_group_layout = bind_group_layout(device);
        let groom = GroomTextures::new(device, queue, &assets.groom, mesh);
        let textures = [&color_texture, &geometry, &wetness_mask, &groom.fragment, &groom.tip];
        let bind_group =
            create_bind_group(device, &bind_group_layout, &[&view_buffer, &fur_buffer], textures, &sampler);
        let light_bind_group = create_bind_group(
            device,
            &bind_group_layout,
            &[&light_view_buffer, &light_fur_buffer],
            textures,
            &sampler,
        );
        FurResources {
            vertex_buffer,
            rest_vertices,
            strand_buffer,
            index_buffer,
            reversed_index_buffer,
            index_count: mesh.indices.len() as u32,
            vertex_count: mesh.positions.len(),
            view_buffer,
            fur_buffer,
            wetness_mask,
            color_texture,
            geometry,
            sampler,
            groom,
            bind_group_layout,
            bind_group,
            light_view_buffer,
            light_fur_buffer,
            light_bind_group,
            shadow: ShadowMaps::new(device, assets.shadow_resolution),
        }
    }

    /// Uploads the parts of the groom `changed` names (a brush stroke); rebuilds the bind group when
    /// a map changed size.
    pub fn write_groom(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        assets: &FurAssets,
        changed: pelage_core::fur::groom::Changed,
    ) {
        if self.groom.write(device, queue, (&assets.groom, &assets.mesh), changed) {
            let textures = [
                &self.color_texture,
                &self.geometry,
                &self.wetness_mask,
                &self.groom.fragment,
                &self.groom.tip,
            ];
            let (layout, sampler) = (&self.bind_group_layout, &self.sampler);
            self.bind_group =
                create_bind_group(device, layout, &[&self.view_buffer, &self.fur_buffer], textures, sampler);
            self.light_bind_group = create_bind_group(
                device,
                layout,
                &[&self.light_view_buffer, &self.light_fur_buffer],
                textures,
                sampler,
            );
        }
    }

    /// Uploads a changed colour texture of the same size (a tint stroke).
    pub fn write_color(&self, queue: &wgpu::Queue, color: &pelage_core::ColorTexture) {
        assert_eq!((color.width, color.height), (self.color_texture.width(), self.color_texture.height()));
        write_whole(queue, &self.color_texture, &color.rgba, 4);
    }

    /// Replaces the mesh's positions and frames with a deformed surface (a clip's pose), in one
    /// buffer write that the base pass and every shell then read.
    pub fn write_surface(&self, queue: &wgpu::Queue, surface: &pelage_core::input::animation::Surface) {
        let mut vertices = Vec::new();
        pose_vertices(&self.rest_vertices, surface, &mut vertices);
        queue.write_buffer(&self.vertex_buffer, 0, bytemuck::cast_slice(&vertices));
    }

    /// The main view's bind groups: the fur's, then the light's maps to read.
    pub fn main_groups(&self) -> [&wgpu::BindGroup; 2] {
        [&self.bind_group, &self.shadow.sample_group]
    }

    /// Binds the mesh buffers that every pass draws with, the triangles in order or `reversed`.
    pub fn bind_buffers(&self, pass: &mut wgpu::RenderPass<'_>, reversed: bool) {
        pass.set_vertex_buffer(0, self.vertex_buffer.slice(..));
        pass.set_vertex_buffer(1, self.strand_buffer.slice(..));
        pass.set_vertex_buffer(2, self.groom.vertex_buffer.slice(..));
        let indices = if reversed { &self.reversed_index_buffer } else { &self.index_buffer };
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
    }
}

/// The bind group all passes share: the two uniform buffers, then the colour, geometry, wetness,
/// groom and tip textures, and the sampler.
fn create_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    [view, fur]: &[&wgpu::Buffer; 2],
    [color, geometry, wetness, groom, tip]: [&wgpu::Texture; 5],
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    use wgpu::TextureViewDimension as D;
    let view_of = |t: &wgpu::Texture, dimension| {
        t.create_view(&wgpu::TextureViewDescriptor { dimension: Some(dimension), ..Default::default() })
    };
    let views = [
        (BINDING_COLOR_TEXTURE, view_of(color, D::D2)),
        (BINDING_GEOMETRY_TEXTURE, view_of(geometry, D::D2Array)),
        (BINDING_WETNESS_MASK, view_of(wetness, D::D2)),
        (BINDING_GROOM_TEXTURE, view_of(groom, D::D2)),
        (BINDING_TIP_TEXTURE, view_of(tip, D::D2)),
    ];
    let mut entries = vec![
        wgpu::BindGroupEntry { binding: BINDING_VIEW, resource: view.as_entire_binding() },
        wgpu::BindGroupEntry { binding: BINDING_FUR, resource: fur.as_entire_binding() },
        wgpu::BindGroupEntry { binding: BINDING_SAMPLER, resource: wgpu::BindingResource::Sampler(sampler) },
    ];
    entries.extend(views.iter().map(|(binding, view)| wgpu::BindGroupEntry {
        binding: *binding,
        resource: wgpu::BindingResource::TextureView(view),
    }));
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("pelage fur"),
        layout,
        entries: &entries,
    })
}
