//! Assets in: the files a user or a model names, read within bounds — meshes (OBJ, PLY, glTF, the
//! procedural torus), their UVs and unwrap, animation rigs, pictures and the fur colour texture —
//! and the test meshes. Nothing here knows the fur.

pub mod animation;
pub mod color_texture;
pub mod files;
pub mod mesh;
pub mod picture;
pub mod raster;
#[doc(hidden)]
pub mod test_models;
