//! Brushes that paint the style maps on the surface: a dab changes every texel whose point on the
//! mesh lies within the brush radius of the point hit (a ball in model space, so a brush is round
//! on the fur whatever the UV map does), and a mirrored dab repeats it across a plane through the
//! mesh's centre. Strokes are undoable: each keeps the rectangle it changed, before and after.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use super::{Groom, MapKind, StyleMap, DEFAULT_MAP_SIDE};
use crate::input::color_texture::ColorTexture;
use crate::input::mesh::{triangles, Mesh};
use crate::input::raster::for_each_texel_in;

/// What a brush does to the texels it covers, each by its weight w (strength × falloff).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BrushKind {
    /// Leans the fur along the stroke, `value` = how far (0 upright … 0.98 nearly flat).
    Comb,
    /// Length toward 1.
    Grow,
    /// Length toward `value`.
    Cut,
    /// Length toward 0: bald.
    Shave,
    /// Density toward `value`.
    Density,
    /// Curl toward `value`.
    Curl,
    /// The colour texture toward `color`.
    Tint,
    /// Every map toward its 3×3 mean.
    Smooth,
    /// Every map toward neutral and the colour back to the original texture.
    Erase,
}

impl BrushKind {
    /// Every kind, in the panel's order.
    pub const ALL: [BrushKind; 9] = [
        BrushKind::Comb,
        BrushKind::Grow,
        BrushKind::Cut,
        BrushKind::Shave,
        BrushKind::Density,
        BrushKind::Curl,
        BrushKind::Tint,
        BrushKind::Smooth,
        BrushKind::Erase,
    ];

    /// Its name in presets and scripts.
    pub fn name(self) -> &'static str {
        match self {
            BrushKind::Comb => "comb",
            BrushKind::Grow => "grow",
            BrushKind::Cut => "cut",
            BrushKind::Shave => "shave",
            BrushKind::Density => "density",
            BrushKind::Curl => "curl",
            BrushKind::Tint => "tint",
            BrushKind::Smooth => "smooth",
            BrushKind::Erase => "erase",
        }
    }

    /// The kind of that name.
    pub fn from_name(name: &str) -> Option<BrushKind> {
        BrushKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The maps (and whether the colour texture) a dab changes.
    fn layers(self, groom: &Groom) -> (Vec<MapKind>, bool) {
        match self {
            BrushKind::Comb => (vec![MapKind::Direction], false),
            BrushKind::Grow | BrushKind::Cut | BrushKind::Shave => (vec![MapKind::Length], false),
            BrushKind::Density => (vec![MapKind::Density], false),
            BrushKind::Curl => (vec![MapKind::Curl], false),
            BrushKind::Tint => (Vec::new(), true),
            BrushKind::Smooth | BrushKind::Erase => {
                (MapKind::ALL.into_iter().filter(|&k| groom.map(k).is_some()).collect(), true)
            }
        }
    }
}

/// A plane through the mesh's centre that every dab is repeated across.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mirror {
    /// No mirror.
    #[default]
    Off,
    /// Mirrored across x = 0.
    X,
    /// Mirrored across y = 0.
    Y,
    /// Mirrored across z = 0.
    Z,
}

impl Mirror {
    /// Every choice, in the panel's order.
    pub const ALL: [Mirror; 4] = [Mirror::Off, Mirror::X, Mirror::Y, Mirror::Z];

    /// Its name in presets and scripts.
    pub fn name(self) -> &'static str {
        match self {
            Mirror::Off => "off",
            Mirror::X => "x",
            Mirror::Y => "y",
            Mirror::Z => "z",
        }
    }

    /// The choice of that name.
    pub fn from_name(name: &str) -> Option<Mirror> {
        Mirror::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The axis the plane is normal to (None: off).
    pub fn axis(self) -> Option<usize> {
        match self {
            Mirror::Off => None,
            Mirror::X => Some(0),
            Mirror::Y => Some(1),
            Mirror::Z => Some(2),
        }
    }
}

/// A grooming brush: what it does and how it lands on the surface.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Brush {
    /// What it does.
    pub kind: BrushKind,
    /// Radius in bounding radii of the mesh.
    pub radius: f32,
    /// Weight at the centre, 0–1.
    pub strength: f32,
    /// 0 = a hard edge; 1 = the weight falls smoothly from the centre to the rim.
    pub falloff: f32,
    /// The target of comb, cut, density and curl.
    pub value: f32,
    /// The tint, sRGB 0–1.
    pub color: [f32; 3],
    /// Whether each dab lands mirrored too.
    pub mirror: Mirror,
}

impl Default for Brush {
    fn default() -> Self {
        Brush {
            kind: BrushKind::Comb,
            radius: 0.15,
            strength: 0.6,
            falloff: 0.7,
            value: 0.6,
            color: [0.9, 0.85, 0.8],
            mirror: Mirror::Off,
        }
    }
}

