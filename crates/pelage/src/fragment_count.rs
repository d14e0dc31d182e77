//! How many shell fragments a frame draws, from occlusion queries around each shell draw (issue
//! 18: what drawing front to back saves): the samples that pass the depth test and are not
//! discarded. Occlusion queries, not pipeline statistics: lavapipe counts a fragment-shader
//! invocation before its depth test, so rejected fragments counted as shaded (measured: the
//! same 29.06 M both ways at 64 layers).

use std::sync::atomic::{AtomicU32, Ordering};

/// One query per shell draw: a frame draws its shells in one draw back to front, in one per
/// batch front to back.
const QUERIES: u32 = pelage_core::fur::shells::MAX_LAYERS + 1;

pub struct FragmentCounter {
    queries: wgpu::QuerySet,
    resolved: wgpu::Buffer,
    readback: wgpu::Buffer,
    /// Queries begun since `start`.
    used: AtomicU32,
}

impl FragmentCounter {
    pub fn new(device: &wgpu::Device) -> FragmentCounter {
        let queries = device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("pelage shell fragments"),
            ty: wgpu::QueryType::Occlusion,
            count: QUERIES,
        });
        let buffer = |usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("pelage shell fragments"),
                size: u64::from(QUERIES) * 8,
                usage,
                mapped_at_creation: false,
            })
        };
        let resolved = buffer(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC);
        let readback = buffer(wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ);
        FragmentCounter { queries, resolved, readback, used: 0.into() }
    }

    /// What a render pass that counts needs in its descriptor.
    pub fn query_set(&self) -> &wgpu::QuerySet {
        &self.queries
    }

    /// A new frame: its draws count from the first query again.
    pub fn start(&self) {
        self.used.store(0, Ordering::Relaxed);
    }

    /// Counts the fragments `draw` draws in `pass` (begun with `query_set`).
    pub fn count(&self, pass: &mut wgpu::RenderPass<'_>, draw: impl FnOnce(&mut wgpu::RenderPass<'_>)) {
        let index = self.used.load(Ordering::Relaxed);
        if index >= QUERIES {
            return draw(pass);
        }
        pass.begin_occlusion_query(index);
        draw(pass);
        pass.end_occlusion_query();
        self.used.store(index + 1, Ordering::Relaxed);
    }

    /// Records the copy of this frame's counts out of the query set (after its passes).
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        let used = self.used.load(Ordering::Relaxed);
        if used > 0 {
            encoder.resolve_query_set(&self.queries, 0..used, &self.resolved, 0);
            encoder.copy_buffer_to_buffer(&self.resolved, 0, &self.readback, 0, u64::from(used) * 8);
        }
    }

    /// The frame's shell fragments drawn, once the submission that resolved them has finished.
    pub fn read(&self, device: &wgpu::Device) -> Option<u64> {
        let bytes = u64::from(self.used.load(Ordering::Relaxed)) * 8;
        if bytes == 0 {
            return Some(0);
        }
        let slice = self.readback.slice(..bytes);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        device.poll(wgpu::PollType::wait_indefinitely()).ok()?;
        let total = {
            let view = slice.get_mapped_range().ok()?;
            view.chunks_exact(8).map(|c| u64::from_le_bytes(c.try_into().expect("8 bytes"))).sum()
        };
        self.readback.unmap();
        Some(total)
    }
}

/// Runs `draw`, counting its fragments where a counter is on.
pub fn counted(
    counter: Option<&FragmentCounter>,
    pass: &mut wgpu::RenderPass<'_>,
    draw: impl FnOnce(&mut wgpu::RenderPass<'_>),
) {
    match counter {
        Some(counter) => counter.count(pass, draw),
        None => draw(pass),
    }
}
