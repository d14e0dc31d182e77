//! Pelage: real-time fur that curls, gets wet, clumps and dries, drawn as texture layers (shells) on
//! wgpu, after Silva, Bando, Chen and Nishita, *Curling and Clumping Fur Represented by Texture
//! Layers* (CGI 2010).
//!
//! The library never assumes a window: give [`FurRenderer`] a device, a queue and a target format,
//! and it records its passes into your encoder. [`render_image`] does the whole job offscreen.
//!
//! ```no_run
//! use pelage::{core::mesh::{torus, TorusParams}, Config, FurAssets, GpuContext};
//!
//! let ctx = GpuContext::headless()?;
//! let config = Config::default();
//! let assets = FurAssets::prepare(torus(&TorusParams::default())?, &config)?;
//! let image = pelage::render_image(&ctx, &assets, &config)?;
//! assert_eq!(image.rgba.len(), (image.width * image.height * 4) as usize);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

/// The README's library example, compiled as a doc test so it cannot rot.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

pub mod context;
pub mod error;
mod fragment_count;
/// The uniforms of one frame (from `pelage_core`, which every host shares).
pub use pelage_core::shader_interface as frame_uniforms;
mod gpu_timer;
mod groom_upload;
pub mod offscreen;
mod offscreen_target;
pub mod passes;
pub mod plan;
pub mod readback;
pub mod renderer;
mod resources;
mod shadow_maps;
pub mod uniforms;

pub use glam;
pub use pelage_core as core;
pub use pelage_core::{Camera, Config, FrameView, FurAssets, Mesh};

pub use context::{DeviceError, GpuContext, GpuError};
pub use error::RenderError;
pub use offscreen::{
    render_image, render_still, render_still_at, DrawnFrame, OffscreenRenderer, OffscreenTarget,
    RenderTimings, RenderedImage,
};
pub use passes::TargetDesc;
pub use renderer::{FrameTarget, FurRenderer};

/// The offscreen colour format: 8-bit sRGB, so shading happens in linear light and is encoded once.
pub const OUTPUT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The depth buffer's format, Pelage's own targets and the light's maps alike.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
