//! The interface between the CPU and Pelage's WGSL (`crates/pelage/src/passes`): the uniform
//! and vertex structs, the constants both sides use and their WGSL declarations, the frame's
//! uniforms and the per-vertex data — no GPU API, so every host (`pelage` on wgpu 30, the Bevy
//! plugin on Bevy's wgpu) fills the same structs the same way. `pelage`'s shader-interface test
//! parses every shader with naga and checks these layouts against it.

mod frame;
mod vertices;

pub use frame::{fur_uniforms, lod_layers, shadow_layers, shadow_uniforms, view_uniforms};
pub use vertices::{f16_bits, groom_fragment_texels, groom_vertices, mesh_vertices, pose_vertices};

use crate::fur::shells::ControlPoint;
use crate::fur::wetness::{ClumpTest, Contraction};
use bytemuck::{Pod, Zeroable};

/// Fragments of a layer whose geometry alpha is below this are discarded (Algorithm 2, step 4).
pub const ALPHA_DISCARD: f32 = 0.02;
/// Where the groom's length map is below this, the fur is shaved off (the skin shows).
pub const GROOM_BALD: f32 = 1.0 / 512.0;
/// A fragment's length map value within this share of its vertices' keeps the layer drawn.
pub const GROOM_LENGTH_TOLERANCE: f32 = 1e-3;
/// Share of the skin colour that does not depend on the light.
pub const SKIN_AMBIENT: f32 = 0.35;
pub use crate::drawing::shading::{WET_REFLECTANCE, WET_SHINE, WET_STRAND_TONE};
pub use crate::drawing::shadow::MIN_TRANSMISSION;
pub use crate::fur::wetness::CLUMP_IDENTITY;

/// The shell pass' `SHADING_MODE` override: the full method, plain shells, or the fill/blend floor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShellShading {
    /// The full method.
    #[default]
    Full = 0,
    /// Plain shells: the texture's alpha, flat colour.
    Plain = 1,
    /// The floor: a trivial blended shell, what fill and blending cost alone.
    Floor = 2,
}

/// `FurUniforms::clump_test` values.
/// Algorithm 2's test at the displaced lookup (docs/METHOD.md, "Clumping").
pub const CLUMP_TEST_DISPLACED: u32 = 0;
/// The test at the undisplaced texel.
pub const CLUMP_TEST_UNDISPLACED: u32 = 1;

/// `FurUniforms::clump_contraction` values.
/// Eq. 5's contraction as the paper writes it.
pub const CLUMP_CONTRACTION_PAPER: u32 = 0;
/// A contraction linear in ρ.
pub const CLUMP_CONTRACTION_LINEAR: u32 = 1;
pub use crate::fur::wetness::MAX_CONTRACTION;

/// `FurUniforms::control_point` values.
/// The Bézier's control point at the strand's midpoint.
pub const CONTROL_POINT_MIDPOINT: u32 = 0;
/// The control point as the paper's equation writes it.
pub const CONTROL_POINT_LITERAL: u32 = 1;
/// No bend: straight shells.
pub const CONTROL_POINT_STRAIGHT: u32 = 2;

/// Bind group 0 slots; `common.wgsl` declares its bindings with these names.
pub const BINDING_VIEW: u32 = 0;
/// `FurUniforms`.
pub const BINDING_FUR: u32 = 1;
/// The coat's colour texture.
pub const BINDING_COLOR_TEXTURE: u32 = 2;
/// The fur's geometry texture (its layers).
pub const BINDING_GEOMETRY_TEXTURE: u32 = 3;
/// The textures' sampler.
pub const BINDING_SAMPLER: u32 = 4;
/// The wetness mask.
pub const BINDING_WETNESS_MASK: u32 = 5;
/// The per-fragment style maps.
pub const BINDING_GROOM_TEXTURE: u32 = 6;
/// The tip colour map.
pub const BINDING_TIP_TEXTURE: u32 = 7;

