// All N layers in one instanced draw, innermost first (instance n = layer n), depth test on,
// depth writes off, alpha blended (SPEC "Rendering", steps 2–3; clumping per Algorithm 2).

// SHADING_FULL: the paper's method. SHADING_PLAIN: plain shells after Lengyel 2001 (no curls, no
// wetness, no clumps). SHADING_FLOOR: geometry alpha in a constant colour, the fill/blend floor.
// The benchmark compares the three; everything else uses the full method.
override SHADING_MODE: u32 = SHADING_FULL;

struct ShellVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) height: f32,
    @location(4) @interpolate(flat) layer: u32,
}

@vertex
fn vs_shell(v: MeshVertex, s: StrandVertex, @builtin(instance_index) layer: u32) -> ShellVarying {
    let h = f32(layer + 1u) / f32(fur.layer_count);
    let frame = StrandFrame(v.normal, v.tangent, v.bitangent, s.tip_delta);
    var offset = beta(h, frame);
    var tangent = normalize(beta_derivative(h, frame));
    if SHADING_MODE == SHADING_FULL {
        let rho = vertex_wetness(v.wet_uv);
        offset = vertex_offset(h, frame, rho);
        tangent = strand_tangent(h, frame, rho);
    }
    let world = (view.model * vec4<f32>(v.position + offset, 1.0)).xyz;
    var out: ShellVarying;
    out.clip = view.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.uv = v.uv;
    out.tangent = (view.model * vec4<f32>(tangent, 0.0)).xyz;
    out.height = h;
    out.layer = layer;
    return out;
}

@fragment
fn fs_shell(in: ShellVarying) -> @location(0) vec4<f32> {
    let h = in.height;
    // With mipmaps on, the tile's screen-space footprint (taken while control flow is still
    // uniform) picks the geometry texture's level so distant fur fades instead of shimmering; off,
    // level 0 keeps every strand crisp. The level follows
    // the footprint's shorter axis: shells seen edge-on at the silhouette would otherwise blur
    // into bands (anisotropic filtering does this properly, but costs 100× on a CPU rasterizer).
    let fx = dpdx(in.uv * fur.tiling);
    let fy = dpdy(in.uv * fur.tiling);
    let minor = min(length(fx), length(fy));
    let scale = select(0.0, minor, fur.mipmaps != 0u);
    let footprint_x = fx * (scale / max(length(fx), 1e-12));
    let footprint_y = fy * (scale / max(length(fy), 1e-12));
    var clump = Clump(vec2<f32>(0.0), true, 0.0);
    if SHADING_MODE == SHADING_FULL {
        clump = clump_offset(in.uv, h);
    }
    // Step 3: d moves both lookups; in the geometry texture it is carried through the tiling.
    let uv_color = in.uv + clump.offset;
    let uv_geo = (in.uv + clump.offset) * fur.tiling;
    let alpha = textureSampleGrad(geometry_texture, repeat_sampler, uv_geo, in.layer, footprint_x, footprint_y).r;
    if SHADING_MODE == SHADING_FLOOR {
        if alpha < ALPHA_DISCARD {
            discard;
        }
        return vec4<f32>(0.5, 0.4, 0.3, alpha);
    }
    let k_color = textureSampleLevel(color_texture, repeat_sampler, uv_color, 0.0).rgb;
    if !clump.keep || alpha < ALPHA_DISCARD {
        discard;
    }
    let wet = wet_look(max(fur.wetness, clump.wetness));
    let e = normalize(in.world - view.eye_position);
    return vec4<f32>(kajiya_kay(normalize(in.tangent), k_color * wet.x, e, h, wet.y), alpha);
}
