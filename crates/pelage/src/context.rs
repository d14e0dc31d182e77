//! The headless GPU context shared by the CLI, the tests and the benchmark. The adapter comes from
//! the environment (`WGPU_BACKEND`, `WGPU_ADAPTER_NAME`), falling back to any adapter, CPU ones too.

use std::fmt::Write as _;

/// Why no GPU context could be opened.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No adapter at all.
    #[error("no GPU adapter found{backends}. Install a Vulkan driver (Debian/Ubuntu: `apt-get install mesa-vulkan-drivers`, which runs on the CPU) or try WGPU_BACKEND=gl")]
    NoAdapter {
        /// The backends `WGPU_BACKEND` allowed, in words (empty: all).
        backends: String,
    },
    /// `WGPU_ADAPTER_NAME` named none of the adapters there are.
    #[error("WGPU_ADAPTER_NAME={wanted} matches no adapter; available: {available}")]
    NoMatchingAdapter {
        /// The name asked for.
        wanted: String,
        /// The adapters there are, by name.
        available: String,
    },
    /// The adapter would not open a device.
    #[error("the adapter refused to open a device: {0}")]
    Device(String),
}

/// An error the device raised outside any error scope (`GpuContext::take_error`).
#[derive(Debug, Clone, PartialEq)]
pub struct DeviceError {
    /// It was an out-of-memory error (else a validation or internal one).
    pub out_of_memory: bool,
    /// The device's own words.
    pub message: String,
}

/// An instance, adapter, device and queue, with nothing tied to a window.
pub struct GpuContext {
    /// The instance the adapter came from.
    pub instance: wgpu::Instance,
    /// The adapter in use.
    pub adapter: wgpu::Adapter,
    /// The device Pelage draws with.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The first error the device raised outside any error scope since the last `take_error`
    /// (a device Pelage opened; one handed in keeps its owner's handler).
    errors: std::sync::Arc<std::sync::Mutex<Option<DeviceError>>>,
}

fn device_kind(kind: wgpu::DeviceType) -> &'static str {
    match kind {
        wgpu::DeviceType::DiscreteGpu => "discrete GPU",
        wgpu::DeviceType::IntegratedGpu => "integrated GPU",
        wgpu::DeviceType::VirtualGpu => "virtual GPU",
        wgpu::DeviceType::Cpu => "CPU",
        wgpu::DeviceType::Other => "other device",
    }
}

/// The adapter line with what the driver strings repeat of the name left out.
fn summary_line(name: &str, backend: &str, kind: &str, driver: &str, driver_info: &str) -> String {
    let mut parts = vec![name.to_string(), backend.to_string(), kind.to_string()];
    if !driver.is_empty() && !name.contains(driver) {
        parts.push(driver.to_string());
    }
    // Drop parenthesised groups of the driver info that the name already says ("(LLVM 15.0.6)").
    let mut info = driver_info.to_string();
    while let Some(open) = info.find('(') {
        let Some(close) = info[open..].find(')').map(|c| open + c) else { break };
        if !name.contains(info[open + 1..close].trim()) {
            break;
        }
        info.replace_range(open..=close, "");
    }
    let info = info.split_whitespace().collect::<Vec<_>>().join(" ");
    if !info.is_empty() && !parts.iter().any(|p| p.contains(&info)) {
        parts.push(info);
    }
    parts.join(", ")
}

/// Real GPUs before virtual and CPU ones; Vulkan before GL among equals.
fn preference(info: &wgpu::AdapterInfo) -> (u8, u8) {
    let kind = match info.device_type {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    };
    (kind, u8::from(info.backend != wgpu::Backend::Vulkan))
}

