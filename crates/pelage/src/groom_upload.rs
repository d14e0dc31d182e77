//! The groom on the GPU: the per-vertex buffer (length, comb, curl), the fragment texture
//! (length, density, clumpiness, as half floats) and the tip colour (their texels from
//! `pelage_core::shader_interface`).

use pelage_core::fur::groom::{Changed, Groom, MapKind};
use pelage_core::Mesh;

use pelage_core::shader_interface::{groom_fragment_texels as fragment_texels, groom_vertices};

/// The groom's GPU copies, rebuilt or rewritten when a brush changes it.
pub struct GroomTextures {
    pub vertex_buffer: wgpu::Buffer,
    pub fragment: wgpu::Texture,
    pub tip: wgpu::Texture,
    /// `fragment` holds the length, density and clumpiness maps (else a neutral 1 × 1): the fur's
    /// passes then take their `groomed` variant.
    pub maps: bool,
}

fn texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    (width, height, data): (u32, u32, Vec<u8>),
    format: wgpu::TextureFormat,
) -> wgpu::Texture {
    let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
    crate::texture_upload::upload_texture(device, queue, label, size, format, (1, &data))
}

impl GroomTextures {
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, groom: &Groom, mesh: &Mesh) -> GroomTextures {
        let vertex_buffer = crate::buffer_upload::buffer_with(
            device,
            queue,
            "pelage groom vertices",
            bytemuck::cast_slice(&groom_vertices(groom, mesh)),
            wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::STORAGE,
        );
        GroomTextures {
            vertex_buffer,
            fragment: texture(
                device,
                queue,
                "pelage groom",
                fragment_texels(groom),
                wgpu::TextureFormat::Rgba16Float,
            ),
            tip: texture(
                device,
                queue,
                "pelage tip colour",
                groom.tip_texels(),
                wgpu::TextureFormat::Rgba8UnormSrgb,
            ),
            maps: groom.has_fragment_maps(),
        }
    }

    /// Rewrites what `changed` says from `groom`: the vertex buffer for length, comb or curl, the
    /// fragment texture for length, density or clumpiness, the tip colour for its map. True when
    /// a texture had to be remade at another size (the bind group must then be rebuilt).
    pub fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        (groom, mesh): (&Groom, &Mesh),
        changed: Changed,
    ) -> bool {
        use wgpu::TextureFormat as F;
        if changed.any(&[MapKind::Length, MapKind::Direction, MapKind::Curl]) {
            queue.write_buffer(&self.vertex_buffer, 0, bytemuck::cast_slice(&groom_vertices(groom, mesh)));
        }
        let mut remade = false;
        let mut rewrite = |target: &mut wgpu::Texture, texels: (u32, u32, Vec<u8>), format: F, label| {
            if (target.width(), target.height()) != (texels.0, texels.1) {
                *target = texture(device, queue, label, texels, format);
                remade = true;
            } else {
                crate::texture_upload::write_whole(
                    queue,
                    target,
                    &texels.2,
                    format.block_copy_size(None).unwrap_or(4),
                );
            }
        };
        if changed.any(&[MapKind::Length, MapKind::Density, MapKind::Clumpiness]) {
            rewrite(&mut self.fragment, fragment_texels(groom), F::Rgba16Float, "pelage groom");
        }
        self.maps = groom.has_fragment_maps();
        if changed.map(MapKind::TipColor) {
            rewrite(&mut self.tip, groom.tip_texels(), F::Rgba8UnormSrgb, "pelage tip colour");
        }
        remade
    }
}
