//! Where the test meshes are, for the workspace's tests and benchmarks: the small ones this
//! repository ships (`assets/models/`, public domain, see `assets/README.md`), then the
//! folder `PELAGE_MODELS` names, then `../shared/models` beside the repository. A test whose mesh
//! is in none of them is skipped, saying which mesh and how to provide it, whether that folder is
//! absent, empty or holds other meshes.

use std::path::{Path, PathBuf};

/// The folder of the meshes this repository ships.
pub fn shipped() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models")
}

/// The folder of the large shared meshes: `PELAGE_MODELS`, else `../shared/models` beside the
/// repository, if it is there (it may still lack a given mesh: `find` says).
pub fn shared_folder() -> Option<PathBuf> {
    let folder = match std::env::var_os("PELAGE_MODELS") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models"),
    };
    folder.is_dir().then_some(folder)
}

/// `name` (a path within a models folder) in the first of `folders` that has it, or why not: a
/// skip message that names the mesh.
pub fn locate(name: &str, folders: &[PathBuf]) -> Result<PathBuf, String> {
    folders.iter().map(|f| f.join(name)).find(|p| p.exists()).ok_or_else(|| {
        format!(
            "skipping: {name} is not in assets/models and PELAGE_MODELS names no folder that has it (set PELAGE_MODELS to the shared test meshes)"
        )
    })
}

/// The mesh file `name` (a path within the models folder), or None, having said on stderr that
/// the test needing it is skipped.
pub fn find(name: &str) -> Option<PathBuf> {
    let folders: Vec<PathBuf> = [Some(shipped()), shared_folder()].into_iter().flatten().collect();
    locate(name, &folders).map_err(|skip| eprintln!("{skip}")).ok()
}

/// In a test: return at once, skipped and naming the mesh, unless every mesh named is found
/// (`find`): shipped, or in the shared folder.
#[doc(hidden)]
#[macro_export]
macro_rules! needs_shared_models {
    ($($name:expr),+ $(,)?) => {
        if [$($name),+].into_iter().any(|name| $crate::input::test_models::find(name).is_none()) {
            return;
        }
    };
}

/// A test mesh that `needs_shared_models!` named.
pub fn shared(name: &str) -> PathBuf {
    find(name).expect("needs_shared_models! names every mesh the test reads")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mesh_missing_from_an_empty_or_absent_folder_is_a_skip_that_names_it() {
        let empty = std::env::temp_dir().join(format!("pelage-empty-models-{}", std::process::id()));
        std::fs::create_dir_all(&empty).unwrap();
        for folders in [vec![empty.clone()], vec![empty.join("absent")], vec![]] {
            let skip = locate("gltf/simple_skin.gltf", &folders).unwrap_err();
            assert!(skip.starts_with("skipping: gltf/simple_skin.gltf is not"), "{skip}");
        }
        std::fs::write(empty.join("here.obj"), "").unwrap();
        assert_eq!(locate("here.obj", &[empty.join("absent"), empty.clone()]), Ok(empty.join("here.obj")));
        std::fs::remove_dir_all(&empty).unwrap();
    }
}

/// A small torus (24 × 12) without its UVs, as a scan would come: its seam copies welded back into
/// one position each.
#[cfg(test)]
pub fn bare_torus() -> crate::input::mesh::RawMesh {
    use crate::input::mesh::{torus, RawMesh, TorusParams};
    let mesh = torus(&TorusParams { major_segments: 24, minor_segments: 12, ..Default::default() }).unwrap();
    let count = mesh.source_position.iter().max().unwrap() + 1;
    let mut raw = RawMesh { positions: vec![glam::Vec3::ZERO; count as usize], ..Default::default() };
    for (v, &p) in mesh.source_position.iter().enumerate() {
        raw.positions[p as usize] = mesh.positions[v];
    }
    raw.position_indices = mesh.indices.iter().map(|&v| mesh.source_position[v as usize]).collect();
    raw
}
