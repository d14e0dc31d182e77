//! `pelage compare TEST.png REF.png`: how far a picture is from its reference (FLIP and the
//! fur-scale structure kept, `pelage_compare`), and where (`--heatmap`).

use std::path::{Path, PathBuf};

use clap::Args;

#[derive(Args)]
pub struct CompareArgs {
    /// The picture to judge (PNG or JPEG).
    pub test: PathBuf,
    /// Its reference, of the same size: `pelage render --reference` with the same flags.
    pub reference: PathBuf,
    /// Write FLIP's error per pixel as a picture (black: none; yellow-white: most), atomically.
    #[arg(long, value_name = "FILE")]
    pub heatmap: Option<PathBuf>,
}

/// A picture file as 8-bit RGBA: its width, height and bytes.
fn load(path: &Path) -> Result<(u32, u32, Vec<u8>), String> {
    let info = std::fs::metadata(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    if !info.is_file() {
        return Err(format!("{}: not a regular file", path.display()));
    }
    let image =
        image::open(path).map_err(|e| format!("{}: cannot decode: {}", path.display(), one_line(&e)))?;
    let rgba = image.to_rgba8();
    Ok((rgba.width(), rgba.height(), rgba.into_raw()))
}

fn one_line(e: &dyn std::fmt::Display) -> String {
    e.to_string().split_whitespace().collect::<Vec<_>>().join(" ")
}

pub fn run(args: CompareArgs) -> Result<(), String> {
    if let Some(path) = &args.heatmap {
        crate::render::check_output(path, "png")?;
    }
    let (tw, th, test) = load(&args.test)?;
    let (rw, rh, reference) = load(&args.reference)?;
    let picture = |w, h, rgba| pelage_compare::Picture::new(w, h, rgba);
    let comparison = pelage_compare::compare(picture(tw, th, &test)?, picture(rw, rh, &reference)?)
        .map_err(|e| format!("{} against {}: {e}", args.test.display(), args.reference.display()))?;
    println!(
        "FLIP       {:.4}   (NVIDIA's LDR-FLIP mean at 67 pixels per degree; 0 = identical)",
        comparison.flip
    );
    println!("structure  {:.3}    (fur-scale detail kept, test ÷ reference; 1 = all of it, below 1 blurred or flat, above 1 noisy)", comparison.structure);
    if let Some(path) = &args.heatmap {
        let map = pelage_compare::heatmap(tw, th, &comparison.error_map);
        pelage::core::output::write_png(path, tw, th, &map)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
