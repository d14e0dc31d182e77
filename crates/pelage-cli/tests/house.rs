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

/// The Rust files under `folder`, recursively.
fn rust_files(folder: &Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(folder).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
    files
}

/// pelage-core's assets-in part (meshes, UVs, animation, pictures) knows nothing of the fur, how
/// it is drawn or the configuration: its arrows point only at itself and the random numbers, so it
/// could leave for a crate of its own without a change.
#[test]
fn the_assets_in_part_names_no_other_part_of_core() {
    let input = Path::new(env!("CARGO_MANIFEST_DIR")).join("../pelage-core/src/input");
    let files = rust_files(&input);
    assert!(files.len() > 20, "found only {} files under {}", files.len(), input.display());
    let others =
        ["crate::fur", "crate::drawing", "crate::settings", "crate::shader_interface", "crate::output"];
    let mut found = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            if let Some(other) = others.iter().find(|o| line.contains(*o)) {
                found.push(format!("{}:{}: {other}", file.display(), n + 1));
            }
        }
    }
    assert!(found.is_empty(), "the assets-in part names the rest of core:\n{}", found.join("\n"));
}
