//! Grooming (not in the paper): style maps over the UV square that vary the fur across
//! the body. Length, direction and curl act per vertex (sampled here at each vertex's shared UV,
//! like its wetness); length, density and clumpiness per fragment, and the tip colour blends from
//! root to tip. No map means the neutral value, so a mesh without a groom renders as before.
//!
//! Channel meanings (all maps linear, none sRGB, except the tip colour):
//! - length: × the fur length, 0 = bald, 1 = full;
//! - density: share of strands kept (a strand stays where its rank is below the value);
//! - direction: the comb, a tangent-space (x, y) in red and green, 0.5 = none (the normal-map
//!   convention): the rest direction is x·T + y·B + √(1 − x² − y²)·N, so p0 = p_root +
//!   L0·normalize(n + comb) with comb = (x, y)/√(1 − x² − y²); |(x, y)| is capped at `MAX_LEAN`;
//! - curl: × Kα and ω (0 = straight, 1 = the configured curl);
//! - clumpiness: × the clump strength;
//! - tip colour: 8-bit sRGB, blended in by `tip_blend`·h from root (h = 0) to tip (h = 1).

mod brush;
mod style_map;
#[cfg(test)]
mod tests;

pub use brush::{rest_point, Brush, BrushKind, Changed, Mirror, Painter, UNDO_DEPTH};
pub use style_map::{StyleMap, MAX_MAP_SIDE};

use std::path::PathBuf;

use glam::{Vec2, Vec3};

use crate::input::mesh::{triangles, Mesh};

/// The largest comb, |(x, y)|: the rest direction keeps 0.2 of the normal, so a combed strand
/// never starts inside the skin.
pub const MAX_LEAN: f32 = 0.98;

/// Side of a map the viewer's brushes create where the groom has none.
pub const DEFAULT_MAP_SIDE: u32 = 512;

/// `[groom]`: the style maps' files (relative to the preset) and the tip blend.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroomConfig {
    /// The length map: × the fur length.
    pub length: Option<PathBuf>,
    /// The density map: how much fur grows.
    pub density: Option<PathBuf>,
    /// The direction map: the comb, tangent-space x and y.
    pub direction: Option<PathBuf>,
    /// The curl map: × the curl radius.
    pub curl: Option<PathBuf>,
    /// The clumpiness map: × how strongly wet fur clumps.
    pub clumpiness: Option<PathBuf>,
    /// The tip colour map.
    pub tip_color: Option<PathBuf>,
    /// How much of the tip colour the tips take (0 = none, the default; 1 = all of it at h = 1).
    pub tip_blend: f32,
}

/// The kinds of style map, in the order `Groom` stores them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapKind {
    /// `groom.length`.
    Length,
    /// `groom.density`.
    Density,
    /// `groom.direction`.
    Direction,
    /// `groom.curl`.
    Curl,
    /// `groom.clumpiness`.
    Clumpiness,
    /// `groom.tip_color`.
    TipColor,
}

impl MapKind {
    /// Every kind, in storage order.
    pub const ALL: [MapKind; 6] = [
        MapKind::Length,
        MapKind::Density,
        MapKind::Direction,
        MapKind::Curl,
        MapKind::Clumpiness,
        MapKind::TipColor,
    ];

    /// The `[groom]` key (and the file stem `Save groom` writes).
    pub fn name(self) -> &'static str {
        match self {
            MapKind::Length => "length",
            MapKind::Density => "density",
            MapKind::Direction => "direction",
            MapKind::Curl => "curl",
            MapKind::Clumpiness => "clumpiness",
            MapKind::TipColor => "tip_color",
        }
    }

    /// Channels a map of this kind holds.
    pub fn channels(self) -> usize {
        match self {
            MapKind::Direction => 2,
            MapKind::TipColor => 3,
            _ => 1,
        }
    }

    /// The value that changes nothing (first `channels` entries count).
    pub fn neutral(self) -> [f32; 3] {
        match self {
            MapKind::Direction => [0.0; 3],
            _ => [1.0; 3],
        }
    }

    pub(crate) fn index(self) -> usize {
        MapKind::ALL.iter().position(|&k| k == self).expect("every kind is listed")
    }
}

