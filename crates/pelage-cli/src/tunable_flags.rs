//! The command-line flags of the tunables, made from their declarations (`tunables::TABLE`): the
//! flag name, the help (doc, symbol, unit, range and the default read from `Config::default()`),
//! the value's syntax checked as clap parses, and the key a range error names.

use clap::{Arg, ArgAction, ArgMatches, Command};
use pelage::core::settings::config::ConfigError;
use pelage::core::settings::tunables::{Flag, Renamed, Slot, Tunable, TABLE};
use pelage::Config;

/// Which declared flags a command takes.
pub trait Keys: Clone + Default + Send + Sync + 'static {
    fn includes(key: &str) -> bool;
}

/// Where the fur grows: a scene's choice, not the unwrap command's (whose output replaces UVs).
const FUR_UVS: &str = "unwrap.fur_uvs";

/// The commands that render: every flag but the unwrap's charts (`--set unwrap.…` still reaches
/// those).
#[derive(Clone, Default)]
pub struct SceneKeys;
impl Keys for SceneKeys {
    fn includes(key: &str) -> bool {
        !key.starts_with("unwrap.") || key == FUR_UVS
    }
}

/// `pelage unwrap`: the unwrap's flags only.
#[derive(Clone, Default)]
pub struct UnwrapKeys;
impl Keys for UnwrapKeys {
    fn includes(key: &str) -> bool {
        key.starts_with("unwrap.") && key != FUR_UVS
    }
}

/// `pelage view`: the groom's flags (`--groom-length FILE`, …); the rest is the panel's.
#[cfg(feature = "viewer")]
#[derive(Clone, Default)]
pub struct GroomKeys;
#[cfg(feature = "viewer")]
impl Keys for GroomKeys {
    fn includes(key: &str) -> bool {
        key.starts_with("groom.")
    }
}

/// The tunable flags given on one command line, each with its text.
#[derive(Clone, Default)]
pub struct TunableFlags<K: Keys = SceneKeys> {
    given: Vec<Given>,
    keys: std::marker::PhantomData<K>,
}

/// One flag given: its tunable, its text (none for a switch), and the old name it was typed as.
#[derive(Clone)]
struct Given {
    tunable: &'static Tunable,
    text: Option<String>,
    old_flag: Option<&'static str>,
}

impl Given {
    /// The flag as the user typed it.
    fn typed(&self) -> &'static str {
        match (self.old_flag, self.tunable.flag) {
            (Some(old), _) => old,
            (None, Flag::Value(name) | Flag::Switch(name, _)) => name,
            (None, Flag::None) => unreachable!("only flags are given"),
        }
    }
}

fn selected<K: Keys>() -> impl Iterator<Item = &'static Tunable> {
    TABLE.iter().filter(|t| K::includes(t.key))
}

/// How a switch's value reads on the command line.
pub fn on_off(on: bool) -> &'static str {
    if on {
        "on"
    } else {
        "off"
    }
}

/// The `--help` text of a tunable's flag.
pub fn help(t: &Tunable) -> String {
    let mut defaults = Config::default();
    let default = match (t.field)(&mut defaults) {
        // `--fins on|off`: a switch that takes a value says which is the default.
        Slot::Switch(on) if matches!(t.flag, Flag::Value(_)) => format!(" [default: {}]", on_off(*on)),
        Slot::Switch(_) => String::new(),
        slot if slot.is_optional() => String::new(),
        slot => format!(" [default: {}]", slot.text()),
    };
    match t.flag {
        // `--no-wet-look`: "Turn off wetness.wet_look: wet fur darker and glossier …".
        Flag::Switch(_, false) => {
            let mut doc = t.describe();
            if let Some(first) = doc.get(..1) {
                doc.replace_range(..1, &first.to_lowercase());
            }
            format!("Turn off {}: {doc}", t.key)
        }
        _ => format!("{}{default}", t.describe()),
    }
}

fn value_name(t: &Tunable) -> &'static str {
    match (t.field)(&mut Config::default()) {
        Slot::Vector(_) => "X,Y,Z",
        Slot::Span(_) => "LO,HI",
        Slot::File(_) => "FILE",
        Slot::Text(_) if t.key.ends_with("clip") => "NAME",
        Slot::Text(_) => "TEXT",
        Slot::Choice(_) => "NAME",
        _ => "VALUE",
    }
}

/// The text if it parses into the tunable's field; else the error clap shows.
fn parse_for(t: &'static Tunable, text: &str) -> Result<String, String> {
    t.set(&mut Config::default(), text)?;
    Ok(text.to_string())
}

fn arg(t: &'static Tunable) -> Option<Arg> {
    let arg = Arg::new(t.key).help(help(t));
    Some(match t.flag {
        Flag::None => return None,
        Flag::Switch(name, _) => arg.long(name).action(ArgAction::SetTrue),
        Flag::Value(name) => arg
            .long(name)
            .value_name(value_name(t))
            .allow_hyphen_values(true)
            .value_parser(move |text: &str| parse_for(t, text)),
    })
}

