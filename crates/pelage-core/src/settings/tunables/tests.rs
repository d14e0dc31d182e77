use std::collections::BTreeMap;

use super::*;

/// Every leaf of the configuration as TOML, by dotted key.
fn leaves(config: &Config) -> BTreeMap<String, toml::Value> {
    fn walk(prefix: &str, table: &toml::Table, out: &mut BTreeMap<String, toml::Value>) {
        for (key, value) in table {
            match value.as_table() {
                Some(inner) => walk(&format!("{prefix}{key}."), inner, out),
                None => {
                    out.insert(format!("{prefix}{key}"), value.clone());
                }
            }
        }
    }
    let mut out = BTreeMap::new();
    walk("", &toml::Table::try_from(config).unwrap(), &mut out);
    out
}

/// Changes the field to some other valid value.
fn nudge(slot: Slot<'_>, rule: Rule) {
    match slot {
        Slot::Float(v) => *v = if *v != 0.0 { *v * 0.5 } else { 0.25 },
        Slot::Count(v) => {
            *v = if let Rule::OneOf(options) = rule { options[0] + options[1] - *v } else { *v + 1 }
        }
        Slot::Seed(v) => *v += 1,
        Slot::Switch(v) => *v = !*v,
        Slot::Vector(v) => v[0] = if v[0] > 0.5 { 0.25 } else { 0.75 },
        Slot::Span(v) => v[1] = (v[1] + v[0]) * 0.5 + 0.01,
        Slot::Choice(v) => {
            let Rule::Named(names) = rule else { panic!("a choice needs Rule::Named") };
            let other = names.iter().find(|n| **n != v.name()).unwrap();
            assert!(v.select(other));
        }
        Slot::MaybeFloat(v) => {
            let Rule::Range { min, max, .. } = rule else { panic!("an optional number needs a range") };
            *v = Some((min + 0.25 * (max - min).min(14.0)) as f32)
        }
        Slot::File(v) => *v = Some("x.png".into()),
        Slot::Text(v) => *v = Some("HI".into()),
    }
}

#[test]
fn each_key_names_its_own_field() {
    // Changing the field a tunable points at changes exactly its key in the TOML, so a key cannot
    // name the wrong field (or a field another key already names).
    let before = leaves(&Config::default());
    for t in TABLE.iter() {
        let mut changed = Config::default();
        nudge((t.field)(&mut changed), t.rule);
        let after = leaves(&changed);
        let differing: Vec<&String> = after.keys().filter(|k| before.get(*k) != after.get(*k)).collect();
        let gone: Vec<&String> = before.keys().filter(|k| !after.contains_key(*k)).collect();
        assert_eq!((differing, gone), (vec![&t.key.to_string()], vec![]), "{}", t.key);
        t.check(&mut changed).unwrap_or_else(|e| panic!("{}: the nudged value is refused: {e}", t.key));
    }
}

#[test]
fn every_key_of_the_configuration_is_declared() {
    let mut full = Config::default();
    for t in TABLE.iter().filter(|t| (t.field)(&mut Config::default()).is_optional()) {
        nudge((t.field)(&mut full), t.rule);
    }
    // Lists of structured entries are checked by their own validation, not declared per field.
    let structured = ["wetness.droplets", "scenario.events"];
    let undeclared: Vec<String> = leaves(&full)
        .into_keys()
        .filter(|k| find(k).is_none() && !structured.contains(&k.as_str()))
        .collect();
    assert!(undeclared.is_empty(), "keys with no declaration: {undeclared:?}");
    // The keys the defaults leave out are exactly the declared optional ones (those with an example).
    let default = leaves(&Config::default());
    let absent: Vec<String> = leaves(&full).into_keys().filter(|k| !default.contains_key(k)).collect();
    let mut optional: Vec<String> =
        TABLE.iter().filter(|t| !t.example.is_empty()).map(|t| t.key.to_string()).collect();
    optional.sort();
    assert_eq!(absent, optional, "keys the defaults leave out against the declared optional ones");
    let mut keys: Vec<&str> = TABLE.iter().map(|t| t.key).collect();
    keys.sort();
    keys.dedup();
    assert_eq!(keys.len(), TABLE.len(), "a key is declared twice");
}

