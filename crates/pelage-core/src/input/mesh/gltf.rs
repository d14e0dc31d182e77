//! glTF 2.0 (`.gltf` with external or embedded buffers, `.glb`): every triangle primitive of the
//! default scene in its rest pose (node transforms, skins and default morph weights applied), UVs
//! (set 0), normals, the first primitive's base-colour texture as the fur colour, and the
//! animation data as a [`Rig`] that poses the same positions at any clip time.

use crate::input::files::Folder;

use base64::Engine as _;
use glam::{Vec2, Vec3};

use super::{MeshError, RawMesh};
use crate::input::animation::{normal_matrix, pose_points, Rig};
use crate::input::color_texture::ColorTexture;

fn invalid(message: impl Into<String>) -> MeshError {
    MeshError::Invalid(message.into())
}

/// Bytes behind a URI: a `data:` URI (base64) or a file beside the glTF (in `folder`, when the
/// glTF came from one, and as far as its policy lets a reference reach).
fn read_uri(uri: &str, folder: Option<Folder>, what: &str) -> Result<Vec<u8>, MeshError> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, payload) = rest
            .split_once(";base64,")
            .ok_or_else(|| invalid(format!("{what}: only base64 data URIs are supported")))?;
        return base64::engine::general_purpose::STANDARD
            .decode(payload)
            .map_err(|e| invalid(format!("{what}: bad base64 data: {e}")));
    }
    let folder = folder.ok_or_else(|| {
        invalid(format!("{what} is a separate file ({uri}), which a browser cannot read: open a .glb, which holds its files"))
    })?;
    // Invalid, not File: the error is then prefixed with the glTF that refers to the file.
    let path = crate::input::files::resolve_reference(folder, uri, what).map_err(invalid)?;
    crate::input::files::read_regular(&path, crate::input::files::MAX_MESH_BYTES, what)
        .map_err(|e| invalid(e.to_string()))
}