impl GroomConfig {
    /// The file `kind` reads, if any.
    pub fn path(&self, kind: MapKind) -> &Option<PathBuf> {
        match kind {
            MapKind::Length => &self.length,
            MapKind::Density => &self.density,
            MapKind::Direction => &self.direction,
            MapKind::Curl => &self.curl,
            MapKind::Clumpiness => &self.clumpiness,
            MapKind::TipColor => &self.tip_color,
        }
    }

    /// (See `path`.)
    pub fn path_mut(&mut self, kind: MapKind) -> &mut Option<PathBuf> {
        match kind {
            MapKind::Length => &mut self.length,
            MapKind::Density => &mut self.density,
            MapKind::Direction => &mut self.direction,
            MapKind::Curl => &mut self.curl,
            MapKind::Clumpiness => &mut self.clumpiness,
            MapKind::TipColor => &mut self.tip_color,
        }
    }
}

/// Per-vertex groom the shell vertex stage reads: length, comb (x, y), curl.
pub type GroomVertexValues = [f32; 4];

/// The loaded style maps; `notes` says what was adjusted on the way (resampling).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Groom {
    maps: [Option<StyleMap>; 6],
    /// What was adjusted on load, in words.
    pub notes: Vec<String>,
}

/// The maps the fragment stage reads, packed into one texture.
const FRAGMENT_MAPS: [MapKind; 3] = [MapKind::Length, MapKind::Density, MapKind::Clumpiness];

impl Groom {
    /// Reads every map `config` names (paths already resolved against the preset). Maps over
    /// `MAX_MAP_SIDE` are resampled down, and fragment maps of different sizes are resampled to
    /// the largest (they share one texture); both are said in `notes`.
    pub fn load(config: &GroomConfig) -> Result<Groom, crate::input::color_texture::TextureError> {
        let mut groom = Groom::default();
        for kind in MapKind::ALL {
            let Some(path) = config.path(kind) else { continue };
            let mut map = StyleMap::load(kind, path)?;
            if map.width > MAX_MAP_SIDE || map.height > MAX_MAP_SIDE {
                let scale = MAX_MAP_SIDE as f32 / map.width.max(map.height) as f32;
                let (w, h) = (
                    (map.width as f32 * scale).round().max(1.0) as u32,
                    (map.height as f32 * scale).round().max(1.0) as u32,
                );
                groom.notes.push(format!(
                    "{}: {}×{} is over {MAX_MAP_SIDE} a side; resampled to {w}×{h}",
                    path.display(),
                    map.width,
                    map.height
                ));
                map = map.resampled(w, h);
            }
            groom.maps[kind.index()] = Some(map);
        }
        groom.share_fragment_size(config);
        Ok(groom)
    }

    /// Resamples the fragment maps to the largest of them, saying which.
    fn share_fragment_size(&mut self, config: &GroomConfig) {
        let Some((w, h)) = self.fragment_size() else { return };
        for kind in FRAGMENT_MAPS {
            let Some(map) = self.maps[kind.index()].as_mut() else { continue };
            if (map.width, map.height) != (w, h) {
                let shown =
                    config.path(kind).as_ref().map_or(kind.name().to_string(), |p| p.display().to_string());
                self.notes.push(format!(
                    "{shown}: {}×{} resampled to {w}×{h}, the size of the largest of the length, density and \
                     clumpiness maps (they share one texture); paint them at one size to avoid this",
                    map.width, map.height
                ));
                *map = map.resampled(w, h);
            }
        }
    }

    fn fragment_size(&self) -> Option<(u32, u32)> {
        FRAGMENT_MAPS
            .iter()
            .filter_map(|&k| self.map(k))
            .map(|m| (m.width, m.height))
            .max_by_key(|&(w, h)| w as u64 * h as u64)
    }

