//! Reading mesh files: format by extension, the material's colour texture, and an automatic UV
//! unwrap for files without UVs, cached in memory (never beside the user's files).

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::SystemTime;

use glam::Vec2;

use super::fur_uvs::{file_stretch, FurUvs, STRETCH_LIMIT};
use super::gltf::parse_gltf;
use super::unwrap::{unwrap, LoadStep, UnwrapConfig, UnwrapReport};
use super::{material, parse_obj, parse_ply, MaterialTexture, Mesh, MeshError, RawMesh};
use crate::input::files::{read_regular, Folder, PathPolicy, MAX_MESH_BYTES};

/// A file's geometry as parsed, its material's colour texture, and notes for the user.
pub struct RawFile {
    /// The geometry.
    pub raw: RawMesh,
    /// Its material's colour texture.
    pub texture: Option<MaterialTexture>,
    /// What loading noticed, for the user.
    pub notes: Vec<String>,
}

/// Reads `.obj`, `.obj.gz`, `.ply`, `.gltf` or `.glb` without building the render mesh; errors
/// name the file. The files it names (buffers, images, materials) may lie where `policy` says.
pub fn read_raw(path: &Path, policy: PathPolicy) -> Result<RawFile, MeshError> {
    let name = path.display().to_string();
    format_of(&name)?;
    let bytes = read_regular(path, MAX_MESH_BYTES, "mesh").map_err(|e| MeshError::File(e.to_string()))?;
    let mut file = parse_raw(&name, &bytes, Some(Folder::of(path, policy)))?;
    if let Some(library) = file.raw.material_library.clone() {
        match material::color_texture(path, &library, file.raw.material.as_deref(), policy) {
            Ok(texture) => file.texture = texture.map(MaterialTexture::File),
            Err(note) => file.notes.push(note),
        }
    }
    Ok(file)
}

/// The formats by the name's ending, longest first (`.obj.gz` before `.obj`).
const FORMATS: [&str; 5] = [".obj.gz", ".obj", ".ply", ".gltf", ".glb"];

fn format_of(name: &str) -> Result<&'static str, MeshError> {
    let lower = name.to_ascii_lowercase();
    FORMATS
        .into_iter()
        .find(|e| lower.ends_with(e))
        .ok_or_else(|| MeshError::UnknownFormat { path: name.to_string() })
}

/// Parses a mesh file's bytes, the format from `name`'s ending. `dir` is where a glTF's external
/// buffers and images are looked for; without one (bytes from a browser) only embedded ones load.
fn parse_raw(name: &str, bytes: &[u8], dir: Option<Folder>) -> Result<RawFile, MeshError> {
    let in_file = |e: MeshError| e.in_file(Path::new(name));
    if bytes.len() as u64 > MAX_MESH_BYTES {
        return Err(MeshError::File(format!(
            "{name}: larger than the {} MB a mesh may be",
            MAX_MESH_BYTES >> 20
        )));
    }
    let raw = match format_of(name)? {
        ".obj.gz" => {
            // A small file may inflate without end: the text stops at the mesh cap.
            let mut text = Vec::new();
            std::io::Read::read_to_end(
                &mut std::io::Read::take(flate2::read::GzDecoder::new(bytes), MAX_MESH_BYTES),
                &mut text,
            )
            .map_err(|source| MeshError::Io { path: name.to_string(), source })?;
            parse_obj(&String::from_utf8_lossy(&text)).map_err(in_file)?
        }
        ".obj" => parse_obj(&String::from_utf8_lossy(bytes)).map_err(in_file)?,
        ".ply" => parse_ply(bytes).map_err(in_file)?,
        _ => {
            let (raw, texture) = parse_gltf(bytes, dir).map_err(in_file)?;
            return Ok(RawFile { raw, texture: texture.map(MaterialTexture::Image), notes: Vec::new() });
        }
    };
    Ok(RawFile { raw, texture: None, notes: Vec::new() })
}

impl Mesh {
    /// Loads a mesh file with the default unwrap settings and no progress reports; the files it
    /// names must lie beside it (`PathPolicy::BesideOnly`).
    pub fn load(path: &Path) -> Result<Mesh, MeshError> {
        Mesh::load_with(path, &UnwrapConfig::default(), PathPolicy::BesideOnly, &|_| {})
    }

    /// Loads a mesh file; one without UVs is unwrapped automatically (and said so in `notes`).
    /// The files it names may lie where `policy` says. `progress` hears about the unwrap's
    /// stages, for a progress bar.
    pub fn load_with(
        path: &Path,
        unwrap: &UnwrapConfig,
        policy: PathPolicy,
        progress: &(dyn Fn(LoadStep) + Sync),
    ) -> Result<Mesh, MeshError> {
        let mut file = read_raw(path, policy)?;
        let report = unwrap_where_needed(&mut file, unwrap, |raw| cached_unwrap(path, raw, unwrap, progress))
            .map_err(|e| e.in_file(path))?;
        Mesh::from_file(file, report).map_err(|e| e.in_file(path))
    }

    /// Builds a mesh from a file's bytes (a browser's file picker or drop), the format from
    /// `name`'s ending; as [`Mesh::load_with`], without the unwrap cache or a glTF's external files.
    pub fn from_bytes(
        name: &str,
        bytes: &[u8],
        unwrap_config: &UnwrapConfig,
        progress: &(dyn Fn(LoadStep) + Sync),
    ) -> Result<Mesh, MeshError> {
        let mut file = parse_raw(name, bytes, None)?;
        let in_file = |e: MeshError| e.in_file(Path::new(name));
        let report =
            unwrap_where_needed(&mut file, unwrap_config, |raw| unwrap(raw, unwrap_config, progress))
                .map_err(in_file)?;
        Mesh::from_file(file, report).map_err(in_file)
    }

