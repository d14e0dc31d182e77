//! CPU-only: every shader parses and validates with naga, and every uniform struct's size and field
//! offsets in Rust match naga's layout of the WGSL declaration.

use pelage::core::shader_interface::*;
use pelage::passes::{shader_source, PASS_SHADERS};
use pelage::vertex_layouts::*;

fn module(name: &str, wgsl: &str) -> naga::Module {
    let source = shader_source(wgsl);
    let module = naga::front::wgsl::parse_str(&source)
        .unwrap_or_else(|e| panic!("{name}.wgsl: {}", e.emit_to_string(&source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}.wgsl does not validate: {e:?}"));
    module
}

/// (size, [(member name, offset)]) of the WGSL struct `name`.
fn wgsl_layout(module: &naga::Module, name: &str) -> (u32, Vec<(String, u32)>) {
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).expect("layout");
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no struct {name}"));
    let naga::TypeInner::Struct { members, .. } = &ty.inner else { panic!("{name} is not a struct") };
    let fields = members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset)).collect();
    (layouter[handle].size, fields)
}

fn assert_same_layout(module: &naga::Module, name: &str, rust_size: usize, rust_fields: &[(&str, usize)]) {
    let (size, fields) = wgsl_layout(module, name);
    let rust: Vec<(String, u32)> = rust_fields.iter().map(|&(n, o)| (n.to_string(), o as u32)).collect();
    assert_eq!(fields, rust, "{name}: WGSL fields (left) vs Rust fields (right)");
    assert_eq!(size as usize, rust_size, "{name}: WGSL size vs Rust size");
}

#[test]
fn every_pass_validates_and_uniforms_match_rust() {
    for (name, wgsl) in PASS_SHADERS {
        let module = module(name, wgsl);
        assert_same_layout(
            &module,
            "ViewUniforms",
            std::mem::size_of::<ViewUniforms>(),
            ViewUniforms::FIELDS,
        );
        assert_same_layout(&module, "FurUniforms", std::mem::size_of::<FurUniforms>(), FurUniforms::FIELDS);
        assert_same_layout(
            &module,
            "ShadowUniforms",
            std::mem::size_of::<ShadowUniforms>(),
            ShadowUniforms::FIELDS,
        );
    }
}

#[test]
fn bindings_are_the_rust_constants() {
    let module = module("shells", PASS_SHADERS[1].1);
    let expected = [
        ("view", BINDING_VIEW),
        ("fur", BINDING_FUR),
        ("color_texture", BINDING_COLOR_TEXTURE),
        ("geometry_texture", BINDING_GEOMETRY_TEXTURE),
        ("repeat_sampler", BINDING_SAMPLER),
        ("wetness_mask", BINDING_WETNESS_MASK),
        ("groom_texture", BINDING_GROOM_TEXTURE),
        ("tip_texture", BINDING_TIP_TEXTURE),
    ];
    for (name, binding) in expected {
        let global = module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_deref() == Some(name))
            .unwrap_or_else(|| panic!("no global {name}"))
            .1;
        let b = global.binding.as_ref().unwrap_or_else(|| panic!("{name} has no binding"));
        assert_eq!((b.group, b.binding), (0, binding), "{name}");
    }
}

