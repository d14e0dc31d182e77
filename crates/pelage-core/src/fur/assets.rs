//! Everything the renderer uploads, prepared on the CPU from a mesh and the configuration.

use glam::Vec2;

use crate::fur::fur_texture::{generate_fur_texture, FurGeometryTexture};
use crate::fur::groom::Groom;
use crate::fur::solid_coat;
use crate::fur::wetness::{clump_size, rasterize_charts, WetnessMask};
use crate::input::color_texture::{ColorTexture, TextureError};
use crate::input::mesh::{uv_stretch, Bounds, MaterialTexture, Mesh};
use crate::settings::config::{Config, DEFAULT_LENGTH};

/// Size of the procedural colour texture.
const PROCEDURAL_COLOR_SIZE: u32 = 256;

/// The strands' colour texture: the configured one first, then the one `mesh`'s material brings,
/// then the procedural coat of `fur.texture.seed`: on the UV square where `mesh`'s colour UVs
/// are seamless for it (or no mesh is given), else baked from its surface (`solid_coat`).
pub fn coat_colour(config: &Config, mesh: Option<&Mesh>) -> Result<ColorTexture, TextureError> {
    let seed = config.fur.texture.seed;
    match (&config.fur.color_texture, mesh.and_then(|m| m.material_texture.as_ref())) {
        (Some(path), _) | (None, Some(MaterialTexture::File(path))) => ColorTexture::load(path),
        (None, Some(MaterialTexture::Image(image))) => Ok(image.clone()),
        (None, None) => Ok(match mesh {
            Some(mesh) if !solid_coat::seamless_color_uvs(mesh) => solid_coat::solid_coat(mesh, seed),
            _ => ColorTexture::procedural(PROCEDURAL_COLOR_SIZE, seed),
        }),
    }
}

/// L0 in mesh units on a mesh of bounding radius `radius` (`FurAssets::fur_length`).
fn fur_length(radius: f32, thin_thickness: Option<f32>, config: &Config) -> f32 {
    match (config.fur.length, thickness_limit(thin_thickness, config)) {
        (Some(length), _) => length * radius,
        (None, Some(limit)) => (DEFAULT_LENGTH * radius).min(limit),
        (None, None) => DEFAULT_LENGTH * radius,
    }
}

fn thickness_limit(thin_thickness: Option<f32>, config: &Config) -> Option<f32> {
    let share = config.fur.thickness_share;
    thin_thickness.filter(|_| share > 0.0).map(|t| share * t)
}

/// Everything the renderer needs that is computed once from the mesh and the configuration: the mesh, the fur's textures, the charts, the groom, the fins' texture.
pub struct FurAssets {
    /// The mesh, with its tangent frames.
    pub mesh: Mesh,
    /// The fur's geometry texture (its layers).
    pub geometry_texture: FurGeometryTexture,
    /// The coat's colour.
    pub color_texture: ColorTexture,
    /// The style maps (`[groom]`); empty = the same fur everywhere.
    pub groom: Groom,
    /// World length of one UV unit along U and V (see `uv_stretch`).
    pub uv_stretch: Vec2,
    /// Edge of the wetness mask, and which of its texels lie on a UV chart.
    pub mask_size: u32,
    /// Per wetness-mask texel: inside a UV chart.
    pub charts: Vec<bool>,
    /// The mesh's bounds, measured once: fur length, framing and strands derive from them.
    pub bounds: Bounds,
    /// Edge of the deep opacity map (`shadows.resolution`).
    pub shadow_resolution: u32,
    /// Every mesh edge once (`fins::fin_edges`) and the strands seen from the side.
    pub fin_edges: Vec<[u32; 4]>,
    /// The fins' texture.
    pub fin_texture: crate::drawing::fins::FinTexture,
    /// How thick the mesh is where it is thin (`mesh::thin_thickness`, mesh units): the fur's
    /// length is held under `fur.thickness_share` of it.
    pub thin_thickness: Option<f32>,
}

