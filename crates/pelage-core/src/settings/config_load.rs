//! Reading and checking a configuration: TOML over the defaults, presets and the files they
//! name (relative to the preset, never outside it), and the rules every key and the keys together
//! must keep (`tunables::TABLE`, then what spans several keys and the work asked for).

use std::path::Path;

use crate::drawing::shell_order::ShellOrder;
use crate::input::files::{Folder, PathPolicy};
use crate::settings::config::{Config, ConfigError, OpenedPreset};

impl Config {
    /// Parses TOML over the defaults: keys it leaves out keep their default.
    pub fn from_toml(text: &str, origin: &str) -> Result<Config, ConfigError> {
        if let Some(line) =
            text.parse::<toml::Table>().ok().as_ref().and_then(crate::settings::tunables::retired_in)
        {
            return Err(ConfigError::Invalid(format!("{origin}: {line}")));
        }
        let config: Config = toml::from_str(text).map_err(|e| ConfigError::Syntax {
            path: origin.to_string(),
            line: e.span().map_or(1, |s| text[..s.start.min(text.len())].matches('\n').count() + 1),
            // One line: toml's messages can span several ("invalid table header" / "duplicate key").
            message: e
                .message()
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect::<Vec<_>>()
                .join(": "),
        })?;
        config.validate()?;
        // Renamed keys are read through serde aliases; each old one used says so, once.
        if let Ok(table) = text.parse::<toml::Table>() {
            for note in crate::settings::tunables::renamed_in(&table) {
                eprintln!("{origin}: {note}");
            }
        }
        Ok(config)
    }

    /// Loads a preset; relative file paths in it (textures, wetness images) are taken relative to
    /// the preset's own folder, so a preset and its images travel together, and may not leave it
    /// (`PathPolicy::BesideOnly`).
    pub fn load(path: &Path) -> Result<Config, ConfigError> {
        Config::load_with(path, PathPolicy::BesideOnly)
    }

    /// `load`, with the files the preset names allowed where `policy` says.
    pub fn load_with(path: &Path, policy: PathPolicy) -> Result<Config, ConfigError> {
        // A regular file within the presets' cap: never a device, a pipe or a runaway file.
        let bytes = crate::input::files::read_regular(path, crate::input::files::MAX_TEXT_BYTES, "preset")
            .map_err(|e| ConfigError::Invalid(e.to_string()))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            ConfigError::Invalid(format!("{}: the preset is not UTF-8 text: {e}", path.display()))
        })?;
        let mut config = Config::from_toml(&text, &path.display().to_string())?;
        // Paths are relative to the preset's folder and, unless the caller allows it, may not
        // leave it: a shared preset must not read (and render into a picture) any file the user
        // can read.
        let folder = Folder::of(path, policy);
        // Every file a preset names is a `Slot::File` tunable: the declarations list them all.
        for t in crate::settings::tunables::TABLE.iter() {
            let crate::settings::tunables::Slot::File(Some(file)) = (t.field)(&mut config) else { continue };
            let what = format!("{}: {}", path.display(), t.key);
            *file = crate::input::files::resolve_in(
                folder,
                &file.to_string_lossy(),
                &what,
                crate::input::files::Referrer::Preset,
            )
            .map_err(ConfigError::Invalid)?;
        }
        Ok(config)
    }

    /// A preset handed over as bytes (a browser's file picker, a game engine's asset), parsed and
    /// checked as `load` does; keys that name files are cleared and listed instead of read, since
    /// such a host hands over only the files it chooses. Errors read as the CLI's, with `name` for
    /// the path.
    pub fn from_preset_bytes(name: &str, bytes: &[u8]) -> Result<OpenedPreset, String> {
        let text = std::str::from_utf8(bytes).map_err(|e| format!("{name}: not UTF-8 text: {e}"))?;
        let mut config = Config::from_toml(text, name).map_err(|e| e.to_string())?;
        let mut dropped_files = Vec::new();
        for t in crate::settings::tunables::TABLE.iter() {
            if let crate::settings::tunables::Slot::File(file @ Some(_)) = (t.field)(&mut config) {
                *file = None;
                dropped_files.push(t.key);
            }
        }
        config.validate().map_err(|e| format!("{name}: {e}"))?;
        Ok(OpenedPreset { config, dropped_files })
    }

    /// Checks every tunable against its declared rule (`tunables::TABLE`), then what spans
    /// several keys: the padding against the page, the droplets, the text, the scenario and the
    /// work a preset asks for.
    pub fn validate(&self) -> Result<(), ConfigError> {
        crate::settings::tunables::check_all(self)?;
        if self.output.shell_order == ShellOrder::FrontToBack && self.output.msaa != 1 {
            return Err(ConfigError::Invalid(format!(
                "output.shell_order = \"front-to-back\" draws one sample per pixel, and output.msaa is {}: set output.msaa = 1, or output.shell_order = \"auto\" (which draws back to front with more samples)",
                self.output.msaa
            )));
        }
        let u = &self.unwrap;
        if u.padding > u.page_size / 8 {
            return Err(ConfigError::OutOfRange {
                key: "unwrap.padding",
                value: u.padding.to_string(),
                allowed: format!("0 to {} (an eighth of unwrap.page_size)", u.page_size / 8),
            });
        }
        let w = &self.wetness;
        if let Some(text) = &w.text {
            crate::fur::wetness::check_text(text).map_err(ConfigError::Invalid)?;
        }
        for (i, d) in w.droplets.iter().enumerate() {
            let ok = d.uv.iter().all(|v| v.is_finite())
                && d.radius > 0.0
                && d.radius <= 1.0
                && (-1.0..=1.0).contains(&d.wetness);
            if !ok {
                return Err(ConfigError::Invalid(format!(
                    "wetness.droplets[{i}]: needs finite uv, 0 < radius ≤ 1 (UV units) and −1 ≤ wetness ≤ 1"
                )));
            }
        }
        self.scenario.validate().map_err(ConfigError::Invalid)?;
        crate::settings::work::check(self).map_err(ConfigError::Invalid)
    }
}
