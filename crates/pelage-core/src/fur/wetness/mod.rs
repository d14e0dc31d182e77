//! Wet fur (docs/METHOD.md, "Wetness mask and droplets", "Clumping"): the mask, where droplets come from,
//! drying, and the CPU reference of the clump offset the fragment shader applies.

mod clump;
pub mod clump_size;
mod droplets;
mod image_io;
mod mask;
mod soak;
#[cfg(test)]
mod tests;
mod text;
mod weather;

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

pub use clump::{
    clump_offset, clump_profile, contraction_factor, Clump, ClumpParams, ClumpTest, Contraction,
    CLUMP_IDENTITY, MAX_CONTRACTION,
};
pub use droplets::{paint_image, DropRanges, Rain, SurfaceSampler};
pub use image_io::{
    decode_mask_png, encode_mask_png, load_grey, load_mask_png, mask_visualization, write_mask_png,
};
pub use mask::{rasterize_charts, Droplet, Rect, WetnessMask};
pub use text::{check_text, text_picture, MAX_TEXT_CHARACTERS, TEXT_CHARACTERS};
pub use weather::Weather;

/// `[wetness]`: the mask, droplets, clumping, the wet look and drying.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WetnessConfig {
    /// Wetness ρ everywhere, 0 (dry) to 1 (soaked), on top of the mask: wet fur loses its curl
    /// (α = (1 − ρ)Kα·h). Clumps need the mask: this alone only straightens.
    pub global: f32,
    /// Edge of the wetness mask in texels, at least (the paper: 256): raised to a power of two
    /// where short fur's clumps would span fewer than three texels (`clump_size::mask_size`).
    pub mask_size: u32,
    /// Drying: ρ lost per second (0.05 = dry 20 s after a soaking).
    pub evaporation: f32,
    /// Clump shape w of Eq. 5: 0 = strands lean straight toward the clump centre, 1 = they bend in
    /// along their length (the paper's Figure 9).
    pub clump_shape: f32,
    /// Scales the clump offset d.
    pub clump_strength: f32,
    /// How d contracts a clump: `linear` (the exact inverse of a linear contraction: soaked bundles
    /// converge to points) or `paper` (Eq. 5 as printed: soaked tips half as wide).
    pub clump_contraction: Contraction,
    /// Which lookup Algorithm 2's step 1 tests: `displaced` (docs/METHOD.md: c_pixel + d must stay
    /// in the fragment's clump, so bundles converge with gaps between them) or `undisplaced` (the
    /// first reading: c_pixel itself, always inside, so soaked fur shows no clumps).
    pub clump_test: ClumpTest,
    /// Clumps are round on the surface: radii are corrected for the UV map's aspect, as isotropic
    /// tiling corrects the fur tile (off: round in UV, ellipses on stretched UVs like the torus').
    pub round_clumps: bool,
    /// Clump radius for painted images and soaking, in UV units (geometric mean of U and V), as
    /// written; none (the default): `clump_size` fur lengths on the surface.
    pub clump_radius: Option<f32>,
    /// **[deviation, default]** Clump radius on the surface in fur lengths L0, for soaking and
    /// painting where `clump_radius` is none: a strand leans toward its clump's centre, so it
    /// cannot gather strands from farther than its length allows, and short fur makes small tufts
    /// (docs/METHOD.md, "Clump size"). 1/3: the paper's torus, as it was drawn in UV units.
    pub clump_size: f32,
    /// **[deviation, default]** A contracting clump packs its strands: the lookup spreads the
    /// strand pattern by 1 + F (Eq. 5's d = F·(c_pixel − c_mask)), which by itself thins every
    /// strand as its clump narrows; strands keep their width, so their coverage of the bundle is
    /// raised by (1 + F)² (α' = 1 − (1 − α)^((1 + F)²)). Measured: with it the fur's continuum
    /// shows the paper's dense pointed wet tufts; without, translucent fans (off: Eq. 5's lookup
    /// alone).
    pub clump_packing: bool,
    /// Wet fur looks wet: darker and glossier where ρ > 0 (not in the paper; off gives its plain colour).
    pub wet_look: bool,
    /// `[wetness.rain]`.
    pub rain: RainConfig,
    /// Seconds of rain before the start (a still render's frame, an animation's first frame).
    pub initial_rain: f32,
    /// Soak everything to exactly this ρ before the start, in clumps (`clump_radius`, 0 = dry).
    pub initial_soak: f32,
    /// A greyscale image (PNG/JPEG) painted into the mask at the start: white = wet.
    pub image: Option<PathBuf>,
    /// Text written in water at the start, across the middle of the UV square (the paper's
    /// Figure 12 c); a built-in 5×7 font: A–Z, 0–9, space and . , - ! ?
    pub text: Option<String>,
    /// Droplets placed at the start.
    pub droplets: Vec<DropletConfig>,
}

impl Default for WetnessConfig {
    fn default() -> Self {
        WetnessConfig {
            global: 0.0,
            mask_size: 256,
            evaporation: 0.05,
            clump_shape: 1.0,
            clump_strength: 1.0,
            clump_contraction: Contraction::Linear,
            clump_test: ClumpTest::Displaced,
            round_clumps: true,
            clump_radius: None,
            clump_size: 1.0 / 3.0,
            clump_packing: true,
            wet_look: true,
            rain: RainConfig::default(),
            initial_rain: 0.0,
            initial_soak: 0.0,
            image: None,
            text: None,
            droplets: Vec::new(),
        }
    }
}

/// Raindrops: how many per second over the whole surface, and how big and wet each is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RainConfig {
    /// Drops a second over the whole surface, for fur of the default length (0.12 R): drops are
    /// sized in fur lengths, and on fur of length L0 they fall (0.12 R / L0)² times as often, so a
    /// shower wets the same share of any coat.
    pub rate: f32,
    /// Drop radius range, in fur lengths L0: each drop is one clump, sized as `clump_size` sizes
    /// a soaking's. (It was `radius`, in R: the old key is refused, never read in the new unit.)
    pub drop_radius: [f32; 2],
    /// ρ_drop range.
    pub wetness: [f32; 2],
    /// The drops' random seed.
    pub seed: u64,
}

impl Default for RainConfig {
    fn default() -> Self {
        RainConfig { rate: 120.0, drop_radius: [1.0 / 3.0, 2.0 / 3.0], wetness: [0.5, 1.0], seed: 11 }
    }
}

/// One explicit droplet: centre and radius in UV units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropletConfig {
    /// Its centre.
    pub uv: [f32; 2],
    /// Its radius.
    pub radius: f32,
    /// ρ_drop, 0 to 1.
    pub wetness: f32,
}
