// Shared by every pass: the uniforms, the bindings, the layer offset v_offset(h) = β(h) + φ(h),
// the clump offset (Eq. 5, Algorithm 2) and Kajiya-Kay shading. Constants in UPPER_CASE come from
// the Rust preamble (`pelage_core::shader_interface::wgsl_constants`), the single source for
// values both sides use.

struct ViewUniforms {
    view_proj: mat4x4<f32>,
    // Model → world, rigid: it moves normals and tangents too.
    model: mat4x4<f32>,
    eye_position: vec3<f32>,
    // The target's size in pixels (clip space → pixels).
    viewport_width: f32,
    // Unit vector towards the light.
    light_direction: vec3<f32>,
    viewport_height: f32,
}

struct FurUniforms {
    tiling: vec2<f32>,
    fur_length: f32,
    layer_count: u32,
    curl_radius: f32,
    curl_frequency: f32,
    wetness: f32,
    control_point: u32,
    specular_strength: f32,
    specular_exponent: f32,
    k_shadow: f32,
    skin_brightness: f32,
    clump_shape: f32,
    clump_strength: f32,
    wet_look: u32,
    clump_test: u32,
    mipmaps: u32,
    clump_contraction: u32,
    clump_metric: vec2<f32>,
    tip_blend: f32,
    lod_layers: f32,
    edge_fade: f32,
    fin_band: f32,
    fin_segments: u32,
    // The geometry texture's layers: the fur's height resolution, apart from the shells drawn.
    texture_layers: u32,
    // The most samples a shell takes through its slab of the fur (1: the shell's height alone).
    sub_samples: u32,
    // How far (texels of the fur tile) a strand's lookup may move between two samples.
    sub_texels: f32,
    // How far on screen (pixels) a strand's lookup may move between two samples, where a
    // texel of the tile is smaller than a pixel.
    sub_pixels: f32,
    // 1 = a contracting clump packs its strands (`wetness.clump_packing`).
    clump_packing: u32,
    // To a multiple of 16 bytes, which WebGL2 requires of a uniform binding.
    _pad0: u32,
    _pad1: u32,
}

struct MeshVertex {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) bitangent: vec3<f32>,
    @location(4) uv: vec2<f32>,
    @location(5) wet_uv: vec2<f32>,
    // The colour texture's UV: the file's own where the fur grows on Pelage's unwrap.
    @location(10) color_uv: vec2<f32>,
}

// Per-vertex strand state from the dynamics: p − p0, the tip's displacement from rest.
struct StrandVertex {
    @location(6) tip_delta: vec3<f32>,
}

// Per-vertex groom (not in the paper): × the fur length, the comb (tangent-space x, y), × the curl.
struct GroomVertex {
    @location(7) length: f32,
    @location(8) lean: vec2<f32>,
    @location(9) curl: f32,
}

@group(0) @binding(BINDING_VIEW) var<uniform> view: ViewUniforms;
@group(0) @binding(BINDING_FUR) var<uniform> fur: FurUniforms;
@group(0) @binding(BINDING_COLOR_TEXTURE) var color_texture: texture_2d<f32>;
@group(0) @binding(BINDING_GEOMETRY_TEXTURE) var geometry_texture: texture_2d_array<f32>;
@group(0) @binding(BINDING_SAMPLER) var repeat_sampler: sampler;
// RGBA = clump centre (u, v), clump radius, wetness ρ. Read texel-exact: clump data must not blend.
@group(0) @binding(BINDING_WETNESS_MASK) var wetness_mask: texture_2d<f32>;
// RGB = the length, density and clumpiness maps (linear); read only by the `GROOMED` pipelines.
@group(0) @binding(BINDING_GROOM_TEXTURE) var groom_texture: texture_2d<f32>;
// The tip colour (sRGB), blended in by fur.tip_blend·h.
@group(0) @binding(BINDING_TIP_TEXTURE) var tip_texture: texture_2d<f32>;

// Built with the samples each shell's fragment takes through its slab (a pipeline of its own:
// `Features::sampled`); without, each shell samples its own height alone, as the paper draws it
// (and the light's passes do), at no cost of the slab's.
override SAMPLED: bool = true;

// Built to read the groom's length, density and clumpiness maps (`Features::groomed`, where the
// groom has them); without, the fur's full length and density everywhere, no tap.
override GROOMED: bool = false;

// Layer `instance` of the drawn ones (`pelage_core::drawing::lod::layer`): its height and the innermost's
// fade. With n = N it is the paper's layer instance + 1 of N, exactly.
struct ShellLayer {
    height: f32,
    fade: f32,
}

// How many shells the main view draws: ⌈n⌉.
fn drawn_layers() -> u32 {
    return u32(ceil(fur.lod_layers));
}

