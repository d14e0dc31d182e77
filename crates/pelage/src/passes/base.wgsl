// The base mesh (the skin), drawn once, opaque, with depth writes (docs/METHOD.md, "Rendering", step 1).

struct SkinVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) world: vec3<f32>,
}

@vertex
fn vs_base(v: MeshVertex) -> SkinVarying {
    var out: SkinVarying;
    let world = view.model * vec4<f32>(v.position, 1.0);
    out.clip = view.view_proj * world;
    out.world = world.xyz;
    out.normal = (view.model * vec4<f32>(v.normal, 0.0)).xyz;
    out.uv = v.color_uv;
    return out;
}

@fragment
fn fs_base(in: SkinVarying) -> @location(0) vec4<f32> {
    // The wet look darkens the fur, not the skin: skin seen between wet clumps keeps its colour.
    let k_color = textureSampleLevel(color_texture, repeat_sampler, in.uv, 0.0).rgb;
    // The skin is the coat colour darkened; a soft Lambert term keeps the shape readable.
    // The fur (and the skin) between it and the light shadows it (beyond the paper).
    let lambert = max(dot(normalize(in.normal), view.light_direction), 0.0) * light_transmission(in.world);
    return vec4<f32>(k_color * fur.skin_brightness * (SKIN_AMBIENT + (1.0 - SKIN_AMBIENT) * lambert), 1.0);
}
