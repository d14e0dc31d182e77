//! The renderer's tunables beyond the paper (issue 14): layer LOD, self-shadowing and fins.

use super::{Slot, Tunable as T, Unit};
use crate::shells::MAX_LAYERS;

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
];
