// All N layers in one instanced draw, innermost first (instance n = layer n), depth test on,
// depth writes off, alpha blended (docs/METHOD.md, "Rendering", steps 2–3; clumping per Algorithm 2). With
// the LOD on, fewer instances span the same length (`shell_layer`); each fragment samples the fur
// through its layer's slab, as often as its strands move there (`shell_coverage`).

// SHADING_FULL: the paper's method. SHADING_PLAIN: plain shells after Lengyel 2001 (no curls, no
// wetness, no clumps). SHADING_FLOOR: geometry alpha in a constant colour, the fill/blend floor.
// The benchmark compares the three; everything else uses the full method.
override SHADING_MODE: u32 = SHADING_FULL;
// Front to back: instance 0 is the outermost layer, and fragments come out
// premultiplied for the under operator (`SHELL_FRONT_TO_BACK_PASS`).
override FRONT_TO_BACK: bool = false;

struct ShellVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
    // The strand tangent T at this height, world space (not normalized).
    @location(2) tangent: vec3<f32>,
    // One layer's height: the same at every vertex of an instance.
    @location(3) @interpolate(flat) height: f32,
    // The same strand one slab down (the next layer in), in clip space: how far, on screen, the
    // fur below this layer lies from it (parallax, bend and curl at once).
    @location(4) below: vec4<f32>,
    // The groom's length at the vertices (× L0), interpolated.
    @location(5) length: f32,
    // × the layer's alpha: the LOD's fade of the innermost layer, times the shells' fade where
    // they are seen edge-on and fins take over. One varying: each costs every fragment.
    @location(6) weight: f32,
    // The light's transmission at the vertices with `SHADOW_VERTEX` (else 1).
    @location(7) lit: f32,
    // The colour texture's UV (`MeshVertex::color_uv`).
    @location(8) color_uv: vec2<f32>,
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
    let lower = max(h - 1.0 / fur.lod_layers, 0.0);
    var offset = beta(h, frame);
    var offset_below = beta(lower, frame);
    var tangent = beta_derivative(h, frame);
    if SHADING_MODE == SHADING_FULL {
        let rho = vertex_wetness(v.wet_uv);
        offset = vertex_offset(h, frame, rho);
        offset_below = vertex_offset(lower, frame, rho);
        tangent = strand_derivative(h, frame, rho);
    }
    // The groom's length scales the whole strand, bend and curl alike.
    let world = (view.model * vec4<f32>(v.position + offset * g.length, 1.0)).xyz;
    let world_below = (view.model * vec4<f32>(v.position + offset_below * g.length, 1.0)).xyz;
    var out: ShellVarying;
    out.clip = view.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.uv = v.uv;
    out.color_uv = v.color_uv;
    out.tangent = (view.model * vec4<f32>(unit_tangent(tangent, frame.normal), 0.0)).xyz;
    out.height = h;
    out.below = view.view_proj * vec4<f32>(world_below, 1.0);
    out.length = g.length;
    out.weight = layer.fade;
    out.lit = 1.0;
    if fur.edge_fade > 0.0 {
        let normal = (view.model * vec4<f32>(v.normal, 0.0)).xyz;
        let facing = abs(dot(normalize(normal), normalize(view.eye_position - world)));
        out.weight *= 1.0 - fur.edge_fade * fin_weight(facing);
    }
    return out;
}

// What the groom texture says at a fragment: how the strands' heights scale there, the density
// and the clumpiness. A strand of local length ℓ_frag·s (s: its length in the tile) reaches the
// layer's height h·ℓ_vertex where h·ℓ_vertex/ℓ_frag ≤ s, so where the map has detail the vertices
// miss, the lookup moves to that height (or the fragment is above every strand).
struct Groomed {
    // × a sample's height before its strands are looked up.
    height_scale: f32,
    density: f32,
    clumpiness: f32,
    bald: bool,
}