impl GpuContext {
    /// Opens the best adapter the environment allows.
    pub fn headless() -> Result<GpuContext, GpuError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        GpuContext::with_instance(instance, None)
    }

    /// Opens the best adapter of `instance` the environment allows that can present to `surface`
    /// (a window's), when one is given.
    pub fn with_instance(
        instance: wgpu::Instance,
        surface: Option<&wgpu::Surface>,
    ) -> Result<GpuContext, GpuError> {
        let backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::all());
        let mut adapters = pollster::block_on(instance.enumerate_adapters(backends));
        adapters.retain(|a| surface.is_none_or(|s| a.is_surface_supported(s)));
        if let Ok(wanted) = std::env::var("WGPU_ADAPTER_NAME") {
            let available = adapters.iter().map(|a| a.get_info().name).collect::<Vec<_>>().join(", ");
            adapters.retain(|a| a.get_info().name.to_lowercase().contains(&wanted.to_lowercase()));
            if adapters.is_empty() {
                return Err(GpuError::NoMatchingAdapter { wanted, available });
            }
        }
        adapters.sort_by_key(|a| preference(&a.get_info()));
        let adapter = adapters.into_iter().next().ok_or_else(|| GpuError::NoAdapter {
            backends: std::env::var("WGPU_BACKEND")
                .map(|b| format!(" for WGPU_BACKEND={b}"))
                .unwrap_or_default(),
        })?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("pelage"),
            // Timestamps let the benchmark read GPU time; nothing else needs a feature.
            required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| GpuError::Device(e.to_string()))?;
        let ctx = GpuContext::from_parts(instance, adapter, device, queue);
        // Errors no scope catches (a frame's staging memory, say) are kept for the next frame to
        // return as a `RenderError`, instead of wgpu's default handler panicking.
        let slot = ctx.errors.clone();
        ctx.device.on_uncaptured_error(std::sync::Arc::new(move |error| {
            let out_of_memory = matches!(error, wgpu::Error::OutOfMemory { .. });
            let mut first = slot.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
            first.get_or_insert(DeviceError {
                out_of_memory,
                message: pelage_core::input::picture::one_line(&error),
            });
        }));
        Ok(ctx)
    }

    /// A context around a device someone else opened (an engine's, a web page's): its errors
    /// outside scopes stay with its owner's handler.
    pub fn from_parts(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> GpuContext {
        GpuContext { instance, adapter, device, queue, errors: Default::default() }
    }

    /// The first error the device raised outside any error scope since the last call, if any.
    pub fn take_error(&self) -> Option<DeviceError> {
        self.errors.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).take()
    }

    /// One line: the adapter, backend, device type and driver, each said once
    /// ("llvmpipe (LLVM 15.0.6, 256 bits), Vulkan, CPU, Mesa 22.3.6").
    pub fn adapter_summary(&self) -> String {
        let info = self.adapter.get_info();
        summary_line(
            &info.name,
            &format!("{:?}", info.backend),
            device_kind(info.device_type),
            &info.driver,
            &info.driver_info,
        )
    }

    /// What `pelage info` prints: the adapter, its driver and the limits that bound a render.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        let limits = self.adapter.limits();
        let mut out = String::new();
        let _ = writeln!(out, "adapter:  {}", info.name);
        let _ = writeln!(out, "backend:  {:?}", info.backend);
        let _ = writeln!(out, "type:     {:?}", info.device_type);
        let _ = writeln!(out, "driver:   {} {}", info.driver, info.driver_info);
        let _ = writeln!(
            out,
            "limits:   2D textures up to {} px, {} array layers, buffers up to {} MiB, {} vertex buffers",
            limits.max_texture_dimension_2d,
            limits.max_texture_array_layers,
            limits.max_buffer_size >> 20,
            limits.max_vertex_buffers
        );
        let _ = writeln!(
            out,
            "msaa 4x:  {}",
            if supports_msaa4(&self.adapter, crate::formats::OUTPUT_FORMAT) { "yes" } else { "no" }
        );
        let timestamps = self.device.features().contains(wgpu::Features::TIMESTAMP_QUERY);
        let _ = writeln!(
            out,
            "timers:   {}",
            if timestamps { "GPU timestamp queries" } else { "none (wall time)" }
        );
        out
    }
}

/// Whether `format` (and the depth format) can be rendered with 4 samples.
pub fn supports_msaa4(adapter: &wgpu::Adapter, format: wgpu::TextureFormat) -> bool {
    [format, crate::formats::DEPTH_FORMAT]
        .iter()
        .all(|&f| adapter.get_texture_format_features(f).flags.sample_count_supported(4))
}

/// Whether `device`'s shaders can read a depth texture texel by texel (the light's maps). naga's
/// GLSL output cannot (`textureLoad` of a depth texture), so on GL and WebGL2 the fur is drawn
/// fully lit: no light maps, the shaders without `shadow_sample.wgsl`.
pub fn reads_depth_textures(device: &wgpu::Device) -> bool {
    device.adapter_info().backend != wgpu::Backend::Gl
}

/// Whether `device` runs on a CPU rasterizer: there a texture read per fragment costs far more
/// than per vertex (`ShadowReceivers::Auto`).
pub fn is_cpu_rasterizer(device: &wgpu::Device) -> bool {
    device.adapter_info().device_type == wgpu::DeviceType::Cpu
}

#[cfg(test)]
mod tests {
    use super::summary_line;

    #[test]
    fn the_adapter_line_says_each_thing_once() {
        let line = summary_line(
            "llvmpipe (LLVM 15.0.6, 256 bits)",
            "Vulkan",
            "CPU",
            "llvmpipe",
            "Mesa 22.3.6 (LLVM 15.0.6)",
        );
        assert_eq!(line, "llvmpipe (LLVM 15.0.6, 256 bits), Vulkan, CPU, Mesa 22.3.6");
        let gpu = summary_line("NVIDIA H100", "Vulkan", "discrete GPU", "NVIDIA", "570.86");
        assert_eq!(gpu, "NVIDIA H100, Vulkan, discrete GPU, 570.86");
        assert_eq!(summary_line("GPU", "Gl", "CPU", "", ""), "GPU, Gl, CPU");
    }
}
