// All N layers in one instanced draw, innermost first (instance n = layer n), depth test on,
// depth writes off, alpha blended (SPEC "Rendering", steps 2–3; clumping per Algorithm 2). With
// the LOD on, fewer instances span the same length (`shell_layer`).

// SHADING_FULL: the paper's method. SHADING_PLAIN: plain shells after Lengyel 2001 (no curls, no
// wetness, no clumps). SHADING_FLOOR: geometry alpha in a constant colour, the fill/blend floor.
// The benchmark compares the three; everything else uses the full method.
override SHADING_MODE: u32 = SHADING_FULL;
// Front to back (issue 18): instance 0 is the outermost layer, and fragments come out
// premultiplied for the under operator (`SHELL_FRONT_TO_BACK_PASS`).
override FRONT_TO_BACK: bool = false;

struct ShellVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) tangent: vec3<f32>,
    // One layer's height: the same at every vertex of an instance.
    @location(3) @interpolate(flat) height: f32,
    @location(4) @interpolate(flat) layer: u32,
    // The groom's length at the vertices (× L0), interpolated.
    @location(5) length: f32,
    // × the layer's alpha: the LOD's fade of the innermost layer, times the shells' fade where
    // they are seen edge-on and fins take over (issue 14). One varying: each costs every fragment.
    @location(6) weight: f32,
    // The light's transmission at the vertices with `SHADOW_VERTEX` (else 1).
    @location(7) lit: f32,
}

// The main view's shells: with `SHADOW_VERTEX` each vertex reads the light's map, so their
// fragments take no tap of their own (on a CPU rasterizer a quarter of the frame, whatever the tap).
@vertex
fn vs_shell(v: MeshVertex, s: StrandVertex, g: GroomVertex, @builtin(instance_index) instance: u32) -> ShellVarying {
    var n = instance;
    if FRONT_TO_BACK {
        n = drawn_layers() - 1u - instance;
    }
    var out = shell_vertex(v, s, g, n);
    if SHADOW_VERTEX {
        out.lit = light_transmission(out.world);
    }
    return out;
}

// The light's passes: the same shells, with no map to read.
@vertex
fn vs_shell_light(v: MeshVertex, s: StrandVertex, g: GroomVertex, @builtin(instance_index) instance: u32) -> ShellVarying {
    return shell_vertex(v, s, g, instance);
}

fn shell_vertex(v: MeshVertex, s: StrandVertex, g: GroomVertex, instance: u32) -> ShellVarying {
    let layer = shell_layer(instance, fur.lod_layers);
    let h = layer.height;
    let frame = strand_frame(v, s, g);
    var offset = beta(h, frame);
    var tangent = normalize(beta_derivative(h, frame));
    if SHADING_MODE == SHADING_FULL {
        let rho = vertex_wetness(v.wet_uv);
        offset = vertex_offset(h, frame, rho);
        tangent = strand_tangent(h, frame, rho);
    }
    // The groom's length scales the whole strand, bend and curl alike.
    let world = (view.model * vec4<f32>(v.position + offset * g.length, 1.0)).xyz;
    var out: ShellVarying;
    out.clip = view.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.uv = v.uv;
    out.tangent = (view.model * vec4<f32>(tangent, 0.0)).xyz;
    out.height = h;
    out.layer = layer.texture_layer;
    out.length = g.length;
    out.weight = layer.fade;
    out.lit = 1.0;
    if fur.edge_fade > 0.0 {
        let normal = normalize((view.model * vec4<f32>(v.normal, 0.0)).xyz);
        out.weight *= 1.0 - fur.edge_fade * fin_weight(abs(dot(normal, normalize(view.eye_position - world))));
    }
    return out;
}

// What the groom texture says at a fragment: the layer whose strands reach this height, the
// density and the clumpiness. A strand of local length ℓ_frag·s (s: its length in the tile)
// reaches the layer's height h·ℓ_vertex where h·ℓ_vertex/ℓ_frag ≤ s, so where the map has detail
// the vertices miss, the lookup moves to that layer (or the fragment is above every strand).
struct Groomed {
    layer: u32,
    // The height the strands are looked up at (the layer's, unless the length map moves it).
    height: f32,
    density: f32,
    clumpiness: f32,
    bald: bool,
}

fn groomed(in: ShellVarying) -> Groomed {
    var out = Groomed(in.layer, in.height, 1.0, 1.0, false);
    if fur.groom_maps == 0u {
        return out;
    }
    let g = textureSampleLevel(groom_texture, repeat_sampler, in.uv, 0.0);
    out.density = g.g;
    out.clumpiness = g.b;
    let l_frag = g.r;
    if l_frag < GROOM_BALD {
        out.bald = true;
        return out;
    }
    if abs(in.length - l_frag) > GROOM_LENGTH_TOLERANCE * l_frag {
        let h = in.height * in.length / l_frag;
        out.height = h;
        out.bald = h > 1.0;
        out.layer = u32(clamp(ceil(h * f32(fur.layer_count)) - 1.0, 0.0, f32(fur.layer_count - 1u)));
    }
    return out;
}