    /// The render mesh of a parsed file whose UVs, if it had none, `unwrapped` made.
    fn from_file(file: RawFile, unwrapped: Option<UnwrapReport>) -> Result<Mesh, MeshError> {
        let RawFile { raw, mut texture, mut notes } = file;
        if let Some(report) = unwrapped {
            notes.push(format!(
                "the file has no UVs; unwrapped them ({}). `pelage unwrap` saves a copy with them",
                report.summary()
            ));
            if texture.take().is_some() {
                notes.push("its material's texture was ignored: without UVs it cannot be placed".into());
            }
        }
        let mut mesh = Mesh::from_raw(raw)?;
        mesh.material_texture = texture;
        mesh.unwrap_report = unwrapped;
        notes.append(&mut mesh.notes);
        mesh.notes = notes;
        Ok(mesh)
    }
}

/// Unwraps a file without UVs (the report says so), and gives the fur of a file whose UVs stretch
/// it its own unwrap (`FurUvs`; a note says so), the colour texture keeping the file's UVs.
fn unwrap_where_needed(
    file: &mut RawFile,
    config: &UnwrapConfig,
    run: impl FnOnce(&mut RawMesh) -> Result<UnwrapReport, MeshError>,
) -> Result<Option<UnwrapReport>, MeshError> {
    if file.raw.uv_indices.is_empty() {
        return run(&mut file.raw).map(Some);
    }
    // What cannot be measured is refused by `Mesh::from_raw`, in its own words.
    let finite =
        file.raw.positions.iter().all(|p| p.is_finite()) && file.raw.uvs.iter().all(|t| t.is_finite());
    let stretch = file_stretch(&file.raw);
    if !finite || !config.fur_uvs.unwraps(stretch) {
        return Ok(None);
    }
    // Welded first: a file splits its positions at its own UV seams, and charts cut there too
    // would add seams the fur need not have.
    let weld = super::weld_positions(&file.raw.positions);
    let mut points = vec![glam::Vec3::ZERO; weld.iter().max().map_or(0, |&w| w as usize + 1)];
    for (p, &w) in file.raw.positions.iter().zip(&weld) {
        points[w as usize] = *p;
    }
    let corners = file.raw.position_indices.iter().map(|&p| weld[p as usize]).collect();
    let mut fur = RawMesh { positions: points, position_indices: corners, ..Default::default() };
    let report = run(&mut fur)?;
    file.raw.fur_uvs = fur.uvs;
    file.raw.fur_uv_indices = fur.uv_indices;
    let why = match config.fur_uvs {
        FurUvs::Unwrap => "unwrap.fur_uvs is \"unwrap\"".to_string(),
        _ => format!(
            "its UVs stretch a fur tile {stretch:.2}×, above {STRETCH_LIMIT}; unwrap.fur_uvs = \"file\" keeps them"
        ),
    };
    file.notes.push(format!(
        "the fur grows on Pelage's own UVs ({why}), the colour texture on the file's; {}",
        report.summary()
    ));
    Ok(None)
}

/// Which file and settings an unwrap was made for: a changed file or setting unwraps again.
#[derive(PartialEq, Eq, Hash)]
struct CacheKey {
    path: PathBuf,
    modified: Option<SystemTime>,
    len: u64,
    config: [u32; 4],
}

struct CachedUnwrap {
    uvs: Vec<Vec2>,
    uv_indices: Vec<u32>,
    report: UnwrapReport,
}

/// Unwraps made in this process, so reopening a mesh (the viewer, a benchmark over layers) is
/// instant. Bounded: a few meshes' UVs are a few MB.
static CACHE: Mutex<Vec<(CacheKey, CachedUnwrap)>> = Mutex::new(Vec::new());
const CACHE_ENTRIES: usize = 8;

fn cached_unwrap(
    path: &Path,
    raw: &mut RawMesh,
    config: &UnwrapConfig,
    progress: &(dyn Fn(LoadStep) + Sync),
) -> Result<UnwrapReport, MeshError> {
    let meta = std::fs::metadata(path).ok();
    let key = CacheKey {
        path: path.canonicalize().unwrap_or_else(|_| path.to_path_buf()),
        modified: meta.as_ref().and_then(|m| m.modified().ok()),
        len: meta.map_or(0, |m| m.len()),
        config: [
            config.page_size,
            config.padding,
            config.max_chart_angle.to_bits(),
            config.max_area_distortion.to_bits(),
        ],
    };
    let cache = CACHE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, hit)) =
        cache.iter().find(|(k, hit)| *k == key && hit.uv_indices.len() == raw.position_indices.len())
    {
        raw.uvs = hit.uvs.clone();
        raw.uv_indices = hit.uv_indices.clone();
        return Ok(hit.report);
    }
    drop(cache);
    let report = unwrap(raw, config, progress)?;
    let mut cache = CACHE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if cache.len() >= CACHE_ENTRIES {
        cache.remove(0);
    }
    let entry = CachedUnwrap { uvs: raw.uvs.clone(), uv_indices: raw.uv_indices.clone(), report };
    cache.push((key, entry));
    Ok(report)
}
