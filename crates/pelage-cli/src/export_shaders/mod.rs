//! `pelage export-shaders`: the skin and shell shaders through naga's back ends, for engines that
//! do not run wgpu (Godot, Unity, Unreal), with `BINDINGS.md` saying how to drive them.

mod bindings;
mod exported;

use std::path::{Path, PathBuf};

use clap::Args;
use naga::ShaderStage;
use pelage::core::shader_interface::ShellShading;
use pelage::passes::{PipelineDesc, BASE_PASS, SHELL_PASS};

pub use exported::{export, Exported, Lang};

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
