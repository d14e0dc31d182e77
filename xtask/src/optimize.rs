//! binaryen's `wasm-opt -Oz` over the page's module, and a check of what it wrote: binaryen 108
//! (Debian 12's) re-numbers exported tables, so wasm-bindgen's `__wbindgen_externrefs` export names
//! the function table and the page fails at start in every browser ("WebAssembly.Table.set():
//! Argument 1 is invalid for table"). A module whose exports changed type is not kept.

use std::path::Path;
use std::process::Command;

use wasmparser::{CompositeInnerType, ExternalKind, Parser, Payload, TypeRef};

/// The features rustc enables for wasm32 by default (a binaryen older than them refuses them),
/// and SIMD, which .cargo/config.toml turns on for the page.
const FEATURES: [&str; 7] = [
    "--enable-bulk-memory",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-mutable-globals",
    "--enable-reference-types",
    "--enable-multivalue",
    "--enable-simd",
];

/// Runs `wasm-opt -Oz` (`program`: `crate::binaryen::wasm_opt_program`) over `module` in place
/// when it is there and its output keeps the module's exports; says what it did.
pub fn wasm_opt(module: &Path, program: &std::ffi::OsStr) -> Result<String, String> {
    let optimized = module.with_extension("opt.wasm");
    let run = Command::new(&program).arg("-Oz").args(FEATURES).arg(module).arg("-o").arg(&optimized).output();
    let out = match run {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(format!(
                "{} not found (binaryen: a smaller module; see --help)",
                program.to_string_lossy()
            ))
        }
        Err(e) => return Err(format!("cannot run {}: {e}", program.to_string_lossy())),
        Ok(out) => out,
    };
    if !out.status.success() {
        return Err(format!("wasm-opt failed: {}", String::from_utf8_lossy(&out.stderr).trim()));
    }
    let read = |path: &Path| std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let (before, after) = (export_types(&read(module)?)?, export_types(&read(&optimized)?)?);
    if let Some(change) = changed_export(&before, &after) {
        let _ = std::fs::remove_file(&optimized);
        return Ok(format!(
            "{} broke the module ({change}): kept it unoptimized; use binaryen 132 or later \
             (unset WASM_OPT: `cargo xtask web` brings {} from npm)",
            version(program),
            crate::binaryen::BINARYEN
        ));
    }
    std::fs::rename(&optimized, module).map_err(|e| format!("{}: {e}", module.display()))?;
    Ok(format!("-Oz ({})", version(program)))
}

/// The first export `after` lost or gave another type, in words.
fn changed_export(before: &[(String, String)], after: &[(String, String)]) -> Option<String> {
    before.iter().find_map(|(name, was)| match after.iter().find(|(n, _)| n == name) {
        None => Some(format!("export `{name}` is gone")),
        Some((_, now)) if now != was => Some(format!("export `{name}` was a {was}, is a {now}")),
        Some(_) => None,
    })
}

fn version(program: &std::ffi::OsStr) -> String {
    Command::new(program)
        .arg("--version")
        .output()
        .ok()
        .map(|out| String::from_utf8_lossy(&out.stdout).trim().to_string())
        .filter(|v| !v.is_empty())
        .unwrap_or_else(|| "wasm-opt".into())
}