    /// Whether the fragment stage has maps to read (length, density or clumpiness).
    pub fn has_fragment_maps(&self) -> bool {
        self.fragment_size().is_some()
    }

    /// The map of `kind`, if loaded.
    pub fn map(&self, kind: MapKind) -> Option<&StyleMap> {
        self.maps[kind.index()].as_ref()
    }

    /// The map of `kind`, created neutral at `side`² (or at the fragment maps' size, which it must
    /// share) if the groom has none yet: what a brush paints into.
    pub fn map_mut(&mut self, kind: MapKind, side: u32) -> &mut StyleMap {
        let (w, h) = match self.fragment_size() {
            Some(size) if FRAGMENT_MAPS.contains(&kind) => size,
            _ => (side, side),
        };
        self.maps[kind.index()].get_or_insert_with(|| StyleMap::neutral(kind, w, h))
    }

    /// Puts back a map as it was (undo), `None` removing it.
    pub fn replace(&mut self, kind: MapKind, map: Option<StyleMap>) {
        self.maps[kind.index()] = map;
    }

    /// No map is loaded.
    pub fn is_empty(&self) -> bool {
        self.maps.iter().all(Option::is_none)
    }

    /// The map's value at `uv`, or the neutral value without one.
    pub fn sample(&self, kind: MapKind, uv: Vec2) -> [f32; 4] {
        match self.map(kind) {
            Some(map) => map.sample(uv),
            None => {
                let n = kind.neutral();
                [n[0], n[1], n[2], 0.0]
            }
        }
    }

    /// The comb at `uv`, capped at `MAX_LEAN`.
    pub fn lean(&self, uv: Vec2) -> Vec2 {
        let [x, y, ..] = self.sample(MapKind::Direction, uv);
        let c = Vec2::new(x, y);
        let length = c.length();
        if length > MAX_LEAN {
            c * (MAX_LEAN / length)
        } else {
            c
        }
    }

    /// Per render vertex: length, comb and curl at the UV of its position's first seam copy, so
    /// the copies of one position keep one shape (as they keep one wetness).
    pub fn vertex_values(&self, mesh: &Mesh) -> Vec<GroomVertexValues> {
        mesh.shared_uvs()
            .into_iter()
            .map(|uv| {
                let c = self.lean(uv);
                [
                    self.sample(MapKind::Length, uv)[0].max(0.0),
                    c.x,
                    c.y,
                    self.sample(MapKind::Curl, uv)[0].max(0.0),
                ]
            })
            .collect()
    }

    /// Per triangle, the comb in the triangle's own frame (`face_frame`), for the strand dynamics:
    /// the mean of its corners' rest directions. Empty without a direction map.
    pub fn face_leans(&self, mesh: &Mesh) -> Vec<Vec2> {
        if self.map(MapKind::Direction).is_none() {
            return Vec::new();
        }
        let leans: Vec<Vec2> = mesh.shared_uvs().into_iter().map(|uv| self.lean(uv)).collect();
        triangles(&mesh.indices)
            .map(|tri| {
                let tri = tri.map(|i| i as usize);
                if tri.iter().all(|&i| leans[i] == Vec2::ZERO) {
                    return Vec2::ZERO;
                }
                let d: Vec3 = tri
                    .iter()
                    .map(|&i| {
                        lean_direction(leans[i], [mesh.tangents[i], mesh.bitangents[i], mesh.normals[i]])
                    })
                    .sum();
                let (t, b, _) = face_frame(tri.map(|i| mesh.positions[i]));
                let d = d.normalize_or_zero();
                let lean = Vec2::new(d.dot(t), d.dot(b));
                lean * (MAX_LEAN / lean.length().max(MAX_LEAN))
            })
            .collect()
    }

