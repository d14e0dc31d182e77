//! A tunable's field, by its type: how it prints, parses from a command-line value and yields its
//! numbers for the range check.

use std::path::PathBuf;

use serde::de::{DeserializeOwned, IntoDeserializer};
use serde::Serialize;

/// An enum field that reads and writes the names its preset uses (serde's).
pub trait Named {
    /// The name the preset uses for the current value.
    fn name(&self) -> String;
    /// Sets the value named `name`; false if no value has that name.
    fn select(&mut self, name: &str) -> bool;
}

impl<T: Serialize + DeserializeOwned> Named for T {
    fn name(&self) -> String {
        match toml::Value::try_from(self) {
            Ok(toml::Value::String(name)) => name,
            other => format!("{other:?}"),
        }
    }
    fn select(&mut self, name: &str) -> bool {
        let parsed: Result<T, serde::de::value::Error> = T::deserialize(name.into_deserializer());
        parsed.map(|value| *self = value).is_ok()
    }
}

/// A mutable view of one tunable's field.
pub enum Slot<'a> {
    /// A number.
    Float(&'a mut f32),
    /// A whole number.
    Count(&'a mut u32),
    /// A random seed.
    Seed(&'a mut u64),
    /// On or off.
    Switch(&'a mut bool),
    /// X, Y, Z.
    Vector(&'a mut [f32; 3]),
    /// Smallest and largest.
    Span(&'a mut [f32; 2]),
    /// One of an enum's names.
    Choice(&'a mut dyn Named),
    /// A number that may be absent ("none").
    MaybeFloat(&'a mut Option<f32>),
    /// A file path, or none.
    File(&'a mut Option<PathBuf>),
    /// Text, or none.
    Text(&'a mut Option<String>),
}

/// A float as a person writes it: `0.12`, `5`, and `1e-45` rather than forty-five zeros.
fn float(value: f32) -> String {
    let magnitude = value.abs();
    if magnitude != 0.0 && !(1e-4..1e7).contains(&magnitude) {
        format!("{value:e}")
    } else {
        value.to_string()
    }
}

fn joined(values: &[f32]) -> String {
    values.iter().map(|&v| float(v)).collect::<Vec<_>>().join(",")
}

/// A switch's value on the command line: on/off (how `--fins on` reads) or true/false.
fn parse_switch(text: &str) -> Option<bool> {
    match text.trim() {
        "on" | "true" => Some(true),
        "off" | "false" => Some(false),
        _ => None,
    }
}

/// `count` numbers separated by commas (brackets allowed: `[1, 0, 0]`).
fn numbers<const N: usize>(text: &str) -> Result<[f32; N], String> {
    let inner = text.trim().trim_start_matches('[').trim_end_matches(']');
    let parts: Vec<f32> = inner
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("`{text}` is not {N} numbers separated by commas"))?;
    parts.try_into().map_err(|_| format!("`{text}` needs exactly {N} numbers separated by commas"))
}

impl Slot<'_> {
    /// The value as a command-line flag takes it (`0.12`, `0.4,0.8,0.45`, `midpoint`, `none`).
    pub fn text(&self) -> String {
        match self {
            Slot::Float(v) => float(**v),
            Slot::Count(v) => v.to_string(),
            Slot::Seed(v) => v.to_string(),
            Slot::Switch(v) => v.to_string(),
            Slot::Vector(v) => joined(&v[..]),
            Slot::Span(v) => joined(&v[..]),
            Slot::Choice(v) => v.name(),
            Slot::MaybeFloat(v) => v.map_or("none".into(), float),
            Slot::File(v) => v.as_ref().map_or("none".into(), |p| p.display().to_string()),
            Slot::Text(v) => v.as_deref().unwrap_or("none").to_string(),
        }
    }

    /// Sets the field from a command-line value; the error says what was expected.
    pub fn parse(&mut self, text: &str) -> Result<(), String> {
        let number = |what: &str| format!("`{text}` is not {what}");
        match self {
            Slot::Float(v) => **v = text.trim().parse().map_err(|_| number("a number"))?,
            Slot::Count(v) => **v = text.trim().parse().map_err(|_| number("a whole number ≥ 0"))?,
            Slot::Seed(v) => **v = text.trim().parse().map_err(|_| number("a whole number ≥ 0"))?,
            Slot::Switch(v) => **v = parse_switch(text).ok_or_else(|| number("on, off, true or false"))?,
            Slot::Vector(v) => **v = numbers::<3>(text)?,
            Slot::Span(v) => **v = numbers::<2>(text)?,
            Slot::Choice(v) => {
                if !v.select(text.trim()) {
                    return Err(format!("`{text}` is not one of its names"));
                }
            }
            Slot::MaybeFloat(v) => {
                **v = match text.trim() {
                    "none" => None,
                    t => Some(t.parse().map_err(|_| number("a number or none"))?),
                }
            }
            // Taken as written: "none" is a value of its own for some (`animation.clip = "none"`
            // is the rest pose, where an absent clip plays the first).
            Slot::File(v) => **v = Some(PathBuf::from(text)),
            Slot::Text(v) => **v = Some(text.to_string()),
        }
        Ok(())
    }

    /// The numbers the range check looks at (none for names, switches, files and text).
    pub fn numbers(&self) -> Vec<f64> {
        match self {
            Slot::Float(v) => vec![**v as f64],
            Slot::Count(v) => vec![**v as f64],
            Slot::Vector(v) => v.iter().map(|&c| c as f64).collect(),
            Slot::Span(v) => v.iter().map(|&c| c as f64).collect(),
            Slot::MaybeFloat(v) => v.iter().map(|&c| c as f64).collect(),
            Slot::Seed(_) | Slot::Switch(_) | Slot::Choice(_) | Slot::File(_) | Slot::Text(_) => vec![],
        }
    }

    /// Whether the numbers are f32s (compared in f32 against the range).
    pub fn is_f32(&self) -> bool {
        matches!(self, Slot::Float(_) | Slot::Vector(_) | Slot::Span(_) | Slot::MaybeFloat(_))
    }

    /// Whether it is a span (smallest, largest).
    pub fn is_span(&self) -> bool {
        matches!(self, Slot::Span(_))
    }

    /// Whether the key may be absent from a configuration.
    pub fn is_optional(&self) -> bool {
        matches!(self, Slot::MaybeFloat(_) | Slot::File(_) | Slot::Text(_))
    }
}
