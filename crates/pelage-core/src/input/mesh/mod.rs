//! Triangle meshes: loading (OBJ, PLY, procedural torus), validation and the per-vertex frame
//! (normal n, tangent u, bitangent v) that the shells are displaced along (docs/METHOD.md, "Inputs").

mod bounds;
mod budget;
mod frame;
mod fur_uvs;
mod gltf;
mod gltf_checks;
mod gltf_rig;
mod indexed;
mod load;
mod material;
mod obj;
mod ply;
pub mod raycast;
mod thickness;
mod torus;
pub mod units;
mod unwrap;

use std::path::Path;

use glam::{Vec2, Vec3};

pub use self::gltf::parse_gltf;
pub use bounds::Bounds;
pub use budget::{
    MAX_JOINTS, MAX_KEYFRAMES, MAX_MORPH_DELTAS, MAX_MORPH_TARGETS, MAX_TRIANGLES, MAX_VERTICES,
};
pub use frame::{angle_weighted_normals, tangent_frames, uv_stretch};
pub use fur_uvs::{file_stretch, local_stretch, FurUvs, STRETCH_LIMIT};
pub use load::{read_raw, RawFile};
pub use obj::{parse_obj, write_obj};
pub use ply::parse_ply;
pub use thickness::{thin_thickness, THIN_QUANTILE};
pub use torus::{torus, TorusParams};
pub use units::{Units, COMFORTABLE_RADIUS};
pub use unwrap::{unwrap, LoadStep, UnwrapConfig, UnwrapReport};

/// Why a mesh could not be loaded. Every message names the problem and, where there is one, the fix.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// Not a readable regular file, too large, or (for a referenced file) outside the model's
    /// folder; the message names the file.
    #[error("{0}")]
    File(String),
    /// The file's name ends in no format Pelage reads.
    #[error("{path}: unknown mesh format (expected .obj, .obj.gz, .ply, .gltf or .glb)")]
    UnknownFormat {
        /// The file.
        path: String,
    },
    /// A line of a text format that does not parse.
    #[error("line {line}: {message}")]
    Parse {
        /// The line, from 1.
        line: usize,
        /// What is wrong with it.
        message: String,
    },
    /// Nothing to grow fur on.
    #[error("the mesh has no triangles")]
    Empty,
    /// A coordinate is NaN or infinite.
    #[error("vertex {index} has a non-finite coordinate (NaN or infinity)")]
    NonFinite {
        /// The vertex, from 0.
        index: usize,
    },
    /// The fur needs UVs and the mesh has none.
    #[error("the mesh has no UV coordinates; unwrap it first (`mesh::unwrap`, or `pelage unwrap MESH --output MESH_WITH_UV.obj`)")]
    NoUvs,
    /// Anything else wrong with the file's contents, in words.
    #[error("{0}")]
    Invalid(String),
    /// An error of the contents, with the file's name in front.
    #[error("{path}: {source}")]
    InFile {
        /// The file.
        path: String,
        /// What is wrong in it.
        source: Box<MeshError>,
    },
}

impl MeshError {
    /// Prefixes the file name, so that a parse error says where it happened.
    pub fn in_file(self, path: &Path) -> MeshError {
        match self {
            MeshError::Io { .. }
            | MeshError::File(_)
            | MeshError::UnknownFormat { .. }
            | MeshError::InFile { .. } => self,
            other => MeshError::InFile { path: path.display().to_string(), source: Box::new(other) },
        }
    }
}

