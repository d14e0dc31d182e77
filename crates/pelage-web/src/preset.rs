//! Presets as the page has them: files the user picks (bytes and a name, opened by
//! `Config::from_preset_bytes`, the CLI's parser and checks) and downloads, instead of paths.

use pelage::Config;

/// The text of a preset download: what `pelage view` saves.
pub fn save(config: &Config) -> String {
    config.to_toml()
}

/// The download's file name: the field's last path part, `.toml` added when it has none.
pub fn download_name(field: &str) -> String {
    let base = field.trim().rsplit(['/', '\\']).next().unwrap_or("").trim();
    let base = if base.is_empty() || base == ".toml" { "preset.toml" } else { base };
    if base.to_ascii_lowercase().ends_with(".toml") {
        base.to_string()
    } else {
        format!("{base}.toml")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pelage::core::settings::tunables::Slot;
    use std::path::Path;

    fn open(name: &str, bytes: &[u8]) -> Result<pelage::core::settings::config::OpenedPreset, String> {
        Config::from_preset_bytes(name, bytes)
    }

    fn presets() -> Vec<std::path::PathBuf> {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets");
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        assert!(files.len() >= 5, "presets in {}: {files:?}", dir.display());
        files
    }

    #[test]
    fn every_preset_opens_as_the_native_viewer_loads_it_and_round_trips() {
        for path in presets() {
            let bytes = std::fs::read(&path).unwrap();
            let name = path.file_name().unwrap().to_str().unwrap();
            let opened = open(name, &bytes).unwrap_or_else(|e| panic!("{e}"));
            let mut native = Config::load(&path).unwrap();
            for key in &opened.dropped_files {
                let t = pelage::core::settings::tunables::find(key).unwrap();
                if let Slot::File(file) = (t.field)(&mut native) {
                    *file = None;
                }
            }
            assert_eq!(opened.config, native, "{name}: the page and `pelage view` disagree");
            let again = open(name, save(&opened.config).as_bytes()).unwrap();
            assert_eq!(again.config, opened.config, "{name}: a saved preset opens as something else");
            assert!(again.dropped_files.is_empty());
        }
    }

    #[test]
    fn a_preset_naming_files_opens_without_them_and_says_which() {
        let text = "mesh = \"dog.obj\"\n[fur]\nlayers = 12\ncolor_texture = \"coat.png\"\n";
        let opened = open("dog.toml", text.as_bytes()).unwrap();
        assert_eq!(opened.config.fur.layers, 12);
        assert_eq!((opened.config.mesh.clone(), opened.config.fur.color_texture.clone()), (None, None));
        assert_eq!(opened.dropped_files, ["mesh", "fur.color_texture"]);
    }

    #[test]
    fn bad_presets_fail_with_the_clis_message() {
        let bad = "[fur]\nlayers = 0\n";
        let dir = std::env::temp_dir().join(format!("pelage-web-preset-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("bad.toml");
        std::fs::write(&path, bad).unwrap();
        let native = Config::load(&path).and_then(|c| c.validate().map(|_| c)).unwrap_err().to_string();
        std::fs::remove_dir_all(&dir).unwrap();
        let page = open("bad.toml", bad.as_bytes()).err().unwrap();
        assert!(native.contains("fur.layers") && page.contains("fur.layers"), "{native} / {page}");
        assert!(open("x.toml", b"[fur\n").unwrap_err().starts_with("x.toml"), "syntax errors name the file");
        assert!(open("x.toml", &[0xff, 0xfe]).unwrap_err().contains("not UTF-8"));
    }

    #[test]
    fn downloads_are_named_from_the_field() {
        assert_eq!(download_name("wet dog"), "wet dog.toml");
        assert_eq!(download_name("presets/velvet.TOML"), "velvet.TOML");
        assert_eq!(download_name("  "), "preset.toml");
        assert_eq!(download_name("../"), "preset.toml");
    }
}
