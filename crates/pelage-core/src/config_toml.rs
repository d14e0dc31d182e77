//! The configuration as TOML a person reads (`--print-config`, saved presets): floats in their
//! shortest form (toml widens f32 to f64: 0.12 printed as 0.11999999731779099), arrays on one
//! line, and every optional key that is unset shown commented out with what it means.

use crate::config::Config;
use crate::tunables::{self, TABLE};

/// Shortest text that reads back as the same f64; values that are exact f32s (all of Pelage's
/// floats) print as the f32 they are.
fn shortest(value: f64) -> String {
    let narrow = value as f32;
    let text = if narrow as f64 == value { format!("{narrow:?}") } else { format!("{value:?}") };
    if text.contains(['.', 'e', 'i', 'n']) {
        text
    } else {
        format!("{text}.0")
    }
}

/// Rewrites the float literals of one TOML line, leaving quoted strings alone.
fn shorten_floats(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    for (i, part) in line.split('"').enumerate() {
        if i > 0 {
            out.push('"');
        }
        if i % 2 == 1 {
            out.push_str(part);
            continue;
        }
        let mut rest = part;
        while let Some(start) = rest.find(|c: char| c.is_ascii_digit() || c == '-') {
            out.push_str(&rest[..start]);
            let len = rest[start..]
                .find(|c: char| !(c.is_ascii_alphanumeric() || "+-._".contains(c)))
                .unwrap_or(rest.len() - start);
            let token = &rest[start..start + len];
            // Keys and bare words start with a letter, so a token starting with a digit or a sign
            // is a number; only those with a fraction or an exponent are floats.
            let float = token.contains(['.', 'e', 'E']) && !token.contains('_');
            match token.parse::<f64>() {
                Ok(v) if float => out.push_str(&shortest(v)),
                _ => out.push_str(token),
            }
            rest = &rest[start + len..];
        }
        out.push_str(rest);
    }
    out
}

/// The table of a dotted key ("" = top level) and its last part.
fn split(key: &str) -> (&str, &str) {
    key.rsplit_once('.').unwrap_or(("", key))
}

/// The dotted key of `key` in `table` ("" = top level).
fn dotted(table: &str, key: &str) -> String {
    if table.is_empty() {
        key.to_string()
    } else {
        format!("{table}.{key}")
    }
}

impl Config {
    /// The configuration as TOML: every tunable under a comment saying what it is (its unit, range
    /// and the paper's symbol, from `tunables::TABLE`), arrays inline, floats shortest, unset
    /// optional keys commented out. Reads back (`from_toml`) as the same configuration.
    pub fn to_toml(&self) -> String {
        let text = toml::to_string(self).expect("the configuration always serializes");
        let value = toml::Table::try_from(self).expect("the configuration is a table");
        let unset = |key: &str| {
            let mut at = Some(&value);
            let (tables, last) = split(key);
            for part in tables.split('.').filter(|p| !p.is_empty()) {
                at = at.and_then(|t| t.get(part)).and_then(toml::Value::as_table);
            }
            at.is_some_and(|t| !t.contains_key(last))
        };
        let commented = |table: &str| -> String {
            TABLE
                .iter()
                .filter(|t| !t.example.is_empty() && split(t.key).0 == table && unset(t.key))
                .map(|t| format!("# {} = {}   # {}\n", split(t.key).1, t.example, t.describe()))
                .collect()
        };
        let mut out = String::new();
        let mut table = String::new();
        // Inside a multi-line string (a clip name with a line break) lines are the value's own.
        let mut in_string = false;
        for line in text.lines() {
            let was_in_string = in_string;
            in_string ^= (line.matches("\"\"\"").count() + line.matches("'''").count()) % 2 == 1;
            if was_in_string {
                out.push_str(line);
                out.push('\n');
                continue;
            }
            if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
                // The unset keys of the table that ends here, right under its last key.
                out.truncate(out.trim_end().len());
                if !out.is_empty() {
                    out.push('\n');
                }
                out.push_str(&commented(&table));
                if !out.is_empty() {
                    out.push('\n');
                }
                table = name.trim_matches(['[', ']']).to_string();
            } else if let Some(t) =
                line.split_once(" = ").and_then(|(k, _)| tunables::find(&dotted(&table, k)))
            {
                out.push_str(&format!("# {}\n", t.describe()));
            }
            out.push_str(&shorten_floats(line));
            out.push('\n');
        }
        out.push_str(&commented(&table));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_configurations_read_back_without_float_noise() {
        let mut config = Config::default();
        config.wetness.droplets.push(crate::wetness::DropletConfig {
            uv: [0.25, 0.7],
            radius: 0.05,
            wetness: 0.8,
        });
        config.scenario = crate::scenario::Scenario::demo();
        config.camera.distance = Some(3.3);
        // A value over several lines keeps them as they are: no declaration's comment inside.
        config.animation.clip = Some("Walk\nspeed = 2\n".into());
        let text = config.to_toml();
        assert_eq!(Config::from_toml(&text, "printed").unwrap(), config, "{text}");
        assert!(
            text.contains("# length = 0.12   # Fur length")
                && text.contains("light_direction = [0.4, 0.8, 0.45]"),
            "{text}"
        );
        assert!(!text.contains("0000000") && !text.contains("9999999"), "float noise:\n{text}");
        assert!(text.contains("# color_texture = ") && !text.contains("# distance = "), "{text}");
        assert!(text.starts_with("# mesh = "), "{text}");
        // Each key under its declaration: doc, symbol, unit and range.
        assert!(
            text.contains(
                "# Shells (Lengyel 2001; the paper uses 16 to 64): the most drawn, each sampling its slab of the fur as its strands need [N; 1 to 1024]\nlayers = 16\n"
            ),
            "{text}"
        );
        assert!(text.contains("[Kα; R; 0 to 1]\ncurl_radius = 0.0\n"), "{text}");
    }

