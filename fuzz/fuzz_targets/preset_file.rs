//! Presets read from disk: the fuzzer's bytes become a file, a symlink to it, a FIFO
//! or a link to a device, chosen by the first byte, and `Config::load` reads it. An error or a
//! configuration, never a panic, a hang (a FIFO has no writer) or a read past the cap.
#![no_main]
use std::path::PathBuf;

fn folder() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pelage-fuzz-preset-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Some((&kind, body)) = data.split_first() else { return };
    let dir = folder();
    let file = dir.join("body.toml");
    let preset = dir.join("preset.toml");
    let _ = std::fs::remove_file(&preset);
    std::fs::write(&file, body).unwrap();
    match kind % 4 {
        0 => std::fs::copy(&file, &preset).map(drop).unwrap(),
        1 => std::os::unix::fs::symlink(&file, &preset).unwrap(),
        2 => {
            let name = std::ffi::CString::new(preset.to_str().unwrap()).unwrap();
            // SAFETY: a NUL-terminated path.
            assert_eq!(unsafe { libc::mkfifo(name.as_ptr(), 0o600) }, 0);
        }
        _ => std::os::unix::fs::symlink("/dev/zero", &preset).unwrap(),
    }
    let result = pelage_core::Config::load(&preset);
    if kind % 4 >= 2 {
        let message = result.expect_err("a FIFO or a device is no preset").to_string();
        assert!(message.contains("not a regular file") && !message.contains('\n'), "{message}");
    } else if let Ok(config) = result {
        let again = pelage_core::Config::from_toml(&config.to_toml(), "printed").expect("reads back");
        assert_eq!(again, config);
    }
});
