//! The texture formats of Pelage's own targets (a host's target may be any colour format).

/// The offscreen colour format: 8-bit sRGB, so shading happens in linear light and is encoded once.
pub const OUTPUT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The depth buffer's format, Pelage's own targets and the light's maps alike.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