    #[test]
    fn floats_are_shortened_outside_strings_only() {
        assert_eq!(shorten_floats("length = 0.11999999731779099"), "length = 0.12");
        assert_eq!(shorten_floats("a = [0.4000000059604645, -1e-7, 3]"), "a = [0.4, -1e-7, 3]");
        assert_eq!(
            shorten_floats("path = \"x0.11999999731779099.png\""),
            "path = \"x0.11999999731779099.png\""
        );
        assert_eq!(shorten_floats("seed = 11"), "seed = 11");
    }
}

impl Config {
    /// Applies one `KEY=VALUE` (`fur.layers=32`, `shading.light_direction=[1,1,0]`,
    /// `wetness.text=CGI10`): the value is read as TOML, or taken as a string when it is not TOML.
    /// Unknown keys and values of the wrong type are errors that name the assignment; ranges are
    /// checked by `validate`, as for presets. A renamed key's old name sets its new one, with a
    /// note on stderr.
    pub fn set_key(&mut self, assignment: &str) -> Result<(), String> {
        let fail = |why: String| format!("--set {assignment}: {why}");
        let (key, raw) = assignment.split_once('=').ok_or_else(|| fail("expected KEY=VALUE".into()))?;
        let mut key = key.trim();
        if let Some((t, Some(note))) = tunables::find_or_renamed(key) {
            eprintln!("--set {assignment}: {note}");
            key = t.key;
        }
        let path: Vec<&str> = key.split('.').collect();
        if path.iter().any(|p| p.is_empty()) {
            return Err(fail("the key is empty or has an empty part".into()));
        }
        let raw = raw.trim();
        let value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(raw.to_string()));
        let mut root = toml::Table::try_from(&*self).map_err(|e| fail(e.to_string()))?;
        let (last, tables) = path.split_last().expect("at least one part");
        let mut table = &mut root;
        for part in tables {
            let entry =
                table.entry(part.to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
            table = entry.as_table_mut().ok_or_else(|| fail(format!("{part} is a value, not a table")))?;
        }
        table.insert(last.to_string(), value);
        let text = toml::to_string(&root).map_err(|e| fail(e.to_string()))?;
        *self = toml::from_str(&text)
            .map_err(|e: toml::de::Error| fail(e.message().trim().replace('\n', ": ")))?;
        Ok(())
    }
}

#[cfg(test)]
mod set_tests {
    use super::*;

    #[test]
    fn set_key_changes_one_tunable_and_names_mistakes() {
        let mut c = Config::default();
        c.set_key("fur.layers=32").unwrap();
        c.set_key("shading.light_direction = [1, 1, 0]").unwrap();
        c.set_key("wetness.text=CGI10").unwrap();
        c.set_key("camera.distance=3.5").unwrap();
        assert_eq!((c.fur.layers, c.shading.light_direction), (32, [1.0, 1.0, 0.0]));
        assert_eq!((c.wetness.text.as_deref(), c.camera.distance), (Some("CGI10"), Some(3.5)));
        let unknown = c.set_key("fur.layres=3").unwrap_err();
        assert!(unknown.contains("--set fur.layres=3") && unknown.contains("layres"), "{unknown}");
        assert!(c.set_key("fur.layers=many").unwrap_err().contains("--set fur.layers=many"));
        assert!(c.set_key("fur.layers").unwrap_err().contains("KEY=VALUE"));
        assert!(c.set_key("fur.layers.x=1").unwrap_err().contains("not a table"));
        assert_eq!(c.fur.layers, 32, "a refused assignment changes nothing");
    }
}