fn shell_layer(instance: u32, drawn: f32) -> ShellLayer {
    let k = ceil(drawn);
    let h = 1.0 - (k - 1.0 - f32(instance)) / drawn;
    let fade = select(1.0, drawn - (k - 1.0), instance == 0u);
    return ShellLayer(h, fade);
}

// The geometry texture's layer holding the strands at height h: the first at or above it
// (texture layer m is the height (m + 1)/T, `pelage_core::fur::shells::layer_height`).
fn texture_layer(h: f32) -> u32 {
    let t = f32(fur.texture_layers);
    return u32(clamp(ceil(h * t - 1e-3) - 1.0, 0.0, t - 1.0));
}

// How many samples a slab takes (`pelage_core::drawing::lod::slab_samples`): its lookups sweep `texels` of
// the tile, a pixel spans `texels_per_pixel`; one sample each `fur.sub_texels`, or each
// `fur.sub_pixels` on screen where that is fewer, 1 to `most`.
fn slab_samples(texels: f32, texels_per_pixel: f32, most: u32) -> u32 {
    let pixels = texels / max(texels_per_pixel, 1e-6);
    let wanted = min(texels / fur.sub_texels, pixels / fur.sub_pixels);
    return u32(clamp(ceil(wanted), 1.0, f32(most)));
}

// α' = 1 − (1 − α)^(V/s): one of s samples through the fur's height stands for 1/s of it, and the
// volume is defined by V = VOLUME_LAYERS layers of the texture's own opacity (so any sample count
// stacks to the coverage the paper's 16 layers give; α itself at s = V).
fn sample_alpha(alpha: f32, samples: f32) -> f32 {
    let exponent = f32(VOLUME_LAYERS) / samples;
    if exponent == 1.0 || alpha >= 1.0 {
        return alpha;
    }
    return 1.0 - pow(1.0 - alpha, exponent);
}

// How fully a fin shows (and a shell fades) where the surface is at |n·v| = `facing` to the view:
// 1 edge-on, 0 from `fur.fin_band` on (`fins::FinConfig::band`).
fn fin_weight(facing: f32) -> f32 {
    return clamp(1.0 - facing / fur.fin_band, 0.0, 1.0);
}

fn mask_at(uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(wetness_mask));
    let texel = clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1);
    return textureLoad(wetness_mask, texel, 0);
}

// ρ at a vertex: the mask's wetness, or the global wetness where that is higher.
fn vertex_wetness(uv: vec2<f32>) -> f32 {
    return clamp(max(fur.wetness, mask_at(uv).a), 0.0, 1.0);
}

// `normal` is the strand's rest axis (the surface normal unless a groom combs it); `curl` scales
// Kα and ω (the groom's curl map, 1 without).
struct StrandFrame {
    normal: vec3<f32>,
    tangent: vec3<f32>,
    bitangent: vec3<f32>,
    tip_delta: vec3<f32>,
    curl: f32,
}

// The frame a groomed vertex's strand grows in: the rest axis x·T + y·B + √(1 − x² − y²)·N for the
// comb (x, y), the curl's plane turned with it (exactly the mesh frame without a comb).
fn strand_frame(v: MeshVertex, s: StrandVertex, g: GroomVertex) -> StrandFrame {
    if all(g.lean == vec2<f32>(0.0)) {
        return StrandFrame(v.normal, v.tangent, v.bitangent, s.tip_delta, g.curl);
    }
    let rest = g.lean.x * v.tangent + g.lean.y * v.bitangent + sqrt(max(1.0 - dot(g.lean, g.lean), 0.0)) * v.normal;
    let u = normalize(v.tangent - rest * dot(v.tangent, rest));
    let w = normalize(v.bitangent - rest * dot(v.bitangent, rest) - u * dot(v.bitangent, u));
    return StrandFrame(rest, u, w, s.tip_delta, g.curl);
}

// β(h) = h·L0·n + h²(p − p0) (midpoint control), (2h − h²)·L0·n + h²(p − p0) (literal), or
// h·L0·n + h·(p − p0) (straight: Lengyel's linear displacement, Figure 6 b).
fn beta(h: f32, f: StrandFrame) -> vec3<f32> {
    var along = h;
    var bend = h * h;
    if fur.control_point == CONTROL_POINT_LITERAL {
        along = 2.0 * h - h * h;
    } else if fur.control_point == CONTROL_POINT_STRAIGHT {
        bend = h;
    }
    return f.normal * (along * fur.fur_length) + f.tip_delta * bend;
}

