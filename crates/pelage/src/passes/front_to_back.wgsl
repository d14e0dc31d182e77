// Front to back with early rejection (`pelage_core::drawing::shell_order`): full-screen passes
// over the premultiplied fur the shells accumulated outermost first.

struct FrontToBackUniforms {
    opaque_alpha: f32,
    _pad0: f32,
    _pad1: f32,
    _pad2: f32,
}

@group(2) @binding(FRONT_TO_BACK_BINDING_ACCUMULATED) var accumulated: texture_2d<f32>;
@group(2) @binding(FRONT_TO_BACK_BINDING_UNIFORMS) var<uniform> front_to_back: FrontToBackUniforms;

// One triangle over the whole target, at depth 0 (in front of everything).
@vertex
fn vs_full_screen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
}

// Writes depth 0 where the fur is opaque so far: the layers still to come fail the depth test
// there, before their fragments are shaded.
@fragment
fn fs_mark_opaque(@builtin(position) pixel: vec4<f32>) {
    if textureLoad(accumulated, vec2<i32>(pixel.xy), 0).a < front_to_back.opaque_alpha {
        discard;
    }
}

// The accumulated fur over the skin and the background (premultiplied "over").
@fragment
fn fs_composite(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(accumulated, vec2<i32>(pixel.xy), 0);
}
