//! Every preset shipped in `presets/` parses and validates, and means something (differs from the defaults).

use std::path::PathBuf;

use pelage_core::input::files::PathPolicy;

/// Every preset in `presets/FOLDER` (not the figures' index), loaded; a preset that fails panics.
fn presets_in(folder: &str) -> Vec<(PathBuf, pelage_core::Config)> {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets").join(folder);
    let mut presets: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml") && !p.ends_with("index.toml"))
        .map(|p| {
            // The figures' presets name the shared models beside the repository, as `pelage
            // figures` allows them to.
            let config =
                pelage_core::Config::load_with(&p, PathPolicy::Anywhere).unwrap_or_else(|e| panic!("{e}"));
            (p, config)
        })
        .collect();
    presets.sort_by(|a, b| a.0.cmp(&b.0));
    presets
}

#[test]
fn shipped_presets_are_valid() {
    let presets = presets_in("");
    for (path, config) in &presets {
        // The paper's torus and Figure 7 (a)'s straight fur are the defaults, named.
        if !path.ends_with("paper-torus.toml") && !path.ends_with("fig7-straight.toml") {
            assert_ne!(*config, pelage_core::Config::default(), "{} changes nothing", path.display());
        }
    }
    assert!(presets.len() >= 3, "only {} presets found", presets.len());
}

#[test]
fn figure_7_presets_carry_the_papers_curls() {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets");
    for (name, radius, frequency) in [
        ("straight", 0.0, 0.0),
        ("wavy", 0.05, 1.0),
        ("large-curls", 0.039, 2.3),
        ("small-curls", 0.009, 7.2),
    ] {
        let config = pelage_core::Config::load(&folder.join(format!("fig7-{name}.toml"))).unwrap();
        assert_eq!((config.fur.curl_radius, config.fur.curl_frequency), (radius, frequency), "{name}");
    }
}

#[test]
fn the_scenario_preset_is_the_built_in_demo() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/scenario-demo.toml");
    let config = pelage_core::Config::load(&path).unwrap();
    assert_eq!(config.scenario, pelage_core::fur::scenario::Scenario::demo());
}

#[test]
fn the_wet_scenario_rains_splashes_and_dries() {
    use pelage_core::fur::scenario::Event;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/scenario-wet.toml");
    let events = pelage_core::Config::load(&path).unwrap().scenario.events;
    assert!(events.iter().any(|e| matches!(e, Event::Rain { .. })));
    assert!(events.iter().any(|e| matches!(e, Event::Splash { .. })));
    assert!(events.iter().any(|e| matches!(e, Event::Dry { .. })));
}

#[test]
fn figure_presets_are_valid_and_their_files_exist() {
    let presets = presets_in("figures");
    for (path, config) in &presets {
        for file in [&config.mesh, &config.fur.color_texture].into_iter().flatten() {
            assert!(file.exists(), "{}: {} is missing", path.display(), file.display());
        }
    }
    assert!(presets.len() >= 20, "only {} figure presets", presets.len());
}

#[test]
fn the_callers_path_policy_decides_whether_a_preset_may_leave_its_folder() {
    let bunny =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../presets/figures/fig10a-bunny.toml");
    let refused = pelage_core::Config::load(&bunny).unwrap_err().to_string();
    assert!(
        refused.contains("mesh")
            && refused.contains("outside the preset's folder")
            && refused.contains("--allow-outside-paths"),
        "{refused}"
    );
    let config = pelage_core::Config::load_with(&bunny, PathPolicy::Anywhere).unwrap();
    assert!(config.mesh.unwrap().ends_with("shared/models/stanford_bunny.obj"));
    // One caller's permission is not another's: the next plain load refuses again.
    assert!(pelage_core::Config::load(&bunny).is_err());
}
