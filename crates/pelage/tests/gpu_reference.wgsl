// Evaluates common.wgsl's functions for a grid of inputs, so a test can hold the GPU to
// pelage-core's CPU reference. Prepended: the constants and common.wgsl.

struct Case {
    // xyz: the surface normal; w: the layer height h.
    normal: vec4<f32>,
    // xyz: tangent u; w: the vertex wetness ρ.
    tangent: vec4<f32>,
    // xyz: bitangent v; w: the specular scale (shine).
    bitangent: vec4<f32>,
    // xyz: p − p0.
    tip_delta: vec4<f32>,
    // xy: c_pixel; z: the fragment's layer height.
    fragment: vec4<f32>,
    // xyz: the shading tangent T; w: the texels a slab's lookups sweep.
    shade_t: vec4<f32>,
    // xyz: the viewing direction E; w: the tile's texels a pixel spans.
    shade_e: vec4<f32>,
    // rgb: K_color.
    k_color: vec4<f32>,
}

struct Evaluation {
    beta: vec4<f32>,
    curl: vec4<f32>,
    // xyz: strand_tangent; w: vertex_wetness at c_pixel.
    tangent: vec4<f32>,
    // xy: d; z: 1 = kept; w: ρ_mask.
    clump: vec4<f32>,
    // rgb: Kajiya-Kay; w: clump_profile(h).
    shade: vec4<f32>,
    // x: a grey 0.5's wet albedo, y: the specular scale (wet_look at ρ); z: slab_samples.
    wet: vec4<f32>,
}

@group(1) @binding(0) var<storage, read> cases: array<Case>;
@group(1) @binding(1) var<storage, read_write> evaluations: array<Evaluation>;

@compute @workgroup_size(64)
fn evaluate(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= arrayLength(&cases) {
        return;
    }
    let c = cases[i];
    let f = StrandFrame(c.normal.xyz, c.tangent.xyz, c.bitangent.xyz, c.tip_delta.xyz, 1.0);
    let h = c.normal.w;
    let rho = c.tangent.w;
    let clump = clump_offset(c.fragment.xy, c.fragment.z, 1.0);
    var e: Evaluation;
    e.beta = vec4<f32>(beta(h, f), 0.0);
    e.curl = vec4<f32>(curl_offset(h, f, rho), 0.0);
    e.tangent = vec4<f32>(strand_tangent(h, f, rho), vertex_wetness(c.fragment.xy));
    e.clump = vec4<f32>(clump.offset, select(0.0, 1.0, clump.keep), clump.wetness);
    e.shade = vec4<f32>(kajiya_kay(c.shade_t.xyz, c.k_color.rgb, c.shade_e.xyz, h, c.bitangent.w), clump_profile(c.fragment.z));
    let wet = wet_look(vec3<f32>(0.5), rho);
    e.wet = vec4<f32>(wet.albedo.x, wet.shine, f32(slab_samples(c.shade_t.w, c.shade_e.w, fur.sub_samples)), 0.0);
    evaluations[i] = e;
}
