//! Where the viewer's mesh comes from, and how its host loads it: a terminal host reads files with
//! a progress bar, a browser host has only the bytes the user handed over.

use std::path::PathBuf;
use std::sync::Arc;

use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::torus;
use pelage::{Config, FurAssets, Mesh};

/// Where the viewer's mesh comes from.
#[derive(Clone, Default)]
pub enum MeshSource {
    /// The built-in torus (`torus` settings), or the preset's `mesh` where the host reads files.
    #[default]
    Torus,
    /// A mesh file read from disk.
    File(PathBuf),
    /// A file's contents without a file system (a browser's picker or drop), the format from the
    /// name's ending.
    Bytes {
        /// The file's name: its ending says the format.
        name: String,
        /// Its contents.
        bytes: Arc<[u8]>,
    },
}

impl MeshSource {
    /// What the panel and messages call it.
    pub fn name(&self) -> String {
        match self {
            MeshSource::Torus => String::new(),
            MeshSource::File(path) => path.display().to_string(),
            MeshSource::Bytes { name, .. } => name.clone(),
        }
    }

    /// The file, for messages that tell the user how to open it again.
    pub fn path(&self) -> Option<&PathBuf> {
        match self {
            MeshSource::File(path) => Some(path),
            _ => None,
        }
    }
}

/// What the host does where loading needs it: report progress, show notes. Function pointers, so
/// a scene keeps its host through rebuilds.
#[derive(Clone, Copy)]
pub struct Host {
    /// Loads a mesh file (with the host's progress report), the files it names allowed where
    /// the policy says; bytes and the torus load the same everywhere.
    pub load_file: fn(&std::path::Path, &Config, PathPolicy) -> Result<Mesh, String>,
    /// Where the files that a model or a preset opened here may name can lie (the command
    /// line's `--allow-outside-paths`).
    pub paths: PathPolicy,
    /// A note for the user (what loading worked around).
    pub note: fn(&str),
}

impl Host {
    /// The mesh `source` names: the torus (or the preset's `mesh`, read as a file), a file, bytes.
    pub fn load(&self, source: &MeshSource, config: &Config) -> Result<Mesh, String> {
        let mesh = match source {
            MeshSource::Torus => match &config.mesh {
                Some(path) => (self.load_file)(path, config, self.paths)?,
                None => return torus(&config.torus).map_err(|e| format!("torus: {e}")),
            },
            MeshSource::File(path) => (self.load_file)(path, config, self.paths)?,
            MeshSource::Bytes { name, bytes } => {
                Mesh::from_bytes(name, bytes, &config.unwrap, &|_| {}).map_err(|e| e.to_string())?
            }
        };
        for note in &mesh.notes {
            (self.note)(&format!("{}: {note}", source.name()));
        }
        Ok(mesh)
    }

    /// The assets the renderer uploads, saying what the groom's maps needed (resampling).
    pub fn prepare(&self, mesh: Mesh, config: &Config) -> Result<FurAssets, String> {
        let assets = FurAssets::prepare(mesh, config).map_err(|e| e.to_string())?;
        for note in &assets.groom.notes {
            (self.note)(note);
        }
        Ok(assets)
    }
}