/// Geometry as parsed from a file, before it is split at UV seams and given a tangent frame.
/// Corners index `positions` and, when present, `uvs` / `normals` separately (face-varying).
#[derive(Debug, Default, Clone)]
pub struct RawMesh {
    /// The file's positions.
    pub positions: Vec<Vec3>,
    /// Its texture coordinates, if any.
    pub uvs: Vec<Vec2>,
    /// Its normals, if any.
    pub normals: Vec<Vec3>,
    /// Per triangle corner: index into `positions`.
    pub position_indices: Vec<u32>,
    /// Per triangle corner: index into `uvs` (empty when the mesh has none).
    pub uv_indices: Vec<u32>,
    /// Per triangle corner: index into `normals` (empty when the mesh has none).
    pub normal_indices: Vec<u32>,
    /// The fur's own parameterization, where it is not `uvs` (`unwrap.fur_uvs`): the fur tile,
    /// clumps, wetness and style maps live on it, the colour texture keeps `uvs`.
    pub fur_uvs: Vec<Vec2>,
    /// Per triangle corner: index into `fur_uvs` (empty: the fur grows on `uvs`).
    pub fur_uv_indices: Vec<u32>,
    /// OBJ: the `mtllib` file and the first `usemtl` material, for the colour texture (`map_Kd`).
    pub material_library: Option<String>,
    /// (See `material_library`.)
    pub material: Option<String>,
    /// glTF: skins, morph targets and clips; `positions` are its rest pose, one per rig position.
    pub rig: Option<std::sync::Arc<crate::input::animation::Rig>>,
}

/// A render-ready mesh: one vertex per distinct (position, UV, fur UV), so that UV seams are split,
/// while `source_position` remembers which raw position each came from and `weld` which lie at one
/// point (their fur must move together).
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Per vertex, mesh units.
    pub positions: Vec<Vec3>,
    /// Per vertex, unit length.
    pub normals: Vec<Vec3>,
    /// Per vertex, the fur's parameterization: the fur tile, the clumps, the wetness mask and the
    /// style maps are looked up there.
    pub uvs: Vec<Vec2>,
    /// Per vertex, the colour texture's UVs: the file's own, where the fur grows on another
    /// parameterization (`RawMesh::fur_uvs`), else the same as `uvs`.
    pub color_uvs: Vec<Vec2>,
    /// Whether `uvs` are Pelage's unwrap of a file that had UVs of its own (`unwrap.fur_uvs`).
    pub own_fur_uvs: bool,
    /// Unit tangent u (direction of increasing colour U: the file's own, whose charts are the
    /// artist's and fewer), orthogonal to the normal.
    pub tangents: Vec<Vec3>,
    /// Unit bitangent v, orthogonal to n and u, oriented like increasing V.
    pub bitangents: Vec<Vec3>,
    /// Index of the original position each vertex was split from (what a rig poses).
    pub source_position: Vec<u32>,
    /// Per vertex, its weld: the vertices at one point of space, whatever the file made of them
    /// (seam copies, and the copies a flat-shaded file splits at every hard edge). The fur grows,
    /// moves and is lit as one there (`weld_positions`), so its shells stay closed.
    pub weld: Vec<u32>,
    /// Three vertex indices a triangle.
    pub indices: Vec<u32>,
    /// Degenerate triangles (repeated corners or zero area) dropped on load.
    pub dropped_triangles: usize,
    /// The colour texture the file's material brings (OBJ `map_Kd`, glTF base colour), if any.
    pub material_texture: Option<MaterialTexture>,
    /// What loading noticed and worked around, for the user to read.
    pub notes: Vec<String>,
    /// Set when the file had no UVs and they were unwrapped on load.
    pub unwrap_report: Option<UnwrapReport>,
    /// The file's skins, morph targets and clips (glTF), posing `source_position`s; `positions`
    /// hold its rest pose.
    pub rig: Option<std::sync::Arc<crate::input::animation::Rig>>,
    /// How `positions` relate to the file's (`Units::FILE` unless its scale was extreme).
    pub units: Units,
}

/// A material's colour texture: a file to read, or an image the mesh file carried.
#[derive(Debug, Clone, PartialEq)]
pub enum MaterialTexture {
    /// An image file, beside the mesh.
    File(std::path::PathBuf),
    /// An image inside the mesh file.
    Image(crate::input::color_texture::ColorTexture),
}

fn all_degenerate(count: usize) -> MeshError {
    MeshError::Invalid(format!(
        "every triangle is degenerate ({count} with repeated corners or zero area); nothing to put fur on"
    ))
}

