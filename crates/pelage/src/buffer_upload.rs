//! Buffers made with their contents. `create_buffer_init` maps a buffer at creation and panics
//! when the device could not make it (out of memory); here it is made unmapped and filled through
//! the queue, so a buffer too big for the device is an error in the caller's error scope
//! (`RenderError::OutOfMemory`), never a panic.

/// A buffer of `usage` (and `COPY_DST`) holding `contents`.
pub(crate) fn buffer_with(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    contents: &[u8],
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    let align = wgpu::COPY_BUFFER_ALIGNMENT;
    let size = (contents.len() as u64).next_multiple_of(align).max(align);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let whole = contents.len() as u64 / align * align;
    if whole > 0 {
        queue.write_buffer(&buffer, 0, &contents[..whole as usize]);
    }
    if whole < contents.len() as u64 {
        let mut tail = [0u8; wgpu::COPY_BUFFER_ALIGNMENT as usize];
        tail[..contents.len() - whole as usize].copy_from_slice(&contents[whole as usize..]);
        queue.write_buffer(&buffer, whole, &tail);
    }
    buffer
}
