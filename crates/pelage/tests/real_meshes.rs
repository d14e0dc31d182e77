//! Every mesh in `../shared/models/` loads and renders a small frame (128×128, 4 layers); those
//! without UVs are unwrapped on load, and their UVs must lie in [0, 1] without overlaps while the
//! triangles stay as they were.

mod common;

use common::{coverage, gpu};
use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::read_raw;
use pelage::core::input::raster::overlapping_texels;
use pelage::{Config, FurAssets, Mesh};

/// The shared meshes (`PELAGE_MODELS`), or None, having said so.
fn shared_meshes() -> Option<Vec<std::path::PathBuf>> {
    let Some(folder) = pelage::core::input::test_models::shared_folder() else {
        eprintln!("skipping: set PELAGE_MODELS to the folder of the shared test meshes");
        return None;
    };
    let mut meshes: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(".obj") || p.to_string_lossy().ends_with(".obj.gz"))
        .collect();
    meshes.sort();
    if meshes.is_empty() {
        eprintln!("skipping: {} holds none of the shared test meshes (.obj, .obj.gz)", folder.display());
        return None;
    }
    Some(meshes)
}

/// Checks what an unwrap must give; returns what is wrong, if anything.
fn check_unwrapped(mesh: &Mesh) -> Option<String> {
    let report = mesh.unwrap_report?;
    if !mesh.uvs.iter().all(|t| (0.0..=1.0).contains(&t.x) && (0.0..=1.0).contains(&t.y)) {
        return Some("UVs outside [0, 1]".into());
    }
    let overlap = overlapping_texels(&mesh.uvs, &mesh.indices, 1024);
    if overlap > 0 || report.overlapping_texels > 0 {
        return Some(format!("{overlap} overlapping texels"));
    }
    (report.stretch > 1.5).then(|| format!("L2 stretch {}", report.stretch))
}

#[test]
fn every_shared_mesh_loads_and_renders_and_unwraps_cleanly() {
    let Some(ctx) = gpu() else { return };
    let Some(meshes) = shared_meshes() else { return };
    assert!(meshes.len() >= 17, "expected the 17 shared meshes, found {}", meshes.len());
    let mut config = Config::default();
    (config.output.width, config.output.height, config.fur.layers) = (128, 128, 4);
    let mut failures = Vec::new();
    let mut unwrapped = 0;
    for path in &meshes {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let triangles = read_raw(path, PathPolicy::BesideOnly).unwrap().raw.position_indices.len() / 3;
        let mesh = match Mesh::load(path) {
            Ok(mesh) => mesh,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        if mesh.triangle_count() + mesh.dropped_triangles != triangles {
            failures.push(format!(
                "{name}: {} + {} dropped ≠ {triangles} triangles",
                mesh.triangle_count(),
                mesh.dropped_triangles
            ));
        }
        unwrapped += mesh.unwrap_report.is_some() as usize;
        if let Some(problem) = check_unwrapped(&mesh) {
            failures.push(format!("{name}: {problem}"));
        }
        let assets = FurAssets::prepare(mesh, &config).unwrap();
        match pelage::render_image(ctx, &assets, &config) {
            // The auto-framed object fills a good part of the frame, fur and all.
            Ok(image) if coverage(&image, &config) < 0.05 => failures
                .push(format!("{name}: only {:.1}% of the frame covered", coverage(&image, &config) * 100.0)),
            Ok(_) => {}
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(unwrapped >= 11, "only {unwrapped} meshes were unwrapped; the shared set has 11 without UVs");
}
