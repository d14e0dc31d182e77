//! Automatic UV parameterization for meshes that come without one. The paper computed its UVs with
//! CGAL; here `uvunwrap` does it (xatlas-style chart growing, LSCM + ARAP flattening, shape packing,
//! pure Rust and deterministic). The only Rust xatlas binding on the registry, xatlas-rs 0.1.3,
//! declares MSVC-mangled symbols and cannot link on Linux, so it was not an option.

use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

use super::{triangles, MeshError, RawMesh};
use crate::input::raster::overlapping_texels;

/// How charts are cut and packed. Padding is in texels of a `page_size` atlas: with the default
/// 1024 and 4, charts sit at least two texels of the default 256² wetness mask apart, so a clump
/// never reads water from a neighbouring chart.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct UnwrapConfig {
    /// Atlas resolution the charts are packed for, in texels.
    pub page_size: u32,
    /// Empty texels around each chart (charts are at least twice this apart).
    pub padding: u32,
    /// Largest angle between a face normal and its chart's mean normal, in degrees: lower gives
    /// flatter charts and more seams.
    pub max_chart_angle: f32,
    /// Largest ratio of a triangle's share of UV area to its share of surface area before its
    /// chart is split.
    pub max_area_distortion: f32,
    /// Where the fur grows on a file that has UVs: its own, or this unwrap (`FurUvs`).
    pub fur_uvs: super::FurUvs,
}

impl Default for UnwrapConfig {
    fn default() -> Self {
        UnwrapConfig {
            page_size: 1024,
            padding: 4,
            max_chart_angle: 70.0,
            max_area_distortion: 4.0,
            fur_uvs: super::FurUvs::Auto,
        }
    }
}

/// What the unwrap produced, for the user to judge it by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnwrapReport {
    /// Charts made.
    pub charts: u32,
    /// Share of the atlas square covered by charts (packing efficiency).
    pub utilization: f32,
    /// Area-weighted L2 stretch (Sander et al. 2001) relative to the mesh's mean UV scale:
    /// 1 means no stretch, 1.1 means texels are 10% longer on average in some direction.
    pub stretch: f32,
    /// Share of the surface whose own L2 stretch exceeds 1.5.
    pub stretched_share: f32,
    /// Texels of the atlas covered by more than one triangle (folds or overlapping charts).
    pub overlapping_texels: usize,
    /// How long it took.
    pub seconds: f32,
}

impl UnwrapReport {
    /// One line for the user.
    pub fn summary(&self) -> String {
        format!(
            "{} charts, {:.0}% of the atlas used, L2 stretch {:.3} ({:.1}% of the surface above 1.5), \
             {} overlapping texels, {:.1} s",
            self.charts,
            self.utilization * 100.0,
            self.stretch,
            self.stretched_share * 100.0,
            self.overlapping_texels,
            self.seconds
        )
    }
}

/// A stage of a long load, for progress bars: `done` of `total` units (total unknown while packing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadStep {
    /// What is being done, as a prefix for a progress line ("unwrap: packing charts ").
    pub stage: &'static str,
    /// What `done` counts ("faces").
    pub unit: &'static str,
    /// How many of `unit` are done.
    pub done: usize,
    /// Of how many, where known.
    pub total: Option<usize>,
}

