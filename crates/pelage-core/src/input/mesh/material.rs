//! OBJ materials: the colour texture (`map_Kd`) of the mesh's material becomes the fur colour.

use std::path::{Path, PathBuf};

use crate::input::files::{read_regular, resolve_reference, Folder, PathPolicy, MAX_TEXT_BYTES};

/// The `map_Kd` of `material` (or of the first material) in the `.mtl` text; options before the
/// file name (`-s 1 1 1 …`) are skipped by taking the last token.
pub fn map_kd(mtl: &str, material: Option<&str>) -> Option<String> {
    let mut current: Option<&str> = None;
    let mut first = None;
    for line in mtl.lines() {
        let mut fields = line.split_whitespace();
        match fields.next() {
            Some("newmtl") => current = fields.next(),
            Some("map_Kd") => {
                let file = line.split_whitespace().last()?.to_string();
                if material.is_none() || current == material {
                    return Some(file);
                }
                first.get_or_insert(file);
            }
            _ => {}
        }
    }
    if material.is_some() {
        None
    } else {
        first
    }
}

/// The colour texture named by the material library beside `obj`: `Ok(None)` when the material has
/// no `map_Kd`, `Err(note)` when the library or the texture is missing (the procedural coat is used).
/// Both files may lie only where `policy` lets the OBJ reach.
pub fn color_texture(
    obj: &Path,
    library: &str,
    material: Option<&str>,
    policy: PathPolicy,
) -> Result<Option<PathBuf>, String> {
    let coat = |e: String| format!("{e}; using the procedural coat");
    let mtl_path = resolve_reference(Folder::of(obj, policy), library, "mtllib").map_err(coat)?;
    let bytes =
        read_regular(&mtl_path, MAX_TEXT_BYTES, "material library").map_err(|e| coat(e.to_string()))?;
    let Some(file) = map_kd(&String::from_utf8_lossy(&bytes), material) else { return Ok(None) };
    let texture: PathBuf = resolve_reference(Folder::of(&mtl_path, policy), &file, "map_Kd").map_err(coat)?;
    if !texture.exists() {
        return Err(format!(
            "{}: map_Kd {} not found; using the procedural coat",
            mtl_path.display(),
            texture.display()
        ));
    }
    Ok(Some(texture))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{MaterialTexture, Mesh};

    #[test]
    fn map_kd_of_the_used_material() {
        let mtl = "newmtl a\nmap_Kd a.png\nnewmtl b\nmap_Kd -s 2 2 1 b.jpg\n";
        assert_eq!(map_kd(mtl, Some("b")).as_deref(), Some("b.jpg"));
        assert_eq!(map_kd(mtl, None).as_deref(), Some("a.png"));
        assert_eq!(map_kd(mtl, Some("c")), None);
    }

    #[test]
    fn the_shared_textured_bunny_brings_its_texture() {
        crate::needs_shared_models!("bunny10k_textured.obj");
        let obj = crate::input::test_models::shared("bunny10k_textured.obj");
        let mesh = Mesh::load(&obj).unwrap();
        let Some(MaterialTexture::File(texture)) = mesh.material_texture else {
            panic!("map_Kd not resolved")
        };
        assert!(texture.ends_with("bunny10k_texture.png") && texture.exists());
    }

    #[test]
    fn a_missing_library_is_a_note_not_an_error() {
        let dir = std::env::temp_dir().join(format!("pelage-mtl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let obj = dir.join("m.obj");
        std::fs::write(&obj, "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 2 0\nvt 0 0\nusemtl x\nf 1/1 2/1 3/1\nf 1/1 3/1 4/1\n").unwrap();
        let mesh = Mesh::load(&obj).unwrap();
        assert!(mesh.material_texture.is_none());
        assert!(mesh.notes.iter().any(|n| n.contains("gone.mtl")), "{:?}", mesh.notes);
        // The second triangle is degenerate (collinear corners) and is dropped, and said so.
        assert_eq!((mesh.triangle_count(), mesh.dropped_triangles), (1, 1));
        assert!(mesh.notes.iter().any(|n| n.contains("dropped 1 degenerate")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