/// A renamed tunable's old flag, hidden from `--help`: it still sets the tunable, with a note.
/// Its id is the old flag (keys have dots, flags none, so they never meet).
fn renamed_arg(t: &'static Tunable) -> Option<Arg> {
    let old = old_flag(t)?;
    Some(arg(t)?.id(old).long(old).hide(true))
}

fn old_flag(t: &Tunable) -> Option<&'static str> {
    t.renamed.map(|r| r.flag).filter(|f| !f.is_empty())
}

impl<K: Keys> clap::Args for TunableFlags<K> {
    fn augment_args(command: Command) -> Command {
        let renamed = selected::<K>().filter_map(renamed_arg);
        selected::<K>().filter_map(arg).chain(renamed).fold(command, Command::arg)
    }
    fn augment_args_for_update(command: Command) -> Command {
        Self::augment_args(command)
    }
}

impl<K: Keys> clap::FromArgMatches for TunableFlags<K> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let mut given = Vec::new();
        for t in selected::<K>() {
            let ids = std::iter::once((t.key, None)).chain(old_flag(t).map(|old| (old, Some(old))));
            for (id, old) in ids {
                let found = match t.flag {
                    Flag::Switch(..) if matches.get_flag(id) => Some(None),
                    Flag::Value(_) => matches.get_one::<String>(id).map(|text| Some(text.clone())),
                    _ => None,
                };
                if let Some(text) = found {
                    given.push(Given { tunable: t, text, old_flag: old });
                }
            }
        }
        Ok(TunableFlags { given, keys: std::marker::PhantomData })
    }
    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl<K: Keys> TunableFlags<K> {
    /// Sets each given flag's field; a flag typed by its old name says its new one, once.
    pub fn apply(&self, config: &mut Config) -> Result<(), String> {
        for given in &self.given {
            let (t, typed) = (given.tunable, given.typed());
            if let (Some(_), Flag::Value(new) | Flag::Switch(new, _)) = (given.old_flag, t.flag) {
                eprintln!("{}", Renamed::note(&format!("--{typed}"), &format!("--{new}")));
            }
            match (t.flag, (t.field)(config), &given.text) {
                (Flag::Switch(_, state), Slot::Switch(v), _) => *v = state,
                (Flag::Value(_), _, Some(text)) => {
                    t.set(config, text).map_err(|e| format!("--{typed} {text}: {e}"))?
                }
                _ => unreachable!("{}: a switch flag sets a switch, a value flag has a value", t.key),
            }
        }
        Ok(())
    }

    /// A range error in the terms the user typed: the flag, when one set the key, and the key.
    pub fn in_flag_terms(&self, error: ConfigError) -> String {
        self.flag_terms(error, None)
    }

    /// As `in_flag_terms`, with one more flag that set the key (`--wind` sets the wind strength).
    pub fn flag_terms(&self, error: ConfigError, extra: Option<(&'static str, &str)>) -> String {
        if let ConfigError::OutOfRange { key, value, allowed } = &error {
            let extra = extra.filter(|(_, k)| k == key).map(|(flag, _)| flag);
            if let Some(flag) = self.flag_for(key).or(extra) {
                return format!(
                    "--{flag} {value} is out of range (allowed: {allowed}; the preset key {key})"
                );
            }
        }
        error.to_string()
    }

    /// The flag given for this preset key ("--shininess" for shading.specular_exponent), as typed.
    pub fn flag_for(&self, key: &str) -> Option<&'static str> {
        self.given.iter().find(|g| g.tunable.key == key).map(Given::typed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flag_takes_its_default_and_names_its_unit() {
        // The help's default must parse back into the same value: the flag and the field agree.
        for t in TABLE.iter().filter(|t| matches!(t.flag, Flag::Value(_))) {
            let mut defaults = Config::default();
            let text = (t.field)(&mut defaults).text();
            if !(t.field)(&mut defaults).is_optional() {
                let mut config = Config::default();
                t.set(&mut config, &parse_for(t, &text).unwrap()).unwrap();
                assert_eq!(config, Config::default(), "{}: --{text} changes the configuration", t.key);
            }
            let unit = t.unit.name();
            assert!(help(t).contains(unit), "{}: the help names the unit {unit}", t.key);
        }
        // A switch with a value takes on and off (`--fins on`).
        let fins = pelage::core::settings::tunables::find("fins.enabled").unwrap();
        let mut config = Config::default();
        fins.set(&mut config, &parse_for(fins, "on").unwrap()).unwrap();
        assert!(config.fins.enabled && help(fins).contains("[default: off]"), "{}", help(fins));
        assert!(parse_for(fins, "maybe").is_err());
        assert!(parse_for(pelage::core::settings::tunables::find("fur.control_point").unwrap(), "bent")
            .unwrap_err()
            .contains("midpoint, literal or straight"));
    }
}