#[test]
fn vertex_attributes_match_the_structs() {
    // The attribute list's offsets must be the Rust struct's, field by field.
    let offsets: Vec<u64> = MESH_VERTEX_ATTRIBUTES.iter().map(|a| a.offset).collect();
    let fields: Vec<u64> = MeshVertex::FIELDS.iter().map(|&(_, o)| o as u64).collect();
    assert_eq!(offsets, fields);
    assert_eq!(STRAND_VERTEX_ATTRIBUTES[0].offset, StrandVertex::FIELDS[0].1 as u64);
    let groom: Vec<u64> = GROOM_VERTEX_ATTRIBUTES.iter().map(|a| a.offset).collect();
    assert_eq!(groom, GroomVertex::FIELDS.iter().map(|&(_, o)| o as u64).collect::<Vec<_>>());
    // And their shader locations must be the WGSL structs' @location, member by member.
    let module = module("shells", PASS_SHADERS[1].1);
    for (name, attributes) in [
        ("MeshVertex", &MESH_VERTEX_ATTRIBUTES[..]),
        ("StrandVertex", &STRAND_VERTEX_ATTRIBUTES),
        ("GroomVertex", &GROOM_VERTEX_ATTRIBUTES),
    ] {
        let ty = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).unwrap().1;
        let naga::TypeInner::Struct { members, .. } = &ty.inner else { panic!("{name} is not a struct") };
        let wgsl: Vec<u32> = members
            .iter()
            .map(|m| match m.binding {
                Some(naga::Binding::Location { location, .. }) => location,
                _ => panic!("{name}: a member without @location"),
            })
            .collect();
        let rust: Vec<u32> = attributes.iter().map(|a| a.shader_location).collect();
        assert_eq!(wgsl, rust, "{name}: WGSL @locations (left) vs the Rust attribute list (right)");
    }
}

#[test]
fn the_deformation_pass_validates_and_its_structs_match_rust() {
    // The compute pass stands alone: it needs none of the constants or common functions.
    let module = naga::front::wgsl::parse_str(pelage::passes::DEFORM_WGSL)
        .unwrap_or_else(|e| panic!("deform.wgsl: {}", e.emit_to_string(pelage::passes::DEFORM_WGSL)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("deform.wgsl does not validate: {e:?}"));
    assert_same_layout(&module, "DeformPoint", std::mem::size_of::<DeformPoint>(), DeformPoint::FIELDS);
    assert_same_layout(&module, "DeformParams", std::mem::size_of::<DeformParams>(), DeformParams::FIELDS);
    // The shader writes the first 12 floats of each 18-float vertex (its stride comes from
    // `DeformParams`): position, normal, tangent, bitangent; the UVs stay the rest pose's.
    assert_eq!(std::mem::size_of::<MeshVertex>(), 72);
    let order: Vec<&str> = MeshVertex::FIELDS.iter().take(4).map(|f| f.0).collect();
    assert_eq!(order, ["position", "normal", "tangent", "bitangent"]);
}

#[test]
fn the_front_to_back_passes_match_rust() {
    let module = module("front_to_back", pelage::passes::FRONT_TO_BACK_WGSL);
    let size = std::mem::size_of::<FrontToBackUniforms>();
    assert_same_layout(&module, "FrontToBackUniforms", size, FrontToBackUniforms::FIELDS);
    for (name, binding) in [
        ("accumulated", FRONT_TO_BACK_BINDING_ACCUMULATED),
        ("front_to_back", FRONT_TO_BACK_BINDING_UNIFORMS),
    ] {
        let global = module.global_variables.iter().find(|(_, g)| g.name.as_deref() == Some(name)).unwrap().1;
        let b = global.binding.as_ref().unwrap_or_else(|| panic!("{name} has no binding"));
        assert_eq!((b.group, b.binding), (2, binding), "{name}");
    }
}

#[test]
fn every_uniform_is_a_multiple_of_16_bytes_for_webgl2() {
    // WebGL2 (no `BUFFER_BINDINGS_NOT_16_BYTE_ALIGNED`) refuses a uniform binding of any other
    // size: the web page's fallback would not start.
    // (The compute deformation pass is left out: WebGL2 has no compute, the CPU deforms there.)
    for (name, wgsl) in PASS_SHADERS {
        let module = module(name, wgsl);
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).expect("layout");
        for (_, global) in module.global_variables.iter() {
            if global.space == naga::AddressSpace::Uniform {
                let size = layouter[global.ty].size;
                let ty = module.types[global.ty].name.clone().unwrap_or_default();
                assert_eq!(size % 16, 0, "{name}.wgsl: uniform {ty} is {size} bytes, not a multiple of 16");
            }
        }
    }
}

#[test]
fn the_picture_copy_validates() {
    let source = pelage::passes::PICTURE_COPY_WGSL;
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .expect("picture_copy.wgsl validates");
}