// R: the strands' coverage; G: their rank, against the density (whole strands go).
fn strand_alpha(uv_geo: vec2<f32>, layer: u32, density: f32, footprint_x: vec2<f32>, footprint_y: vec2<f32>) -> f32 {
    let strand = textureSampleGrad(geometry_texture, repeat_sampler, uv_geo, layer, footprint_x, footprint_y).rg;
    return select(strand.r, 0.0, strand.g >= density);
}

// What one fragment of a layer covers: its alpha (Algorithm 2, steps 1–4), where its colour is
// looked up, the mask's wetness there, and whether it is drawn at all. The main view and the
// light's opacity pass both read the fur through it.
struct Coverage {
    alpha: f32,
    uv_color: vec2<f32>,
    wetness: f32,
    visible: bool,
}

fn shell_coverage(in: ShellVarying) -> Coverage {
    let h = in.height;
    // With mipmaps on, the tile's screen-space footprint (taken while control flow is still
    // uniform: call this first) picks the geometry texture's level so distant fur fades instead
    // of shimmering; off, level 0 keeps every strand crisp. The level follows
    // the footprint's shorter axis: shells seen edge-on at the silhouette would otherwise blur
    // into bands (anisotropic filtering does this properly, but costs 100× on a CPU rasterizer).
    let fx = dpdx(in.uv * fur.tiling);
    let fy = dpdy(in.uv * fur.tiling);
    let minor = min(length(fx), length(fy));
    let scale = select(0.0, minor, fur.mipmaps != 0u);
    let footprint_x = fx * (scale / max(length(fx), 1e-12));
    let footprint_y = fy * (scale / max(length(fy), 1e-12));
    let groom = groomed(in);
    if groom.bald {
        return Coverage(0.0, in.uv, 0.0, false);
    }
    var clump = Clump(vec2<f32>(0.0), true, 0.0);
    if SHADING_MODE == SHADING_FULL {
        clump = clump_offset(in.uv, h, groom.clumpiness);
    }
    // Step 3: d moves both lookups; in the geometry texture it is carried through the tiling.
    let uv_color = in.uv + clump.offset;
    let uv_geo = (in.uv + clump.offset) * fur.tiling;
    var alpha = strand_alpha(uv_geo, groom.layer, groom.density, footprint_x, footprint_y);
    if LOD && fur.lod_layers < f32(fur.layer_count) {
        // Fewer layers than N (the LOD): the strands between the two texture layers around the
        // height, so a layer sliding with the camera changes smoothly.
        let t = clamp(groom.height * f32(fur.layer_count) - 1.0, 0.0, f32(fur.layer_count - 1u));
        let below = u32(floor(t));
        let above = min(below + 1u, fur.layer_count - 1u);
        alpha = mix(
            strand_alpha(uv_geo, below, groom.density, footprint_x, footprint_y),
            strand_alpha(uv_geo, above, groom.density, footprint_x, footprint_y),
            t - floor(t),
        );
    }
    alpha = layer_alpha(alpha, in.weight);
    return Coverage(alpha, uv_color, clump.wetness, clump.keep && alpha >= ALPHA_DISCARD);
}

@fragment
fn fs_shell(in: ShellVarying) -> @location(0) vec4<f32> {
    let h = in.height;
    let cover = shell_coverage(in);
    if !cover.visible {
        discard;
    }
    if SHADING_MODE == SHADING_FLOOR {
        return blended(vec3<f32>(0.5, 0.4, 0.3), cover.alpha);
    }
    var k_color = textureSampleLevel(color_texture, repeat_sampler, cover.uv_color, 0.0).rgb;
    if fur.tip_blend > 0.0 {
        let tip = textureSampleLevel(tip_texture, repeat_sampler, cover.uv_color, 0.0).rgb;
        k_color = mix(k_color, tip, fur.tip_blend * h);
    }
    let wet = wet_look(max(fur.wetness, cover.wetness));
    let e = normalize(in.world - view.eye_position);
    var lit = in.lit;
    if !SHADOW_VERTEX {
        lit = light_transmission(in.world);
    }
    return blended(kajiya_kay(normalize(in.tangent), k_color * wet.x, e, h, wet.y) * lit, cover.alpha);
}

// A fragment as the pass blends it: straight alpha over, or premultiplied under.
fn blended(color: vec3<f32>, alpha: f32) -> vec4<f32> {
    if FRONT_TO_BACK {
        return vec4<f32>(color * alpha, alpha);
    }
    return vec4<f32>(color, alpha);
}
