//! The groom on the GPU: the per-vertex buffer (length, comb, curl), the fragment texture
//! (length, density, clumpiness, as half floats) and the tip colour.

use pelage_core::groom::{Changed, Groom, MapKind};
use pelage_core::Mesh;
use wgpu::util::DeviceExt as _;

use crate::uniforms::GroomVertex;

/// An f32 as IEEE half-float bits, rounded to nearest even (what Rgba16Float textures hold).
pub fn f16_bits(v: f32) -> u16 {
    let bits = v.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let a = v.abs();
    if a.is_nan() {
        return sign | 0x7e00;
    }
    if a >= 65520.0 {
        return sign | 0x7c00;
    }
    if a < 6.103_515_6e-5 {
        // Subnormal halves: multiples of 2⁻²⁴.
        return sign | (a * 16_777_216.0).round() as u16;
    }
    let a_bits = a.to_bits();
    let exponent = ((a_bits >> 23) as i32 - 127 + 15) as u32;
    let mantissa = a_bits & 0x7f_ffff;
    let mut half = (exponent << 10) | (mantissa >> 13);
    let rest = mantissa & 0x1fff;
    if rest > 0x1000 || (rest == 0x1000 && half & 1 == 1) {
        half += 1;
    }
    sign | half as u16
}

pub fn groom_vertices(groom: &Groom, mesh: &Mesh) -> Vec<GroomVertex> {
    groom
        .vertex_values(mesh)
        .into_iter()
        .map(|[length, x, y, curl]| GroomVertex { length, lean: [x, y], curl })
        .collect()
}

/// The fragment maps as Rgba16Float texels and their size; a 1×1 neutral texel without maps.
fn fragment_texels(groom: &Groom) -> (u32, u32, Vec<u8>) {
    let (w, h, texels) = groom.fragment_texels().unwrap_or((1, 1, vec![[1.0; 4]]));
    (w, h, texels.iter().flatten().flat_map(|&v| f16_bits(v).to_le_bytes()).collect())
}

/// The groom's GPU copies, rebuilt or rewritten when a brush changes it.
pub struct GroomTextures {
    pub vertex_buffer: wgpu::Buffer,
    pub fragment: wgpu::Texture,
    pub tip: wgpu::Texture,
}

fn texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    (width, height, data): (u32, u32, Vec<u8>),
    format: wgpu::TextureFormat,
) -> wgpu::Texture {
    let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
    crate::resources::upload_texture(device, queue, label, size, format, (1, &data))
}

impl GroomTextures {
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, groom: &Groom, mesh: &Mesh) -> GroomTextures {
        let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("pelage groom vertices"),
            contents: bytemuck::cast_slice(&groom_vertices(groom, mesh)),
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::STORAGE,
        });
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
                write_whole(queue, target, &texels.2, format.block_copy_size(None).unwrap_or(4));
            }
        };
        if changed.any(&[MapKind::Length, MapKind::Density, MapKind::Clumpiness]) {
            rewrite(&mut self.fragment, fragment_texels(groom), F::Rgba16Float, "pelage groom");
        }
        if changed.map(MapKind::TipColor) {
            rewrite(&mut self.tip, groom.tip_texels(), F::Rgba8UnormSrgb, "pelage tip colour");
        }
        remade
    }
}

/// Overwrites all of a 2D texture's level 0 with `data` (`texel_bytes` per texel).
pub fn write_whole(queue: &wgpu::Queue, texture: &wgpu::Texture, data: &[u8], texel_bytes: u32) {
    queue.write_texture(
        texture.as_image_copy(),
        data,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(texture.width() * texel_bytes),
            rows_per_image: None,
        },
        texture.size(),
    );
}

#[cfg(test)]
mod tests {
    use super::f16_bits;

    #[test]
    fn half_floats_round_to_nearest() {
        assert_eq!(f16_bits(1.0), 0x3c00);
        assert_eq!(f16_bits(0.5), 0x3800);
        assert_eq!(f16_bits(0.0), 0);
        assert_eq!(f16_bits(-2.0), 0xc000);
        assert_eq!(f16_bits(65504.0), 0x7bff);
        assert_eq!(f16_bits(1e6), 0x7c00);
        assert_eq!(f16_bits(1.0 / 3.0), 0x3555);
        assert_eq!(f16_bits(2f32.powi(-24)), 1, "the smallest subnormal");
    }
}
