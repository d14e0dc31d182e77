//! The order the shells are drawn in. Back to front is the paper's: innermost layer
//! first, each blended over what is there. Front to back draws the same fragments in exactly the
//! reverse order with the "under" operator, C += (1 − A)·α·c, A += (1 − A)·α, into a
//! premultiplied accumulation target that is composited over the skin afterwards: the same
//! picture up to rounding. Its point is early rejection: between batches of layers, the pixels
//! whose coverage A has passed `opaque_alpha` are marked in the depth buffer, and the rest of the
//! layers fail the depth test there before their fragments are shaded.

use serde::{Deserialize, Serialize};

use crate::fur::fur_texture::FurGeometryTexture;

/// `auto` draws front to back where it is predicted to skip at least this share of the shells'
/// fragments (`OpacityProfile::saving`). Measured on lavapipe (BENCHMARKS.md): a rejected
/// fragment still costs a quarter to a third of a shaded one and a mark ~20 ms at 800×600, so
/// front to back breaks even near a 10 % saving; the default torus at 64 layers is predicted at
/// 8.8 % and measured at 0.96× the frame (the default threshold keeps it back to front), a plush
/// coat at 65 % and 0.44×.
pub const AUTO_MIN_SAVING: f64 = 0.2;

/// `output.shell_order`: the order the shells are drawn in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShellOrder {
    /// Front to back where the fur's opacity profile predicts at least `AUTO_MIN_SAVING` of the
    /// shells' fragments skipped, back to front elsewhere and always with more than one sample
    /// per pixel. Calibrated on lavapipe; no GPU has been measured (BENCHMARKS.md).
    #[default]
    Auto,
    /// Innermost layer first, each blended over: the reference.
    BackToFront,
    /// Outermost layer first, under what is there, with early rejection (one sample per pixel).
    FrontToBack,
}

impl ShellOrder {
    /// Whether the shells are drawn front to back into a target of `samples` per pixel (the
    /// accumulation target has one), for fur predicted to save `saving` of its fragments so.
    pub fn front_to_back(self, samples: u32, saving: f64) -> bool {
        samples == 1
            && match self {
                ShellOrder::Auto => saving >= AUTO_MIN_SAVING,
                ShellOrder::BackToFront => false,
                ShellOrder::FrontToBack => true,
            }
    }
}

/// When the fur turns opaque, drawn outermost layer first: the geometry texture's texels seen
/// head-on (straight fur, one texel a pixel), their coverage accumulated as the under operator
/// does. The prediction `auto` decides by: deterministic, from the fur alone. Oblique views see
/// more fur per pixel and turn opaque sooner, so it errs towards back to front.
#[derive(Debug, Clone, PartialEq)]
pub struct OpacityProfile {
    /// The coverage it counts as opaque.
    pub opaque_alpha: f32,
    /// `opaque[k]`: the share of the texels whose coverage has reached `opaque_alpha` after the
    /// outermost k layers (k = 0 to N).
    opaque: Vec<f64>,
}

impl OpacityProfile {
    /// The profile of `texture`'s fur, opaque at `opaque_alpha`.
    pub fn of(texture: &FurGeometryTexture, opaque_alpha: f32) -> OpacityProfile {
        let area = (texture.size * texture.size) as usize;
        let mut transmitted = vec![1.0f32; area];
        let mut opaque = vec![false; area];
        let (mut reached, mut shares) = (0u64, vec![0.0]);
        // Each of the texture's layers stands for VOLUME_LAYERS / layers of the fur's opacity.
        let exponent = crate::fur::shells::VOLUME_LAYERS as f32 / texture.layers.max(1) as f32;
        for layer in (0..texture.layers).rev() {
            for ((t, done), &alpha) in transmitted.iter_mut().zip(&mut opaque).zip(texture.layer(layer)) {
                if *done {
                    continue;
                }
                *t *= (1.0 - f32::from(alpha) / 255.0).powf(exponent);
                if 1.0 - *t >= opaque_alpha {
                    *done = true;
                    reached += 1;
                }
            }
            shares.push(reached as f64 / area.max(1) as f64);
        }
        OpacityProfile { opaque_alpha, opaque: shares }
    }

    /// The share of the texels opaque after the outer `fraction` of the layers.
    pub fn opaque_after(&self, fraction: f64) -> f64 {
        let layers = self.opaque.len() - 1;
        self.opaque[((fraction * layers as f64).floor() as usize).min(layers)]
    }

    /// Where front to back marks the opaque pixels, `drawn` layers in batches of `per_batch`:
    /// at the candidates where the texels turned opaque since the last mark, times the layers
    /// still to draw, reach `MARK_PAYS_LAYERS`.
    pub fn marks(&self, drawn: u32, per_batch: u32) -> Vec<u32> {
        let mut marks = Vec::new();
        let mut marked = 0.0;
        for m in mark_candidates(drawn, per_batch) {
            let opaque = self.opaque_after(f64::from(m) / f64::from(drawn));
            if (opaque - marked) * f64::from(drawn - m) >= MARK_PAYS_LAYERS {
                marks.push(m);
                marked = opaque;
            }
        }
        marks
    }

    /// The share of the shells' fragments front to back skips with the opaque pixels marked at
    /// `marks` of `drawn` layers: a texel opaque after k layers skips the layers after the first
    /// mark at or past k.
    pub fn saving(&self, drawn: u32, marks: &[u32]) -> f64 {
        let (skipped, _) = marks.iter().fold((0.0, 0.0), |(skipped, before), &m| {
            let opaque = self.opaque_after(f64::from(m) / f64::from(drawn));
            (skipped + (opaque - before) * f64::from(drawn - m), opaque)
        });
        skipped / f64::from(drawn.max(1))
    }
}

