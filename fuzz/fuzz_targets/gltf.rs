//! glTF JSON or GLB → raw mesh → render mesh: errors, never panics, never overflows the stack.
//! External URIs resolve in an empty folder, so nothing outside is read.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let folder = std::env::temp_dir().join("pelage-fuzz-empty");
    if let Ok((raw, _)) = pelage_core::input::mesh::parse_gltf(
        data,
        Some(pelage_core::input::files::Folder {
            path: &folder,
            policy: pelage_core::input::files::PathPolicy::BesideOnly,
        }),
    ) {
        let _ = pelage_core::Mesh::from_raw(raw);
    }
});
