//! `pelage export-shaders`: the skin and shell shaders through naga's back ends, for engines that
//! do not run wgpu (Godot, Unity, Unreal), with `BINDINGS.md` saying how to drive them.

mod bindings;

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use naga::back::PipelineConstants;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::{Module, ShaderStage};
use pelage::passes::{pipeline_constants, unshadowed_source, Features, PipelineDesc, BASE_PASS, SHELL_PASS};
use pelage::uniforms::ShellShading;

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

/// The passes exported: the skin (drawn once, opaque) and the shells (instanced, one per layer,
/// the paper's full method).
const PASSES: [(&str, &PipelineDesc, Option<ShellShading>); 2] =
    [("base", &BASE_PASS, None), ("shells", &SHELL_PASS, Some(ShellShading::Full))];

/// One pass, parsed, with its constants resolved and validated.
pub struct Exported {
    pub name: &'static str,
    pub desc: &'static PipelineDesc,
    /// The pipeline constants it was built with (the rest at their defaults).
    pub constants: Vec<(&'static str, f64)>,
    pub module: Module,
    pub info: ModuleInfo,
}

fn validate(module: &Module) -> Result<ModuleInfo, String> {
    Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(module)
        .map_err(|e| format!("{e:?}"))
}

/// The pass' module with the constants of the renderer's default variant without shadows
/// (`Features::SAMPLED`: each shell's fragment samples its slab, back to front; the view
/// uniforms' viewport size must be set), reading the groom's maps (a neutral 1 × 1 groom texture
/// draws full length and density) and without the light's map (`unshadowed_source`: it needs
/// passes of its own).
pub fn export(
    (name, desc, shading): (&'static str, &'static PipelineDesc, Option<ShellShading>),
) -> Result<Exported, String> {
    let source = unshadowed_source(desc.wgsl);
    let module = naga::front::wgsl::parse_str(&source)
        .map_err(|e| format!("{name}: {}", e.emit_to_string(&source)))?;
    let info = validate(&module).map_err(|e| format!("{name}: {e}"))?;
    let constants = pipeline_constants(desc, shading, Features::SAMPLED.groomed());
    let resolved: PipelineConstants = constants.iter().map(|&(k, v)| (k.to_string(), v)).collect();
    let (module, _) = naga::back::pipeline_constants::process_overrides(&module, &info, None, &resolved)
        .map_err(|e| format!("{name}: {e}"))?;
    // What the constants switched off goes, the overrides with it.
    let mut module = module.into_owned();
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    let info = validate(&module).map_err(|e| format!("{name}: {e}"))?;
    Ok(Exported { name, desc, constants, module, info })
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
    let passes = PASSES.into_iter().map(export).collect::<Result<Vec<_>, _>>()?;
    for pass in &passes {
        for (file, bytes) in write(pass, args.lang)? {
            write_file(&args.output_dir, &file, &bytes)?;
            println!("wrote {}", args.output_dir.join(&file).display());
        }
    }
    let doc = bindings::document(&passes, args.lang)?;
    write_file(&args.output_dir, "BINDINGS.md", doc.as_bytes())?;
    println!("wrote {}", args.output_dir.join("BINDINGS.md").display());
    Ok(())
}