/// Bind group 1 slots: the light's deep opacity map as the main passes read it
/// (`shadow_sample.wgsl`); the opacity pass binds the first two only.
pub const SHADOW_BINDING_UNIFORMS: u32 = 0;
/// z0: the depth of the fur's first surface from the light.
pub const SHADOW_BINDING_DEPTH: u32 = 1;
/// The opacity layers.
pub const SHADOW_BINDING_OPACITY: u32 = 2;
/// Their sampler.
pub const SHADOW_BINDING_SAMPLER: u32 = 3;
/// The skin's depth from the light.
pub const SHADOW_BINDING_SKIN_DEPTH: u32 = 4;
/// The comparison sampler for the skin's depth.
pub const SHADOW_BINDING_COMPARE: u32 = 5;

/// Bind group 2 slots of the fin pass (`fins.wgsl`): the edges and the mesh's vertex buffers read
/// as storage, and the fin texture.
pub const FIN_BINDING_EDGES: u32 = 0;
/// The mesh's vertices.
pub const FIN_BINDING_VERTICES: u32 = 1;
/// The strands' tips.
pub const FIN_BINDING_STRANDS: u32 = 2;
/// The per-vertex groom.
pub const FIN_BINDING_GROOM: u32 = 3;
/// The fin texture.
pub const FIN_BINDING_TEXTURE: u32 = 4;
/// Bind group 2 slots of the front-to-back passes (`front_to_back.wgsl`): the accumulated fur and
/// its uniforms.
pub const FRONT_TO_BACK_BINDING_ACCUMULATED: u32 = 0;
/// Their uniforms.
pub const FRONT_TO_BACK_BINDING_UNIFORMS: u32 = 1;
/// Floats per vertex of the mesh, strand and groom buffers, as the fin pass reads them.
pub const MESH_VERTEX_FLOATS: u32 = (std::mem::size_of::<MeshVertex>() / 4) as u32;
/// (See `MESH_VERTEX_FLOATS`.)
pub const STRAND_VERTEX_FLOATS: u32 = (std::mem::size_of::<StrandVertex>() / 4) as u32;
/// (See `MESH_VERTEX_FLOATS`.)
pub const GROOM_VERTEX_FLOATS: u32 = (std::mem::size_of::<GroomVertex>() / 4) as u32;
pub use crate::drawing::fins::{FIN_ROOT_FADE, FIN_ROWS, NO_TRIANGLE as FIN_NO_TRIANGLE};
pub use crate::fur::shells::VOLUME_LAYERS;

