//! Textures made from or overwritten with CPU bytes: the fur's own, the groom's, the fins'.

use wgpu::util::DeviceExt as _;

/// A sampled texture of `format` made with `data`: `mip_level_count` levels, mip-major.
pub(crate) fn upload_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    size: wgpu::Extent3d,
    format: wgpu::TextureFormat,
    (mip_level_count, data): (u32, &[u8]),
) -> wgpu::Texture {
    device.create_texture_with_data(
        queue,
        &wgpu::TextureDescriptor {
            label: Some(label),
            size,
            mip_level_count,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        // Every layer's level 0, then every layer's level 1, …: how the fur texture stores its mips.
        wgpu::util::TextureDataOrder::MipMajor,
        data,
    )
}

/// Overwrites all of a 2D texture's level 0 with `data` (`texel_bytes` per texel).
pub(crate) fn write_whole(queue: &wgpu::Queue, texture: &wgpu::Texture, data: &[u8], texel_bytes: u32) {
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
