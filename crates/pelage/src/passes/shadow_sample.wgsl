// How a fragment of the main view reads the light's deep opacity map (beyond the paper; the CPU reference
// is `pelage_core::drawing::shadow`): bind group 1, written by the shadow pass before the main pass.

// Built with the shadow taps (a pipeline of its own: `Features::shadows`); without, lit everywhere.
override SHADOWED: bool = true;
// The shells read the map per vertex and interpolate it (`ShadowReceivers::Vertex`).
override SHADOW_VERTEX: bool = false;

struct ShadowUniforms {
    light_view_proj: mat4x4<f32>,
    channel_depths: vec3<f32>,
    bias: f32,
    opacity: f32,
    strength: f32,
    _pad: f32,
    enabled: u32,
}

@group(1) @binding(SHADOW_BINDING_UNIFORMS) var<uniform> shadow: ShadowUniforms;
// z0: the depth of the fur's outer envelope seen from the light.
@group(1) @binding(SHADOW_BINDING_DEPTH) var shadow_depth: texture_depth_2d;
// The optical depth σ gathered in four depth ranges behind z0 (`channel_depths`, then the rest).
@group(1) @binding(SHADOW_BINDING_OPACITY) var shadow_opacity: texture_2d<f32>;
@group(1) @binding(SHADOW_BINDING_SAMPLER) var shadow_sampler: sampler;
// The skin's depth seen from the light: nothing passes behind it. Compared with a filtering
// comparison sampler, so the skin's shadow edge is soft (2 × 2 texels).
@group(1) @binding(SHADOW_BINDING_SKIN_DEPTH) var shadow_skin_depth: texture_depth_2d;
@group(1) @binding(SHADOW_BINDING_COMPARE) var shadow_compare: sampler_comparison;

// The light's map coordinates (x, y in [0, 1], top row first) and depth of a world position.
fn light_space(world: vec3<f32>) -> vec3<f32> {
    let p = shadow.light_view_proj * vec4<f32>(world, 1.0);
    return vec3<f32>(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5, p.z);
}

// `shadow::opacity_at`: σ in front of depth dz behind z0, each channel spread over its range.
fn opacity_in_front(channels: vec4<f32>, dz: f32) -> f32 {
    let d = shadow.channel_depths;
    let last = d.z + (d.z - d.y);
    let lo = vec4<f32>(0.0, d.x, d.y, d.z);
    let hi = vec4<f32>(d.x, d.y, d.z, last);
    return dot(channels, clamp((vec4<f32>(dz) - lo) / (hi - lo), vec4<f32>(0.0), vec4<f32>(1.0)));
}

// The light reaching a world position through the fur and skin in front of it, as a factor on
// the lit terms: 1 − strength·(1 − T). One tap, filtered: the optical depth bilinearly, the skin
// by 2 × 2 comparison (four taps cost twice the frame on a CPU rasterizer, for no visible gain
// at the default map size).
fn light_transmission(world: vec3<f32>) -> f32 {
    // `enabled` scales the shade rather than being branched on: lavapipe (Mesa 22.3) compiles a
    // new shader variant for a branch on a uniform alone ("inlinable uniforms") at every frame and
    // never frees it, 2.4 MB a frame (`pelage animate` grew so; `tests/long_run.rs`).
    if !SHADOWED {
        return 1.0;
    }
    let p = light_space(world);
    if any(p.xy < vec2<f32>(0.0)) || any(p.xy > vec2<f32>(1.0)) {
        return 1.0;
    }
    let size = vec2<i32>(textureDimensions(shadow_opacity));
    let texel = clamp(vec2<i32>(p.xy * vec2<f32>(size)), vec2<i32>(0), size - 1);
    let before_skin = textureSampleCompareLevel(shadow_skin_depth, shadow_compare, p.xy, p.z - shadow.bias);
    let z0 = textureLoad(shadow_depth, texel, 0);
    let channels = textureSampleLevel(shadow_opacity, shadow_sampler, p.xy, 0.0);
    let t = before_skin * exp(-shadow.opacity * opacity_in_front(channels, p.z - z0 - shadow.bias));
    return 1.0 - f32(shadow.enabled != 0u) * shadow.strength * (1.0 - t);
}