impl Mesh {
    /// Validates the raw geometry, splits seams and builds normals and tangent frames.
    pub fn from_raw(mut raw: RawMesh) -> Result<Mesh, MeshError> {
        validate(&raw)?;
        if raw.uv_indices.is_empty() {
            return Err(MeshError::NoUvs);
        }
        let (units, radius) = Units::needed(&raw.positions);
        let mut notes = Vec::new();
        if !units.is_file() {
            if raw.rig.is_some() {
                let [lo, hi] = COMFORTABLE_RADIUS;
                return Err(MeshError::Invalid(format!(
                    "its bounding radius is {radius:.3e} units; an animated mesh must lie between {lo} and \
                     {hi}: export it in other units"
                )));
            }
            units.to_internal(&mut raw.positions);
            notes.push(units.note(radius));
        }
        let welded = weld_positions(&raw.positions);
        let normals_per_weld = welded_normals(&raw, &welded);
        let mut key_to_vertex = std::collections::HashMap::new();
        let mut mesh = Mesh {
            positions: Vec::new(),
            normals: Vec::new(),
            uvs: Vec::new(),
            color_uvs: Vec::new(),
            own_fur_uvs: !raw.fur_uv_indices.is_empty(),
            tangents: Vec::new(),
            bitangents: Vec::new(),
            source_position: Vec::new(),
            weld: Vec::new(),
            indices: Vec::with_capacity(raw.position_indices.len()),
            dropped_triangles: 0,
            material_texture: None,
            notes,
            unwrap_report: None,
            rig: raw.rig.clone(),
            units,
        };
        let keep = proper_triangles(&raw.positions, &raw.position_indices);
        mesh.dropped_triangles = keep.iter().filter(|&&k| !k).count();
        if mesh.dropped_triangles == keep.len() {
            return Err(all_degenerate(keep.len()));
        }
        if mesh.dropped_triangles > 0 {
            mesh.notes.push(format!(
                "dropped {} degenerate triangles (repeated corners or zero area)",
                mesh.dropped_triangles
            ));
        }
        let mut used = vec![false; raw.positions.len()];
        for (i, &p) in raw.position_indices.iter().enumerate() {
            used[p as usize] |= keep[i / 3];
        }
        let unused = used.iter().filter(|&&u| !u).count();
        if unused > 0 {
            mesh.notes.push(format!("dropped {unused} vertices that no triangle uses"));
        }
        let fur_indices = if raw.fur_uv_indices.is_empty() { None } else { Some(&raw.fur_uv_indices) };
        for (i, (&p, &t)) in raw.position_indices.iter().zip(&raw.uv_indices).enumerate() {
            if !keep[i / 3] {
                continue;
            }
            let f = fur_indices.map(|f| f[i]);
            let vertex = *key_to_vertex.entry((p, t, f)).or_insert_with(|| {
                mesh.positions.push(raw.positions[p as usize]);
                mesh.normals.push(normals_per_weld[welded[p as usize] as usize]);
                mesh.color_uvs.push(raw.uvs[t as usize]);
                mesh.uvs.push(f.map_or(raw.uvs[t as usize], |f| raw.fur_uvs[f as usize]));
                mesh.source_position.push(p);
                mesh.weld.push(welded[p as usize]);
                mesh.positions.len() as u32 - 1
            });
            mesh.indices.push(vertex);
        }
        let (tangents, bitangents) =
            tangent_frames(&mesh.positions, &mesh.normals, &mesh.color_uvs, &mesh.indices, &mesh.weld);
        mesh.tangents = tangents;
        mesh.bitangents = bitangents;
        Ok(mesh)
    }

    /// Triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The bounds of its positions.
    pub fn bounds(&self) -> Bounds {
        Bounds::of(&self.positions)
    }

    /// Per vertex, the UV of its weld's first copy: what every copy of a position reads its
    /// wetness and groom at, so the copies keep one shape across a UV seam or a hard edge.
    pub fn shared_uvs(&self) -> Vec<Vec2> {
        let welds = self.weld.iter().map(|&w| w as usize + 1).max().unwrap_or(0);
        let mut first_copy = vec![u32::MAX; welds];
        for (v, &w) in self.weld.iter().enumerate().rev() {
            first_copy[w as usize] = v as u32;
        }
        self.weld.iter().map(|&w| self.uvs[first_copy[w as usize] as usize]).collect()
    }
}