/// Gives `raw` a new UV parameterization (replacing any it had): charts packed into the unit
/// square with padding, the triangles and their order unchanged.
pub fn unwrap(
    raw: &mut RawMesh,
    config: &UnwrapConfig,
    progress: &(dyn Fn(LoadStep) + Sync),
) -> Result<UnwrapReport, MeshError> {
    let start = crate::Instant::now();
    if raw.position_indices.is_empty() {
        return Err(MeshError::Empty);
    }
    // Charts do not depend on the units, but the unwrapper's arithmetic does: work at R ≈ 1.
    let mut positions = raw.positions.clone();
    let (units, radius) = super::Units::needed(&positions);
    units.to_internal(&mut positions);
    let keep = super::proper_triangles(&positions, &raw.position_indices);
    if !keep.contains(&true) && !units.is_file() {
        return Err(MeshError::Invalid(format!(
            "nothing to unwrap: at this mesh's scale (a bounding radius of {:.3e}) none of its {} \
             triangles has a measurable area (a stray far vertex?)",
            radius,
            keep.len()
        )));
    }
    if !keep.contains(&true) {
        return Err(super::all_degenerate(keep.len()));
    }
    let points: Vec<[f32; 3]> = positions.iter().map(|p| p.to_array()).collect();
    let input = uvunwrap::MeshInput::new(&points, &raw.position_indices);
    let options = uvunwrap::Options {
        max_chart_angle: config.max_chart_angle,
        max_area_distortion: config.max_area_distortion,
        density: uvunwrap::Density::Auto { page_size: config.page_size },
        padding: config.padding,
        ..Default::default()
    };
    let report = |p: uvunwrap::Progress| {
        let (stage, unit) = match p.stage {
            uvunwrap::Stage::Segmenting => ("unwrap: cutting charts ", "meshes"),
            uvunwrap::Stage::Parameterizing => ("unwrap: flattening charts ", "faces"),
            uvunwrap::Stage::Packing => ("unwrap: packing charts ", "trials"),
            _ => ("unwrap: writing UVs ", "meshes"),
        };
        progress(LoadStep { stage, unit, done: p.done, total: p.total });
        true
    };
    let atlas = uvunwrap::generate_with_progress(&[input], &options, report).map_err(unwrap_error)?;
    if atlas.chart_count == 0 {
        // Coordinates too large to measure (1e30): nothing to flatten, and UVs of all zeros
        // would look like success.
        return Err(MeshError::Invalid(format!(
            "nothing to unwrap: none of the {} triangles has a measurable area (coordinates too large?)",
            raw.position_indices.len() / 3
        )));
    }
    let out = atlas.meshes.into_iter().next().ok_or_else(|| unwrap_failed("it returned no mesh"))?;
    if out.indices.len() != raw.position_indices.len() {
        return Err(unwrap_failed("it changed the triangle count"));
    }
    // One scale for both axes: a page cropped below its width keeps texels square.
    let (w, h) = (atlas.width as f32, atlas.height as f32);
    let scale = Vec2::new(w, h) / w.max(h);
    raw.uvs = out.vertices.iter().map(|v| Vec2::from_array(v.uv) * scale).collect();
    raw.uv_indices = out.indices;
    if raw.uvs.iter().any(|t| !(0.0..=1.0).contains(&t.x) || !(0.0..=1.0).contains(&t.y)) {
        return Err(unwrap_failed("it produced UVs outside [0, 1]"));
    }
    let (stretch, stretched_share) = l2_stretch(&positions, &raw.position_indices, &raw.uvs, &raw.uv_indices);
    Ok(UnwrapReport {
        charts: atlas.chart_count,
        utilization: atlas.utilization,
        stretch,
        stretched_share,
        overlapping_texels: overlapping_texels(&raw.uvs, &raw.uv_indices, config.page_size),
        seconds: start.elapsed().as_secs_f32(),
    })
}

fn unwrap_failed(why: &str) -> MeshError {
    MeshError::Invalid(format!("the UV unwrapper failed: {why}"))
}

fn unwrap_error(e: uvunwrap::Error) -> MeshError {
    let fix = match e {
        uvunwrap::Error::ChartTooLarge { .. } | uvunwrap::Error::AtlasTooLarge { .. } => {
            "; lower unwrap.padding or raise unwrap.page_size"
        }
        uvunwrap::Error::InvalidOption { .. } => "; check the [unwrap] settings",
        _ => "",
    };
    MeshError::Invalid(format!("cannot unwrap UVs: {e}{fix}"))
}

