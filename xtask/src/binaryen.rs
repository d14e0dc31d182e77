//! Which `wasm-opt` the page is optimized with: `$WASM_OPT` when it names one, else binaryen
//! `BINARYEN` from npm, installed once under `target/web/binaryen` (Debian 12's binaryen 108
//! breaks the module, and the page is 10.2 MB without it against ≤ 8 MB with it), else whatever
//! `wasm-opt` is on PATH.

use std::ffi::OsString;
use std::path::Path;
use std::process::Command;

/// npm's binaryen, pinned: 132 is the first seen to keep the module's exports.
pub const BINARYEN: &str = "binaryen@132.0.0";

/// The program to run and, where it is not the pinned one, why.
pub fn wasm_opt_program(root: &Path) -> (OsString, Option<String>) {
    if let Some(named) = std::env::var_os("WASM_OPT") {
        return (named, None);
    }
    let prefix = root.join("target/web/binaryen");
    let installed = prefix.join("node_modules/.bin/wasm-opt");
    if installed.exists() {
        return (installed.into(), None);
    }
    eprintln!("installing {BINARYEN} from npm into {} (once) …", prefix.display());
    let run = Command::new("npm")
        .args(["install", "--no-audit", "--no-fund", "--no-save", "--prefix"])
        .arg(&prefix)
        .arg(BINARYEN)
        .output();
    let why = match run {
        Ok(out) if out.status.success() && installed.exists() => return (installed.into(), None),
        Ok(out) => format!("npm install {BINARYEN} failed: {}", last_line(&out.stderr)),
        Err(e) => format!("npm is not there ({e}); install Node.js and npm, or set WASM_OPT"),
    };
    ("wasm-opt".into(), Some(why))
}

fn last_line(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(bytes);
    text.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("no message").trim().to_string()
}
