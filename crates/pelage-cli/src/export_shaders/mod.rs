//! `pelage export-shaders`: the skin and shell shaders through naga's back ends, for engines that
//! do not run wgpu (Godot, Unity, Unreal), with `BINDINGS.md` saying how to drive them.

mod bindings;

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use naga::back::PipelineConstants;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::{Module, ShaderStage};
use pelage::passes::{unshadowed_source, PipelineDesc, BASE_PASS, SHELL_PASS};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Lang {
    /// WGSL with the pipeline constants resolved.
    Wgsl,
    /// GLSL 4.50 core (Vulkan-style bindings), one file per stage: NAME.vert, NAME.frag.
    Glsl,
    /// SPIR-V 1.0 binary modules, both stages in each: NAME.spv.
    Spirv,
    /// HLSL shader model 6.0: NAME.hlsl (vs_* and fs_* entry points).
    Hlsl,
    /// Metal Shading Language 2.1: NAME.metal.
    Msl,
}

#[derive(Args)]
pub struct ExportShadersArgs {
    /// The shading language to write.
    #[arg(long, value_enum)]
    pub lang: Lang,
    /// The folder the shaders and BINDINGS.md go to (made if missing; files in it are replaced).
    #[arg(long, default_value = "shaders")]
    pub output_dir: PathBuf,
}

/// The passes exported: the skin (drawn once, opaque) and the shells (instanced, one per layer).
const PASSES: [(&str, &PipelineDesc); 2] = [("base", &BASE_PASS), ("shells", &SHELL_PASS)];

/// The pipeline constants the exported shaders are built with: the paper's full method, every
/// layer drawn, back to front; no self-shadowing (`unshadowed_source`: the light's opacity map
/// needs passes of its own).
const CONSTANTS: [(&str, f64); 5] =
    [("SHADING_MODE", 0.0), ("SHADOWED", 0.0), ("SHADOW_VERTEX", 0.0), ("LOD", 0.0), ("FRONT_TO_BACK", 0.0)];

/// One pass, parsed, with its constants resolved and validated.
pub struct Exported {
    pub name: &'static str,
    pub desc: &'static PipelineDesc,
    pub module: Module,
    pub info: ModuleInfo,
}

fn validate(module: &Module) -> Result<ModuleInfo, String> {
    Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(module)
        .map_err(|e| format!("{e:?}"))
}

/// The pass' module as the renderer builds it, its overrides resolved to `CONSTANTS`.
pub fn export(name: &'static str, desc: &'static PipelineDesc) -> Result<Exported, String> {
    let source = unshadowed_source(desc.wgsl);
    let module = naga::front::wgsl::parse_str(&source)
        .map_err(|e| format!("{name}: {}", e.emit_to_string(&source)))?;
    let info = validate(&module).map_err(|e| format!("{name}: {e}"))?;
    let declared: Vec<String> = module.overrides.iter().filter_map(|(_, o)| o.name.clone()).collect();
    let constants: PipelineConstants = CONSTANTS
        .iter()
        .filter(|(k, _)| declared.iter().any(|d| d == k))
        .map(|&(k, v)| (k.to_string(), v))
        .collect();
    let (module, _) = naga::back::pipeline_constants::process_overrides(&module, &info, None, &constants)
        .map_err(|e| format!("{name}: {e}"))?;
    // What the constants switched off goes, the overrides with it.
    let mut module = module.into_owned();
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    let info = validate(&module).map_err(|e| format!("{name}: {e}"))?;
    Ok(Exported { name, desc, module, info })
}

/// Each file of one pass in `lang`: (file name, bytes).
fn write(pass: &Exported, lang: Lang) -> Result<Vec<(String, Vec<u8>)>, String> {
    let (m, info, name) = (&pass.module, &pass.info, pass.name);
    let err = |e: &dyn std::fmt::Display| format!("{name} ({lang:?}): {e}");
    Ok(match lang {
        Lang::Wgsl => {
            let text = naga::back::wgsl::write_string(m, info, naga::back::wgsl::WriterFlags::empty())
                .map_err(|e| err(&e))?;
            vec![(format!("{name}.wgsl"), text.into_bytes())]
        }
        Lang::Spirv => {
            let options = naga::back::spv::Options::default();
            let words = naga::back::spv::write_vec(m, info, &options, None).map_err(|e| err(&e))?;
            vec![(format!("{name}.spv"), words.iter().flat_map(|w| w.to_le_bytes()).collect())]
        }
        Lang::Glsl => {
            let mut files = Vec::new();
            for (stage, entry, extension) in [
                (ShaderStage::Vertex, pass.desc.entry.0, "vert"),
                (ShaderStage::Fragment, pass.desc.entry.1, "frag"),
            ] {
                let options = naga::back::glsl::Options {
                    version: naga::back::glsl::Version::Desktop(450),
                    writer_flags: naga::back::glsl::WriterFlags::empty(),
                    ..Default::default()
                };
                let pipeline = naga::back::glsl::PipelineOptions {
                    shader_stage: stage,
                    entry_point: entry.to_string(),
                    multiview: None,
                };
                let mut text = String::new();
                let policies = naga::proc::BoundsCheckPolicies::default();
                naga::back::glsl::Writer::new(&mut text, m, info, &options, &pipeline, policies)
                    .and_then(|mut w| w.write())
                    .map_err(|e| err(&e))?;
                files.push((format!("{name}.{extension}"), text.into_bytes()));
            }
            files
        }
        Lang::Hlsl => {
            let options = naga::back::hlsl::Options {
                shader_model: naga::back::hlsl::ShaderModel::V6_0,
                ..Default::default()
            };
            let pipeline = naga::back::hlsl::PipelineOptions::default();
            let mut text = String::new();
            naga::back::hlsl::Writer::new(&mut text, &options, &pipeline)
                .write(m, info, None)
                .map_err(|e| err(&e))?;
            vec![(format!("{name}.hlsl"), text.into_bytes())]
        }
        Lang::Msl => {
            let options = naga::back::msl::Options { lang_version: (2, 1), ..Default::default() };
            let pipeline = naga::back::msl::PipelineOptions::default();
            let (text, _) =
                naga::back::msl::write_string(m, info, &options, &pipeline).map_err(|e| err(&e))?;
            vec![(format!("{name}.metal"), text.into_bytes())]
        }
    })
}

fn write_file(dir: &Path, name: &str, bytes: &[u8]) -> Result<(), String> {
    let path = dir.join(name);
    pelage::core::output::write_atomic(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn run(args: ExportShadersArgs) -> Result<(), String> {
    std::fs::create_dir_all(&args.output_dir).map_err(|e| format!("{}: {e}", args.output_dir.display()))?;
    let passes = PASSES.iter().map(|&(name, desc)| export(name, desc)).collect::<Result<Vec<_>, _>>()?;
    for pass in &passes {
        for (file, bytes) in write(pass, args.lang)? {
            write_file(&args.output_dir, &file, &bytes)?;
            println!("wrote {}", args.output_dir.join(&file).display());
        }
    }
    let doc = bindings::document(&passes, args.lang, &CONSTANTS);
    write_file(&args.output_dir, "BINDINGS.md", doc.as_bytes())?;
    println!("wrote {}", args.output_dir.join("BINDINGS.md").display());
    Ok(())
}