fn beta_derivative(h: f32, f: StrandFrame) -> vec3<f32> {
    var along = 1.0;
    var bend = 2.0 * h;
    if fur.control_point == CONTROL_POINT_LITERAL {
        along = 2.0 - 2.0 * h;
    } else if fur.control_point == CONTROL_POINT_STRAIGHT {
        bend = 1.0;
    }
    return f.normal * (along * fur.fur_length) + f.tip_delta * bend;
}

// φ(h) = α(h)(cos(ωh)u + sin(ωh)v), α(h) = (1 − ρ)Kα·h; Kα in mesh units (R·Kα by default).
fn curl_offset(h: f32, f: StrandFrame, rho: f32) -> vec3<f32> {
    let alpha = (1.0 - rho) * (fur.curl_radius * f.curl) * h;
    let angle = (fur.curl_frequency * f.curl) * h;
    return (f.tangent * cos(angle) + f.bitangent * sin(angle)) * alpha;
}

fn curl_derivative(h: f32, f: StrandFrame, rho: f32) -> vec3<f32> {
    let k = (1.0 - rho) * (fur.curl_radius * f.curl);
    let w = (fur.curl_frequency * f.curl) * h;
    return (f.tangent * (cos(w) - w * sin(w)) + f.bitangent * (sin(w) + w * cos(w))) * k;
}

fn vertex_offset(h: f32, f: StrandFrame, rho: f32) -> vec3<f32> {
    return beta(h, f) + curl_offset(h, f, rho);
}

// The derivative of the whole offset along h: where the strand runs, mesh units per unit of h.
fn strand_derivative(h: f32, f: StrandFrame, rho: f32) -> vec3<f32> {
    return beta_derivative(h, f) + curl_derivative(h, f, rho);
}

// T: `strand_derivative` normalized (`normal` where it vanishes).
fn unit_tangent(d: vec3<f32>, normal: vec3<f32>) -> vec3<f32> {
    if dot(d, d) < 1e-20 {
        return normal;
    }
    return normalize(d);
}

fn strand_tangent(h: f32, f: StrandFrame, rho: f32) -> vec3<f32> {
    return unit_tangent(strand_derivative(h, f, rho), f.normal);
}

// Eq. 5 with docs/METHOD.md's reading: f(h) = (1 − w)·h + w·(1 + ln h / ln N), rising from 0 at h = 1/N to
// 1, with N the volume's VOLUME_LAYERS (not the shells drawn: more samples draw the same clumps)
// and f = 0 below 1/N.
fn clump_profile(h: f32) -> f32 {
    let bent = max(1.0 + log(h) / log(f32(VOLUME_LAYERS)), 0.0);
    return (1.0 - fur.clump_shape) * h + fur.clump_shape * bent;
}

struct Clump {
    offset: vec2<f32>,
    keep: bool,
    // ρ_mask at this fragment.
    wetness: f32,
    // How much denser the strands pack here than dry: the lookup spreads the pattern by 1 + F,
    // so strands that keep their width cover (1 + F)² as much of the bundle's cross-section.
    packing: f32,
}

// d = factor·(c_pixel − c_mask) for a = strength·f(h)·ρ: Eq. 5 as printed, or the exact inverse
// of a linear contraction (soaked bundles converge to points).
fn contraction_factor(a: f32) -> f32 {
    if fur.clump_contraction == CLUMP_CONTRACTION_LINEAR {
        let c = min(a, MAX_CONTRACTION);
        return c / (1.0 - c);
    }
    return a;
}

// A UV vector's squared length on the surface, in the mask's radius units (round clumps on
// stretched UVs).
fn clump_distance_squared(v: vec2<f32>) -> f32 {
    let m = v * fur.clump_metric;
    return dot(m, m);
}

// The mask at a fragment (Algorithm 2's c_mask, r_mask, ρ_mask), read once and shared by the
// samples a fragment takes through its slab.
struct ClumpSite {
    centre: vec2<f32>,
    radius: f32,
    wetness: f32,
}

fn clump_site(c_pixel: vec2<f32>) -> ClumpSite {
    let mask = mask_at(c_pixel);
    return ClumpSite(mask.rg, mask.b, mask.a);
}

// Eq. 5's d for the lookup at c_pixel in the clump `site`, where the profile f(h) is `profile`.
fn clump_d(site: ClumpSite, c_pixel: vec2<f32>, profile: f32, clumpiness: f32) -> vec2<f32> {
    let a = (fur.clump_strength * clumpiness) * profile * site.wetness;
    return contraction_factor(a) * (c_pixel - site.centre);
}