fn buffers(
    document: &gltf::Document,
    blob: Option<Vec<u8>>,
    folder: Option<Folder>,
) -> Result<Vec<Vec<u8>>, MeshError> {
    let mut blob = blob;
    let mut out = Vec::new();
    for buffer in document.buffers() {
        let what = format!("buffer {}", buffer.index());
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => {
                blob.take().ok_or_else(|| invalid(format!("{what}: the GLB has no binary chunk")))?
            }
            gltf::buffer::Source::Uri(uri) => read_uri(uri, folder, &what)?,
        };
        if data.len() < buffer.length() {
            return Err(invalid(format!(
                "{what} holds {} bytes but declares {}",
                data.len(),
                buffer.length()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

/// Every accessor and buffer view stays inside its data: checked here, because reading past them
/// would panic inside the glTF reader.
fn check_ranges(document: &gltf::Document, buffers: &[Vec<u8>]) -> Result<(), MeshError> {
    for view in document.views() {
        if view.offset() + view.length() > buffers[view.buffer().index()].len() {
            return Err(invalid(format!("buffer view {} reaches past its buffer", view.index())));
        }
    }
    for accessor in document.accessors() {
        let Some(view) = accessor.view() else { continue };
        let element = accessor.size();
        let stride = view.stride().unwrap_or(element);
        let needed = accessor.offset() + stride * accessor.count().saturating_sub(1) + element;
        if accessor.count() > 0 && needed > view.length() {
            return Err(invalid(format!(
                "accessor {} reads past buffer view {} ({needed} > {} bytes)",
                accessor.index(),
                view.index(),
                view.length()
            )));
        }
    }
    Ok(())
}

/// The first primitive's base-colour texture, decoded.
fn base_color(
    document: &gltf::Document,
    buffers: &[Vec<u8>],
    folder: Option<Folder>,
) -> Result<Option<ColorTexture>, MeshError> {
    let texture = document
        .meshes()
        .flat_map(|m| m.primitives().collect::<Vec<_>>())
        .find_map(|p| p.material().pbr_metallic_roughness().base_color_texture());
    let Some(info) = texture else { return Ok(None) };
    let image = info.texture().source();
    let what = format!("texture image {}", image.index());
    let bytes = match image.source() {
        gltf::image::Source::View { view, .. } => {
            let data = &buffers[view.buffer().index()];
            data.get(view.offset()..view.offset() + view.length())
                .ok_or_else(|| invalid(format!("{what}: view out of range")))?
                .to_vec()
        }
        gltf::image::Source::Uri { uri, .. } => read_uri(uri, folder, &what)?,
    };
    let decoded = crate::input::picture::decode(&bytes, &what).map_err(invalid)?.to_rgba8();
    Ok(Some(ColorTexture { width: decoded.width(), height: decoded.height(), rgba: decoded.into_raw() }))
}

/// One triangle primitive as `node` places it: mesh-space positions and normals into the raw
/// mesh, the rest (skin, morph targets, the node) into the rig, which poses them all at the end.
fn add_primitive(
    raw: &mut RawMesh,
    rig: &mut Rig,
    node: &gltf::Node,
    primitive: &gltf::Primitive,
    buffers: &[Vec<u8>],
) -> Result<(), MeshError> {
    if primitive.mode() != gltf::mesh::Mode::Triangles {
        return Ok(());
    }
    let reader = primitive.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let positions: Vec<Vec3> = reader
        .read_positions()
        .ok_or_else(|| invalid("a primitive has no POSITION"))?
        .map(Vec3::from_array)
        .collect();
    let uvs: Option<Vec<Vec2>> =
        reader.read_tex_coords(0).map(|t| t.into_f32().map(Vec2::from_array).collect());
    let normals: Option<Vec<Vec3>> = reader.read_normals().map(|n| n.map(Vec3::from_array).collect());
    let count = positions.len() as u32;
    let indices: Vec<u32> = match reader.read_indices() {
        Some(i) => i.into_u32().collect(),
        None => (0..count).collect(),
    };
    let lengths = [normals.as_ref().map(Vec::len), uvs.as_ref().map(Vec::len)];
    super::indexed::check_indexed(positions.len(), lengths, &indices)?;
    super::gltf_rig::add_part(rig, node, primitive, buffers, &positions)?;
    let base = raw.positions.len() as u32;
    raw.positions.extend(&positions);
    if let Some(normals) = normals {
        raw.normals.extend(normals);
    }
    let corners: Vec<u32> = indices.chunks_exact(3).flatten().map(|&i| base + i).collect();
    raw.position_indices.extend(&corners);
    if let Some(uvs) = uvs {
        raw.uv_indices.extend(corners.iter().map(|&c| c - base + raw.uvs.len() as u32));
        raw.uvs.extend(uvs);
    }
    if !raw.normals.is_empty() {
        raw.normal_indices.extend(&corners);
    }
    Ok(())
}

/// The node's meshes and its descendants': walked with a stack, not by recursion (a hostile file
/// may nest thousands of levels; `check_json` bounds and un-cycles it).
fn add_node(
    raw: &mut RawMesh,
    rig: &mut Rig,
    node: gltf::Node,
    buffers: &[Vec<u8>],
) -> Result<(), MeshError> {
    let mut stack = vec![node];
    while let Some(node) = stack.pop() {
        if let Some(mesh) = node.mesh() {
            for primitive in mesh.primitives() {
                add_primitive(raw, rig, &node, &primitive, buffers)?;
            }
        }
        stack.extend(node.children());
    }
    Ok(())
}

/// Places every raw position (and normal, where all have one) where the rig's rest pose puts it:
/// node transforms, skins and the default morph weights applied.
fn pose_at_rest(raw: &mut RawMesh, rig: &Rig) {
    let rest = pose_points(rig, &rig.rest_pose());
    for (p, r) in raw.positions.iter_mut().zip(&rest) {
        *p = r.position;
    }
    if raw.normals.len() == raw.positions.len() {
        for (n, r) in raw.normals.iter_mut().zip(&rest) {
            *n = (normal_matrix(r.linear) * (*n + r.normal_delta)).normalize_or_zero();
        }
    }
}

/// Parses a glTF or GLB file's default scene (or its first) into one raw mesh and its texture.
pub fn parse_gltf(
    bytes: &[u8],
    folder: Option<Folder>,
) -> Result<(RawMesh, Option<ColorTexture>), MeshError> {
    let gltf::Gltf { document, blob } =
        gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| invalid(format!("glTF: {e}")))?;
    // Our checks first: the crate's own validation panics on some of what they refuse.
    super::gltf_checks::check_json(document.as_json())?;
    let document =
        gltf::Document::from_json(document.into_json()).map_err(|e| invalid(format!("glTF: {e}")))?;
    let buffers = buffers(&document, blob, folder)?;
    check_ranges(&document, &buffers)?;
    let scene = document
        .default_scene()
        .or_else(|| document.scenes().next())
        .ok_or_else(|| invalid("glTF: no scene"))?;
    let mut raw = RawMesh::default();
    let mut rig = super::gltf_rig::start_rig(&document, &buffers);
    for node in scene.nodes() {
        add_node(&mut raw, &mut rig, node, &buffers)?;
    }
    super::gltf_rig::add_clips(&mut rig, &document, &buffers)?;
    if raw.uv_indices.len() != raw.position_indices.len() {
        // Some primitives have no UVs: the whole mesh is unwrapped instead.
        raw.uvs.clear();
        raw.uv_indices.clear();
    }
    if raw.normals.len() != raw.positions.len() {
        // Some primitives had normals and others not: compute them all instead.
        raw.normals.clear();
        raw.normal_indices.clear();
    }
    pose_at_rest(&mut raw, &rig);
    if rig.is_animated() || !rig.skins.is_empty() || rig.morph_target_count() > 0 {
        raw.rig = Some(std::sync::Arc::new(rig));
    }
    Ok((raw, base_color(&document, &buffers, folder)?))
}

#[cfg(test)]
#[path = "gltf_tests.rs"]
mod tests;
