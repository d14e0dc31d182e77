//! PLY (ASCII or binary) → raw mesh → render mesh: errors, never panics.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(raw) = pelage_core::input::mesh::parse_ply(data) {
        let _ = pelage_core::Mesh::from_raw(raw);
    }
});
