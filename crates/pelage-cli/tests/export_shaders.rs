//! `pelage export-shaders`: every language writes the skin and shell shaders and BINDINGS.md; the
//! GLSL passes glslangValidator and the SPIR-V spirv-val (Debian's glslang-tools and
//! spirv-tools, which CI installs); BINDINGS.md names every binding and means every uniform.

mod common;

use std::path::Path;
use std::process::Command;

use common::*;

/// Exports `lang` into a scratch folder of its own (`test` names it: tests run at once).
fn export(lang: &str, test: &str) -> std::path::PathBuf {
    let dir = scratch(&format!("export-{lang}-{test}"));
    ok(pelage(&["export-shaders", "--lang", lang, "--output-dir", "out"], &dir));
    dir.join("out")
}

/// Runs a validator; a missing tool is a failure that says what to install.
fn validator(tool: &str, args: &[&Path]) {
    let out = Command::new(tool)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{tool}: {e} (apt-get install glslang-tools spirv-tools)"));
    assert!(
        out.status.success(),
        "{tool} {args:?} refused it:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn glsl_passes_glslang() {
    let dir = export("glsl", "glslang");
    for file in ["base.vert", "base.frag", "shells.vert", "shells.frag"] {
        let path = dir.join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("#version 450"), "{file}: {}", &text[..40.min(text.len())]);
        validator("glslangValidator", &[&path]);
    }
}

#[test]
fn spirv_passes_spirv_val() {
    let dir = export("spirv", "spirv-val");
    for file in ["base.spv", "shells.spv"] {
        let bytes = std::fs::read(dir.join(file)).unwrap();
        assert_eq!(&bytes[..4], &0x0723_0203u32.to_le_bytes(), "{file}: the SPIR-V magic number");
        validator("spirv-val", &[&dir.join(file)]);
    }
}

#[test]
fn every_language_writes_both_passes_with_their_entry_points() {
    for (lang, files, entry) in [
        ("wgsl", ["base.wgsl", "shells.wgsl"], "fn fs_shell"),
        ("hlsl", ["base.hlsl", "shells.hlsl"], "fs_shell"),
        ("msl", ["base.metal", "shells.metal"], "fs_shell"),
    ] {
        let dir = export(lang, "entries");
        let shells = std::fs::read_to_string(dir.join(files[1])).unwrap();
        assert!(shells.contains(entry) && shells.contains("vs_shell"), "{lang}: the shell entry points");
        assert!(std::fs::read_to_string(dir.join(files[0])).unwrap().contains("fs_base"), "{lang}: the skin");
        assert!(!shells.contains("override "), "{lang}: pipeline constants resolved");
    }
}

#[test]
fn bindings_md_names_every_binding_and_means_every_uniform() {
    let dir = export("wgsl", "bindings");
    let doc = std::fs::read_to_string(dir.join("BINDINGS.md")).unwrap();
    for binding in
        ["`view`", "`fur`", "`color_texture`", "`geometry_texture`", "`repeat_sampler`", "`wetness_mask`"]
    {
        assert!(doc.contains(binding), "BINDINGS.md lists {binding}");
    }
    for attribute in ["| 0 | `position` | vec3<f32> | MeshVertex |", "`tip_delta`", "`length`"] {
        assert!(doc.contains(attribute), "BINDINGS.md lists the vertex input {attribute}");
    }
    // Every FurUniforms row has its offset, type and a meaning.
    let rows: Vec<&str> = doc
        .lines()
        .skip_while(|l| !l.starts_with("### `FurUniforms`"))
        .skip(4)
        .take_while(|l| l.starts_with('|'))
        .collect();
    let fields = pelage::core::shader_interface::FurUniforms::FIELDS.len();
    assert_eq!(rows.len(), fields, "one row per FurUniforms field:\n{}", rows.join("\n"));
    assert!(rows.iter().all(|r| !r.ends_with("|  |")), "every field means something:\n{}", rows.join("\n"));
    assert!(doc.contains("| 8 | `fur_length` | f32 | L0 in mesh units. |"), "{doc}");
    assert!(doc.contains("layer_count: 16"), "the worked example: the default torus' 16 layers");
}

#[test]
fn an_unknown_language_is_refused_with_the_choices() {
    let dir = scratch("export-bad");
    let out = pelage(&["export-shaders", "--lang", "cg"], &dir);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("glsl") && stderr.contains("spirv"), "{stderr}");
}
