// How a fragment of the main view reads the light's deep opacity map (issue 14; the CPU reference
// is `pelage_core::shadow`): bind group 1, written by the shadow pass before the main pass.

// Built with the shadow taps (a pipeline of its own: `Features::shadows`); without, lit everywhere.
override SHADOWED: bool = true;

struct ShadowUniforms {
    light_view_proj: mat4x4<f32>,
    channel_depths: vec3<f32>,
    bias: f32,
    opacity: f32,
    strength: f32,
    softness: f32,
    enabled: u32,
}

@group(1) @binding(SHADOW_BINDING_UNIFORMS) var<uniform> shadow: ShadowUniforms;
// z0: the depth of the fur's outer envelope seen from the light.
@group(1) @binding(SHADOW_BINDING_DEPTH) var shadow_depth: texture_depth_2d;
// The optical depth σ gathered in four depth ranges behind z0 (`channel_depths`, then the rest).
@group(1) @binding(SHADOW_BINDING_OPACITY) var shadow_opacity: texture_2d<f32>;
@group(1) @binding(SHADOW_BINDING_SAMPLER) var shadow_sampler: sampler;
// The skin's depth seen from the light: nothing passes behind it.
@group(1) @binding(SHADOW_BINDING_SKIN_DEPTH) var shadow_skin_depth: texture_depth_2d;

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

// T of one filter tap `offset` texels from the fragment's point in the map (1 outside it).
fn transmission_tap(p: vec3<f32>, offset: vec2<f32>) -> f32 {
    let size = vec2<f32>(textureDimensions(shadow_opacity));
    let uv = p.xy + offset / size;
    if any(uv < vec2<f32>(0.0)) || any(uv > vec2<f32>(1.0)) {
        return 1.0;
    }
    let texel = clamp(vec2<i32>(uv * size), vec2<i32>(0), vec2<i32>(size) - 1);
    if p.z - shadow.bias > textureLoad(shadow_skin_depth, texel, 0) {
        return 0.0;
    }
    let z0 = textureLoad(shadow_depth, texel, 0);
    let channels = textureSampleLevel(shadow_opacity, shadow_sampler, uv, 0.0);
    return exp(-shadow.opacity * opacity_in_front(channels, p.z - z0 - shadow.bias));
}

// The light reaching a world position through the fur and skin in front of it, as a factor on
// the lit terms: 1 − strength·(1 − T), T filtered over four taps `softness` texels out.
fn light_transmission(world: vec3<f32>) -> f32 {
    if !SHADOWED || shadow.enabled == 0u {
        return 1.0;
    }
    let p = light_space(world);
    let s = shadow.softness * 0.5;
    let t = (transmission_tap(p, vec2<f32>(-s, -2.0 * s)) + transmission_tap(p, vec2<f32>(2.0 * s, -s))
        + transmission_tap(p, vec2<f32>(s, 2.0 * s)) + transmission_tap(p, vec2<f32>(-2.0 * s, s))) * 0.25;
    return 1.0 - shadow.strength * (1.0 - t);
}
