//! OBJ text → raw mesh → render mesh (seams, normals, tangent frames): errors, never panics.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(raw) = pelage_core::input::mesh::parse_obj(&String::from_utf8_lossy(data)) {
        let _ = pelage_core::Mesh::from_raw(raw);
    }
});
