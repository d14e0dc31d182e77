//! `BINDINGS.md`: what an engine must bind and draw to run the exported shaders, read off the
//! shader modules themselves (bindings, layouts, vertex inputs) and the Rust uniform structs
//! (what each field means), with one frame's uniforms worked out for the default torus.

use std::fmt::Write as _;

use naga::common::wgsl::TypeContext as _;
use naga::{Module, TypeInner};
use pelage::core::input::mesh::torus;
use pelage::core::shader_interface::{fur_uniforms, view_uniforms};
use pelage::core::shader_interface::{FurUniforms, GroomVertex, MeshVertex, StrandVertex, ViewUniforms};
use pelage::{Camera, Config, FurAssets};

use super::exported::{Exported, Lang};

/// What each texture and sampler holds (the WGSL comments in `common.wgsl`, as a table).
const RESOURCES: [(&str, &str); 6] = [
    ("color_texture", "RGBA8 sRGB: the coat colour k_color, sampled at the clumped UV"),
    ("geometry_texture", "RG8 2D array, one layer per shell (N), mipmapped: R the strands' coverage α, G their rank against the groom's density"),
    ("repeat_sampler", "linear, repeat, linear mipmaps: every texture above"),
    ("wetness_mask", "RGBA32F, read texel-exact (textureLoad): clump centre (u, v), clump radius, wetness ρ"),
    ("groom_texture", "RGBA16F: length, density, clumpiness maps (without maps: one texel of (1, 1, 1))"),
    ("tip_texture", "RGBA8 sRGB: the tip colour, blended in by `fur.tip_blend`·h"),
];

/// A type as WGSL spells it.
fn type_name(module: &Module, ty: naga::Handle<naga::Type>) -> String {
    module.to_ctx().type_to_string(ty)
}

fn vertex_inputs(out: &mut String, pass: &Exported) {
    let m = &pass.module;
    let Some(ep) = m.entry_points.iter().find(|e| e.name == pass.desc.entry.0) else { return };
    out.push_str("| location | attribute | type | buffer |\n|---:|---|---|---|\n");
    for arg in &ep.function.arguments {
        let TypeInner::Struct { members, .. } = &m.types[arg.ty].inner else { continue };
        for member in members {
            if let Some(naga::Binding::Location { location, .. }) = member.binding {
                let name = member.name.as_deref().unwrap_or("");
                let _ = writeln!(
                    out,
                    "| {location} | `{name}` | {} | {} |",
                    type_name(m, member.ty),
                    type_name(m, arg.ty)
                );
            }
        }
    }
    let _ = writeln!(
        out,
        "\nOne vertex buffer per struct, per vertex, tightly packed 32-bit floats: `MeshVertex` {} bytes (buffer 0), `StrandVertex` {} (buffer 1), `GroomVertex` {} (buffer 2). The instance index is the layer (instance n is layer n, innermost first).\n",
        std::mem::size_of::<MeshVertex>(),
        std::mem::size_of::<StrandVertex>(),
        std::mem::size_of::<GroomVertex>()
    );
}

/// Every resource either entry point uses, by group and binding.
fn resources(out: &mut String, pass: &Exported) {
    let m = &pass.module;
    out.push_str("| group | binding | name | type | holds |\n|---:|---:|---|---|---|\n");
    for (handle, global) in m.global_variables.iter() {
        let used = (0..m.entry_points.len()).any(|i| !pass.info.get_entry_point(i)[handle].is_empty());
        let (Some(b), true) = (&global.binding, used) else { continue };
        let name = global.name.as_deref().unwrap_or("");
        let holds = RESOURCES.iter().find(|(n, _)| *n == name).map_or("uniform buffer (below)", |(_, h)| h);
        let _ = writeln!(
            out,
            "| {} | {} | `{name}` | {} | {holds} |",
            b.group,
            b.binding,
            type_name(m, global.ty)
        );
    }
    out.push('\n');
}

