//! Where the test meshes are, for the workspace's tests and benchmarks: the small ones this
//! repository ships (`assets/models/`, public domain, see `assets/README.md`), then the
//! folder `PELAGE_MODELS` names, then `../shared/models` beside the repository. A test whose mesh
//! is in none of them is skipped, saying which mesh and how to provide it.

use std::path::{Path, PathBuf};

/// The folder of the meshes this repository ships.
pub fn shipped() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models")
}

/// The folder of the large shared meshes: `PELAGE_MODELS`, else `../shared/models` beside the
/// repository, if it is there.
pub fn shared_folder() -> Option<PathBuf> {
    let folder = match std::env::var_os("PELAGE_MODELS") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models"),
    };
    folder.is_dir().then_some(folder)
}

/// The mesh file `name` (a path within the models folder), or None, having said on stderr that
/// the test needing it is skipped.
pub fn find(name: &str) -> Option<PathBuf> {
    let found =
        [Some(shipped()), shared_folder()].into_iter().flatten().map(|f| f.join(name)).find(|p| p.exists());
    if found.is_none() {
        eprintln!(
            "skipping: {name} is not in assets/models and PELAGE_MODELS names no folder that has it (set PELAGE_MODELS to the shared test meshes)"
        );
    }
    found
}

/// In a test: return at once (skipped, saying so) unless the shared meshes are there.
#[doc(hidden)]
#[macro_export]
macro_rules! needs_shared_models {
    () => {
        if $crate::input::test_models::shared_folder().is_none() {
            eprintln!("skipping: this test reads the shared test meshes; set PELAGE_MODELS to their folder");
            return;
        }
    };
}

/// A file among the shared meshes (call `needs_shared_models!` first).
pub fn shared(name: &str) -> PathBuf {
    shared_folder().expect("needs_shared_models! was checked").join(name)
}