#[test]
fn declarations_are_consistent() {
    let mut flags = Vec::new();
    for t in TABLE.iter() {
        let mut config = Config::default();
        let slot = (t.field)(&mut config);
        assert!(!t.doc.is_empty() && !t.doc.contains('\n'), "{}: one line of doc", t.key);
        match t.rule {
            Rule::Range { min, max, view: [lo, hi] } => {
                assert!(min <= lo && lo < hi && hi <= max, "{}: the viewer's range lies inside", t.key);
                assert!(
                    !slot.numbers().is_empty() || slot.is_optional(),
                    "{}: a range needs a number",
                    t.key
                );
            }
            Rule::Named(names) => {
                let Slot::Choice(choice) = slot else { panic!("{}: names need a choice", t.key) };
                assert!(names.contains(&choice.name().as_str()), "{}: the default is listed", t.key);
                for name in names {
                    assert!(choice.select(name) && choice.name() == *name, "{}: {name} reads back", t.key);
                }
                assert!(!choice.select("bogus"), "{}", t.key);
            }
            Rule::OneOf(_) => assert!(matches!(slot, Slot::Count(_)), "{}", t.key),
            Rule::Direction { .. } => assert!(matches!(slot, Slot::Vector(_)), "{}", t.key),
            Rule::Any => {
                assert!(slot.numbers().is_empty() || t.key.ends_with("seed"), "{}: unbounded", t.key)
            }
        }
        match t.flag {
            Flag::Switch(name, _) => {
                assert!(matches!((t.field)(&mut Config::default()), Slot::Switch(_)), "{}", t.key);
                flags.push(name);
            }
            Flag::Value(name) => flags.push(name),
            Flag::None => {}
        }
        assert_eq!(t.example.is_empty(), !(t.field)(&mut Config::default()).is_optional(), "{}", t.key);
    }
    let count = flags.len();
    flags.sort();
    flags.dedup();
    assert_eq!(flags.len(), count, "a flag name is used twice");
}

#[test]
fn the_defaults_pass_and_errors_name_the_key() {
    check_all(&Config::default()).unwrap();
    let mut c = Config::default();
    c.dynamics.substep = 0.1; // the bound itself, as an f32
    c.wetness.rain.drop_radius = [0.3, 0.3];
    check_all(&c).unwrap();
    c.fur.layers = 0;
    assert_eq!(check_all(&c).unwrap_err().to_string(), "fur.layers = 0 is out of range (allowed: 1 to 1024)");
    let mut c = Config::default();
    c.wetness.rain.drop_radius = [0.3, 0.2];
    assert!(check_all(&c).unwrap_err().to_string().contains("wetness.rain.drop_radius = 0.3,0.2"));
    let mut c = Config::default();
    c.shading.light_direction = [1e-45, 0.0, 0.0];
    assert!(check_all(&c).unwrap_err().to_string().contains("length 1e-6"));
    let mut c = Config::default();
    c.output.msaa = 2;
    assert!(check_all(&c).unwrap_err().to_string().contains("1 or 4"));
    let mut c = Config::default();
    c.camera.distance = Some(f32::NAN);
    assert!(check_all(&c).unwrap_err().to_string().starts_with("camera.distance = NaN"));
}

