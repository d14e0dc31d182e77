//! Meshes between Bevy and Pelage: a Bevy `Mesh` read into Pelage's (split at UV seams, given a
//! tangent frame), and Pelage's meshes (the procedural torus, a loaded file) as Bevy ones.

use bevy::asset::RenderAssetUsages;
use bevy::image::Image;
use bevy::mesh::{Indices, Mesh, PrimitiveTopology, VertexAttributeValues};
use bevy::render::render_resource::{Extent3d, TextureDimension, TextureFormat};
use pelage_core::input::mesh::RawMesh;

/// A Bevy mesh as Pelage's (split at UV seams, given a tangent frame), or why it cannot grow fur:
/// each message says what the mesh needs.
pub fn fur_mesh(mesh: &Mesh) -> Result<pelage_core::Mesh, String> {
    skinned_fur_mesh(mesh, None)
}

/// As `fur_mesh`, for a mesh Bevy skins with these inverse bind matrices: the result has the rig
/// (`skin::rig`) its fur is posed by.
pub fn skinned_fur_mesh(
    mesh: &Mesh,
    inverse_bindposes: Option<&[bevy::math::Mat4]>,
) -> Result<pelage_core::Mesh, String> {
    if mesh.primitive_topology() != PrimitiveTopology::TriangleList {
        return Err(format!("its topology is {:?}: fur grows on a triangle list", mesh.primitive_topology()));
    }
    let attribute = |id| {
        mesh.try_attribute_option(id)
            .map_err(|e| format!("{e}: keep the mesh in the main world (RenderAssetUsages::MAIN_WORLD)"))
    };
    let positions = match attribute(Mesh::ATTRIBUTE_POSITION)? {
        Some(VertexAttributeValues::Float32x3(p)) => p,
        _ => return Err("it has no Float32x3 positions".into()),
    };
    let normals = match attribute(Mesh::ATTRIBUTE_NORMAL)? {
        Some(VertexAttributeValues::Float32x3(n)) => Some(n.as_slice()),
        _ => None,
    };
    let uvs = match attribute(Mesh::ATTRIBUTE_UV_0)? {
        Some(VertexAttributeValues::Float32x2(uv)) => uv.as_slice(),
        _ => {
            return Err(
                "it has no UVs (ATTRIBUTE_UV_0): the fur and the wetness mask are laid out in UV space"
                    .into(),
            )
        }
    };
    let indices: Vec<u32> = match mesh.try_indices() {
        Ok(indices) => indices.iter().map(|i| i as u32).collect(),
        Err(_) => (0..positions.len() as u32).collect(),
    };
    let mut raw =
        RawMesh::from_indexed(positions, normals, Some(uvs), &indices).map_err(|e| e.to_string())?;
    if let Some(inverse_bindposes) = inverse_bindposes {
        raw = crate::skin::with_rig(mesh, raw, &indices, inverse_bindposes)?;
    }
    pelage_core::Mesh::from_raw(raw).map_err(|e| e.to_string())
}

/// A Pelage mesh as a Bevy one (positions, normals, the colour texture's UVs, triangles), in the
/// mesh's file units so the fur the plugin grows on it lines up.
pub fn bevy_mesh(mesh: &pelage_core::Mesh) -> Mesh {
    let units = mesh.units;
    let positions: Vec<[f32; 3]> = mesh.positions.iter().map(|&p| units.file_point(p).to_array()).collect();
    let normals: Vec<[f32; 3]> = mesh.normals.iter().map(|n| n.to_array()).collect();
    let uvs: Vec<[f32; 2]> = mesh.color_uvs.iter().map(|uv| uv.to_array()).collect();
    Mesh::new(PrimitiveTopology::TriangleList, RenderAssetUsages::default())
        .with_inserted_attribute(Mesh::ATTRIBUTE_POSITION, positions)
        .with_inserted_attribute(Mesh::ATTRIBUTE_NORMAL, normals)
        .with_inserted_attribute(Mesh::ATTRIBUTE_UV_0, uvs)
        .with_inserted_indices(Indices::U32(mesh.indices.clone()))
}

/// A mesh file through Pelage's readers (OBJ, OBJ.GZ, PLY, glTF; UVs unwrapped where it has none)
/// as a Bevy mesh; errors name the file and the fix, as the CLI's do.
pub fn load_mesh(path: &std::path::Path) -> Result<Mesh, pelage_core::MeshError> {
    pelage_core::Mesh::load(path).map(|mesh| bevy_mesh(&mesh))
}

/// The coat's colour texture as `Fur` with `config` colours its strands (the procedural coat of
/// `fur.texture.seed`, or `fur.color_texture`), for the skin's material so that skin seen between
/// clumps matches the fur.
pub fn coat_texture(config: &pelage_core::Config) -> Result<Image, String> {
    let coat = pelage_core::fur::assets::coat_colour(config, None).map_err(|e| e.to_string())?;
    Ok(Image::new(
        Extent3d { width: coat.width, height: coat.height, depth_or_array_layers: 1 },
        TextureDimension::D2,
        coat.rgba,
        TextureFormat::Rgba8UnormSrgb,
        RenderAssetUsages::default(),
    ))
}

/// Pelage's default torus (the CLI's `[torus]` defaults) as a Bevy mesh: no files needed.
pub fn torus() -> Mesh {
    let torus = pelage_core::input::mesh::torus(&pelage_core::input::mesh::TorusParams::default())
        .expect("the default torus parameters are valid");
    bevy_mesh(&torus)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_torus_goes_to_bevy_and_back_unchanged() {
        let bevy = torus();
        let back = fur_mesh(&bevy).unwrap();
        let original = pelage_core::input::mesh::torus(&Default::default()).unwrap();
        assert_eq!(back.indices.len(), original.indices.len());
        assert_eq!(back.positions.len(), original.positions.len());
        for (a, b) in back.positions.iter().zip(&original.positions) {
            assert!((*a - *b).length() < 1e-6, "{a} against {b}");
        }
    }

    #[test]
    fn a_mesh_without_uvs_is_refused_with_the_reason() {
        let mesh = Mesh::new(PrimitiveTopology::TriangleList, RenderAssetUsages::default())
            .with_inserted_attribute(
                Mesh::ATTRIBUTE_POSITION,
                vec![[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            );
        let error = fur_mesh(&mesh).unwrap_err();
        assert!(error.contains("no UVs"), "{error}");
        let lines = Mesh::new(PrimitiveTopology::LineList, RenderAssetUsages::default());
        assert!(fur_mesh(&lines).unwrap_err().contains("triangle list"));
    }
}