    /// The fragment maps packed per texel as (length, density, clumpiness, 1), with the size; None
    /// when the groom has none of them (the shader then skips the lookup).
    pub fn fragment_texels(&self) -> Option<(u32, u32, Vec<[f32; 4]>)> {
        let (w, h) = self.fragment_size()?;
        let value = |kind: MapKind, i: usize| self.map(kind).map_or(1.0, |m| m.values[i]);
        let texels = (0..w as usize * h as usize)
            .map(|i| {
                [value(MapKind::Length, i), value(MapKind::Density, i), value(MapKind::Clumpiness, i), 1.0]
            })
            .collect();
        Some((w, h, texels))
    }

    /// The tip colour as RGBA8 sRGB with its size (1×1 white without a map).
    pub fn tip_texels(&self) -> (u32, u32, Vec<u8>) {
        match self.map(MapKind::TipColor) {
            Some(m) => (
                m.width,
                m.height,
                m.values
                    .chunks_exact(3)
                    .flat_map(|c| [c[0], c[1], c[2], 1.0].map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8))
                    .collect(),
            ),
            None => (1, 1, vec![255; 4]),
        }
    }
}

/// Writes a groomed preset `preset` (…/NAME.toml): every map of `groom` as a PNG in the folder
/// NAME-groom beside it (and `color`, when given, as its colour texture there), then `config` with
/// `[groom]` (and `fur.color_texture`) naming them relative to the preset, so opening the preset
/// restores the look. A map the groom does not have is left out of the preset. Atomic per file.
pub fn save_groomed_preset(
    preset: &std::path::Path,
    groom: &Groom,
    color: Option<&crate::ColorTexture>,
    config: &crate::Config,
) -> Result<crate::Config, String> {
    let stem = preset.file_stem().ok_or_else(|| format!("{}: names no file", preset.display()))?;
    let folder_name = format!("{}-groom", stem.to_string_lossy());
    let folder = preset.parent().unwrap_or(std::path::Path::new("")).join(&folder_name);
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: cannot create: {e}", folder.display()))?;
    let mut saved = config.clone();
    saved.groom = GroomConfig { tip_blend: config.groom.tip_blend, ..Default::default() };
    for kind in MapKind::ALL {
        if let Some(map) = groom.map(kind) {
            let file = format!("{}.png", kind.name());
            map.save(kind, &folder.join(&file))?;
            *saved.groom.path_mut(kind) = Some(PathBuf::from(&folder_name).join(file));
        }
    }
    if let Some(color) = color {
        crate::output::write_png(&folder.join("color.png"), color.width, color.height, &color.rgba)?;
        saved.fur.color_texture = Some(PathBuf::from(&folder_name).join("color.png"));
    }
    crate::output::write_atomic(preset, saved.to_toml().as_bytes())
        .map_err(|e| format!("{}: cannot write: {e}", preset.display()))?;
    Ok(saved)
}

/// A triangle's own frame: its first edge, the in-plane perpendicular, its normal. It follows the
/// triangle through any pose, so a comb stored in it follows the skin.
pub fn face_frame(p: [Vec3; 3]) -> (Vec3, Vec3, Vec3) {
    let n = (p[1] - p[0]).cross(p[2] - p[0]).try_normalize().unwrap_or(Vec3::Y);
    let t = (p[1] - p[0]).try_normalize().unwrap_or_else(|| n.any_orthonormal_vector());
    (t, n.cross(t), n)
}

/// The direction a comb `lean` gives in the frame [t, b, n]: x·t + y·b + √(1 − x² − y²)·n (the
/// shader's `strand_frame` does the same per vertex).
pub fn lean_direction(lean: Vec2, [t, b, n]: [Vec3; 3]) -> Vec3 {
    lean.x * t + lean.y * b + (1.0 - lean.length_squared()).max(0.0).sqrt() * n
}

/// The rest direction of a strand on triangle `p` combed by `lean` (its frame's x, y): the face
/// normal itself when there is no comb.
pub fn rest_direction(p: [Vec3; 3], lean: Vec2) -> (Vec3, Vec3) {
    let (t, b, n) = face_frame(p);
    if lean == Vec2::ZERO {
        return (n, n);
    }
    (n, lean_direction(lean, [t, b, n]))
}
