//! How the fur is drawn, on the CPU side: the camera, the layer LOD and the shells' order, fins,
//! the light's self-shadowing, and the CPU references (Kajiya-Kay shading, the continuum
//! reference) that the GPU passes are held to.

pub mod camera;
pub mod fins;
pub mod lod;
pub mod reference;
pub mod shading;
pub mod shadow;
pub mod shell_order;
