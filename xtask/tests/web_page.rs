//! The web page, built by `cargo xtask web` (at most 8 MB) and driven in headless Chromium on WebGPU and on WebGL2
//! (`crates/pelage-web/tests/browser.py`: first frame, fur beyond the bare torus, a click that wets
//! the fur and the mask there, the soak key's clumps, a mesh through the file picker). Needs
//! Debian's `chromium` and Python's `playwright`, `numpy`, `pillow` (`.ci/run` installs them); a
//! browser that does not start is a failure. `PELAGE_SKIP_BROWSER=1` skips it, saying so.

use std::path::{Path, PathBuf};
use std::process::Command;

#[test]
fn the_web_page_draws_wets_and_clumps_in_a_real_browser() {
    if std::env::var_os("PELAGE_SKIP_BROWSER").is_some() {
        eprintln!("SKIPPED: PELAGE_SKIP_BROWSER is set; the web page was not built or tested");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let site = root.join("target/web-test/site");
    let out = root.join("target/web-test/artifacts");
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).unwrap();
    // The page as it ships: optimized by the binaryen `cargo xtask web` brings from npm (about
    // 4 minutes here, most of them wasm-opt's), and within its size.
    let built = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["web", "--out-dir"])
        .arg(&site)
        .status()
        .expect("run cargo xtask web");
    assert!(built.success(), "cargo xtask web failed ({built})");
    let module = std::fs::metadata(site.join("pelage_web_bg.wasm")).expect("the page's module").len();
    eprintln!("pelage_web_bg.wasm: {:.2} MB", module as f64 / 1e6);
    assert!(module <= 8_000_000, "the page's module is {module} bytes, over 8 MB: was wasm-opt run?");
    // The shared meshes (PELAGE_MODELS, or beside the repository): without Wuson the page's own
    // torus is tested alone.
    let models = std::env::var_os("PELAGE_MODELS").map_or(root.join("../shared/models"), PathBuf::from);
    let mesh = models.join("wuson_skinned.glb");
    let driver = root.join("crates/pelage-web/tests/browser.py");
    let run = Command::new("python3")
        .arg(&driver)
        .arg(&site)
        .arg(&out)
        .args(mesh.exists().then_some(&mesh))
        .output()
        .unwrap_or_else(|e| panic!("cannot run python3 {}: {e}", driver.display()));
    let report = String::from_utf8_lossy(&run.stdout);
    std::fs::write(out.join("report.json"), report.as_bytes()).unwrap();
    println!("{report}");
    assert!(
        run.status.success(),
        "the browser test failed ({}); screenshots in {}\n{report}\n{}\n(needs `apt-get install chromium` and `pip install playwright numpy pillow`)",
        run.status,
        out.display(),
        String::from_utf8_lossy(&run.stderr)
    );
}
