//! Pelage: real-time fur that curls, gets wet, clumps and dries, drawn as texture layers (shells) on
//! wgpu, after Silva, Bando, Chen and Nishita, *Curling and Clumping Fur Represented by Texture
//! Layers* (CGI 2010).
//!
//! The library never assumes a window: give [`FurRenderer`] a device, a queue and a target format,
//! and it records its passes into your encoder. [`render_image`] does the whole job offscreen.
//!
//! ```no_run
//! use pelage::{core::input::mesh::{torus, TorusParams}, Config, FurAssets, GpuContext};
//!
//! let ctx = GpuContext::headless()?;
//! let config = Config::default();
//! let assets = FurAssets::prepare(torus(&TorusParams::default())?, &config)?;
//! let image = pelage::render_image(&ctx, &assets, &config)?;
//! assert_eq!(image.rgba.len(), (image.width * image.height * 4) as usize);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![deny(missing_docs)]

/// The README's library example, compiled as a doc test so it cannot rot.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

mod buffer_upload;
pub mod context;
pub mod error;
mod formats;
mod fragment_count;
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
mod texture_upload;
pub mod vertex_layouts;

pub use glam;
pub use pelage_core as core;
pub use pelage_core::{Camera, Config, FrameView, FurAssets, Mesh};

pub use context::{DeviceError, GpuContext, GpuError};
pub use error::RenderError;
pub use formats::{DEPTH_FORMAT, OUTPUT_FORMAT};
pub use offscreen::{
    render_image, render_still, render_still_at, DrawnFrame, OffscreenRenderer, OffscreenTarget,
    RenderTimings, RenderedImage, StillFrames,
};
pub use passes::TargetDesc;
pub use renderer::{FrameTarget, FurRenderer};