/// The triangles of an index list, as corner triples.
pub fn triangles(indices: &[u32]) -> impl Iterator<Item = [u32; 3]> + '_ {
    indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]])
}

/// Refuses what would otherwise become a silently wrong picture or a panic downstream.
fn validate(raw: &RawMesh) -> Result<(), MeshError> {
    if raw.position_indices.is_empty() {
        return Err(MeshError::Empty);
    }
    if let Some(index) = raw.positions.iter().position(|p| !p.is_finite()) {
        return Err(MeshError::NonFinite { index });
    }
    let mut uvs = raw.uvs.iter().chain(&raw.fur_uvs);
    if uvs.any(|t| !t.is_finite()) || raw.normals.iter().any(|n| !n.is_finite()) {
        return Err(MeshError::Invalid("a UV or normal has a non-finite value".into()));
    }
    let check = |indices: &[u32], len: usize, what: &str| match indices.iter().find(|&&i| i as usize >= len) {
        Some(i) => Err(MeshError::Invalid(format!("{what} index {} is out of range ({len} {what}s)", i + 1))),
        None => Ok(()),
    };
    check(&raw.position_indices, raw.positions.len(), "vertex")?;
    check(&raw.uv_indices, raw.uvs.len(), "UV")?;
    check(&raw.fur_uv_indices, raw.fur_uvs.len(), "fur UV")?;
    check(&raw.normal_indices, raw.normals.len(), "normal")?;
    let counts = [
        (raw.uv_indices.len(), "UV"),
        (raw.normal_indices.len(), "normal"),
        (raw.fur_uv_indices.len(), "fur UV"),
    ];
    for (len, what) in counts {
        if len != 0 && len != raw.position_indices.len() {
            return Err(MeshError::Invalid(format!("some faces have {what}s and others do not")));
        }
    }
    Ok(())
}

/// Which triangles are proper: three distinct corners spanning a non-zero area.
fn proper_triangles(positions: &[Vec3], indices: &[u32]) -> Vec<bool> {
    indices
        .chunks_exact(3)
        .map(|t| {
            let p = [t[0], t[1], t[2]].map(|i| positions[i as usize]);
            t[0] != t[1]
                && t[1] != t[2]
                && t[0] != t[2]
                && (p[1] - p[0]).cross(p[2] - p[0]).length_squared() > 0.0
        })
        .collect()
}

/// Per raw position, its weld: a dense index shared by every position at the same point (the same
/// coordinates to the bit; -0 and +0 alike).
pub fn weld_positions(positions: &[Vec3]) -> Vec<u32> {
    let mut first = std::collections::HashMap::with_capacity(positions.len());
    let key = |p: Vec3| (p + Vec3::ZERO).to_array().map(f32::to_bits);
    positions
        .iter()
        .map(|&p| {
            let next = first.len() as u32;
            *first.entry(key(p)).or_insert(next)
        })
        .collect()
}

/// One normal per weld, shared by every vertex there so that shells stay watertight, across UV
/// seams and across the hard edges of a flat-shaded file alike: the file's normals averaged when
/// it has them (a hard edge's faces then lean the fur between them), angle-weighted face normals
/// otherwise.
fn welded_normals(raw: &RawMesh, welded: &[u32]) -> Vec<Vec3> {
    let welds = welded.iter().map(|&w| w as usize + 1).max().unwrap_or(0);
    let corners: Vec<u32> = raw.position_indices.iter().map(|&p| welded[p as usize]).collect();
    let mut points = vec![Vec3::ZERO; welds];
    for (p, &w) in raw.positions.iter().zip(welded) {
        points[w as usize] = *p;
    }
    let computed = angle_weighted_normals(&points, &corners);
    if raw.normal_indices.is_empty() {
        return computed;
    }
    let mut sum = vec![Vec3::ZERO; welds];
    for (&w, &n) in corners.iter().zip(&raw.normal_indices) {
        sum[w as usize] += raw.normals[n as usize];
    }
    sum.iter().zip(computed).map(|(s, c)| s.try_normalize().unwrap_or(c)).collect()
}