#[test]
fn command_line_values_parse_into_their_fields() {
    let mut c = Config::default();
    for (key, text) in [
        ("fur.layers", "32"),
        ("shading.light_direction", "-1,0.5,0"),
        ("wetness.rain.drop_radius", "[0.1, 0.2]"),
        ("fur.control_point", "straight"),
        ("camera.distance", "2.5"),
        ("animation.clip", "Walk"),
    ] {
        find(key).unwrap().set(&mut c, text).unwrap();
    }
    assert_eq!((c.fur.layers, c.shading.light_direction), (32, [-1.0, 0.5, 0.0]));
    assert_eq!((c.wetness.rain.drop_radius, c.camera.distance), ([0.1, 0.2], Some(2.5)));
    assert_eq!(c.fur.control_point, crate::fur::shells::ControlPoint::Straight);
    assert_eq!(find("fur.control_point").unwrap().value_text(&c), "straight");
    let mut slot = (find("shading.light_direction").unwrap().field)(&mut c);
    assert!(slot.parse("1,2").unwrap_err().contains("exactly 3"));
    assert!(find("fur.layers").unwrap().set(&mut c, "many").is_err());
    let names = find("fur.control_point").unwrap().set(&mut c, "bent").unwrap_err();
    assert_eq!(names, "`bent` is not midpoint, literal or straight");
    assert_eq!(find("wetness.rain.rate").unwrap().label(), "rain rate");
    assert_eq!(find("fur.texture.root_radius").unwrap().label(), "root radius");
}

#[test]
fn renamed_keys_are_found_under_their_old_names_and_never_clash() {
    let (t, note) = find_or_renamed("shading.shadow").unwrap();
    assert_eq!(t.key, "shading.k_shadow");
    assert!(note.unwrap().contains("`shading.shadow` is now `shading.k_shadow`"));
    assert!(find_or_renamed("shading.k_shadow").unwrap().1.is_none());
    let old: toml::Table = "[shading]\nshadow = 4.0\n".parse().unwrap();
    assert_eq!(renamed_in(&old).len(), 1);
    assert!(renamed_in(&"[shading]\nk_shadow = 4.0\n".parse().unwrap()).is_empty());
    assert_eq!(Config::from_toml("[shading]\nshadow = 4.0\n", "old").unwrap().shading.k_shadow, 4.0);
    // An old key or flag is no one's current name.
    for t in TABLE.iter().filter_map(|t| t.renamed) {
        assert!(find(t.key).is_none(), "{} is still a key", t.key);
        let flags = TABLE.iter().filter_map(|u| match u.flag {
            Flag::Value(f) | Flag::Switch(f, _) => Some(f),
            Flag::None => None,
        });
        assert!(flags.clone().all(|f| f != t.flag), "--{} is still a flag", t.flag);
    }
}

#[test]
fn a_key_whose_unit_changed_is_refused_naming_the_new_key_and_the_conversion() {
    let old =
        Config::from_toml("[wetness.rain]\nradius = [0.04, 0.08]\n", "old.toml").unwrap_err().to_string();
    assert!(
        old.starts_with("old.toml: ") && old.contains("wetness.rain.drop_radius, in fur lengths"),
        "{old}"
    );
    let set = Config::default().set_key("wetness.rain.radius=[0.04, 0.08]").unwrap_err();
    assert!(set.contains("divide the old values by the fur length"), "{set}");
    let splash = "[[scenario.events]]\nkind = \"splash\"\nat = 1.0\norigin = [0.0, 3.0, 0.0]\n\
                  toward = [0.0, 0.0, 0.0]\nradius = 0.15\nwetness = 1.0\n";
    let refused = Config::from_toml(splash, "s.toml").unwrap_err().to_string();
    assert!(refused.contains("drop_radius, in fur lengths") && !refused.contains('\n'), "{refused}");
    let fixed = splash.replace("radius = 0.15", "drop_radius = 1.25");
    assert_eq!(Config::from_toml(&fixed, "s.toml").unwrap().scenario.events.len(), 1);
    assert_eq!(
        Config::from_toml("[wetness.rain]\ndrop_radius = [0.5, 1.0]\n", "t")
            .unwrap()
            .wetness
            .rain
            .drop_radius,
        [0.5, 1.0]
    );
}
