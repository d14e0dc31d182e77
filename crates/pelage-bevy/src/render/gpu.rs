//! One furry entity's GPU copies in Bevy's render world: the mesh, strand and groom buffers, the
//! fur, colour, mask and groom textures, and its fur uniforms — built from the same
//! `pelage_core` data `pelage`'s renderer uploads.

use bevy::render::render_resource::*;
use bevy::render::renderer::{RenderDevice, RenderQueue};
use pelage_core::animation::Surface;
use pelage_core::shader_interface as si;
use pelage_core::FurAssets;

use super::MaskPatch;

/// What changes every frame.
#[derive(Clone, Copy)]
pub struct Frame<'a> {
    pub tips: &'a [[f32; 3]],
    pub uniforms: &'a si::FurUniforms,
    pub mask: Option<&'a MaskPatch>,
    pub surface: Option<&'a Surface>,
}

pub struct GpuFur {
    pub generation: u64,
    pub vertices: Buffer,
    /// The rest vertices, to rewrite in a skinned mesh's pose, and the posed ones (kept, so a
    /// frame allocates nothing).
    rest: Vec<si::MeshVertex>,
    posed: Vec<si::MeshVertex>,
    pub strands: Buffer,
    pub groom: Buffer,
    pub indices: Buffer,
    pub index_count: u32,
    /// The shells drawn: N (`fur.layers`), from the last uniforms written.
    pub layers: u32,
    pub fur_uniforms: Buffer,
    mask: Texture,
    pub views: [TextureView; 5],
    pub sampler: Sampler,
}

fn texture(
    (device, queue): (&RenderDevice, &RenderQueue),
    label: &'static str,
    (width, height, layers, levels): (u32, u32, u32, u32),
    format: TextureFormat,
    data: &[u8],
) -> Texture {
    device.create_texture_with_data(
        queue,
        &TextureDescriptor {
            label: Some(label),
            size: Extent3d { width, height, depth_or_array_layers: layers },
            mip_level_count: levels,
            sample_count: 1,
            dimension: TextureDimension::D2,
            format,
            usage: TextureUsages::TEXTURE_BINDING | TextureUsages::COPY_DST,
            view_formats: &[],
        },
        // Every layer's level 0, then every layer's level 1, …: how the fur texture stores its mips.
        TextureDataOrder::MipMajor,
        data,
    )
}

fn view(texture: &Texture, dimension: TextureViewDimension) -> TextureView {
    texture.create_view(&TextureViewDescriptor { dimension: Some(dimension), ..Default::default() })
}

impl GpuFur {
    pub fn new(gpu: (&RenderDevice, &RenderQueue), assets: &FurAssets, generation: u64) -> GpuFur {
        let (device, _) = gpu;
        let buffer = |label, contents: &[u8], usage| {
            device.create_buffer_with_data(&BufferInitDescriptor { label: Some(label), contents, usage })
        };
        let mesh = &assets.mesh;
        let rest = si::mesh_vertices(mesh);
        let vertices =
            buffer("pelage mesh", bytemuck::cast_slice(&rest), BufferUsages::VERTEX | BufferUsages::COPY_DST);
        let still = vec![si::StrandVertex::default(); mesh.positions.len()];
        let strands = buffer(
            "pelage strands",
            bytemuck::cast_slice(&still),
            BufferUsages::VERTEX | BufferUsages::COPY_DST,
        );
        let groom_vertices = si::groom_vertices(&assets.groom, mesh);
        let groom = buffer("pelage groom", bytemuck::cast_slice(&groom_vertices), BufferUsages::VERTEX);
        let indices = buffer("pelage indices", bytemuck::cast_slice(&mesh.indices), BufferUsages::INDEX);
        let fur_uniforms = buffer(
            "pelage fur uniforms",
            bytemuck::bytes_of(&si::FurUniforms::default()),
            BufferUsages::UNIFORM | BufferUsages::COPY_DST,
        );
        let geo = &assets.geometry_texture;
        let (levels, alpha_rank) = geo.alpha_rank_levels();
        let geometry = texture(
            gpu,
            "pelage fur geometry",
            (geo.size, geo.size, geo.layers, levels),
            TextureFormat::Rg8Unorm,
            &alpha_rank,
        );
        let c = &assets.color_texture;
        let color = texture(
            gpu,
            "pelage fur colour",
            (c.width, c.height, 1, 1),
            TextureFormat::Rgba8UnormSrgb,
            &c.rgba,
        );
        let n = assets.mask_size;
        let dry = vec![0u8; (n * n * 16) as usize];
        let mask = texture(gpu, "pelage wetness mask", (n, n, 1, 1), TextureFormat::Rgba32Float, &dry);
        let (w, h, texels) = si::groom_fragment_texels(&assets.groom);
        let fragment = texture(gpu, "pelage groom maps", (w, h, 1, 1), TextureFormat::Rgba16Float, &texels);
        let (w, h, tip_texels) = assets.groom.tip_texels();
        let tip = texture(gpu, "pelage tip colour", (w, h, 1, 1), TextureFormat::Rgba8UnormSrgb, &tip_texels);
        let sampler = device.create_sampler(&SamplerDescriptor {
            label: Some("pelage repeat"),
            address_mode_u: AddressMode::Repeat,
            address_mode_v: AddressMode::Repeat,
            mag_filter: FilterMode::Linear,
            min_filter: FilterMode::Linear,
            mipmap_filter: MipmapFilterMode::Linear,
            ..Default::default()
        });
        let d2 = TextureViewDimension::D2;
        GpuFur {
            generation,
            vertices,
            rest,
            posed: Vec::new(),
            strands,
            groom,
            indices,
            index_count: mesh.indices.len() as u32,
            layers: 0,
            fur_uniforms,
            views: [
                view(&color, d2),
                view(&geometry, TextureViewDimension::D2Array),
                view(&mask, d2),
                view(&fragment, d2),
                view(&tip, d2),
            ],
            mask,
            sampler,
        }
    }

