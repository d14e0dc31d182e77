//! `pelage info`: the GPU adapter Pelage would use, or what a mesh file holds — triangles, UVs,
//! material, skins, joints, morph targets and clips — read without unwrapping or rendering it.

use std::path::PathBuf;

use clap::Args;
use pelage::core::input::files::PathPolicy;
use pelage::core::input::mesh::{read_raw, Bounds, MaterialTexture};

#[derive(Args)]
pub struct InfoArgs {
    /// A mesh file to describe (.obj, .obj.gz, .ply, .gltf, .glb); without one, the GPU adapter.
    pub mesh: Option<PathBuf>,
}

pub fn run(args: InfoArgs, paths: PathPolicy) -> Result<(), String> {
    let Some(path) = args.mesh else {
        let ctx = pelage::GpuContext::headless().map_err(|e| e.to_string())?;
        print!("{}", ctx.describe());
        return Ok(());
    };
    let file = read_raw(&path, paths).map_err(|e| e.to_string())?;
    print!("{}", describe(&path.display().to_string(), &file));
    Ok(())
}

/// Where the file's UVs come from and, where it has them, how they stretch a fur tile and so where
/// the fur grows by default (`unwrap.fur_uvs`).
fn uv_line(raw: &pelage::core::input::mesh::RawMesh) -> String {
    use pelage::core::input::mesh::{file_stretch, FurUvs};
    if raw.uv_indices.is_empty() {
        return "none (unwrapped on load; `pelage unwrap` saves a copy)".into();
    }
    let stretch = file_stretch(raw);
    let fur = if FurUvs::Auto.unwraps(stretch) { "Pelage's own unwrap" } else { "these" };
    format!("from the file; they stretch a fur tile {stretch:.2}× (1 keeps it square), so by default the fur grows on {fur}")
}

fn describe(name: &str, file: &pelage::core::input::mesh::RawFile) -> String {
    let raw = &file.raw;
    let bounds = Bounds::of(&raw.positions);
    // In f64 and with exponents where the file's units are extreme (R = 1.7e19, not inf).
    let radius = pelage::core::input::mesh::units::bounds_f64(&raw.positions).1;
    let [lo, hi] = pelage::core::input::mesh::COMFORTABLE_RADIUS;
    let number = |v: f64| if (lo..=hi).contains(&radius) { format!("{v:.4}") } else { format!("{v:.4e}") };
    let corner = |c: pelage::glam::Vec3| c.to_array().map(|v| number(v as f64)).join(", ");
    let mut out = format!(
        "{name}\n  triangles: {}\n  positions: {}\n  UVs: {}\n  normals: {}\n  bounds: [{}] .. [{}] (R = {})\n",
        raw.position_indices.len() / 3,
        raw.positions.len(),
        uv_line(raw),
        if raw.normal_indices.is_empty() { "computed (angle-weighted)" } else { "from the file" },
        corner(bounds.min),
        corner(bounds.max),
        number(radius),
    );
    out += &format!(
        "  material texture: {}\n",
        match &file.texture {
            None => "none".to_string(),
            Some(MaterialTexture::File(path)) => path.display().to_string(),
            Some(MaterialTexture::Image(image)) => format!("embedded {}×{} image", image.width, image.height),
        }
    );
    let Some(rig) = raw.rig.as_deref() else {
        out += "  skins: none\n  morph targets: none\n  clips: none\n";
        return out;
    };
    let skins: Vec<String> = rig
        .skins
        .iter()
        .enumerate()
        .map(|(i, s)| {
            format!("{} ({} joints)", s.name.clone().unwrap_or_else(|| format!("skin {i}")), s.joints.len())
        })
        .collect();
    out += &format!(
        "  skins: {}\n  joints: {}\n  morph targets: {}\n  clips: {}\n",
        if skins.is_empty() { "none".into() } else { skins.join(", ") },
        rig.joint_count(),
        rig.morph_target_count(),
        if rig.clips.is_empty() { "none".into() } else { rig.clips.len().to_string() }
    );
    for clip in &rig.clips {
        out += &format!("    {:?}: {:.3} s, {} channels\n", clip.name, clip.duration, clip.channels.len());
    }
    out
}
