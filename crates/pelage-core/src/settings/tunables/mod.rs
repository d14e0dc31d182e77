//! Every tunable declared once (`TABLE`): its preset key, the paper's symbol, its unit, its allowed
//! range, a one-line doc and its command-line flag, with the field it names. From the table come
//! the range checks and their errors (`check`), the CLI flags and their help (pelage-cli), the
//! viewer's widgets and tooltips, and the `--print-config` comments. Defaults stay in the config
//! structs' `Default` impls and are read through the same field, never copied.

mod slot;
mod table;
mod table_render;
mod tunable;

pub use slot::{Named, Slot};
pub use tunable::{Flag, Renamed, Rule, Tunable, Unit, MAX_PICTURE_EDGE};

use crate::settings::config::{Config, ConfigError};

/// Every tunable, in the order `--print-config` and `--help` show them: the paper's and the tools'
/// (`table.rs`), then the renderer's own beyond the paper (`table_render.rs`).
pub static TABLE: std::sync::LazyLock<Vec<Tunable>> =
    std::sync::LazyLock::new(|| [table::PAPER_AND_TOOLS, table_render::RENDER].concat());

/// The tunable with this preset key.
pub fn find(key: &str) -> Option<&'static Tunable> {
    TABLE.iter().find(|t| t.key == key)
}

/// The tunable with this key or, renamed, with this old key, and the note the old name prints.
pub fn find_or_renamed(key: &str) -> Option<(&'static Tunable, Option<String>)> {
    find(key).map(|t| (t, None)).or_else(|| {
        let t = TABLE.iter().find(|t| t.renamed.is_some_and(|r| r.key == key))?;
        Some((t, Some(Renamed::note(key, t.key))))
    })
}

/// Keys that changed their unit with their name: one used is refused with its line, never read
/// with the new meaning.
const RETIRED: &[(&str, &str)] = &[(
    "wetness.rain.radius",
    "wetness.rain.radius (in R) is now wetness.rain.drop_radius, in fur lengths: divide the old values by the fur length (fur.length, 0.12 by default)",
)];

/// The line for a retired key, if `key` is one.
pub fn retired(key: &str) -> Option<&'static str> {
    RETIRED.iter().find(|(old, _)| *old == key).map(|(_, line)| *line)
}

/// The line for the first retired key the TOML `table` sets, and the scenario's splash events
/// that still give a `radius` (now `drop_radius`, in fur lengths).
pub fn retired_in(table: &toml::Table) -> Option<String> {
    if let Some((_, line)) = RETIRED.iter().find(|(old, _)| holds(table, old)) {
        return Some(line.to_string());
    }
    let events = table.get("scenario")?.get("events")?.as_array()?;
    let splash = |e: &&toml::Value| e.get("kind").and_then(|k| k.as_str()) == Some("splash");
    events.iter().filter(splash).any(|e| e.get("radius").is_some()).then(|| {
        "a splash event's radius (in R) is now drop_radius, in fur lengths: divide the old value by the fur length (fur.length, 0.12 by default)".to_string()
    })
}

/// Why `key` names no tunable, with the nearest key when one is near (a typo) and where the
/// keys are listed.
pub fn unknown_key(key: &str) -> String {
    if let Some(line) = retired(key) {
        return line.to_string();
    }
    let nearest = TABLE
        .iter()
        .map(|t| (strsim::levenshtein(key, t.key), t.key))
        .min()
        .filter(|&(distance, _)| distance <= 3);
    let hint = nearest.map_or(String::new(), |(_, near)| format!(" (did you mean `{near}`?)"));
    // A key of the configuration that holds more than one value (droplets, scenario events).
    let structured = toml::Table::try_from(Config::default()).is_ok_and(|table| holds(&table, key));
    if structured {
        return format!("`{key}` holds a list or a table, not one value: set it in a preset (--preset FILE)");
    }
    format!("`{key}` is not a tunable{hint}; `pelage render --print-config` lists them all")
}

/// The notes for the old keys a preset's TOML uses (its `Config` reads them through serde
/// aliases): one line each.
pub fn renamed_in(table: &toml::Table) -> Vec<String> {
    TABLE
        .iter()
        .filter_map(|t| t.renamed.filter(|r| holds(table, r.key)).map(|r| Renamed::note(r.key, t.key)))
        .collect()
}

/// Whether the TOML `table` sets the dotted `key`.
fn holds(table: &toml::Table, key: &str) -> bool {
    let (tables, last) = key.rsplit_once('.').unwrap_or(("", key));
    let mut inner = table;
    for part in tables.split('.').filter(|p| !p.is_empty()) {
        match inner.get(part).and_then(toml::Value::as_table) {
            Some(t) => inner = t,
            None => return false,
        }
    }
    inner.contains_key(last)
}

/// Checks every tunable of `config` against its rule, in table order.
pub fn check_all(config: &Config) -> Result<(), ConfigError> {
    let mut scratch = config.clone();
    TABLE.iter().try_for_each(|t| t.check(&mut scratch))
}

#[cfg(test)]
mod tests;
