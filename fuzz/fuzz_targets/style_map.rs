//! Any bytes as each kind of style map: an error or a map that samples, resamples and
//! encodes back, never a panic.
#![no_main]
use pelage_core::fur::groom::{MapKind, StyleMap};
use pelage_core::glam::Vec2;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for kind in MapKind::ALL {
        let Ok(map) = StyleMap::decode(kind, data) else { continue };
        for uv in [Vec2::ZERO, Vec2::new(0.5, 0.25), Vec2::new(-3.7, 9.1), Vec2::splat(f32::MAX)] {
            let _ = map.sample(uv);
        }
        let _ = map.resampled(3, 2);
        let back = map.encode(kind).expect("a decoded map encodes");
        StyleMap::decode(kind, &back).expect("an encoded map decodes");
    }
});