impl FurAssets {
    /// Builds them: the fur texture, the coat, the charts and the groom's maps, as `config` says.
    pub fn prepare(mut mesh: Mesh, config: &Config) -> Result<FurAssets, TextureError> {
        // With no texture to place, the procedural coat lies on the fur's UVs: Pelage's own charts
        // never overlap, where an artist's may (mirrored halves sharing texels).
        if config.fur.color_texture.is_none() && mesh.material_texture.is_none() {
            mesh.color_uvs.clone_from(&mesh.uvs);
        }
        let color_texture = coat_colour(config, Some(&mesh))?;
        let geometry_texture = generate_fur_texture(
            &config.fur.texture,
            crate::fur::shells::texture_layers(config.fur.layers, config.fur.texture.size),
        );
        let uv_stretch = uv_stretch(&mesh.positions, &mesh.uvs, &mesh.indices);
        let bounds = mesh.bounds();
        let thin_thickness = crate::input::mesh::thin_thickness(&mesh);
        let length = fur_length(bounds.radius(), thin_thickness, config);
        let mask_size = clump_size::mask_size(&config.wetness, length, clump_size::uv_length(uv_stretch));
        let charts = rasterize_charts(&mesh.uvs, &mesh.indices, mask_size);
        let groom = Groom::load(&config.groom)?;
        let shadow_resolution = config.shadows.resolution;
        let fin_edges = crate::drawing::fins::fin_edges(&mesh);
        let fin_texture = crate::drawing::fins::fin_texture(&config.fur.texture);
        Ok(FurAssets {
            mesh,
            geometry_texture,
            color_texture,
            groom,
            uv_stretch,
            mask_size,
            charts,
            bounds,
            shadow_resolution,
            fin_edges,
            fin_texture,
            thin_thickness,
        })
    }

    /// Whether `prepare` would make other assets from `b` than from `a`: the settings it reads
    /// (the fur texture and its layers, the coat, the wetness mask's size, the groom's maps, the
    /// shadow map's size). What else a host rebuilds on (a new mesh, its renderer's MSAA) is its own.
    pub fn inputs_differ(a: &Config, b: &Config) -> bool {
        a.fur.layers != b.fur.layers
            || a.fur.texture != b.fur.texture
            || a.fur.color_texture != b.fur.color_texture
            || a.wetness.mask_size != b.wetness.mask_size
            || a.shadows.resolution != b.shadows.resolution
            || crate::fur::groom::MapKind::ALL.iter().any(|&k| a.groom.path(k) != b.groom.path(k))
    }

    /// Whether a host must build the fur again — `prepare`, then a new `FurSimulation` and its
    /// renderer — to show `b` after `a`: the assets' inputs (`inputs_differ`), and what the
    /// simulation bakes when it starts: the strands' rest length (`fur.length`,
    /// `fur.thickness_share`), the wind's seeded gusts and the mask's clump metric
    /// (`wetness.round_clumps`), and a mask these assets hold at another size than `b`'s clumps
    /// need (`mask_size_for`). Every other setting takes effect in place. What else a host
    /// builds from (its mesh's source, its target's MSAA) is its own to compare.
    pub fn rebuild_needed(&self, a: &Config, b: &Config) -> bool {
        FurAssets::inputs_differ(a, b)
            || (a.fur.length, a.fur.thickness_share) != (b.fur.length, b.fur.thickness_share)
            || a.dynamics.wind != b.dynamics.wind
            || a.wetness.round_clumps != b.wetness.round_clumps
            || self.mask_size != self.mask_size_for(b)
    }

    /// The wetness mask's edge `config` asks of this mesh: `wetness.mask_size`, grown where the
    /// clumps its fur length sizes need finer texels (`clump_size::mask_size`).
    pub fn mask_size_for(&self, config: &Config) -> u32 {
        clump_size::mask_size(&config.wetness, self.fur_length(config), self.uv_length())
    }

    /// Surface length of one UV unit (`clump_size::uv_length`).
    pub fn uv_length(&self) -> f32 {
        clump_size::uv_length(self.uv_stretch)
    }

    /// L0 in mesh units: the configured length, a fraction of the bounding radius; without one
    /// `DEFAULT_LENGTH`, at most `fur.thickness_share` of the mesh's thin parts.
    pub fn fur_length(&self, config: &Config) -> f32 {
        fur_length(self.bounds.radius(), self.thin_thickness, config)
    }

    fn thickness_limit(&self, config: &Config) -> Option<f32> {
        thickness_limit(self.thin_thickness, config)
    }

    /// A line for the user where the default length was shortened to suit the mesh, saying how to
    /// choose another.
    pub fn length_note(&self, config: &Config) -> Option<String> {
        let limit = self.thickness_limit(config).filter(|_| config.fur.length.is_none())?;
        let radius = self.bounds.radius();
        (DEFAULT_LENGTH * radius > limit).then(|| {
            format!(
                "fur length {:.3} R: the default {DEFAULT_LENGTH} R shortened to {} of the mesh's thin parts ({:.3} R thick), so they keep their shape; --length (fur.length) sets it",
                limit / radius,
                config.fur.thickness_share,
                self.thin_thickness.unwrap_or(0.0) / radius
            )
        })
    }

    /// A line for the user where style maps are read on Pelage's own UVs of a file that has UVs of
    /// its own: a map painted on those would land elsewhere.
    pub fn style_map_note(&self, config: &Config) -> Option<String> {
        let painted = crate::fur::groom::MapKind::ALL.iter().any(|&k| config.groom.path(k).is_some());
        (painted && self.mesh.own_fur_uvs).then(|| {
            "the style maps are read on Pelage's own UVs of this mesh, where its fur grows (its UVs stretch the fur);              maps painted on the file's UVs need unwrap.fur_uvs = \"file\" (--fur-uvs file)"
                .to_string()
        })
    }

