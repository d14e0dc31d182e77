// The finished picture as a UI that blends in gamma space samples it (egui): sRGB-encoded bytes
// in a plain Rgba8Unorm texture. Drawn only where a texture cannot be viewed in another format
// (WebGL2); elsewhere `OffscreenTarget::picture` views the same bytes directly.

@group(0) @binding(0) var finished: texture_2d<f32>;

@vertex
fn vs_full_screen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
}

// The sRGB transfer function (IEC 61966-2-1), as the sRGB target encoded it.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_copy(@builtin(position) pixel: vec4<f32>) -> @location(0) vec4<f32> {
    let c = textureLoad(finished, vec2<i32>(pixel.xy), 0);
    return vec4<f32>(encode_srgb(c.rgb), c.a);
}