impl Brush {
    fn weight(&self, distance: f32, radius: f32) -> f32 {
        let x = distance / radius.max(1e-12);
        if x >= 1.0 {
            return 0.0;
        }
        let edge = 1.0 - self.falloff.clamp(0.0, 1.0);
        let t = ((x - edge) / (1.0 - edge).max(1e-6)).clamp(0.0, 1.0);
        self.strength.clamp(0.0, 1.0) * (1.0 - t * t * (3.0 - 2.0 * t))
    }
}

/// Where each texel of a `width` × `height` map lies on the mesh (position and tangent frame), for
/// the texels on a UV chart and a two-texel gutter around them (so bilinear lookups at a chart's
/// edge read painted values too).
pub struct TexelSurface {
    width: u32,
    /// (texel index, position, tangent, bitangent), sorted by the grid cell of the position.
    texels: Vec<(usize, Vec3, Vec3, Vec3)>,
    /// A grid over the mesh (`GRID_CELLS` cells across its bounding radius): each cell's run of
    /// `texels`, so a dab visits the texels near it only, not the whole map.
    cells: HashMap<[i32; 3], std::ops::Range<usize>>,
    cell: f32,
}

/// Grid cells across the mesh's bounding radius.
const GRID_CELLS: f32 = 32.0;

impl TexelSurface {
    /// Over `uvs`: the mesh's fur UVs for a style map, its colour UVs for the colour texture.
    pub fn new(mesh: &Mesh, uvs: &[Vec2], width: u32, height: u32) -> TexelSurface {
        let mut at: Vec<Option<usize>> = vec![None; width as usize * height as usize];
        let mut texels = Vec::new();
        for tri in triangles(&mesh.indices) {
            let [a, b, c] = tri.map(|i| i as usize);
            let uv = [uvs[a], uvs[b], uvs[c]];
            let area = (uv[1] - uv[0]).perp_dot(uv[2] - uv[0]);
            for_each_texel_in(uv, [width, height], |x, y| {
                let i = (y * width + x) as usize;
                if at[i].is_some() {
                    return;
                }
                let p = Vec2::new((x as f32 + 0.5) / width as f32, (y as f32 + 0.5) / height as f32);
                let wb = (p - uv[0]).perp_dot(uv[2] - uv[0]) / area;
                let wc = (uv[1] - uv[0]).perp_dot(p - uv[0]) / area;
                let w = [1.0 - wb - wc, wb, wc];
                let mix = |v: &[Vec3]| v[a] * w[0] + v[b] * w[1] + v[c] * w[2];
                at[i] = Some(texels.len());
                texels.push((i, mix(&mesh.positions), mix(&mesh.tangents), mix(&mesh.bitangents)));
            });
        }
        // The gutter: two rings of off-chart texels copy a neighbour on the chart.
        for _ in 0..2 {
            let ring: Vec<(usize, usize)> = (0..at.len())
                .filter(|&i| at[i].is_none())
                .filter_map(|i| {
                    let (x, y) = ((i % width as usize) as i64, (i / width as usize) as i64);
                    [(-1, 0), (1, 0), (0, -1), (0, 1)].into_iter().find_map(|(dx, dy)| {
                        let (nx, ny) = (x + dx, y + dy);
                        let inside = nx >= 0 && ny >= 0 && nx < width as i64 && ny < height as i64;
                        inside.then(|| at[(ny * width as i64 + nx) as usize]).flatten().map(|j| (i, j))
                    })
                })
                .collect();
            for (i, j) in ring {
                let (_, p, t, b) = texels[j];
                at[i] = Some(texels.len());
                texels.push((i, p, t, b));
            }
        }
        let cell = mesh.bounds().radius().max(1e-30) / GRID_CELLS;
        let key = |p: Vec3| (p / cell).floor().as_ivec3().to_array();
        texels.sort_by_key(|t| key(t.1));
        let mut cells = HashMap::new();
        let mut start = 0;
        for end in 1..=texels.len() {
            if end == texels.len() || key(texels[end].1) != key(texels[start].1) {
                cells.insert(key(texels[start].1), start..end);
                start = end;
            }
        }
        TexelSurface { width, texels, cells, cell }
    }

    /// The texels whose grid cell a ball of `radius` around `centre` may reach.
    fn near(&self, centre: Vec3, radius: f32) -> impl Iterator<Item = &(usize, Vec3, Vec3, Vec3)> {
        let lo = ((centre - radius) / self.cell).floor().as_ivec3();
        let hi = ((centre + radius) / self.cell).floor().as_ivec3();
        // A ball wider than the grid (or a point far off it) reaches every cell there is.
        let span = (hi - lo).max_element() as i64 + 1;
        let every = span.pow(3) > self.cells.len() as i64;
        let keys: Vec<std::ops::Range<usize>> = if every {
            self.cells.values().cloned().collect()
        } else {
            (lo.x..=hi.x)
                .flat_map(|x| (lo.y..=hi.y).flat_map(move |y| (lo.z..=hi.z).map(move |z| [x, y, z])))
                .filter_map(|k| self.cells.get(&k).cloned())
                .collect()
        };
        keys.into_iter().flat_map(|range| self.texels[range].iter())
    }
}