fn groomed(in: ShellVarying) -> Groomed {
    // A pipeline constant, not a uniform: lavapipe (Mesa 22.3) compiles and keeps a new shader
    // variant at every frame for a branch on a uniform alone (1.2 MB a frame in the light's
    // opacity pass; `tests/long_run.rs`).
    if !GROOMED {
        return Groomed(1.0, 1.0, 1.0, false);
    }
    let g = textureSampleLevel(groom_texture, repeat_sampler, in.uv, 0.0);
    let l_frag = g.r;
    let rescaled = abs(in.length - l_frag) > GROOM_LENGTH_TOLERANCE * l_frag;
    return Groomed(select(1.0, in.length / l_frag, rescaled), g.g, g.b, l_frag < GROOM_BALD);
}

// R: the strands' coverage; G: their rank, against the density (whole strands go). Returns the
// coverage and the rank.
fn strand_alpha(uv_geo: vec2<f32>, layer: u32, density: f32, level: f32) -> vec2<f32> {
    let strand = textureSampleLevel(geometry_texture, repeat_sampler, uv_geo, layer, level).rg;
    return vec2<f32>(select(strand.r, 0.0, strand.g >= density), strand.g);
}

// What one fragment of a layer covers: its alpha (Algorithm 2, steps 1–4, at each of its
// samples), where its colour is looked up, the height it is shaded at, the mask's wetness there,
// and whether it is drawn at all. The main view and the light's opacity pass both read the fur
// through it.
struct Coverage {
    alpha: f32,
    uv_color: vec2<f32>,
    height: f32,
    wetness: f32,
    visible: bool,
    // The strands' rank where they cover, weighted like the colour lookup (0 to 1).
    rank: f32,
    // Where a clump gathers them, the strands' sideways run in UV per unit of h (`clump_lean`).
    lean: vec2<f32>,
}

// How far in UV the fur one slab down lies from this fragment's lookup: the same strand one layer
// in is `below` on screen, so the pixel there sees what this layer has one shift back. From the
// UV's screen derivatives `uv_x`, `uv_y` (any mesh's UV scale and stretch are in them).
fn slab_across(in: ShellVarying, uv_x: vec2<f32>, uv_y: vec2<f32>) -> vec2<f32> {
    // Behind the camera (a camera inside the fur): no way through the slab to follow.
    if !(in.below.w > 1e-6) {
        return vec2<f32>(0.0);
    }
    let ndc = in.below.xy / in.below.w;
    let pixel = vec2<f32>((ndc.x * 0.5 + 0.5) * view.viewport_width, (0.5 - ndc.y * 0.5) * view.viewport_height);
    let shift = pixel - in.clip.xy;
    return -(uv_x * shift.x + uv_y * shift.y);
}

// What a fragment's samples have gathered: the light they let through, the colour lookup and
// height weighted by what each covers, and the strongest strand alpha met (Algorithm 2, step 4).
struct Samples {
    transmit: f32,
    uv_color: vec2<f32>,
    height: f32,
    strongest: f32,
    rank: f32,
    // Where the samples cross the slab (before the clump moves their lookups), weighted alike.
    at: vec2<f32>,
}

// The ray through a layer's slab, `count` samples: sample j is j/count of the way down its depth
// (in h) and across (in UV), and one of `samples` through the fur's whole height. Eq. 5's f(h) at
// the slab's top and bottom: within one slab it is taken as linear (no logarithm per sample).
struct Slab {
    uv: vec2<f32>,
    height: f32,
    across: vec2<f32>,
    depth: f32,
    count: f32,
    samples: f32,
    profile: vec2<f32>,
}

// Where a fragment looks its strands up: the groom there, its clump, the mip level.
struct StrandLookup {
    groom: Groomed,
    site: ClumpSite,
    level: f32,
}