// Algorithm 2, steps 1–3: the texture-coordinate offset d toward the clump centre and whether the
// fragment survives. Dry fur (ρ = 0) keeps its own coordinates. Step 1 tests the displaced lookup
// (docs/METHOD.md): it must stay within r_mask of c_mask, on a texel of the same clump.
// `clumpiness` scales the strength (the groom's map, 1 without); `profile` is f(h) at the height.
fn clump_in(site: ClumpSite, c_pixel: vec2<f32>, profile: f32, clumpiness: f32) -> Clump {
    if site.wetness == 0.0 {
        return Clump(vec2<f32>(0.0), true, 0.0, 1.0);
    }
    let a = (fur.clump_strength * clumpiness) * profile * site.wetness;
    let factor = contraction_factor(a);
    let d = factor * (c_pixel - site.centre);
    let landing = mask_at(c_pixel + d);
    var tested = c_pixel - site.centre;
    if fur.clump_test == CLUMP_TEST_DISPLACED {
        tested += d;
    }
    // Squared: no square roots per sample.
    let other = landing.rg - site.centre;
    var outside = clump_distance_squared(tested) > site.radius * site.radius;
    if fur.clump_test == CLUMP_TEST_DISPLACED {
        outside = outside || dot(other, other) > CLUMP_IDENTITY * CLUMP_IDENTITY;
    }
    // Step 2: the displaced lookup left the wet area.
    let spread = select(1.0, 1.0 + factor, fur.clump_packing != 0u);
    return Clump(d, !outside && landing.a != 0.0, site.wetness, spread * spread);
}

fn clump_offset(c_pixel: vec2<f32>, h: f32, clumpiness: f32) -> Clump {
    return clump_in(clump_site(c_pixel), c_pixel, clump_profile(h), clumpiness);
}

// Kajiya-Kay with the shadow factor γ (docs/METHOD.md, "Rendering", the paper's Eq. 6). L is the unit vector
// from the fragment towards the light, E the viewing direction from the camera towards the
// fragment **[choice]**: so the '+' form peaks on the reflection cone θ_E = π − θ_L, where a
// strand's highlight is (with E towards the camera it peaked on the light's own cone).
fn kajiya_kay(t: vec3<f32>, k_color: vec3<f32>, e: vec3<f32>, h: f32, shine: f32) -> vec3<f32> {
    let l = view.light_direction;
    let sin_tl = length(cross(t, l));
    let sin_te = length(cross(t, e));
    let diffuse = k_color * sin_tl;
    let cosine = max(dot(t, l) * dot(t, e) + sin_tl * sin_te, 0.0);
    let specular = fur.specular_strength * shine * pow(cosine, fur.specular_exponent);
    let gamma = (fur.k_shadow - 1.0 + h) / fur.k_shadow;
    return gamma * (diffuse + vec3<f32>(specular));
}

// The wet look (not in the paper; on by default): wet fur darker and glossier. The albedo a of a
// rough surface under water becomes a(1 − r)/(1 − r·a) (Lekner and Dorf 1988: light the water's
// surface reflects back in, r ≈ WET_REFLECTANCE, meets the surface again), here with r·ρ for
// wetness ρ; the specular scale grows with ρ (a water film).
struct WetLook {
    albedo: vec3<f32>,
    shine: f32,
}

fn wet_look(k: vec3<f32>, rho: f32) -> WetLook {
    if fur.wet_look == 0u {
        return WetLook(k, 1.0);
    }
    let r = WET_REFLECTANCE * rho;
    return WetLook(k * (1.0 - r) / (vec3<f32>(1.0) - r * k), 1.0 + WET_SHINE * rho);
}

// Strand to strand, a coat's tone varies; dry fur shows its strands by the gaps between them,
// which a packed wet clump closes, so there each strand's tone (from its rank) carries it:
// × 1 ± WET_STRAND_TONE·ρ.
fn strand_tone(rank: f32, rho: f32) -> f32 {
    return 1.0 + WET_STRAND_TONE * rho * (2.0 * rank - 1.0);
}

// Where a clump gathers the strands (Eq. 5), the sideways run in UV per unit of h of the strand
// that passes `c_pixel` at height h: the strand rooted at ℓ lies at c + (ℓ − c)/(1 + F(h)), F the
// contraction factor, so from its root to its tip it runs −(ℓ − c)·F(1)/(1 + F(1)), and
// ℓ − c = (c_pixel − c)(1 + F(h)). The chord, not the local slope: one direction a strand, so every
// sampling of the height shades it alike.
fn clump_lean(site: ClumpSite, c_pixel: vec2<f32>, h: f32, clumpiness: f32) -> vec2<f32> {
    if site.wetness == 0.0 {
        return vec2<f32>(0.0);
    }
    let k = fur.clump_strength * clumpiness * site.wetness;
    let here = contraction_factor(k * clump_profile(h));
    let tip = contraction_factor(k * clump_profile(1.0));
    return -(c_pixel - site.centre) * (1.0 + here) * (tip / (1.0 + tip));
}
