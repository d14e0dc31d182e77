//! What one tunable is: its key, symbol, unit, rule, doc and flag, with the field it names, and
//! how a value is checked against its rule and written in help text.

use crate::settings::config::{Config, ConfigError};

use super::slot::Slot;

/// The widest and tallest picture a render may ask for, pixels.
pub const MAX_PICTURE_EDGE: u32 = 8192;

/// What a value is measured in. Lengths on the surface are relative, so one preset suits a mesh in
/// any units: R is the mesh's bounding radius, half its bounding box's diagonal; L0 the fur length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// A count, a ratio or a factor.
    Plain,
    /// Fractions of R.
    BoundingRadius,
    /// Fractions of the fur length L0.
    FurLength,
    /// The UV square is 1 wide.
    Uv,
    /// Texels of a texture.
    Texels,
    /// Pixels on screen.
    Pixels,
    /// Degrees.
    Degrees,
    /// Radians.
    Radians,
    /// Seconds.
    Seconds,
    /// Per second.
    PerSecond,
    /// Cycles per second.
    Hertz,
    /// Drops a second.
    DropsPerSecond,
    /// The mesh file's own units.
    MeshUnits,
    /// Strand mass, the unit the spring and damping constants are per.
    Mass,
    /// Spring constant: mass/s² (force per fur length of tip displacement).
    MassPerSecond2,
    /// Damping constant: mass/s (force per fur length per second).
    MassPerSecond,
    /// Acceleration in bounding radii per second², like the object's own motion.
    BoundingRadiusPerSecond2,
    /// Force: mass × fur lengths per second².
    Force,
    /// sRGB components, 0 to 1.
    Srgb,
}

impl Unit {
    /// The unit as a reader sees it beside a number ("" for plain numbers).
    pub fn name(self) -> &'static str {
        match self {
            Unit::Plain => "",
            Unit::BoundingRadius => "R",
            Unit::FurLength => "L0",
            Unit::Uv => "UV",
            Unit::Texels => "texels",
            Unit::Pixels => "pixels",
            Unit::Degrees => "degrees",
            Unit::Radians => "radians",
            Unit::Seconds => "s",
            Unit::PerSecond => "1/s",
            Unit::Hertz => "Hz",
            Unit::DropsPerSecond => "drops/s",
            Unit::MeshUnits => "mesh units",
            Unit::Mass => "mass",
            Unit::MassPerSecond2 => "mass/s²",
            Unit::MassPerSecond => "mass/s",
            Unit::BoundingRadiusPerSecond2 => "R/s²",
            Unit::Force => "mass·L0/s²",
            Unit::Srgb => "sRGB",
        }
    }
}

/// What values a tunable allows (for numbers: each component of a vector or span).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// `min` to `max`; the viewer's slider spans `view` (within the range; typing reaches the rest).
    Range {
        /// The least allowed.
        min: f64,
        /// The most allowed.
        max: f64,
        /// The viewer's slider's span.
        view: [f64; 2],
    },
    /// One of these values (the viewer shows one button each).
    OneOf(&'static [u32]),
    /// A finite, non-zero direction (normalized on use), each component within ±`max`.
    Direction {
        /// The largest magnitude of a component.
        max: f32,
    },
    /// One of these names (an enum, as its preset spells it).
    Named(&'static [&'static str]),
    /// Anything of the field's type: seeds, switches, files, text.
    Any,
}

/// How the command line sets a tunable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flag {
    /// Only through a preset or `--set`.
    None,
    /// `--NAME VALUE`.
    Value(&'static str),
    /// `--NAME` with no value, setting the switch to the given state (`--no-wet-look` sets false).
    Switch(&'static str, bool),
}

/// One tunable. Build with `Tunable::new(key, field)` and the chained setters.
#[derive(Clone, Copy)]
pub struct Tunable {
    /// The preset key, dotted (`fur.curl_radius`).
    pub key: &'static str,
    /// The paper's symbol ("" where it has none).
    pub symbol: &'static str,
    /// What its numbers are measured in.
    pub unit: Unit,
    /// What values it allows.
    pub rule: Rule,
    /// One line saying what it does.
    pub doc: &'static str,
    /// How the command line sets it.
    pub flag: Flag,
    /// For keys that may be absent: a value to show, commented out, in `--print-config`.
    pub example: &'static str,
    /// The field the key names.
    pub field: fn(&mut Config) -> Slot<'_>,
    /// Its key and flag before a rename (flag "" where it had none): still read, with a note
    /// (`Renamed::note`), for one release.
    pub renamed: Option<Renamed>,
}

/// A tunable's names before a rename.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Renamed {
    /// The old preset key.
    pub key: &'static str,
    /// The old flag, without its dashes ("" for none).
    pub flag: &'static str,
}

impl Renamed {
    /// The one line a preset, `--set` or flag that used the old name prints: "`old` is now `new`".
    pub fn note(old: &str, new: &str) -> String {
        format!("note: `{old}` is now `{new}`; the old name is read until Pelage 0.2")
    }
}

