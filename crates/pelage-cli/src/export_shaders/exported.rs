//! One pass' module as `export-shaders` writes it: parsed, its pipeline constants resolved, what
//! they switch off compacted away, validated; and the languages it is written in.

use clap::ValueEnum;
use naga::back::PipelineConstants;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::Module;
use pelage::core::shader_interface::ShellShading;
use pelage::passes::{pipeline_constants, unshadowed_source, Features, PipelineDesc};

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
