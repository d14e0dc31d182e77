//! Preset TOML → validated configuration → printed and read back: errors, never panics, and a
//! configuration that validates prints as TOML that reads back as the same configuration.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(config) = pelage_core::Config::from_toml(&String::from_utf8_lossy(data), "fuzz.toml") {
        let again =
            pelage_core::Config::from_toml(&config.to_toml(), "printed").expect("printed config reads back");
        assert_eq!(again, config);
    }
});