/// WGSL declarations of the constants above, prepended to every shader.
pub fn wgsl_constants() -> String {
    format!(
        "const ALPHA_DISCARD: f32 = {ALPHA_DISCARD:?};\n\
         const GROOM_BALD: f32 = {GROOM_BALD:?};\n\
         const GROOM_LENGTH_TOLERANCE: f32 = {GROOM_LENGTH_TOLERANCE:?};\n\
         const SKIN_AMBIENT: f32 = {SKIN_AMBIENT:?};\n\
         const WET_REFLECTANCE: f32 = {WET_REFLECTANCE:?};\n\
         const WET_STRAND_TONE: f32 = {WET_STRAND_TONE:?};\n\
         const CLUMP_IDENTITY: f32 = {CLUMP_IDENTITY:?};\n\
         const WET_SHINE: f32 = {WET_SHINE:?};\n\
         const SHADING_FULL: u32 = {}u;\n\
         const SHADING_PLAIN: u32 = {}u;\n\
         const SHADING_FLOOR: u32 = {}u;\n\
         const CONTROL_POINT_MIDPOINT: u32 = {CONTROL_POINT_MIDPOINT}u;\n\
         const CLUMP_TEST_DISPLACED: u32 = {CLUMP_TEST_DISPLACED}u;\n\
         const CLUMP_CONTRACTION_PAPER: u32 = {CLUMP_CONTRACTION_PAPER}u;\n\
         const CLUMP_CONTRACTION_LINEAR: u32 = {CLUMP_CONTRACTION_LINEAR}u;\n\
         const MAX_CONTRACTION: f32 = {MAX_CONTRACTION:?};\n\
         const CLUMP_TEST_UNDISPLACED: u32 = {CLUMP_TEST_UNDISPLACED}u;\n\
         const CONTROL_POINT_LITERAL: u32 = {CONTROL_POINT_LITERAL}u;\n\
         const CONTROL_POINT_STRAIGHT: u32 = {CONTROL_POINT_STRAIGHT}u;\n\
         const BINDING_VIEW: u32 = {BINDING_VIEW}u;\n\
         const BINDING_FUR: u32 = {BINDING_FUR}u;\n\
         const BINDING_COLOR_TEXTURE: u32 = {BINDING_COLOR_TEXTURE}u;\n\
         const BINDING_GEOMETRY_TEXTURE: u32 = {BINDING_GEOMETRY_TEXTURE}u;\n\
         const BINDING_SAMPLER: u32 = {BINDING_SAMPLER}u;\n\
         const BINDING_WETNESS_MASK: u32 = {BINDING_WETNESS_MASK}u;\n\
         const BINDING_GROOM_TEXTURE: u32 = {BINDING_GROOM_TEXTURE}u;\n\
         const BINDING_TIP_TEXTURE: u32 = {BINDING_TIP_TEXTURE}u;\n\
         const SHADOW_BINDING_UNIFORMS: u32 = {SHADOW_BINDING_UNIFORMS}u;\n\
         const SHADOW_BINDING_DEPTH: u32 = {SHADOW_BINDING_DEPTH}u;\n\
         const SHADOW_BINDING_OPACITY: u32 = {SHADOW_BINDING_OPACITY}u;\n\
         const SHADOW_BINDING_SAMPLER: u32 = {SHADOW_BINDING_SAMPLER}u;\n\
         const SHADOW_BINDING_SKIN_DEPTH: u32 = {SHADOW_BINDING_SKIN_DEPTH}u;\n\
         const SHADOW_BINDING_COMPARE: u32 = {SHADOW_BINDING_COMPARE}u;\n\
         const FIN_BINDING_EDGES: u32 = {FIN_BINDING_EDGES}u;\n\
         const FIN_BINDING_VERTICES: u32 = {FIN_BINDING_VERTICES}u;\n\
         const FIN_BINDING_STRANDS: u32 = {FIN_BINDING_STRANDS}u;\n\
         const FIN_BINDING_GROOM: u32 = {FIN_BINDING_GROOM}u;\n\
         const FIN_BINDING_TEXTURE: u32 = {FIN_BINDING_TEXTURE}u;\n\
         const MESH_VERTEX_FLOATS: u32 = {MESH_VERTEX_FLOATS}u;\n\
         const STRAND_VERTEX_FLOATS: u32 = {STRAND_VERTEX_FLOATS}u;\n\
         const GROOM_VERTEX_FLOATS: u32 = {GROOM_VERTEX_FLOATS}u;\n\
         const FRONT_TO_BACK_BINDING_ACCUMULATED: u32 = {FRONT_TO_BACK_BINDING_ACCUMULATED}u;\n\
         const FRONT_TO_BACK_BINDING_UNIFORMS: u32 = {FRONT_TO_BACK_BINDING_UNIFORMS}u;\n\
         const FIN_ROWS: u32 = {FIN_ROWS}u;\n\
         const FIN_ROOT_FADE: f32 = {FIN_ROOT_FADE:?};\n\
         const FIN_NO_TRIANGLE: u32 = {FIN_NO_TRIANGLE}u;\n\
         const MIN_TRANSMISSION: f32 = {MIN_TRANSMISSION:?};\n\
         const VOLUME_LAYERS: u32 = {VOLUME_LAYERS}u;\n",
        ShellShading::Full as u32,
        ShellShading::Plain as u32,
        ShellShading::Floor as u32
    )
}

/// A pass' whole shader: the constants above, `common.wgsl`, how a fragment is lit (the light's
/// opacity map, or full light), then the pass itself.
pub fn assemble_shader(common_wgsl: &str, light_wgsl: &str, pass_wgsl: &str) -> String {
    format!("{}\n{}\n{}\n{}", wgsl_constants(), common_wgsl, light_wgsl, pass_wgsl)
}

/// `FurUniforms::clump_contraction`'s value for `contraction`.
pub fn contraction_code(contraction: Contraction) -> u32 {
    match contraction {
        Contraction::Paper => CLUMP_CONTRACTION_PAPER,
        Contraction::Linear => CLUMP_CONTRACTION_LINEAR,
    }
}

/// `FurUniforms::clump_test`'s value for `test`.
pub fn clump_test_code(test: ClumpTest) -> u32 {
    match test {
        ClumpTest::Displaced => CLUMP_TEST_DISPLACED,
        ClumpTest::Undisplaced => CLUMP_TEST_UNDISPLACED,
    }
}