/// A mark of the opaque pixels pays where the texels turned opaque since the last mark, times
/// the layers still to draw, reach this many whole layers. Measured on lavapipe (BENCHMARKS.md):
/// a mark (a full-screen pass, ~20 ms at 800×600) costs about what shading two thirds of a layer
/// of the torus costs, and a rejected fragment still a quarter to a third of a shaded one.
pub const MARK_PAYS_LAYERS: f64 = 1.0;

/// The instance ranges drawn between marks: `drawn` instances (instance 0 is the outermost
/// layer front to back), a mark after each instance count in `marks` (ascending, inside).
pub fn batches(drawn: u32, marks: &[u32]) -> impl Iterator<Item = std::ops::Range<u32>> + '_ {
    let starts = std::iter::once(0).chain(marks.iter().copied());
    let ends = marks.iter().copied().chain(std::iter::once(drawn));
    starts.zip(ends).filter(|(a, b)| a < b).map(|(a, b)| a..b)
}

/// Every `per_batch`-th instance count below `drawn`: where marks may go.
pub fn mark_candidates(drawn: u32, per_batch: u32) -> impl Iterator<Item = u32> {
    let step = per_batch.max(1);
    (1..drawn.div_ceil(step)).map(move |b| b * step)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_cover_every_instance_once_in_order() {
        for (drawn, per_batch) in [(16, 8), (64, 8), (13, 4), (5, 16), (1, 1), (7, 0)] {
            let marks: Vec<u32> = mark_candidates(drawn, per_batch).collect();
            let ranges: Vec<_> = batches(drawn, &marks).collect();
            let flat: Vec<u32> = ranges.iter().cloned().flatten().collect();
            assert_eq!(flat, (0..drawn).collect::<Vec<_>>(), "{drawn} in batches of {per_batch}");
            assert!(ranges.iter().all(|r| r.len() as u32 <= per_batch.max(1) && !r.is_empty()));
        }
        assert_eq!(mark_candidates(64, 8).collect::<Vec<_>>(), [8, 16, 24, 32, 40, 48, 56]);
        assert_eq!(batches(64, &[40, 56]).collect::<Vec<_>>(), [0..40, 40..56, 56..64]);
        assert_eq!(batches(0, &[]).count(), 0);
    }

    #[test]
    fn auto_is_front_to_back_where_enough_is_saved_with_one_sample() {
        assert!(ShellOrder::Auto.front_to_back(1, AUTO_MIN_SAVING));
        assert!(!ShellOrder::Auto.front_to_back(1, AUTO_MIN_SAVING - 0.01));
        assert!(!ShellOrder::Auto.front_to_back(4, 0.9));
        for saving in [0.0, 0.9] {
            assert!(ShellOrder::FrontToBack.front_to_back(1, saving));
            assert!(!ShellOrder::FrontToBack.front_to_back(4, saving));
            assert!(!ShellOrder::BackToFront.front_to_back(1, saving));
        }
    }

    fn texture(layers: u32, alpha: impl Fn(u32, usize) -> u8) -> FurGeometryTexture {
        let size = 4;
        let area = (size * size) as usize;
        let texels =
            (0..layers).flat_map(|n| (0..area).map(move |t| (n, t))).map(|(n, t)| alpha(n, t)).collect();
        FurGeometryTexture { size, layers, texels, ranks: vec![0; area] }
    }

    #[test]
    fn opaque_fur_is_marked_once_and_skips_the_rest_and_empty_fur_is_never_marked() {
        let solid = OpacityProfile::of(&texture(16, |_, _| 255), 0.995);
        assert_eq!(solid.marks(16, 4), [4], "one mark: nothing turns opaque after it");
        assert_eq!(solid.saving(16, &[4]), 12.0 / 16.0);
        assert_eq!(solid.saving(16, &[]), 0.0);
        let empty = OpacityProfile::of(&texture(16, |_, _| 0), 0.995);
        assert!(empty.marks(16, 1).is_empty());
        assert_eq!(empty.saving(16, &[4, 8]), 0.0);
    }

    #[test]
    fn marks_go_where_the_fur_turns_opaque_and_the_saving_follows() {
        // Half-covered layers: 1 − 0.5^k reaches 0.995 after 8 layers, 0.9 after 4.
        let sheer = texture(16, |_, _| 128);
        let (strict, loose) = (OpacityProfile::of(&sheer, 0.995), OpacityProfile::of(&sheer, 0.9));
        assert_eq!(strict.marks(16, 2), [8]);
        assert_eq!(loose.marks(16, 2), [4]);
        assert_eq!(strict.saving(16, &strict.marks(16, 2)), 8.0 / 16.0);
        assert_eq!(loose.saving(16, &[4]), 12.0 / 16.0);
        // A mark before anything is opaque saves nothing; one late saves less.
        assert_eq!(strict.saving(16, &[4, 8]), strict.saving(16, &[8]));
        assert!(strict.saving(16, &[12]) < strict.saving(16, &[8]));
        // Half the texels opaque from the outermost layer, half never: one early mark.
        let half = OpacityProfile::of(&texture(8, |_, t| if t % 2 == 0 { 255 } else { 0 }), 0.995);
        assert_eq!(half.marks(8, 2), [2]);
        assert_eq!(half.saving(8, &[2]), 0.5 * 6.0 / 8.0);
    }
}