    /// The UV map's aspect: surface length per UV unit along U and V, scaled to a geometric mean
    /// of 1 ((1, 1) where it cannot be measured).
    pub fn uv_aspect(&self) -> Vec2 {
        let s = self.uv_stretch;
        if !(s.x > 0.0 && s.y > 0.0 && s.is_finite()) {
            return Vec2::ONE;
        }
        s / (s.x * s.y).sqrt()
    }

    /// Repeats of the geometry tile along U and V. With isotropic tiling the tile is stretched so
    /// its texels are square on the surface, keeping the geometric mean at `fur.tiling`.
    pub fn tiling(&self, config: &Config) -> Vec2 {
        let aspect = if config.fur.isotropic_tiling { self.uv_aspect() } else { Vec2::ONE };
        aspect * config.fur.tiling
    }

    /// The metric clump radii are measured in: the UV aspect, so clumps are round on the surface
    /// (docs/METHOD.md, "Clumping"), or plain UV distance with `wetness.round_clumps` off.
    pub fn clump_metric(&self, config: &Config) -> Vec2 {
        if config.wetness.round_clumps {
            self.uv_aspect()
        } else {
            Vec2::ONE
        }
    }

    /// A dry wetness mask for these assets: their chart layout and clump metric.
    pub fn wetness_mask(&self, config: &Config) -> WetnessMask {
        WetnessMask::new(self.mask_size, self.charts.clone()).with_metric(self.clump_metric(config))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::{torus, TorusParams};

    #[test]
    fn the_inputs_of_prepare_differ_where_it_reads_them() {
        let base = Config::default();
        let changed = |edit: fn(&mut Config)| {
            let mut c = base.clone();
            edit(&mut c);
            FurAssets::inputs_differ(&base, &c)
        };
        assert!(!changed(|_| {}));
        assert!(changed(|c| c.fur.texture.density += 1));
        assert!(changed(|c| c.fur.layers *= 2));
        assert!(changed(|c| c.wetness.mask_size /= 2));
        assert!(changed(|c| c.shadows.resolution /= 2), "the viewer's check had it, Bevy's did not");
        assert!(changed(|c| c.fur.color_texture = Some("coat.png".into())));
        // Uniforms: the same textures take the new values.
        assert!(!changed(|c| c.fur.curl_radius = 0.05));
        assert!(!changed(|c| c.wetness.clump_strength = 2.0));
    }

    #[test]
    fn a_rebuild_follows_what_the_simulation_bakes_too() {
        let mut base = Config::default();
        base.fur.texture.size = 16;
        let assets = FurAssets::prepare(torus(&TorusParams::default()).unwrap(), &base).unwrap();
        let rebuilds = |edit: fn(&mut Config)| {
            let mut c = base.clone();
            edit(&mut c);
            assets.rebuild_needed(&base, &c)
        };
        assert!(!rebuilds(|_| {}));
        assert!(rebuilds(|c| c.fur.layers *= 2), "the assets' inputs");
        assert!(rebuilds(|c| c.fur.length = Some(0.3)), "the strands' rest length");
        assert!(rebuilds(|c| c.dynamics.wind.strength += 1.0), "the wind's gusts");
        assert!(rebuilds(|c| c.wetness.round_clumps = !c.wetness.round_clumps), "the clump metric");
        assert!(!rebuilds(|c| c.groom.tip_blend = 0.5), "a uniform");
        assert!(!rebuilds(|c| c.fins.enabled = !c.fins.enabled), "the renderer draws them or not");
        assert!(!rebuilds(|c| c.wetness.clump_size = 0.4), "clumps the mask resolves: a uniform");
        assert!(rebuilds(|c| c.wetness.clump_size = 0.05), "clumps that need a finer mask");
    }

    #[test]
    fn isotropic_tiling_follows_the_torus_aspect() {
        let mut config = Config::default();
        config.fur.texture.size = 16;
        let assets = FurAssets::prepare(torus(&TorusParams::default()).unwrap(), &config).unwrap();
        let tiling = assets.tiling(&config);
        // U runs around the ring, V around the tube (2π·0.35). Area-weighted, the ring's radius
        // R + r·cos φ averages to R(1 + r²/2R²).
        let ratio = tiling.x / tiling.y;
        assert!((ratio - (1.0 + 0.35f32.powi(2) / 2.0) / 0.35).abs() < 0.02, "{tiling}");
        assert!((tiling.x * tiling.y).sqrt() - config.fur.tiling < 1e-4);
        config.fur.isotropic_tiling = false;
        assert_eq!(assets.tiling(&config), Vec2::splat(config.fur.tiling));
    }
}