// Sample j of the slab: Algorithm 2 at that height and place, composited under the ones above.
fn add_sample(taken: ptr<function, Samples>, slab: Slab, look: StrandLookup, j: u32) {
    let t = f32(j) / slab.count;
    let hj = slab.height - slab.depth * t;
    let strands_at = hj * look.groom.height_scale;
    if hj <= 0.0 || strands_at > 1.0 {
        return;
    }
    let c_pixel = slab.uv + slab.across * t;
    let clump = clump_in(look.site, c_pixel, mix(slab.profile.x, slab.profile.y, t), look.groom.clumpiness);
    if !clump.keep {
        return;
    }
    // Step 3: d moves both lookups; in the geometry texture it is carried through the tiling.
    let lookup = c_pixel + clump.offset;
    let layer = texture_layer(strands_at);
    let strand = strand_alpha(lookup * fur.tiling, layer, look.groom.density, look.level);
    let a = strand.x;
    let covered = (*taken).transmit * sample_alpha(a, slab.samples / clump.packing);
    (*taken).strongest = max((*taken).strongest, a);
    (*taken).uv_color += covered * lookup;
    (*taken).rank += covered * strand.y;
    (*taken).at += covered * c_pixel;
    (*taken).height += covered * hj;
    (*taken).transmit -= covered;
}

fn shell_coverage(in: ShellVarying, most_samples: u32) -> Coverage {
    let h = in.height;
    // With mipmaps on, the tile's screen-space footprint (taken while control flow is still
    // uniform: call this first) picks the geometry texture's level so distant fur fades instead
    // of shimmering; off, level 0 keeps every strand crisp. The level follows the footprint's
    // shorter axis: shells seen edge-on at the silhouette would otherwise blur into bands
    // (anisotropic filtering does this properly, but costs 100× on a CPU rasterizer). One level
    // for all the fragment's samples: explicit gradients cost every sample their own.
    let uv_x = dpdx(in.uv);
    let uv_y = dpdy(in.uv);
    let minor = min(length(uv_x * fur.tiling), length(uv_y * fur.tiling));
    let tile = f32(textureDimensions(geometry_texture).x);
    let level = select(0.0, max(log2(minor * tile), 0.0), fur.mipmaps != 0u);
    let groom = groomed(in);
    if groom.bald {
        return Coverage(0.0, in.uv, h, 0.0, false, 0.0, vec2<f32>(0.0));
    }
    var site = ClumpSite(in.uv, 0.0, 0.0);
    if SHADING_MODE == SHADING_FULL {
        site = clump_site(in.uv);
    }
    // How many samples the slab needs: its lookups sweep this far (the ray's run, and the clump
    // offset's change over the slab's depth), `fur.sub_texels` of the tile apart at most, or
    // `fur.sub_pixels` on screen where a texel is smaller than a pixel.
    let depth = 1.0 / fur.lod_layers;
    var across = vec2<f32>(0.0);
    var profile = vec2<f32>(clump_profile(h));
    var count = 1u;
    if SAMPLED && most_samples > 1u {
        across = slab_across(in, uv_x, uv_y);
        var sweep = abs(across);
        if site.wetness > 0.0 {
            profile.y = clump_profile(max(h - depth, 1e-6));
            sweep += abs(clump_d(site, in.uv, profile.x, groom.clumpiness) - clump_d(site, in.uv, profile.y, groom.clumpiness));
        }
        count = slab_samples(length(sweep * fur.tiling) * tile, minor * tile, most_samples);
    }
    // The samples, outermost first, composited within the fragment; shaded once, where they
    // cover. The shell's own height first, outside the loop: most fragments need no other.
    var taken = Samples(1.0, vec2<f32>(0.0), 0.0, 0.0, 0.0, vec2<f32>(0.0));
    let slab = Slab(in.uv, h, across, depth, f32(count), fur.lod_layers * f32(count), profile);
    let strands = StrandLookup(groom, site, level);
    add_sample(&taken, slab, strands, 0u);
    for (var j = 1u; j < count; j++) {
        add_sample(&taken, slab, strands, j);
    }
    // Step 4 on the geometry texture's own alpha: a sample's share of the height thins it, but a
    // strand's soft edge is there however finely the height is sampled.
    let kept = 1.0 - taken.transmit;
    let alpha = kept * in.weight;
    if !(taken.strongest >= ALPHA_DISCARD) || alpha <= 0.0 {
        return Coverage(alpha, in.uv, h, site.wetness, false, 0.0, vec2<f32>(0.0));
    }
    let height = taken.height / kept;
    let lean = clump_lean(site, taken.at / kept, height, groom.clumpiness);
    return Coverage(alpha, taken.uv_color / kept, height, site.wetness, true, taken.rank / kept, lean);
}