/// `FurUniforms::control_point`'s value for `control`.
pub fn control_point_code(control: ControlPoint) -> u32 {
    match control {
        ControlPoint::Midpoint => CONTROL_POINT_MIDPOINT,
        ControlPoint::Literal => CONTROL_POINT_LITERAL,
        ControlPoint::Straight => CONTROL_POINT_STRAIGHT,
    }
}

/// Declares a `#[repr(C)]` Pod struct, `FIELDS`, its (name, byte offset) list for the layout
/// test, and `DOCS`, each field's doc comment (for `pelage export-shaders`' BINDINGS.md).
macro_rules! gpu_struct {
    ($(#[$meta:meta])* $name:ident { $($(#[doc = $doc:literal])* $field:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
        pub struct $name { $($(#[doc = $doc])* pub $field: $ty,)* }
        impl $name {
            /// Each field's name and byte offset.
            pub const FIELDS: &'static [(&'static str, usize)] =
                &[$((stringify!($field), std::mem::offset_of!($name, $field)),)*];
            /// Each field's doc comment, its lines joined by newlines.
            pub const DOCS: &'static [(&'static str, &'static str)] =
                &[$((stringify!($field), concat!($($doc, "\n"),*)),)*];
        }
    };
}

gpu_struct! {
    /// Camera and light, once per frame.
    ViewUniforms {
        /// World → clip space: the camera's projection × view (column-major, depth 0 to 1).
        view_proj: [[f32; 4]; 4],
        /// Model → world (rigid).
        model: [[f32; 4]; 4],
        /// The camera's position, world units.
        eye_position: [f32; 3],
        /// The target's width in pixels (clip space → pixels).
        viewport_width: f32,
        /// Unit vector towards the light.
        light_direction: [f32; 3],
        /// The target's height in pixels.
        viewport_height: f32,
    }
}

gpu_struct! {
    /// Fur geometry, curls, clumps and shading parameters.
    FurUniforms {
        /// Fur texture tiles per UV unit, u and v.
        tiling: [f32; 2],
        /// L0 in mesh units.
        fur_length: f32,
        /// N, the shell layers (`fur.layers`): the most the main view draws.
        layer_count: u32,
        /// Kα in mesh units (`CurlUnits::scale`).
        curl_radius: f32,
        /// Curl frequency ω, radians over the strand length (× the groom's curl).
        curl_frequency: f32,
        /// Wetness ρ everywhere, 0 to 1; a texel of the mask wetter than this wins.
        wetness: f32,
        /// The strand's middle control point: `CONTROL_POINT_MIDPOINT`, `_LITERAL` or `_STRAIGHT`.
        control_point: u32,
        /// K_s, Kajiya-Kay's specular weight.
        specular_strength: f32,
        /// p, the specular term's Phong exponent.
        specular_exponent: f32,
        /// K_shadow ≥ 1: γ = (K_shadow − 1 + h)/K_shadow darkens the inner layers.
        k_shadow: f32,
        /// The skin is the colour texture × this.
        skin_brightness: f32,
        /// w of Eq. 5: 0 = strands lean straight toward the clump centre, 1 = they bend in along their length.
        clump_shape: f32,
        /// Scales the clump offset d.
        clump_strength: f32,
        /// 1 = wet fur darker and glossier.
        wet_look: u32,
        /// Algorithm 2's step-1 test: `CLUMP_TEST_DISPLACED` or `CLUMP_TEST_UNDISPLACED`.
        clump_test: u32,
        /// 1 = the geometry texture is mipmapped (distant fur fades instead of shimmering).
        mipmaps: u32,
        /// `CLUMP_CONTRACTION_PAPER` or `CLUMP_CONTRACTION_LINEAR`.
        clump_contraction: u32,
        /// The wetness mask's metric: clump radii are ‖(p − c)·clump_metric‖ (round clumps).
        clump_metric: [f32; 2],
        /// How much of the tip colour the tips take (`groom.tip_blend`).
        tip_blend: f32,
        /// n, the layers drawn (`lod::layer`): `layer_count` draws every layer as the paper does.
        lod_layers: f32,
        /// How much the shells fade where they are seen edge-on (0 = not at all; fins draw there).
        edge_fade: f32,
        /// Fins (and the shells' fade) show where |n·v| is below this (`fins.band`).
        fin_band: f32,
        /// Segments along a fin's height.
        fin_segments: u32,
        /// The geometry texture's layers: the fur's height resolution, apart from the shells drawn.
        texture_layers: u32,
        /// The most samples a shell's fragment takes through its slab of the fur (1: its height alone).
        sub_samples: u32,
        /// How far, in texels of the fur tile, a strand's lookup may move between two samples.
        sub_texels: f32,
        /// How far on screen, in pixels, a strand's lookup may move between two samples (where a texel
        /// of the tile is smaller than a pixel).
        sub_pixels: f32,
        /// 1 = a contracting clump packs its strands (`wetness.clump_packing`).
        clump_packing: u32,
        /// Unused: with `_pad1`, pads the struct to a multiple of 16 bytes (WebGL2 requires it).
        _pad0: u32,
        /// Unused (`_pad0`).
        _pad1: u32,
    }
}

gpu_struct! {
    /// The light's deep opacity map (`pelage_core::drawing::shadow`), once per frame.
    ShadowUniforms {
        /// World → the light's clip space (orthographic, depth 0 to 1).
        light_view_proj: [[f32; 4]; 4],
        /// Upper depths behind z0 of the first three channels, light depth units.
        channel_depths: [f32; 3],
        /// Fur in front of a receiver by less than this is skipped, light depth units.
        bias: f32,
        /// κ.
        opacity: f32,
        /// 0 no shadow, 1 black.
        strength: f32,
        /// Padding to the WGSL layout.
        _pad: f32,
        /// 0 = lit everywhere (the maps are not read).
        enabled: u32,
    }
}

gpu_struct! {
    /// Front to back's early rejection (`pelage_core::drawing::shell_order`).
    FrontToBackUniforms {
        /// A pixel covered this much is opaque: the layers under it are not shaded.
        opaque_alpha: f32,
        /// Padding to the WGSL layout.
        _pad0: f32,
        /// Padding to the WGSL layout.
        _pad1: f32,
        /// Padding to the WGSL layout.
        _pad2: f32,
    }
}

gpu_struct! {
    /// One base-mesh vertex (vertex buffer 0).
    MeshVertex {
        /// Mesh units.
        position: [f32; 3],
        /// Unit normal.
        normal: [f32; 3],
        /// Unit tangent (along u).
        tangent: [f32; 3],
        /// Unit bitangent (along v).
        bitangent: [f32; 3],
        /// Texture coordinates.
        uv: [f32; 2],
        /// The UV of the position's first seam copy: every copy reads its wetness ρ (which
        /// straightens curls) there, so curly wet fur stays closed across UV seams.
        wet_uv: [f32; 2],
        /// The colour texture's UVs: the file's own where the fur grows on Pelage's unwrap
        /// (`Mesh::color_uvs`), else `uv`.
        color_uv: [f32; 2],
    }
}

gpu_struct! {
    /// One raw position of a rig, for the deformation pass (`DeformTables`' `PointEntry`).
    DeformPoint {
        /// Where its primitive stores it (mesh space), w = 1.
        position: [f32; 4],
        /// Its joints, indices into the pose's joint matrices.
        joints: [u32; 8],
        /// Their weights, summing to one.
        weights: [f32; 8],
        /// First delta triple, stride between targets, target count, first weight.
        morph: [u32; 4],
    }
}

gpu_struct! {
    /// The deformation pass' sizes.
    DeformParams {
        /// Vertices to deform.
        vertex_count: u32,
        /// Floats per vertex of the mesh buffer.
        floats_per_vertex: u32,
        /// Padding to the WGSL layout.
        _pad0: u32,
        /// Padding to the WGSL layout.
        _pad1: u32,
    }
}

gpu_struct! {
    /// Per-vertex strand state (vertex buffer 1), rewritten once per frame by the dynamics.
    StrandVertex {
        /// p − p0 in mesh units.
        tip_delta: [f32; 3],
    }
}

gpu_struct! {
    /// Per-vertex groom (vertex buffer 2): the style maps at the vertex's shared UV.
    GroomVertex {
        /// × the fur length.
        length: f32,
        /// The comb, tangent-space (x, y).
        lean: [f32; 2],
        /// × Kα and ω.
        curl: f32,
    }
}
