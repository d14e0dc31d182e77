//! The renderer's tunables beyond the paper: layer LOD, self-shadowing and fins.

use super::slot::Slot;
use super::tunable::{Rule, Tunable as T, Unit};
use crate::fur::shells::MAX_LAYERS;

pub static RENDER: &[T] = &[
    T::new("lod.enabled", |c| Slot::Switch(&mut c.lod.enabled))
        .doc("Layer LOD: draw fewer shells where the fur is few pixels tall (on or off)")
        .flag("lod"),
    T::new("lod.min_layers", |c| Slot::Count(&mut c.lod.min_layers))
        .range_viewed(1.0, MAX_LAYERS as f64, 1.0, 32.0)
        .doc("Fewest layers the LOD draws, however far the fur")
        .flag("min-layers"),
    T::new("lod.pixels_per_layer", |c| Slot::Float(&mut c.lod.pixels_per_layer))
        .unit(Unit::Pixels)
        .range_viewed(0.05, 64.0, 0.25, 8.0)
        .doc("Projected fur length per layer drawn: 1 puts the shells a pixel apart at the silhouette")
        .flag("pixels-per-layer"),
    T::new("lod.sub_samples", |c| Slot::Count(&mut c.lod.sub_samples))
        .range_viewed(1.0, 64.0, 1.0, 16.0)
        .doc("Most samples a shell takes through its slab of the fur where strands move sideways (curls, clumps, the view's parallax); 1: the shell's height alone")
        .flag("sub-samples"),
    T::new("lod.sub_texels", |c| Slot::Float(&mut c.lod.sub_texels))
        .unit(Unit::Texels)
        .range_viewed(0.05, 64.0, 0.25, 8.0)
        .doc("How far a strand's lookup may move between two samples, in texels of the fur tile: lower, more samples")
        .flag("sub-texels"),
    T::new("lod.sub_pixels", |c| Slot::Float(&mut c.lod.sub_pixels))
        .unit(Unit::Pixels)
        .range_viewed(0.05, 64.0, 0.1, 8.0)
        .doc("How far on screen a strand's lookup may move between two samples where a texel is smaller than a pixel: lower, more samples far away")
        .flag("sub-pixels"),
    T::new("shadows.enabled", |c| Slot::Switch(&mut c.shadows.enabled))
        .doc("Self-shadowing: fur shadows itself and the skin through a deep opacity map (on or off)")
        .flag("shadows"),
    T::new("shadows.strength", |c| Slot::Float(&mut c.shadows.strength))
        .range(0.0, 1.0)
        .doc("How dark full shadow is: 0 none, 1 black")
        .flag("shadow-strength"),
    T::new("shadows.opacity", |c| Slot::Float(&mut c.shadows.opacity))
        .symbol("κ")
        .range_viewed(0.0, 16.0, 0.0, 2.0)
        .doc("Optical depth per unit of the fur's −ln(1 − α): 1 physical, less lets more light through")
        .flag("shadow-opacity"),
    T::new("shadows.resolution", |c| Slot::Count(&mut c.shadows.resolution))
        .unit(Unit::Texels)
        .range_viewed(16.0, 4096.0, 64.0, 2048.0)
        .doc("Edge of the opacity map seen from the light")
        .flag("shadow-resolution"),
    T::new("shadows.layers", |c| Slot::Count(&mut c.shadows.layers))
        .range_viewed(1.0, MAX_LAYERS as f64, 1.0, 32.0)
        .doc("Fur layers drawn into the opacity map (each stands for N/layers of the shells)")
        .flag("shadow-layers"),
    T::new("shadows.bias", |c| Slot::Float(&mut c.shadows.bias))
        .unit(Unit::FurLength)
        .range(0.0, 4.0)
        .doc("Depth of fur in front of a fragment that does not shadow it: no self-shadow acne")
        .flag("shadow-bias"),
    T::new("shadows.receivers", |c| Slot::Choice(&mut c.shadows.receivers))
        .rule(Rule::Named(&["auto", "fragment", "vertex"]))
        .doc("Where the shells read the light's map: per fragment (full detail), per vertex (the shadow smoothed over each triangle; far cheaper on a CPU renderer, see BENCHMARKS.md), or auto: vertex on CPU adapters, fragment on GPUs")
        .flag("shadow-receivers"),
    T::new("fins.enabled", |c| Slot::Switch(&mut c.fins.enabled))
        .doc("Fins: strands seen from the side where the surface is edge-on, so the silhouette is not striped (on or off)")
        .flag("fins"),
    T::new("fins.band", |c| Slot::Float(&mut c.fins.band))
        .range(0.01, 1.0)
        .doc("Fins show where |n·v| is below this, fully where the surface is exactly edge-on")
        .flag("fin-band"),
    T::new("fins.shell_fade", |c| Slot::Float(&mut c.fins.shell_fade))
        .range(0.0, 1.0)
        .doc("How much the shells fade where fins show fully (0 not at all, 1 gone)")
        .flag("fin-shell-fade"),
    T::new("fins.segments", |c| Slot::Count(&mut c.fins.segments))
        .range_viewed(1.0, 64.0, 1.0, 16.0)
        .doc("Segments along a fin's height: how closely it follows a bent or curled strand")
        .flag("fin-segments"),
];
