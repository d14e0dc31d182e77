//! Configuration: every tunable in one serde tree (`Config`), declared once in `tunables::TABLE`,
//! read from presets and written back as commented TOML, checked, and the work it asks for
//! estimated.

pub mod config;
mod config_load;
mod config_toml;
pub mod memory;
pub mod tunables;
pub mod work;
