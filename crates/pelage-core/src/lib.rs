//! The CPU side of Pelage: everything that needs no GPU (meshes, fur textures, layer offsets, camera,
//! configuration). The `pelage` crate adds the wgpu passes on top.

#![deny(missing_docs)]

pub mod animation;
pub mod assets;
pub mod camera;
pub mod color_texture;
pub mod config;
mod config_load;
mod config_toml;
pub mod dynamics;
pub mod files;
pub mod fins;
pub mod fur_texture;
pub mod groom;
pub mod lod;
pub mod mesh;
pub mod output;
pub mod picture;
pub mod raster;
pub mod reference;
pub mod rng;
pub mod scenario;
pub mod shader_interface;
pub mod shading;
pub mod shadow;
pub mod shell_order;
pub mod shells;
#[doc(hidden)]
pub mod test_models;
pub mod tunables;
/// A clock that also runs in a browser (`std::time::Instant` panics on wasm32-unknown-unknown).
pub use web_time::Instant;
pub mod wetness;
pub mod work;

pub use glam;

pub use assets::FurAssets;
pub use camera::{Camera, CameraConfig, FrameView};
pub use color_texture::ColorTexture;
pub use config::Config;
pub use fur_texture::{generate_fur_texture, FurGeometryTexture, FurTextureParams};
pub use mesh::{Bounds, Mesh, MeshError};
