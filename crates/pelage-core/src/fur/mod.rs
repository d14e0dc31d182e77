//! The fur model (docs/METHOD.md): the fur geometry texture, layer offsets (β, φ, curls), strand
//! dynamics, wetness, droplets and clumps, grooming, the scenario that drives them, and the assets
//! the renderer uploads.

pub mod assets;
pub mod dynamics;
pub mod fur_texture;
pub mod groom;
pub mod scenario;
pub mod shells;
pub mod solid_coat;
pub mod wetness;