/// The part of one layer (a map, or the colour texture) a stroke changed, before and after.
#[derive(Debug, Clone)]
struct Patch {
    kind: Option<MapKind>,
    /// The map did not exist before the stroke (undo removes it).
    created: bool,
    size: (u32, u32),
    rect: [u32; 4],
    before: Vec<f32>,
    after: Vec<f32>,
}

/// What an edit changed: which maps, and whether the colour texture (what to upload again).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Changed {
    maps: [bool; 6],
    /// The colour texture changed.
    pub color: bool,
}

impl Changed {
    /// Everything: after an undo, or new assets.
    pub const ALL: Changed = Changed { maps: [true; 6], color: true };

    /// The map of `kind` changed.
    pub fn map(&self, kind: MapKind) -> bool {
        self.maps[kind.index()]
    }

    /// Whether any of `kinds` changed.
    pub fn any(&self, kinds: &[MapKind]) -> bool {
        kinds.iter().any(|&k| self.map(k))
    }

    /// A map (`Some`) or the colour texture (`None`) changed.
    fn add(&mut self, layer: Option<MapKind>) {
        match layer {
            Some(kind) => self.maps[kind.index()] = true,
            None => self.color = true,
        }
    }

    /// Adds what `other` changed.
    pub fn merge(&mut self, other: Changed) {
        for (a, b) in self.maps.iter_mut().zip(other.maps) {
            *a |= b;
        }
        self.color |= other.color;
    }
}

/// One stroke, undoable.
#[derive(Debug, Clone, Default)]
pub struct GroomEdit {
    patches: Vec<Patch>,
}

/// A layer's values and width, whichever kind it is.
fn layer_values<'a>(
    groom: &'a mut Groom,
    color: &'a mut ColorTexture,
    kind: Option<MapKind>,
) -> LayerRef<'a> {
    match kind {
        Some(k) => {
            let map = groom.map_mut(k, DEFAULT_MAP_SIDE);
            LayerRef::Map(map)
        }
        None => LayerRef::Color(color),
    }
}

enum LayerRef<'a> {
    Map(&'a mut StyleMap),
    Color(&'a mut ColorTexture),
}

impl LayerRef<'_> {
    fn size(&self) -> (u32, u32, usize) {
        match self {
            LayerRef::Map(m) => (m.width, m.height, m.channels),
            LayerRef::Color(c) => (c.width, c.height, 4),
        }
    }

    fn read(&self, i: usize) -> f32 {
        match self {
            LayerRef::Map(m) => m.values[i],
            LayerRef::Color(c) => c.rgba[i] as f32 / 255.0,
        }
    }

    fn write(&mut self, i: usize, v: f32) {
        match self {
            LayerRef::Map(m) => m.values[i] = v,
            LayerRef::Color(c) => c.rgba[i] = (v.clamp(0.0, 1.0) * 255.0).round() as u8,
        }
    }
}

/// A stroke in progress: each layer's values before it and the texels it touched.
struct Open {
    before: HashMap<Option<MapKind>, (bool, Vec<f32>)>,
    touched: HashMap<Option<MapKind>, [u32; 4]>,
    /// The previous dab's point: a comb follows the stroke from it.
    last: Option<Vec3>,
}

/// Paints strokes on a groom and the colour texture, and undoes and redoes them.
pub struct Painter {
    /// Per layer size and whether it is the colour texture (which lies on the colour UVs).
    surfaces: HashMap<(u32, u32, bool), TexelSurface>,
    centre: Vec3,
    radius: f32,
    original_color: ColorTexture,
    undo: Vec<GroomEdit>,
    redo: Vec<GroomEdit>,
    open: Option<Open>,
}

/// Strokes kept for undo.
pub const UNDO_DEPTH: usize = 100;

mod paint;
pub use paint::rest_point;

impl Painter {
    /// The strokes the undo list holds.
    pub fn undo_depth(&self) -> usize {
        self.undo.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_finds_every_texel_a_ball_reaches() {
        let mesh = crate::input::mesh::torus(&Default::default()).unwrap();
        let surface = TexelSurface::new(&mesh, &mesh.uvs, 96, 64);
        let radius = mesh.bounds().radius();
        for (centre, r) in
            [(Vec3::ZERO, 0.3), (mesh.positions[17], 0.05), (mesh.positions[400], 0.2), (Vec3::X * 9.0, 20.0)]
        {
            let r = r * radius;
            let mut near: Vec<usize> =
                surface.near(centre, r).filter(|t| (t.1 - centre).length() < r).map(|t| t.0).collect();
            let mut all: Vec<usize> =
                surface.texels.iter().filter(|t| (t.1 - centre).length() < r).map(|t| t.0).collect();
            near.sort();
            all.sort();
            assert_eq!(near, all, "ball at {centre} of radius {r}");
        }
    }
}
