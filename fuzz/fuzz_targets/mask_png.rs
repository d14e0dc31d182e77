//! A wetness-mask PNG into a 16² mask: errors, never panics.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut mask = pelage_core::fur::wetness::WetnessMask::new(16, vec![true; 256]);
    let _ = pelage_core::fur::wetness::decode_mask_png(&mut mask, data);
});
