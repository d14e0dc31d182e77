//! The house rules a script checks: no crate has an import loop between its modules
//! (`scripts/module-cycles.py`, which says how it reads the arrows).

use std::path::Path;
use std::process::Command;

#[test]
fn no_crate_has_an_import_loop_between_its_modules() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let script = root.join("scripts/module-cycles.py");
    let out = match Command::new("python3").arg(&script).output() {
        Ok(out) => out,
        Err(e) => {
            eprintln!("skipping: python3 does not run here ({e}); the import-loop check needs it");
            return;
        }
    };
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        report.contains("pelage-core:") && report.contains("pelage:"),
        "the script read no crate: {report}"
    );
    assert!(
        out.status.success(),
        "import loops between modules:\n{report}{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