/// Area-weighted L2 stretch of the map from surface to UV, normalized by the mean scale, and the
/// share of surface area above 1.5. Per triangle, L2² is half the squared Frobenius norm of the
/// Jacobian (the mean of its squared singular values).
fn l2_stretch(positions: &[Vec3], position_indices: &[u32], uvs: &[Vec2], uv_indices: &[u32]) -> (f32, f32) {
    let per_triangle: Vec<(f64, f64)> =
        super::fur_uvs::uv_jacobians(positions, position_indices, uvs, uv_indices)
            .into_iter()
            .map(|(area, jx, jy)| (area, (jx.length_squared() + jy.length_squared()) * 0.5))
            .collect();
    let surface: f64 = per_triangle.iter().map(|t| t.0).sum();
    let uv_area: f64 = triangles(uv_indices)
        .map(|t| {
            let [t0, t1, t2] = t.map(|i| uvs[i as usize].as_dvec2());
            (t1 - t0).perp_dot(t2 - t0).abs() * 0.5
        })
        .sum();
    if surface <= 0.0 || uv_area <= 0.0 {
        return (f32::INFINITY, 1.0);
    }
    let mean_scale2 = uv_area / surface;
    let mean = (per_triangle.iter().map(|&(a, s2)| a * s2).sum::<f64>() / surface / mean_scale2).sqrt();
    let stretched: f64 = per_triangle.iter().filter(|&&(_, s2)| s2 / mean_scale2 > 2.25).map(|t| t.0).sum();
    // `+ 0.0` turns the empty sum's −0.0 into 0.
    (mean as f32, (stretched / surface + 0.0) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::mesh::Mesh;

    #[test]
    fn a_torus_unwraps_into_the_unit_square_without_overlap() {
        let mut raw = crate::input::test_models::bare_torus();
        let before = raw.position_indices.clone();
        let report = unwrap(&mut raw, &UnwrapConfig::default(), &|_| {}).unwrap();
        assert_eq!(raw.position_indices, before, "triangles unchanged");
        assert_eq!(raw.uv_indices.len(), before.len());
        assert!(raw.uvs.iter().all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y)));
        assert_eq!(report.overlapping_texels, 0, "{}", report.summary());
        assert!(report.charts >= 1 && report.utilization > 0.2, "{}", report.summary());
        assert!(report.stretch >= 1.0 && report.stretch < 1.5, "{}", report.summary());
        // Seam copies of one position share the whole frame (normal for β, tangent and bitangent
        // for the curl φ), so shells stay closed across chart seams.
        let mesh = Mesh::from_raw(raw).unwrap();
        let mut frame_of = std::collections::HashMap::new();
        for (v, &p) in mesh.source_position.iter().enumerate() {
            let frame = (mesh.normals[v], mesh.tangents[v], mesh.bitangents[v]);
            assert_eq!(*frame_of.entry(p).or_insert(frame), frame);
        }
        assert!(mesh.positions.len() > frame_of.len(), "the unwrap cut seams");
    }

    #[test]
    fn stretch_is_one_for_an_isometric_map_and_grows_with_anisotropy() {
        let positions = [Vec3::ZERO, Vec3::X, Vec3::Y];
        let indices = [0, 1, 2];
        let square = [Vec2::ZERO, Vec2::X, Vec2::Y];
        let (s, share) = l2_stretch(&positions, &indices, &square, &indices);
        assert!((s - 1.0).abs() < 1e-6 && share == 0.0, "{s}");
        // Scaled 4:1 with the same area: σ = 2 and 1/2, L2 = sqrt((4 + 1/4) / 2) ≈ 1.458.
        let squashed = [Vec2::ZERO, Vec2::X * 2.0, Vec2::Y * 0.5];
        let (s, _) = l2_stretch(&positions, &indices, &squashed, &indices);
        assert!((s - 1.4577).abs() < 1e-3, "{s}");
    }

    #[test]
    fn bad_settings_are_named() {
        let mut raw = crate::input::test_models::bare_torus();
        let config = UnwrapConfig { padding: 600, ..Default::default() };
        let message = unwrap(&mut raw, &config, &|_| {}).unwrap_err().to_string();
        // The library's own words name the broken rule; ours say where to fix it.
        assert!(message.contains("unwrap"), "{message}");
        assert!(message.contains("padding") && message.contains("[unwrap] settings"), "{message}");
    }

    #[test]
    fn a_mesh_of_only_degenerate_triangles_is_an_error_not_a_panic() {
        let mut raw = RawMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::X * 2.0],
            position_indices: vec![0, 1, 2, 0, 0, 1],
            ..Default::default()
        };
        // Refused before the unwrapper runs, in the words the render mesh would use.
        let error = unwrap(&mut raw, &UnwrapConfig::default(), &|_| {}).unwrap_err().to_string();
        assert!(error.contains("every triangle is degenerate (2"), "{error}");
        let mut empty = RawMesh::default();
        assert!(matches!(unwrap(&mut empty, &UnwrapConfig::default(), &|_| {}), Err(MeshError::Empty)));
    }
}
