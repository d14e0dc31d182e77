//! The fuzz targets' seeds and every crasher the fuzzers or the issue found (`fuzz/seeds`,
//! `fuzz/regressions`), replayed through the same loaders as an ordinary test: each input is an
//! error or a mesh, never a panic. (The fuzzers themselves need nightly: see the README.)

use std::path::Path;

use pelage_core::fur::wetness::{decode_mask_png, WetnessMask};
use pelage_core::input::mesh::{parse_gltf, parse_obj, parse_ply};
use pelage_core::{Config, Mesh};

fn inputs(target: &str) -> Vec<(String, Vec<u8>)> {
    let fuzz = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    let mut out = Vec::new();
    for folder in ["seeds", "regressions"] {
        let Ok(entries) = std::fs::read_dir(fuzz.join(folder).join(target)) else { continue };
        for entry in entries {
            let path = entry.unwrap().path();
            out.push((path.display().to_string(), std::fs::read(&path).unwrap()));
        }
    }
    out
}

#[test]
fn every_seed_and_crasher_is_a_result_not_a_panic() {
    let empty = std::env::temp_dir().join("pelage-fuzz-empty");
    let mut count = 0;
    for (_, bytes) in inputs("obj") {
        let _ = parse_obj(&String::from_utf8_lossy(&bytes)).map(Mesh::from_raw);
        count += 1;
    }
    for (_, bytes) in inputs("ply") {
        let _ = parse_ply(&bytes).map(Mesh::from_raw);
        count += 1;
    }
    let gltf = inputs("gltf");
    for (name, bytes) in &gltf {
        let result = parse_gltf(
            bytes,
            Some(pelage_core::input::files::Folder { path: &empty, policy: Default::default() }),
        );
        assert_eq!(result.is_err(), name.contains("regressions"), "{name}: {:?}", result.err());
    }
    for (name, bytes) in inputs("preset") {
        let config = Config::from_toml(&String::from_utf8_lossy(&bytes), &name).unwrap();
        assert_eq!(Config::from_toml(&config.to_toml(), "printed").unwrap(), config, "{name}");
        count += 1;
    }
    for (name, bytes) in inputs("mask_png") {
        let mut mask = WetnessMask::new(16, vec![true; 256]);
        decode_mask_png(&mut mask, &bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        count += 1;
    }
    for (name, bytes) in inputs("style_map") {
        let kinds = pelage_core::fur::groom::MapKind::ALL;
        let decoded =
            kinds.iter().filter(|&&k| pelage_core::fur::groom::StyleMap::decode(k, &bytes).is_ok()).count();
        assert!(decoded > 0, "{name}: a seed decodes as some kind of map");
        count += 1;
    }
    for (name, bytes) in inputs("text_picture") {
        let text = String::from_utf8_lossy(&bytes);
        pelage_core::fur::wetness::check_text(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (grey, size) = pelage_core::fur::wetness::text_picture(&text);
        assert_eq!(grey.len(), (size * size) as usize, "{name}");
        count += 1;
    }
    assert!(count + gltf.len() >= 19, "only {} inputs found", count + gltf.len());
}

/// `preset_file`'s inputs: the first byte makes the preset a file, a link to one, a FIFO or a link
/// to /dev/zero; only the first two are read, the others refused at once (a FIFO never hangs).
#[cfg(unix)]
#[test]
fn presets_from_disk_replay_as_the_fuzzer_made_them() {
    let dir = std::env::temp_dir().join(format!("pelage-fuzz-preset-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let seeds = inputs("preset_file");
    assert!(seeds.len() >= 4, "one seed of each kind");
    for (name, bytes) in seeds {
        let (kind, body) = bytes.split_first().unwrap();
        let (file, preset) = (dir.join("body.toml"), dir.join("preset.toml"));
        let _ = std::fs::remove_file(&preset);
        std::fs::write(&file, body).unwrap();
        match kind % 4 {
            0 => drop(std::fs::copy(&file, &preset).unwrap()),
            1 => std::os::unix::fs::symlink(&file, &preset).unwrap(),
            2 => {
                let path = std::ffi::CString::new(preset.to_str().unwrap()).unwrap();
                // SAFETY: a NUL-terminated path.
                assert_eq!(unsafe { libc::mkfifo(path.as_ptr(), 0o600) }, 0);
            }
            _ => std::os::unix::fs::symlink("/dev/zero", &preset).unwrap(),
        }
        let result = Config::load(&preset);
        if kind % 4 >= 2 {
            assert!(result.unwrap_err().to_string().contains("not a regular file"), "{name}");
        } else {
            result.unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
