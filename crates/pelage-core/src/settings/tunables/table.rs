//! The table: every tunable of `Config`, in the order `--print-config` and `--help` show them.
//! Paper symbols: N layers, L0 fur length, Kα and ω the curl (Eq. 3), ρ wetness, w the clump
//! shape (Eq. 5), d the clump offset, K_s and p the specular term, K_shadow the self-shadow, k, c,
//! m and h the strand dynamics, g gravity.

use super::slot::Slot;
use super::tunable::{Rule, Tunable as T, Unit};
use crate::fur::shells::MAX_LAYERS;

const NAMES_CONTROL_POINT: &[&str] = &["midpoint", "literal", "straight"];
const NAMES_CURL_UNITS: &[&str] = &["bounding-radius", "fur-length"];
const NAMES_FUR_UVS: &[&str] = &["auto", "file", "unwrap"];
const NAMES_CONTRACTION: &[&str] = &["linear", "paper"];
const NAMES_CLUMP_TEST: &[&str] = &["displaced", "undisplaced"];

pub static PAPER_AND_TOOLS: &[T] = &[
    T::new("mesh", |c| Slot::File(&mut c.mesh))
        .doc("Mesh to render when the command line names none, relative to the preset; absent: the torus")
        .example("\"model.obj\""),
    // Fur.
    T::new("fur.layers", |c| Slot::Count(&mut c.fur.layers))
        .symbol("N")
        .range_viewed(1.0, MAX_LAYERS as f64, 1.0, 128.0)
        .doc("Shells (Lengyel 2001; the paper uses 16 to 64): the most drawn, each sampling its slab of the fur as its strands need")
        .flag("layers"),
    T::new("fur.length", |c| Slot::MaybeFloat(&mut c.fur.length))
        .symbol("L0")
        .unit(Unit::BoundingRadius)
        .range_viewed(0.0, 2.0, 0.005, 0.5)
        .doc("Fur length, as a fraction of the mesh's bounding radius (half its bounding box's diagonal); absent: 0.12, shorter where the mesh is thin (fur.thickness_share)")
        .flag("length")
        .example("0.12"),
    T::new("fur.thickness_share", |c| Slot::Float(&mut c.fur.thickness_share))
        .range_viewed(0.0, 10.0, 0.0, 2.0)
        .doc("Without a fur.length: the fur at most this share of the mesh's thickness where it is thin (its 10th percentile, measured inward), so limbs stay limbs; 0: 0.12 everywhere")
        .flag("thickness-share"),
    T::new("fur.tiling", |c| Slot::Float(&mut c.fur.tiling))
        .range_viewed(0.01, 1000.0, 0.5, 40.0)
        .doc("Repeats of the fur tile over the UV square")
        .flag("tiling"),
    T::new("fur.isotropic_tiling", |c| Slot::Switch(&mut c.fur.isotropic_tiling))
        .doc("Stretch the tile along U or V so strands stay round where the UV map is anisotropic"),
    T::new("fur.mipmaps", |c| Slot::Switch(&mut c.fur.mipmaps))
        .doc("Mipmap the fur texture: no shimmer in motion, softer silhouettes")
        .switch("mipmaps", true),
    T::new("fur.curl_radius", |c| Slot::Float(&mut c.fur.curl_radius))
        .symbol("Kα")
        .unit(Unit::BoundingRadius)
        .range_viewed(0.0, 1.0, 0.0, 0.15)
        .doc("Curl radius of Eq. 3 (Figure 7: 0.05 wavy, 0.039 large curls, 0.009 small curls)")
        .flag("curl-radius"),
    T::new("fur.curl_units", |c| Slot::Choice(&mut c.fur.curl_units))
        .rule(Rule::Named(NAMES_CURL_UNITS))
        .doc("What the curl radius is measured in: R (docs/METHOD.md) or fur lengths (the first reading)")
        .flag("curl-units"),
    T::new("fur.curl_frequency", |c| Slot::Float(&mut c.fur.curl_frequency))
        .symbol("ω")
        .unit(Unit::Radians)
        .range_viewed(0.0, 100.0, 0.0, 20.0)
        .doc("Curl frequency of Eq. 3, over the strand (Figure 7: 1.0 wavy, 7.2 small curls)")
        .flag("curl-frequency"),
    T::new("fur.control_point", |c| Slot::Choice(&mut c.fur.control_point))
        .rule(Rule::Named(NAMES_CONTROL_POINT))
        .doc("Strand Bézier middle point: midpoint (even layers), literal (the paper's p0) or straight (Figure 6 b)")
        .flag("control-point"),
    T::new("fur.color_texture", |c| Slot::File(&mut c.fur.color_texture))
        .doc("Fur colour texture, PNG or JPEG; absent: the mesh material's, else a procedural two-tone coat")
        .flag("color-texture")
        .example("\"coat.png\""),
    T::new("fur.texture.size", |c| Slot::Count(&mut c.fur.texture.size))
        .unit(Unit::Texels)
        .range_viewed(8.0, 2048.0, 32.0, 1024.0)
        .doc("Edge of the fur tile (the paper: 256)"),
    T::new("fur.texture.density", |c| Slot::Count(&mut c.fur.texture.density))
        .range_viewed(0.0, 1e6, 100.0, 20_000.0)
        .doc("Strands scattered per fur tile")
        .flag("density"),
    T::new("fur.texture.min_spacing", |c| Slot::Float(&mut c.fur.texture.min_spacing))
        .unit(Unit::Texels)
        .range_viewed(0.0, 64.0, 0.0, 8.0)
        .doc("Smallest distance between two strand roots"),
    T::new("fur.texture.length_min", |c| Slot::Float(&mut c.fur.texture.length_min))
        .symbol("l_min")
        .unit(Unit::FurLength)
        .range(0.0, 1.0)
        .doc("Shortest strand; lengths are uniform from it to 1")
        .flag("length-min"),
    T::new("fur.texture.root_radius", |c| Slot::Float(&mut c.fur.texture.root_radius))
        .unit(Unit::Texels)
        .range_viewed(0.1, 64.0, 0.3, 6.0)
        .doc("Strand radius at the root, in texels of the tile")
        .flag("root-radius"),
    T::new("fur.texture.taper", |c| Slot::Float(&mut c.fur.texture.taper))
        .range(0.0, 1.0)
        .doc("Tip thinning: 0 cylinders, 1 pointed")
        .flag("taper"),
    T::new("fur.texture.seed", |c| Slot::Seed(&mut c.fur.texture.seed))
        .doc("Seed of the fur texture and the procedural colours")
        .flag("seed"),
    // Shading.
    T::new("shading.light_direction", |c| Slot::Vector(&mut c.shading.light_direction))
        .rule(Rule::Direction { max: 1e5 })
        .doc("Direction towards the light, world space, X,Y,Z")
        .flag("light"),
    T::new("shading.specular_strength", |c| Slot::Float(&mut c.shading.specular_strength))
        .symbol("K_s")
        .range_viewed(0.0, 10.0, 0.0, 2.0)
        .doc("Kajiya-Kay specular strength")
        .flag("specular"),
    T::new("shading.specular_exponent", |c| Slot::Float(&mut c.shading.specular_exponent))
        .symbol("p")
        .range_viewed(1.0, 1000.0, 1.0, 200.0)
        .doc("Kajiya-Kay specular (Phong) exponent")
        .flag("shininess"),
    T::new("shading.k_shadow", |c| Slot::Float(&mut c.shading.k_shadow))
        .symbol("K_shadow")
        .range_viewed(1.0, 100.0, 1.0, 8.0)
        .doc("The paper's shadow factor: inner layers darkened by γ = (K_shadow − 1 + h)/K_shadow (not the light's self-shadowing, [shadows])")
        .flag("k-shadow")
        .renamed_from("shading.shadow", "shadow"),
    T::new("shading.skin_brightness", |c| Slot::Float(&mut c.shading.skin_brightness))
        .range(0.0, 1.0)
        .doc("Brightness of the skin: the colour texture times this"),
    T::new("shading.background", |c| Slot::Vector(&mut c.shading.background))
        .unit(Unit::Srgb)
        .range(0.0, 1.0)
        .doc("Background colour"),
    // Camera.
    T::new("camera.yaw", |c| Slot::MaybeFloat(&mut c.camera.yaw))
        .unit(Unit::Degrees)
        .range_viewed(-3600.0, 3600.0, 0.0, 360.0)
        .doc("Camera rotation about the vertical axis (0 looks along −z); absent: 20° round from the mesh's widest side")
        .flag("yaw")
        .example("140"),
    T::new("camera.pitch", |c| Slot::Float(&mut c.camera.pitch))
        .unit(Unit::Degrees)
        .range_viewed(-89.9, 89.9, -89.0, 89.0)
        .doc("Camera elevation above the horizon")
        .flag("pitch"),
    T::new("camera.fov", |c| Slot::Float(&mut c.camera.fov))
        .unit(Unit::Degrees)
        .range_viewed(1.0, 170.0, 5.0, 120.0)
        .doc("Vertical field of view")
        .flag("fov"),
    T::new("camera.distance", |c| Slot::MaybeFloat(&mut c.camera.distance))
        .unit(Unit::MeshUnits)
        .range_viewed(1e-4, 1e6, 0.1, 50.0)
        .doc("Camera distance from the mesh centre; absent: frame the furry mesh")
        .flag("distance")
        .example("4.0"),
    // Output.
    T::new("output.width", |c| Slot::Count(&mut c.output.width))
        .unit(Unit::Pixels)
        .range(1.0, super::tunable::MAX_PICTURE_EDGE as f64)
        .doc("Image width")
        .flag("width"),
    T::new("output.height", |c| Slot::Count(&mut c.output.height))
        .unit(Unit::Pixels)
        .range(1.0, super::tunable::MAX_PICTURE_EDGE as f64)
        .doc("Image height")
        .flag("height"),
    T::new("output.msaa", |c| Slot::Count(&mut c.output.msaa))
        .rule(Rule::OneOf(&[1, 4]))
        .doc("Samples per pixel: 4 smooths the skin's silhouette where fur is sparse, for about twice the frame on a CPU rasterizer; 4 falls back to 1 where the adapter cannot")
        .flag("msaa"),
    T::new("output.shell_order", |c| Slot::Choice(&mut c.output.shell_order))
        .rule(Rule::Named(&["auto", "back-to-front", "front-to-back"]))
        .doc("The shells' order: back-to-front (innermost first, blended over: the reference), front-to-back (outermost first, under, skipping the layers under opaque fur; one sample per pixel) or auto: front-to-back where the fur's opacity profile predicts a fifth of the fragments skipped, with one sample")
        .flag("shell-order"),
    T::new("output.opaque_alpha", |c| Slot::Float(&mut c.output.opaque_alpha))
        .range(0.1, 1.0)
        .doc("Front to back: the coverage at which a pixel counts as opaque and the layers under it are skipped (1 skips none)")
        .flag("opaque-alpha"),
    T::new("output.layers_per_batch", |c| Slot::Count(&mut c.output.layers_per_batch))
        .range_viewed(1.0, crate::fur::shells::MAX_LAYERS as f64, 1.0, 32.0)
        .doc("Front to back: the opaque pixels may be marked after every this many layers (a full-screen pass each), where the fur's opacity profile says a mark pays")
        .flag("layers-per-batch"),
    T::new("output.float_blending", |c| Slot::Switch(&mut c.output.float_blending))
        .doc("Blend the fur in 16-bit floats, encoded to 8-bit sRGB once at the end: exact where many thin layers each add a little (references, hundreds of shells)")
        .switch("float-blending", true),
    T::new("output.show_strands", |c| Slot::Switch(&mut c.output.show_strands))
        .doc("Draw the virtual mass-spring strands, root to tip, as white lines (Figure 4)")
        .switch("show-strands", true),
    // The embedded torus.
    T::new("torus.major_radius", |c| Slot::Float(&mut c.torus.major_radius))
        .unit(Unit::MeshUnits)
        .range_viewed(0.01, 100.0, 0.1, 5.0)
        .doc("Default mesh: radius of the ring (more than the tube's)"),
    T::new("torus.minor_radius", |c| Slot::Float(&mut c.torus.minor_radius))
        .unit(Unit::MeshUnits)
        .range_viewed(0.001, 100.0, 0.05, 2.0)
        .doc("Default mesh: radius of the tube"),
    T::new("torus.major_segments", |c| Slot::Count(&mut c.torus.major_segments))
        .range_viewed(3.0, 20_000.0, 3.0, 400.0)
        .doc("Default mesh: segments around the ring (at most 4,000,000 quads in all)"),
    T::new("torus.minor_segments", |c| Slot::Count(&mut c.torus.minor_segments))
        .range_viewed(3.0, 20_000.0, 3.0, 300.0)
        .doc("Default mesh: segments around the tube"),
    // Strand dynamics.
    T::new("dynamics.enabled", |c| Slot::Switch(&mut c.dynamics.enabled))
        .doc("Simulate the strands; off: fur at rest (β = h·L0·n), no gravity, wind or inertia")
        .switch("no-dynamics", false),
    T::new("dynamics.stiffness", |c| Slot::Float(&mut c.dynamics.stiffness))
        .symbol("k")
        .unit(Unit::MassPerSecond2)
        .range_viewed(0.0, 1e6, 0.0, 400.0)
        .doc("Strand spring constant: higher is stiffer fur")
        .flag("stiffness"),
    T::new("dynamics.mass", |c| Slot::Float(&mut c.dynamics.mass))
        .symbol("m")
        .unit(Unit::Mass)
        .range_viewed(1e-4, 1e4, 0.05, 10.0)
        .doc("Strand mass (scales how wind and the springs act, not gravity)"),
    T::new("dynamics.damping", |c| Slot::Float(&mut c.dynamics.damping))
        .symbol("c")
        .unit(Unit::MassPerSecond)
        .range_viewed(0.0, 1e5, 0.0, 60.0)
        .doc("Strand damping: higher settles faster")
        .flag("damping"),
    T::new("dynamics.substep", |c| Slot::Float(&mut c.dynamics.substep))
        .symbol("h")
        .unit(Unit::Seconds)
        .range_viewed(1e-4, 0.1, 0.001, 0.05)
        .doc("Largest fixed simulation step; longer frames are split into equal substeps"),
    T::new("dynamics.gravity", |c| Slot::Vector(&mut c.dynamics.gravity))
        .symbol("g")
        .unit(Unit::BoundingRadiusPerSecond2)
        .range(-1e5, 1e5)
        .doc("Gravity, world space, X,Y,Z, in the unit of the object's own motion (the default: 9.81 L0/s² at L0 = 0.12 R)")
        .flag("gravity"),
    T::new("dynamics.settle", |c| Slot::Float(&mut c.dynamics.settle))
        .unit(Unit::Seconds)
        .range_viewed(0.0, 60.0, 0.0, 10.0)
        .doc("Time the fur settles before a still frame or the first animation frame"),
    T::new("dynamics.wind.direction", |c| Slot::Vector(&mut c.dynamics.wind.direction))
        .range(-1e5, 1e5)
        .doc("Wind direction, world space (normalized on use; --wind sets it with the strength)"),
    T::new("dynamics.wind.strength", |c| Slot::Float(&mut c.dynamics.wind.strength))
        .unit(Unit::Force)
        .range_viewed(-1e5, 1e5, 0.0, 200.0)
        .doc("Steady wind force on each strand"),
    T::new("dynamics.wind.gusts", |c| Slot::Float(&mut c.dynamics.wind.gusts))
        .range_viewed(0.0, 10.0, 0.0, 2.0)
        .doc("Gust amplitude relative to the wind: 0 steady, 1 gusts as strong as the wind")
        .flag("gusts"),
    T::new("dynamics.wind.gust_frequency", |c| Slot::Float(&mut c.dynamics.wind.gust_frequency))
        .unit(Unit::Hertz)
        .range_viewed(0.0, 100.0, 0.0, 5.0)
        .doc("How fast gusts change"),
    T::new("dynamics.wind.gust_scale", |c| Slot::Float(&mut c.dynamics.wind.gust_scale))
        .unit(Unit::BoundingRadius)
        .range_viewed(1e-3, 1e3, 0.01, 10.0)
        .doc("Size of a gust over the surface"),
    T::new("dynamics.wind.seed", |c| Slot::Seed(&mut c.dynamics.wind.seed)).doc("Seed of the gusts"),
    // Wetness and clumps.
    T::new("wetness.global", |c| Slot::Float(&mut c.wetness.global))
        .symbol("ρ")
        .range(0.0, 1.0)
        .doc("Wetness everywhere, 0 dry to 1 soaked: wet fur loses its curl, α = (1 − ρ)Kα·h")
        .flag("wetness"),
    T::new("wetness.mask_size", |c| Slot::Count(&mut c.wetness.mask_size))
        .unit(Unit::Texels)
        .range(16.0, 4096.0)
        .doc("Edge of the wetness mask, at least (the paper: 256): raised to a power of two, up to 2048, where short fur's clumps would span fewer than 3 texels"),
    T::new("wetness.evaporation", |c| Slot::Float(&mut c.wetness.evaporation))
        .unit(Unit::PerSecond)
        .range_viewed(0.0, 100.0, 0.0, 2.0)
        .doc("Drying: ρ lost per second (0.05 = dry 20 s after a soaking)")
        .flag("evaporation"),
    T::new("wetness.clump_shape", |c| Slot::Float(&mut c.wetness.clump_shape))
        .symbol("w")
        .range(0.0, 1.0)
        .doc("Clump shape of Eq. 5: 0 strands lean straight to the clump centre, 1 they bend in")
        .flag("clump-shape"),
    T::new("wetness.clump_strength", |c| Slot::Float(&mut c.wetness.clump_strength))
        .range_viewed(0.0, 10.0, 0.0, 3.0)
        .doc("Scales the clump offset d of Eq. 5")
        .flag("clump-strength"),
    T::new("wetness.clump_contraction", |c| Slot::Choice(&mut c.wetness.clump_contraction))
        .rule(Rule::Named(NAMES_CONTRACTION))
        .doc("How d contracts a clump: linear (bundles converge to points) or paper (Eq. 5 as printed)")
        .flag("clump-contraction"),
    T::new("wetness.clump_test", |c| Slot::Choice(&mut c.wetness.clump_test))
        .rule(Rule::Named(NAMES_CLUMP_TEST))
        .doc("Algorithm 2 step 1 on c_pixel + d (displaced, docs/METHOD.md: bundles with gaps) or on c_pixel (no clumps)")
        .flag("clump-test"),
    T::new("wetness.clump_packing", |c| Slot::Switch(&mut c.wetness.clump_packing))
        .doc("A contracting clump packs its strands (they keep their width), so soaked tufts are dense and pointed; off: Eq. 5's lookup alone, which thins them")
        .switch("no-clump-packing", false),
    T::new("wetness.round_clumps", |c| Slot::Switch(&mut c.wetness.round_clumps))
        .doc("Clumps round on the surface, not in UV (ellipses where the UV map is stretched)")
        .switch("no-round-clumps", false),
    T::new("wetness.clump_size", |c| Slot::Float(&mut c.wetness.clump_size))
        .unit(Unit::FurLength)
        .range_viewed(0.02, 4.0, 0.05, 1.5)
        .doc("Clump radius on the surface for soaking and painted images, in fur lengths: short fur makes small tufts, long fur large ones (wetness.clump_radius, where set, overrides it)")
        .flag("clump-size"),
    T::new("wetness.clump_radius", |c| Slot::MaybeFloat(&mut c.wetness.clump_radius))
        .unit(Unit::Uv)
        .range_viewed(1e-3, 0.5, 0.002, 0.1)
        .doc("Clump radius for painted images and soaking in UV units (geometric mean of U and V); absent: wetness.clump_size fur lengths")
        .example("0.02"),
    T::new("wetness.wet_look", |c| Slot::Switch(&mut c.wetness.wet_look))
        .doc("Wet fur darker and glossier (not in the paper; off: its plain colour)")
        .switch("no-wet-look", false),
    T::new("wetness.initial_rain", |c| Slot::Float(&mut c.wetness.initial_rain))
        .unit(Unit::Seconds)
        .range_viewed(0.0, 3600.0, 0.0, 10.0)
        .doc("Rain before the start (rate and drop sizes from wetness.rain)")
        .flag("rain-seconds"),
    T::new("wetness.initial_soak", |c| Slot::Float(&mut c.wetness.initial_soak))
        .symbol("ρ")
        .range(0.0, 1.0)
        .doc("Soak everything to exactly this wetness before the start, in clumps (0 = dry)")
        .flag("soak"),
    T::new("wetness.image", |c| Slot::File(&mut c.wetness.image))
        .doc("Greyscale image (PNG/JPEG) painted into the wetness mask over the UV square: white = wet")
        .flag("wetness-image")
        .example("\"letters.png\""),
    T::new("wetness.text", |c| Slot::Text(&mut c.wetness.text))
        .doc("Text written in water across the UV square (Figure 12 c); A-Z, 0-9, space and . , - ! ?")
        .flag("wetness-text")
        .example("\"CGI10\""),
    T::new("wetness.rain.rate", |c| Slot::Float(&mut c.wetness.rain.rate))
        .unit(Unit::DropsPerSecond)
        .range_viewed(0.0, 1e6, 0.0, 3000.0)
        .doc("Rain: drops falling on the whole surface for 0.12 R fur; (0.12 R / length)² times as many on other fur"),
    T::new("wetness.rain.drop_radius", |c| Slot::Span(&mut c.wetness.rain.drop_radius))
        .unit(Unit::FurLength)
        .range_viewed(0.0, 8.0, 0.0, 2.0)
        .doc("Rain: smallest and largest drop radius, in fur lengths (each drop is one clump)"),
    T::new("wetness.rain.wetness", |c| Slot::Span(&mut c.wetness.rain.wetness))
        .symbol("ρ_drop")
        .range(0.0, 1.0)
        .doc("Rain: driest and wettest drop"),
    T::new("wetness.rain.seed", |c| Slot::Seed(&mut c.wetness.rain.seed)).doc("Seed of the rain"),
    // Grooming: style maps over the UV square (README "Grooming").
    T::new("groom.length", |c| Slot::File(&mut c.groom.length))
        .doc("Length map, PNG 8/16-bit, linear grey: × the fur length, black = bald, white = full")
        .flag("groom-length")
        .example("\"groom/length.png\""),
    T::new("groom.density", |c| Slot::File(&mut c.groom.density))
        .doc("Density map, linear grey: the share of strands kept (thinning removes whole strands)")
        .flag("groom-density")
        .example("\"groom/density.png\""),
    T::new("groom.direction", |c| Slot::File(&mut c.groom.direction))
        .doc("Direction (comb) map, linear RG in tangent space, 0.5 = upright, as normal maps store it")
        .flag("groom-direction")
        .example("\"groom/direction.png\""),
    T::new("groom.curl", |c| Slot::File(&mut c.groom.curl))
        .doc("Curl map, linear grey: × the curl radius Kα and frequency ω (black = straight)")
        .flag("groom-curl")
        .example("\"groom/curl.png\""),
    T::new("groom.clumpiness", |c| Slot::File(&mut c.groom.clumpiness))
        .doc("Clumpiness map, linear grey: × the clump strength where the fur is wet")
        .flag("groom-clumpiness")
        .example("\"groom/clumpiness.png\""),
    T::new("groom.tip_color", |c| Slot::File(&mut c.groom.tip_color))
        .doc("Tip colour map, 8-bit sRGB like the colour texture; blended in by groom.tip_blend")
        .flag("groom-tip-color")
        .example("\"groom/tip_color.png\""),
    T::new("groom.tip_blend", |c| Slot::Float(&mut c.groom.tip_blend))
        .range(0.0, 1.0)
        .doc("How much of the tip colour the tips take, rising from the root (0 = none; white tips without a map)")
        .flag("tip-blend"),
    // Unwrapping: meshes without UVs, and the fur's own parameterization.
    T::new("unwrap.fur_uvs", |c| Slot::Choice(&mut c.unwrap.fur_uvs))
        .rule(Rule::Named(NAMES_FUR_UVS))
        .doc("Where the fur grows on a file with UVs: auto (Pelage's unwrap where the file's stretch a tile over 1.4×), file, unwrap; colour keeps the file's")
        .flag("fur-uvs"),
    T::new("unwrap.page_size", |c| Slot::Count(&mut c.unwrap.page_size))
        .unit(Unit::Texels)
        .range(64.0, 8192.0)
        .doc("Atlas the charts of a mesh without UVs are packed for")
        .flag("page-size"),
    T::new("unwrap.padding", |c| Slot::Count(&mut c.unwrap.padding))
        .unit(Unit::Texels)
        .range_viewed(0.0, 1024.0, 0.0, 16.0)
        .doc("Empty texels around each chart, at most an eighth of the page")
        .flag("padding"),
    T::new("unwrap.max_chart_angle", |c| Slot::Float(&mut c.unwrap.max_chart_angle))
        .unit(Unit::Degrees)
        .range_viewed(1.0, 89.0, 5.0, 89.0)
        .doc("Largest angle between a face and its chart's mean normal: lower, flatter charts")
        .flag("max-chart-angle"),
    T::new("unwrap.max_area_distortion", |c| Slot::Float(&mut c.unwrap.max_area_distortion))
        .range_viewed(1.0, 1000.0, 1.0, 20.0)
        .doc("Largest ratio of a triangle's UV area share to its surface share before a split")
        .flag("max-area-distortion"),
    // Animation.
    T::new("animation.speed", |c| Slot::Float(&mut c.animation.speed))
        .range_viewed(-10.0, 10.0, -2.0, 2.0)
        .doc("Clip playback speed: 1 as authored, 0.5 half speed, negative backwards")
        .flag("speed"),
    T::new("animation.clip", |c| Slot::Text(&mut c.animation.clip))
        .doc("The glTF clip to play (`pelage info MESH` lists them); none: the rest pose; absent: none, animate the first")
        .flag("clip")
        .example("\"Wuson_Run\""),
];
