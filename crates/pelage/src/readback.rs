//! Copying a 4-byte-per-texel texture back to memory: one buffer with rows padded to wgpu's copy
//! alignment, read out tightly packed. The offscreen target and the viewer's screenshots share it.

/// A mappable buffer for one `width` × `height` texture of 4-byte texels.
pub struct Readback {
    buffer: wgpu::Buffer,
    width: u32,
    height: u32,
    padded_row: u32,
}

impl Readback {
    /// A buffer that holds a `width` × `height` RGBA8 picture, rows padded as copies need.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Readback {
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("pelage read-back"),
            size: padded_row as u64 * height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Readback { buffer, width, height, padded_row }
    }

    /// Records the copy of `texture` (this size, 4 bytes a texel) into the buffer.
    pub fn copy_from(&self, encoder: &mut wgpu::CommandEncoder, texture: &wgpu::Texture) {
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: None,
                },
            },
            wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
        );
    }

    /// Waits for the copy and returns the texels tightly packed, top row first.
    pub fn read(&self, device: &wgpu::Device) -> Result<Vec<u8>, crate::error::RenderError> {
        use crate::error::RenderError;
        let slice = self.buffer.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::DeviceLost { doing: "reading back", detail: e.to_string() })?;
        let mut out = Vec::with_capacity((self.width * self.height * 4) as usize);
        {
            let mapped = slice.get_mapped_range().map_err(|e| RenderError::Map(e.to_string()))?;
            for row in mapped.chunks(self.padded_row as usize) {
                out.extend_from_slice(&row[..(self.width * 4) as usize]);
            }
        }
        self.buffer.unmap();
        Ok(out)
    }
}

/// A whole buffer's contents as f32s (it needs COPY_SRC): copied, waited for, mapped.
pub fn read_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
) -> Result<Vec<f32>, crate::error::RenderError> {
    use crate::error::RenderError;
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("pelage buffer read-back"),
        size: buffer.size(),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, buffer.size());
    queue.submit([encoder.finish()]);
    let slice = staging.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::DeviceLost { doing: "reading back", detail: e.to_string() })?;
    let out = bytemuck::cast_slice(&slice.get_mapped_range().map_err(|e| RenderError::Map(e.to_string()))?)
        .to_vec();
    staging.unmap();
    Ok(out)
}