impl Tunable {
    /// A tunable of `key`, reading and writing `field`; the setters add the rest.
    pub const fn new(key: &'static str, field: fn(&mut Config) -> Slot<'_>) -> Tunable {
        Tunable {
            key,
            symbol: "",
            unit: Unit::Plain,
            rule: Rule::Any,
            doc: "",
            flag: Flag::None,
            example: "",
            field,
            renamed: None,
        }
    }
    /// The paper's symbol.
    pub const fn symbol(self, symbol: &'static str) -> Tunable {
        Tunable { symbol, ..self }
    }
    /// The unit.
    pub const fn unit(self, unit: Unit) -> Tunable {
        Tunable { unit, ..self }
    }
    /// Allowed `min` to `max`, the viewer's slider over all of it.
    pub const fn range(self, min: f64, max: f64) -> Tunable {
        Tunable { rule: Rule::Range { min, max, view: [min, max] }, ..self }
    }
    /// Allowed `min` to `max`, the viewer's slider over the useful `lo` to `hi` only.
    pub const fn range_viewed(self, min: f64, max: f64, lo: f64, hi: f64) -> Tunable {
        Tunable { rule: Rule::Range { min, max, view: [lo, hi] }, ..self }
    }
    /// The allowed values.
    pub const fn rule(self, rule: Rule) -> Tunable {
        Tunable { rule, ..self }
    }
    /// The one-line description.
    pub const fn doc(self, doc: &'static str) -> Tunable {
        Tunable { doc, ..self }
    }
    /// Set by `--NAME VALUE`.
    pub const fn flag(self, name: &'static str) -> Tunable {
        Tunable { flag: Flag::Value(name), ..self }
    }
    /// Set by `--NAME`, to `sets`.
    pub const fn switch(self, name: &'static str, sets: bool) -> Tunable {
        Tunable { flag: Flag::Switch(name, sets), ..self }
    }
    /// A value `--print-config` shows, commented out, for a key that may be absent.
    pub const fn example(self, example: &'static str) -> Tunable {
        Tunable { example, ..self }
    }
    /// Was `key` in presets and `--flag` on the command line before a rename.
    pub const fn renamed_from(self, key: &'static str, flag: &'static str) -> Tunable {
        Tunable { renamed: Some(Renamed { key, flag }), ..self }
    }

    /// The key in words, for the viewer's label: its last part ("curl radius"), after the wind's
    /// or the rain's table ("rain rate"; the fur texture's keys read well alone).
    pub fn label(&self) -> String {
        let parts: Vec<&str> = self.key.split('.').collect();
        match parts.as_slice() {
            [_, table, last] if *table != "texture" => format!("{table} {last}"),
            _ => parts.last().copied().unwrap_or(self.key).to_string(),
        }
        .replace('_', " ")
    }

    /// Sets the field in `config` from a command-line value (`0.12`, `1,0,0`, `midpoint`); the
    /// error says what was expected, naming the choices where there are some.
    pub fn set(&self, config: &mut Config, text: &str) -> Result<(), String> {
        (self.field)(config).parse(text).map_err(|e| match self.rule {
            Rule::Named(names) => format!("`{text}` is not {}", list(names.iter().map(|n| n.to_string()))),
            _ => e,
        })
    }

    /// "N; 1 to 1024": the symbol, the unit and the range, as far as they exist.
    pub fn facts(&self) -> String {
        let mut parts: Vec<String> = Vec::new();
        if !self.symbol.is_empty() {
            parts.push(self.symbol.to_string());
        }
        if !self.unit.name().is_empty() {
            parts.push(self.unit.name().to_string());
        }
        match self.rule {
            Rule::Range { min, max, .. } => parts.push(format!("{min} to {max}")),
            Rule::OneOf(values) => parts.push(list(values.iter().map(u32::to_string))),
            Rule::Named(names) => parts.push(list(names.iter().map(|n| n.to_string()))),
            Rule::Direction { .. } => parts.push("normalized on use".into()),
            Rule::Any => {}
        }
        parts.join("; ")
    }

    /// The doc with its facts: the viewer's tooltip and the start of the CLI help.
    pub fn describe(&self) -> String {
        let facts = self.facts();
        if facts.is_empty() {
            self.doc.to_string()
        } else {
            format!("{} [{facts}]", self.doc)
        }
    }

    /// The value in `config`, as a flag or `--print-config` writes it ("none" when absent).
    pub fn value_text(&self, config: &Config) -> String {
        (self.field)(&mut config.clone()).text()
    }

    /// Checks the value in `config` against the rule; the error names the key.
    pub fn check(&self, config: &mut Config) -> Result<(), ConfigError> {
        let slot = (self.field)(config);
        let refuse = |allowed: String| ConfigError::OutOfRange { key: self.key, value: slot.text(), allowed };
        let numbers = slot.numbers();
        match self.rule {
            Rule::Range { min, max, .. } => {
                // Compare in the field's own precision: 0.1 as an f32 is above 0.1 as an f64.
                let inside = |v: f64| match slot.is_f32() {
                    true => v as f32 >= min as f32 && v as f32 <= max as f32,
                    false => v >= min && v <= max,
                };
                if !numbers.iter().all(|&v| inside(v)) {
                    return Err(refuse(format!("{min} to {max}")));
                }
                if slot.is_span() && numbers[0] > numbers[1] {
                    return Err(refuse(format!("{min} to {max}, the first no more than the second")));
                }
            }
            Rule::OneOf(values) => {
                if !numbers.iter().all(|v| values.iter().any(|&a| a as f64 == *v)) {
                    return Err(refuse(list(values.iter().map(u32::to_string))));
                }
            }
            Rule::Direction { max } => {
                let finite = numbers.iter().all(|v| v.is_finite() && v.abs() <= max as f64);
                let length = numbers.iter().map(|v| v * v).sum::<f64>().sqrt();
                if !finite || length < 1e-6 {
                    return Err(refuse(format!(
                        "finite numbers up to {max}, a vector of length 1e-6 or more (it is normalized)"
                    )));
                }
            }
            Rule::Named(_) | Rule::Any => {}
        }
        Ok(())
    }
}

/// "a, b or c".
fn list(items: impl Iterator<Item = String>) -> String {
    let items: Vec<String> = items.collect();
    match items.as_slice() {
        [init @ .., last] if !init.is_empty() => format!("{} or {last}", init.join(", ")),
        _ => items.concat(),
    }
}
