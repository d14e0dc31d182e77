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

/// "1.95" → (1, 95, 0).
fn version(text: &str) -> (u32, u32, u32) {
    let mut parts = text.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
    (parts.next().unwrap_or(0), parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

/// Each crate's `rust-version` is true: no lower than the highest any of its dependencies (normal
/// and build, every platform, through the lock) declares, so a toolchain it accepts can build it.
#[test]
fn every_crate_declares_a_rust_version_its_dependencies_allow() {
    use serde_json::Value;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--locked", "--format-version", "1"])
        .current_dir(&root)
        .output()
        .expect("run cargo metadata");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let metadata: Value = serde_json::from_slice(&out.stdout).unwrap();
    let packages: std::collections::HashMap<&str, &Value> =
        metadata["packages"].as_array().unwrap().iter().map(|p| (p["id"].as_str().unwrap(), p)).collect();
    let nodes: std::collections::HashMap<&str, &Value> = metadata["resolve"]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| (n["id"].as_str().unwrap(), n))
        .collect();
    // A dependency an ordinary build compiles: a normal or build one (kind null or "build").
    let built = |dep: &&Value| dep["dep_kinds"].as_array().unwrap().iter().any(|k| k["kind"] != "dev");
    let mut wrong = Vec::new();
    for member in metadata["workspace_members"].as_array().unwrap() {
        let member = member.as_str().unwrap();
        let name = packages[member]["name"].as_str().unwrap();
        let (mut seen, mut stack) = (std::collections::HashSet::new(), vec![member]);
        let mut highest: Option<((u32, u32, u32), String)> = None;
        while let Some(id) = stack.pop() {
            for dep in nodes[id]["deps"].as_array().unwrap().iter().filter(built) {
                let dep = dep["pkg"].as_str().unwrap();
                if !seen.insert(dep) {
                    continue;
                }
                stack.push(dep);
                let package = packages[dep];
                if let Some(needs) = package["rust_version"].as_str() {
                    if highest.as_ref().is_none_or(|(most, _)| version(needs) > *most) {
                        let who = format!("{} {} needs {needs}", package["name"], package["version"]);
                        highest = Some((version(needs), who.replace('"', "")));
                    }
                }
            }
        }
        let Some((needed, who)) = highest else { continue };
        match packages[member]["rust_version"].as_str() {
            None => wrong.push(format!("{name} declares no rust-version ({who})")),
            Some(declared) if version(declared) < needed => {
                wrong.push(format!("{name} declares rust-version {declared}, but {who}"))
            }
            Some(_) => {}
        }
    }
    assert!(wrong.is_empty(), "rust-version too low:\n{}", wrong.join("\n"));
}
