//! The configuration as TOML a person reads (`--print-config`, saved presets), built on a TOML
//! document model (toml_edit) rather than by editing text: floats in their shortest form (toml
//! widens f32 to f64: 0.12 printed as 0.11999999731779099), arrays on one line, every tunable
//! under its declaration, and every optional key that is unset shown commented out.

use toml_edit::{DocumentMut, Item, Table, Value};

use crate::settings::config::Config;
use crate::settings::tunables::{self, TABLE};

/// The shortest literal that reads back as the same f64; values that are exact f32s (all of
/// Pelage's floats) are written as the f32 they are.
fn shortest(value: f64) -> String {
    let narrow = value as f32;
    let text = if narrow as f64 == value { format!("{narrow:?}") } else { format!("{value:?}") };
    if text.contains(['.', 'e', 'i', 'n']) {
        text
    } else {
        format!("{text}.0")
    }
}

/// Replaces every float in `value` (inside arrays and inline tables too) by the value parsed from
/// its shortest literal, keeping its decoration.
fn shorten_floats(value: &mut Value) {
    match value {
        Value::Float(f) => {
            let mut short: Value = shortest(*f.value()).parse().expect("a float literal parses");
            *short.decor_mut() = f.decor().clone();
            *value = short;
        }
        Value::Array(array) => array.iter_mut().for_each(shorten_floats),
        Value::InlineTable(table) => table.iter_mut().for_each(|(_, v)| shorten_floats(v)),
        _ => {}
    }
}