/// A field's doc comment (`gpu_struct!`'s `DOCS`) on one line.
fn field_doc(docs: &[(&str, &str)], field: &str) -> String {
    let doc = docs.iter().find(|(f, _)| *f == field).map_or("", |(_, d)| d);
    doc.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A uniform struct's layout (offsets from naga) with what each field means.
fn layout(out: &mut String, module: &Module, name: &str, docs: &[(&str, &str)]) {
    let Some((_, ty)) = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)) else { return };
    let TypeInner::Struct { members, span } = &ty.inner else { return };
    let _ = writeln!(out, "### `{name}` ({span} bytes, WGSL uniform layout)\n");
    out.push_str("| offset | field | type | meaning |\n|---:|---|---|---|\n");
    for member in members {
        let field = member.name.as_deref().unwrap_or("");
        let _ = writeln!(
            out,
            "| {} | `{field}` | {} | {} |",
            member.offset,
            type_name(module, member.ty),
            field_doc(docs, field)
        );
    }
    out.push('\n');
}

/// One frame's uniforms for the default torus, as `pelage render` writes them.
fn worked_example(out: &mut String) -> Result<(), String> {
    let config = Config::default().paper_method();
    let mesh = torus(&config.torus).map_err(|e| e.to_string())?;
    let assets = FurAssets::prepare(mesh, &config).map_err(|e| e.to_string())?;
    let aspect = config.output.width as f32 / config.output.height as f32;
    let camera = Camera::framing(&assets.mesh.positions, assets.fur_length(&config), &config.camera, aspect);
    let frame = camera.frame_view(config.output.height);
    let view: ViewUniforms = view_uniforms(&frame, pelage::glam::Mat4::IDENTITY, &config);
    let fur: FurUniforms = fur_uniforms(&assets, &config);
    out.push_str("## A worked example: the default torus, one frame\n\n`pelage render` with the default configuration (800×600, 16 layers, the paper's method) writes these values; bytes are little-endian, in the order and at the offsets above.\n\n```text\n");
    let _ = writeln!(out, "{view:#?}\n{fur:#?}");
    out.push_str("```\n");
    Ok(())
}

pub fn document(passes: &[Exported], lang: Lang) -> Result<String, String> {
    let mut out = format!(
        "# Pelage's shell shaders ({})\n\nWritten by `pelage export-shaders --lang {}` from the WGSL the renderer runs (naga's back ends), fully lit (the light's opacity map needs passes of its own), with the pipeline constants below (the others at their defaults).\n\nHow to draw a frame (the paper's method, docs/METHOD.md \"Rendering\"):\n\n1. **base** (the skin): the mesh once, opaque, depth test less-or-equal with depth writes, back faces culled.\n2. **shells**: the same mesh drawn N times instanced (N = `fur.layer_count`), depth test less-or-equal *without* depth writes, back faces culled, alpha blended (source alpha, one minus source alpha), after the skin.\n\nBoth passes bind the same resources; each layer's offset, curl, clumps and Kajiya-Kay shading happen in the shaders. The strand buffer (`StrandVertex.tip_delta`, p − p0 per vertex) is the engine's to update each frame from its own strand simulation (or zeros for fur at rest).\n\n",
        format!("{lang:?}").to_uppercase(),
        format!("{lang:?}").to_lowercase(),
    );
    for pass in passes {
        let constants: Vec<String> = pass.constants.iter().map(|(k, v)| format!("`{k}` = {v}")).collect();
        let _ = writeln!(
            out,
            "## {} (`{}`, `{}`)\n\nPipeline constants: {}.\n\n### Vertex inputs\n",
            pass.name,
            pass.desc.entry.0,
            pass.desc.entry.1,
            constants.join(", ")
        );
        vertex_inputs(&mut out, pass);
        out.push_str("### Resources\n\n");
        resources(&mut out, pass);
    }
    out.push_str("## Uniform layouts\n\n");
    let module = &passes[passes.len() - 1].module;
    layout(&mut out, module, "ViewUniforms", ViewUniforms::DOCS);
    layout(&mut out, module, "FurUniforms", FurUniforms::DOCS);
    worked_example(&mut out)?;
    Ok(out)
}