    /// This frame's strands and fur uniforms, the posed surface of a skinned mesh, and the part
    /// of the mask that changed.
    pub fn write(&mut self, queue: &RenderQueue, frame: &Frame<'_>) {
        let Frame { tips, uniforms, mask, surface } = *frame;
        queue.write_buffer(&self.strands, 0, bytemuck::cast_slice(tips));
        if let Some(surface) = surface {
            si::pose_vertices(&self.rest, surface, &mut self.posed);
            queue.write_buffer(&self.vertices, 0, bytemuck::cast_slice(&self.posed));
        }
        queue.write_buffer(&self.fur_uniforms, 0, bytemuck::bytes_of(uniforms));
        self.layers = uniforms.layer_count;
        if let Some(MaskPatch { rect, texels }) = mask {
            let width = rect.x1 - rect.x0;
            queue.write_texture(
                TexelCopyTextureInfo {
                    texture: &self.mask,
                    mip_level: 0,
                    origin: Origin3d { x: rect.x0, y: rect.y0, z: 0 },
                    aspect: TextureAspect::All,
                },
                bytemuck::cast_slice(texels),
                TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(width * 16), rows_per_image: None },
                Extent3d { width, height: rect.y1 - rect.y0, depth_or_array_layers: 1 },
            );
        }
    }

    /// Bind group 0 for one view: its uniforms, then this fur's uniforms and textures.
    pub fn bind_group(
        &self,
        device: &RenderDevice,
        layout: &BindGroupLayout,
        view_uniforms: &Buffer,
    ) -> BindGroup {
        let [color, geometry, mask, groom, tip] = &self.views;
        device.create_bind_group(
            "pelage fur",
            layout,
            &[
                BindGroupEntry { binding: si::BINDING_VIEW, resource: view_uniforms.as_entire_binding() },
                BindGroupEntry { binding: si::BINDING_FUR, resource: self.fur_uniforms.as_entire_binding() },
                BindGroupEntry {
                    binding: si::BINDING_COLOR_TEXTURE,
                    resource: BindingResource::TextureView(color),
                },
                BindGroupEntry {
                    binding: si::BINDING_GEOMETRY_TEXTURE,
                    resource: BindingResource::TextureView(geometry),
                },
                BindGroupEntry {
                    binding: si::BINDING_SAMPLER,
                    resource: BindingResource::Sampler(&self.sampler),
                },
                BindGroupEntry {
                    binding: si::BINDING_WETNESS_MASK,
                    resource: BindingResource::TextureView(mask),
                },
                BindGroupEntry {
                    binding: si::BINDING_GROOM_TEXTURE,
                    resource: BindingResource::TextureView(groom),
                },
                BindGroupEntry {
                    binding: si::BINDING_TIP_TEXTURE,
                    resource: BindingResource::TextureView(tip),
                },
            ],
        )
    }
}
