//! `cargo xtask web [--out-dir DIR] [--no-opt]`: builds the viewer's web page — the wasm build of
//! `pelage-web`, wasm-bindgen's JS glue, `wasm-opt` when it is installed, and `index.html` — into a
//! static folder any file server serves (default `target/web/site`).

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod binaryen;
mod optimize;
mod site;

/// The Cargo profile the page builds with (the workspace Cargo.toml says why).
const PROFILE: &str = "web";

const USAGE: &str = "usage: cargo xtask web [--out-dir DIR] [--no-opt]

Builds the Pelage viewer as a web page: a static folder (index.html, pelage_web.js,
pelage_web_bg.wasm) that any static file server serves, e.g.
    python3 -m http.server -d target/web/site 8000   then open http://127.0.0.1:8000

  --out-dir DIR   where the page goes (default target/web/site); replaced whole
  --no-opt        skip wasm-opt even when it is installed

binaryen's wasm-opt makes the module smaller (7.4 MB against 10.2): the first run installs
binaryen 132 from npm into target/web/binaryen (needs Node.js and npm; about 100 MB), and later
runs reuse it. WASM_OPT=PATH names another (binaryen 132 or later: Debian 12's 108 breaks the
module, which is then kept unoptimized, saying so).

Needs the wasm target once: rustup target add wasm32-unknown-unknown";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().ok_or("no workspace")?.to_path_buf();
    let mut out_dir = root.join("target/web/site");
    let mut optimize = true;
    let mut rest = args.iter();
    match rest.next().map(String::as_str) {
        Some("web") => {}
        Some("-h" | "--help") | None => {
            println!("{USAGE}");
            return Ok(());
        }
        Some(other) => return Err(format!("unknown task `{other}`\n\n{USAGE}")),
    }
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--out-dir" => out_dir = rest.next().ok_or("--out-dir needs a folder")?.into(),
            "--no-opt" => optimize = false,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown option `{other}`\n\n{USAGE}")),
        }
    }
    let wasm = build_wasm(&root)?;
    let report = site::assemble(&root, &wasm, &out_dir, optimize)?;
    println!("{report}");
    Ok(())
}

/// `cargo build` of `pelage-web` for the browser, in its own target folder (so it can run while
/// another cargo holds the workspace's); returns the `.wasm` it wrote.
fn build_wasm(root: &Path) -> Result<PathBuf, String> {
    let target_dir = root.join("target/web");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "-p",
            "pelage-web",
            "--lib",
            "--target",
            "wasm32-unknown-unknown",
            "--profile",
            PROFILE,
        ])
        .arg("--target-dir")
        .arg(&target_dir)
        // The lock the workspace builds with: the glue below is made by this same wasm-bindgen.
        .arg("--locked")
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "the wasm build failed ({status}); if the target is missing: rustup target add wasm32-unknown-unknown"
        ));
    }
    Ok(target_dir.join("wasm32-unknown-unknown").join(PROFILE).join("pelage_web.wasm"))
}
