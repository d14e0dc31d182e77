//! The CPU side of Pelage: everything that needs no GPU (meshes, fur textures, layer offsets, camera,
//! configuration). The `pelage` crate adds the wgpu passes on top.

#![deny(missing_docs)]

pub mod drawing;
pub mod fur;
pub mod input;
pub mod output;
pub mod rng;
pub mod settings;
pub mod shader_interface;
/// A clock that also runs in a browser (`std::time::Instant` panics on wasm32-unknown-unknown).
pub use web_time::Instant;

pub use glam;

pub use drawing::camera::{Camera, CameraConfig, FrameView};
pub use fur::assets::FurAssets;
pub use fur::fur_texture::{generate_fur_texture, FurGeometryTexture, FurTextureParams};
pub use input::color_texture::ColorTexture;
pub use input::mesh::{Bounds, Mesh, MeshError};
pub use settings::config::Config;