// The fur's UV as the colour UV and the surface see it. Both maps are affine on a triangle, so the
// screen derivatives give each one's Jacobian in the fur's UV: J = D·F⁻¹ (exact per triangle, as
// derivatives never cross a triangle's edge, so no seam of either map draws a line). Zero where
// the fur's derivatives are degenerate (the fragment keeps its own colour and tangent). Every
// derivative is taken before any branch: WebGPU holds them to uniform control flow.
struct UvMaps {
    to_color: mat2x2<f32>,
    to_world: mat2x3<f32>,
}

fn uv_maps(in: ShellVarying) -> UvMaps {
    let f_x = dpdx(in.uv);
    let f_y = dpdy(in.uv);
    let c = mat2x2<f32>(dpdx(in.color_uv), dpdy(in.color_uv));
    let w = mat2x3<f32>(dpdx(in.world), dpdy(in.world));
    let det = f_x.x * f_y.y - f_y.x * f_x.y;
    let usable = abs(det) > 0.0 && abs(det) < 1e30;
    let inverse = mat2x2<f32>(vec2<f32>(f_y.y, -f_x.y), vec2<f32>(-f_y.x, f_x.x)) * (1.0 / select(1.0, det, usable));
    let keep = select(0.0, 1.0, usable);
    return UvMaps(c * inverse * keep, w * inverse * keep);
}

@fragment
fn fs_shell(in: ShellVarying) -> @location(0) vec4<f32> {
    // Derivatives first, while control flow is uniform.
    let maps = uv_maps(in);
    let cover = shell_coverage(in, fur.sub_samples);
    if !cover.visible {
        discard;
    }
    if SHADING_MODE == SHADING_FLOOR {
        return blended(vec3<f32>(0.5, 0.4, 0.3), cover.alpha);
    }
    let h = cover.height;
    let uv_color = in.color_uv + maps.to_color * (cover.uv_color - in.uv);
    var k_color = textureSampleLevel(color_texture, repeat_sampler, uv_color, 0.0).rgb;
    k_color *= strand_tone(cover.rank, cover.wetness);
    if fur.tip_blend > 0.0 {
        let tip = textureSampleLevel(tip_texture, repeat_sampler, cover.uv_color, 0.0).rgb;
        k_color = mix(k_color, tip, fur.tip_blend * h);
    }
    let wet = wet_look(k_color, max(fur.wetness, cover.wetness));
    let e = normalize(in.world - view.eye_position);
    var lit = in.lit;
    if !SHADOW_VERTEX {
        lit = light_transmission(in.world);
    }
    // In a clump the strand runs toward the clump's tip as well as along the vertex's tangent.
    let t = normalize(normalize(in.tangent) * (fur.fur_length * in.length) + maps.to_world * cover.lean);
    return blended(kajiya_kay(t, wet.albedo, e, h, wet.shine) * lit, cover.alpha);
}

// A fragment as the pass blends it: straight alpha over, or premultiplied under.
fn blended(color: vec3<f32>, alpha: f32) -> vec4<f32> {
    if FRONT_TO_BACK {
        return vec4<f32>(color * alpha, alpha);
    }
    return vec4<f32>(color, alpha);
}
