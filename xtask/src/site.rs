//! The static folder: wasm-bindgen's glue and module, optimized when `wasm-opt` is there, the page,
//! written beside the destination and swapped in whole.

use std::io::Write as _;
use std::path::Path;

/// The page's files go here before they replace `out_dir`.
fn staging(out_dir: &Path) -> std::path::PathBuf {
    let name = out_dir.file_name().map_or("site".into(), |n| n.to_string_lossy().into_owned());
    out_dir.with_file_name(format!(".{name}.partial-{}", std::process::id()))
}

/// Builds the folder from the `.wasm` cargo wrote; returns the size report.
pub fn assemble(root: &Path, wasm: &Path, out_dir: &Path, optimize: bool) -> Result<String, String> {
    let stage = staging(out_dir);
    let _ = std::fs::remove_dir_all(&stage);
    std::fs::create_dir_all(&stage).map_err(|e| format!("{}: {e}", stage.display()))?;
    let built = (|| {
        wasm_bindgen_cli_support::Bindgen::new()
            .input_path(wasm)
            .web(true)
            .map_err(|e| e.to_string())?
            .typescript(false)
            .generate(&stage)
            .map_err(|e| format!("wasm-bindgen: {e:#}"))?;
        let module = stage.join("pelage_web_bg.wasm");
        let unoptimized = size(&module)?;
        let optimizer = if optimize {
            let (program, why) = crate::binaryen::wasm_opt_program(root);
            let done = crate::optimize::wasm_opt(&module, &program)?;
            match why {
                Some(why) => format!("{done}; {why}"),
                None => done,
            }
        } else {
            "skipped".into()
        };
        let page = root.join("crates/pelage-web/web/index.html");
        std::fs::copy(&page, stage.join("index.html")).map_err(|e| format!("{}: {e}", page.display()))?;
        let bytes = std::fs::read(&module).map_err(|e| format!("{}: {e}", module.display()))?;
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        gz.write_all(&bytes).and_then(|_| gz.flush()).map_err(|e| e.to_string())?;
        let gzipped = gz.finish().map_err(|e| e.to_string())?.len();
        Ok::<_, String>(format!(
            "wrote {}\n  pelage_web_bg.wasm: {} ({} before wasm-opt; gzip -9: {})\n  wasm-opt: {optimizer}",
            out_dir.display(),
            mb(bytes.len() as u64),
            mb(unoptimized),
            mb(gzipped as u64)
        ))
    })();
    match built {
        Ok(report) => {
            // Swap whole: a server never sees half a page, a failed build leaves the old one.
            let _ = std::fs::remove_dir_all(out_dir);
            std::fs::rename(&stage, out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
            Ok(report)
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&stage);
            Err(e)
        }
    }
}

fn size(path: &Path) -> Result<u64, String> {
    Ok(std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?.len())
}

fn mb(bytes: u64) -> String {
    format!("{:.2} MB", bytes as f64 / 1e6)
}