/// The dotted key of `key` in the table at `path` ("" = top level).
fn dotted(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// The unset optional tunables of the table at `path`, one commented-out line each with an example
/// value and what the key means.
fn unset_lines(table: &Table, path: &str) -> String {
    TABLE
        .iter()
        .filter(|t| !t.example.is_empty())
        .filter_map(|t| {
            let (parent, last) = t.key.rsplit_once('.').unwrap_or(("", t.key));
            (parent == path && !table.contains_key(last))
                .then(|| format!("# {last} = {}   # {}\n", t.example, t.describe()))
        })
        .collect()
}

/// Decorates the table at `path` and the tables inside it: each tunable under its declaration,
/// floats shortest, and the unset optional keys commented out at the table's top (under its
/// header; before the first table for the top level, which `top` receives).
fn decorate(table: &mut Table, path: &str, top: &mut String) {
    let unset = unset_lines(table, path);
    let mut first_key = true;
    for (mut key, item) in table.iter_mut() {
        let inner = dotted(path, key.get());
        match item {
            Item::Value(value) => {
                shorten_floats(value);
                let mut prefix = if first_key { unset.clone() } else { String::new() };
                if let Some(t) = tunables::find(&inner) {
                    prefix += &format!("# {}\n", t.describe());
                }
                if !prefix.is_empty() {
                    key.leaf_decor_mut().set_prefix(prefix);
                }
                first_key = false;
            }
            Item::Table(sub) => decorate(sub, &inner, top),
            Item::ArrayOfTables(array) => array.iter_mut().for_each(|sub| decorate(sub, &inner, top)),
            Item::None => {}
        }
    }
    if first_key && !unset.is_empty() {
        // No key of its own holds the lines: the header does (or, at the top level, the start).
        if path.is_empty() {
            *top = unset;
        } else {
            table.decor_mut().set_suffix(format!("\n{}", unset.trim_end()));
        }
    }
}

impl Config {
    /// The configuration as TOML: every tunable under a comment saying what it is (its unit, range
    /// and the paper's symbol, from `tunables::TABLE`), arrays inline, floats shortest, unset
    /// optional keys commented out. Reads back (`from_toml`) as the same configuration.
    pub fn to_toml(&self) -> String {
        let text = toml::to_string(self).expect("the configuration always serializes");
        let mut document: DocumentMut = text.parse().expect("toml's own output parses");
        let mut top = String::new();
        decorate(document.as_table_mut(), "", &mut top);
        let body = document.to_string();
        if top.is_empty() {
            body
        } else {
            format!("{top}\n{body}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_configurations_read_back_without_float_noise() {
        let mut config = Config::default();
        config.wetness.droplets.push(crate::fur::wetness::DropletConfig {
            uv: [0.25, 0.7],
            radius: 1e-7,
            wetness: 0.8,
        });
        config.scenario = crate::fur::scenario::Scenario::demo();
        config.camera.distance = Some(3.3);
        // A value over several lines keeps them as they are: no declaration's comment inside.
        config.animation.clip = Some("Walk\nspeed = 2\n".into());
        let text = config.to_toml();
        assert_eq!(Config::from_toml(&text, "printed").unwrap(), config, "{text}");
        assert!(text.contains("# color_texture = ") && !text.contains("# distance = "), "{text}");
        assert!(text.contains("light_direction = [0.4, 0.8, 0.45]"), "{text}");
        assert!(text.contains("radius = 1e-7\n") && text.contains("uv = [0.25, 0.7]"), "{text}");
        assert!(!text.contains("0000000") && !text.contains("9999999"), "float noise:\n{text}");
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
    fn unset_optional_keys_are_listed_in_their_own_table() {
        let text = Config::default().to_toml();
        // Under [camera], before its first key; read back, they stay unset.
        let camera = &text[text.find("[camera]").unwrap()..];
        let camera = &camera[..camera[1..].find("\n[").unwrap()];
        assert!(camera.contains("# distance = "), "{camera}");
        assert_eq!(Config::from_toml(&text, "printed").unwrap(), Config::default());
        assert_eq!(text.matches("# distance = ").count(), 1, "{text}");
    }

    #[test]
    fn floats_are_shortened_inside_arrays_and_strings_are_left_alone() {
        let mut value: Value = "[0.4000000059604645, -1e-7, 3, \"x0.11999999731779099\"]".parse().unwrap();
        shorten_floats(&mut value);
        assert_eq!(value.to_string(), "[0.4, -1e-7, 3, \"x0.11999999731779099\"]");
        let mut single: Value = "0.11999999731779099".parse().unwrap();
        shorten_floats(&mut single);
        assert_eq!(single.to_string(), "0.12");
    }
}

impl Config {
    /// Applies one `KEY=VALUE` (`fur.layers=32`, `shading.light_direction=[1,1,0]`,
    /// `wetness.text=CGI10`) to the tunable of that key, read as its flag reads it
    /// (`Tunable::set`, the one parser of flags, `--set` and the viewer; a TOML string's quotes
    /// are taken off first). Unknown keys and values of the wrong type are errors that name the
    /// assignment; ranges are checked by `validate`, as for presets. A renamed key's old name sets
    /// its new one, with a note on stderr.
    pub fn set_key(&mut self, assignment: &str) -> Result<(), String> {
        let fail = |why: String| format!("--set {assignment}: {why}");
        let (key, raw) = assignment.split_once('=').ok_or_else(|| fail("expected KEY=VALUE".into()))?;
        let key = key.trim();
        let (tunable, note) =
            tunables::find_or_renamed(key).ok_or_else(|| fail(tunables::unknown_key(key)))?;
        if let Some(note) = note {
            eprintln!("--set {assignment}: {note}");
        }
        let raw = raw.trim();
        let text = match raw.parse::<Value>() {
            Ok(Value::String(s)) => s.into_value(),
            _ => raw.to_string(),
        };
        tunable.set(self, &text).map_err(fail)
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
        c.set_key("output.shell_order=\"front-to-back\"").unwrap();
        assert_eq!(c.output.shell_order, crate::drawing::shell_order::ShellOrder::FrontToBack);
        assert_eq!((c.fur.layers, c.shading.light_direction), (32, [1.0, 1.0, 0.0]));
        assert_eq!((c.wetness.text.as_deref(), c.camera.distance), (Some("CGI10"), Some(3.5)));
        let unknown = c.set_key("fur.layres=3").unwrap_err();
        assert!(unknown.contains("--set fur.layres=3") && unknown.contains("`fur.layers`"), "{unknown}");
        assert!(c.set_key("fur.layers=many").unwrap_err().contains("--set fur.layers=many"));
        assert!(c.set_key("fur.layers").unwrap_err().contains("KEY=VALUE"));
        assert!(c.set_key("fur.layers.x=1").unwrap_err().contains("not a tunable"));
        // "none" is the rest pose, not an absent clip (which `pelage animate` fills with the first).
        c.set_key("animation.clip=none").unwrap();
        assert_eq!(c.animation.clip.as_deref(), Some(crate::input::animation::NO_CLIP));
        let droplets = c.set_key("wetness.droplets=[]").unwrap_err();
        assert!(droplets.contains("holds a list or a table") && droplets.contains("preset"), "{droplets}");
        assert_eq!(c.fur.layers, 32, "a refused assignment changes nothing");
    }

    /// A value of the tunable's type other than the default, as a flag writes it.
    fn another(t: &tunables::Tunable) -> String {
        use tunables::{Rule, Slot};
        let mut config = Config::default();
        let slot = (t.field)(&mut config);
        let current = slot.text();
        match slot {
            Slot::Float(v) => (*v + 0.5).to_string(),
            Slot::Count(v) => (*v + 1).to_string(),
            Slot::Seed(v) => (*v + 1).to_string(),
            Slot::Switch(v) => (!*v).to_string(),
            Slot::Vector(v) => v.map(|c| (c + 0.5).to_string()).join(","),
            Slot::Span(v) => v.map(|c| (c + 0.5).to_string()).join(","),
            Slot::Choice(_) => match t.rule {
                Rule::Named(names) => names.iter().find(|n| **n != current).expect("two names").to_string(),
                _ => panic!("{}: a choice without names", t.key),
            },
            Slot::MaybeFloat(v) => v.map_or("0.5".into(), |_| "none".into()),
            Slot::File(_) => "elsewhere.png".into(),
            Slot::Text(_) => "OTHER".into(),
        }
    }

    /// `--set`, a flag and the viewer read a value alike: every tunable set by `set_key` to a value
    /// other than its default holds what `Slot::parse` makes of that text, and set back to the
    /// default's own text it is the default again.
    #[test]
    fn every_tunable_is_set_by_set_key_as_its_flag_sets_it() {
        for t in TABLE.iter() {
            let (default, other) = ((t.field)(&mut Config::default()).text(), another(t));
            assert_ne!(default, other, "{}", t.key);
            let mut parsed = Config::default();
            (t.field)(&mut parsed).parse(&other).unwrap_or_else(|e| panic!("{}: {e}", t.key));
            let mut set = Config::default();
            set.set_key(&format!("{}={other}", t.key)).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!((t.field)(&mut set).text(), (t.field)(&mut parsed).text(), "{}", t.key);
            if !(t.field)(&mut Config::default()).is_optional() {
                set.set_key(&format!("{}={default}", t.key)).unwrap_or_else(|e| panic!("{e}"));
                assert_eq!((t.field)(&mut set).text(), default, "{}", t.key);
            }
        }
    }
}