/// Each export's name and what it is (a function's signature, a table's element type…), in
/// export order: what the JS glue relies on.
pub fn export_types(module: &[u8]) -> Result<Vec<(String, String)>, String> {
    let bad = |e: wasmparser::BinaryReaderError| format!("not a valid module: {e}");
    let (mut signatures, mut functions, mut tables, mut memories, mut globals) =
        (Vec::new(), Vec::new(), Vec::new(), 0, Vec::new());
    let mut exports = Vec::new();
    for payload in Parser::new(0).parse_all(module) {
        match payload.map_err(bad)? {
            Payload::TypeSection(reader) => {
                for group in reader {
                    for ty in group.map_err(bad)?.into_types() {
                        signatures.push(match &ty.composite_type.inner {
                            CompositeInnerType::Func(f) => format!("func {f}"),
                            other => format!("{other:?}"),
                        });
                    }
                }
            }
            Payload::ImportSection(reader) => {
                for import in reader.into_imports() {
                    match import.map_err(bad)?.ty {
                        TypeRef::Func(ty) => functions.push(ty),
                        TypeRef::Table(t) => tables.push(format!("table of {}", t.element_type)),
                        TypeRef::Memory(_) => memories += 1,
                        TypeRef::Global(g) => globals.push(format!("global {}", g.content_type)),
                        _ => {}
                    }
                }
            }
            Payload::FunctionSection(reader) => {
                for ty in reader {
                    functions.push(ty.map_err(bad)?);
                }
            }
            Payload::TableSection(reader) => {
                for table in reader {
                    tables.push(format!("table of {}", table.map_err(bad)?.ty.element_type));
                }
            }
            Payload::MemorySection(reader) => memories += reader.count(),
            Payload::GlobalSection(reader) => {
                for global in reader {
                    globals.push(format!("global {}", global.map_err(bad)?.ty.content_type));
                }
            }
            Payload::ExportSection(reader) => {
                for export in reader {
                    let export = export.map_err(bad)?;
                    exports.push((export.name.to_string(), export.kind, export.index as usize));
                }
            }
            _ => {}
        }
    }
    let missing = || "an export names nothing in the module".to_string();
    exports
        .into_iter()
        .map(|(name, kind, index)| {
            let what = match kind {
                ExternalKind::Func => {
                    let ty = *functions.get(index).ok_or_else(missing)? as usize;
                    signatures.get(ty).ok_or_else(missing)?.clone()
                }
                ExternalKind::Table => tables.get(index).ok_or_else(missing)?.clone(),
                ExternalKind::Memory if index < memories as usize => "memory".into(),
                ExternalKind::Global => globals.get(index).ok_or_else(missing)?.clone(),
                ExternalKind::Memory => return Err(missing()),
                other => format!("{other:?}"),
            };
            Ok((name, what))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A module with a function table and an externref table, exporting a function `f` and the
    /// externref table as `t` (`t_table` 1), or the function table under that name (0).
    fn module(t_table: u8) -> Vec<u8> {
        let mut m = b"\0asm\x01\0\0\0".to_vec();
        m.extend([1, 4, 1, 0x60, 0, 0]); // types: () -> ()
        m.extend([3, 2, 1, 0]); // one function of type 0
        m.extend([4, 7, 2, 0x70, 0, 1, 0x6f, 0, 0]); // tables: funcref (min 1), externref
        m.extend([7, 9, 2, 1, b'f', 0, 0, 1, b't', 1, t_table]); // exports
        m.extend([10, 4, 1, 2, 0, 0x0b]); // the function's empty body
        m
    }

    #[test]
    fn export_types_name_each_export() {
        let types = export_types(&module(1)).unwrap();
        assert_eq!(types.len(), 2, "{types:?}");
        assert_eq!(types[0].0, "f");
        assert!(types[0].1.starts_with("func"), "{types:?}");
        assert_eq!(types[1].0, "t");
        assert!(types[1].1.contains("extern"), "{types:?}");
    }

    #[test]
    fn a_retyped_table_export_is_caught() {
        let (good, bad) = (export_types(&module(1)).unwrap(), export_types(&module(0)).unwrap());
        assert_eq!(changed_export(&good, &good), None);
        let change = changed_export(&good, &bad).expect("the export now names the function table");
        assert!(change.contains("`t`") && change.contains("func"), "{change}");
        assert!(changed_export(&good, &bad[..1]).unwrap().contains("gone"));
    }

    #[test]
    fn garbage_is_not_a_module() {
        assert!(export_types(b"\0asm\x01\0\0\0\x07\xff").unwrap_err().contains("not a valid module"));
    }

    /// Whatever wasm-opt is installed (none, a good one, Debian's 108 that re-numbers the table),
    /// the module left on disk keeps its exports.
    #[test]
    fn optimizing_never_leaves_a_broken_module() {
        let dir = std::env::temp_dir().join(format!("pelage-xtask-opt-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("m.wasm");
        std::fs::write(&path, module(1)).unwrap();
        let program = std::env::var_os("WASM_OPT").unwrap_or_else(|| "wasm-opt".into());
        let said = wasm_opt(&path, &program).unwrap();
        eprintln!("wasm-opt: {said}");
        let after = export_types(&std::fs::read(&path).unwrap()).unwrap();
        assert_eq!(changed_export(&export_types(&module(1)).unwrap(), &after), None, "{said}");
        assert!(!dir.join("m.opt.wasm").exists(), "{said}: the rejected output was left behind");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
