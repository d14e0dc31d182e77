// The light's passes (beyond the paper; follows shells.wgsl, whose vertex stage they reuse through the
// light's view and fur uniforms): the depth passes write the skin's depth and z0, the fur's outer
// envelope, with no fragment stage; the opacity pass adds each fur fragment's optical depth
// σ = −ln(1 − α) to the channel its depth behind z0 falls in (additive blending). The skin is
// opaque: an ordinary shadow map (its depth) stands for it, not the channels.

// One-hot: the channel of a fragment dz behind z0 (`ShadowUniforms::channel_depths`).
fn channel(dz: f32) -> vec4<f32> {
    let d = shadow.channel_depths;
    if dz < d.x {
        return vec4<f32>(1.0, 0.0, 0.0, 0.0);
    } else if dz < d.y {
        return vec4<f32>(0.0, 1.0, 0.0, 0.0);
    } else if dz < d.z {
        return vec4<f32>(0.0, 0.0, 1.0, 0.0);
    }
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}

// `shadow::optical_depth`.
fn optical_depth(alpha: f32) -> f32 {
    return max(-log(max(1.0 - clamp(alpha, 0.0, 1.0), MIN_TRANSMISSION)), 0.0);
}

@fragment
fn fs_shell_opacity(in: ShellVarying) -> @location(0) vec4<f32> {
    let cover = shell_coverage(in, 1u);
    if !cover.visible {
        discard;
    }
    let z0 = textureLoad(shadow_depth, vec2<i32>(in.clip.xy), 0);
    return channel(in.clip.z - z0) * optical_depth(cover.alpha);
}
