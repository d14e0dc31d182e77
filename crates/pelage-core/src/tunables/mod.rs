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
pub use tunable::{Flag, Rule, Tunable, Unit, MAX_PICTURE_EDGE};

use crate::config::{Config, ConfigError};

/// Every tunable, in the order `--print-config` and `--help` show them: the paper's and the tools'
/// (`table.rs`), then the renderer's own beyond the paper (`table_render.rs`).
pub static TABLE: std::sync::LazyLock<Vec<Tunable>> =
    std::sync::LazyLock::new(|| [table::PAPER_AND_TOOLS, table_render::RENDER].concat());

/// The tunable with this preset key.
pub fn find(key: &str) -> Option<&'static Tunable> {
    TABLE.iter().find(|t| t.key == key)
}

/// Checks every tunable of `config` against its rule, in table order.
pub fn check_all(config: &Config) -> Result<(), ConfigError> {
    let mut scratch = config.clone();
    TABLE.iter().try_for_each(|t| t.check(&mut scratch))
}

#[cfg(test)]
mod tests;
