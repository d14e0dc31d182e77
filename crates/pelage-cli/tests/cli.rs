//! End to end: the real `pelage` binary, on the shared headless adapter.

mod common;

use std::path::Path;

use common::*;

#[test]
fn default_render_writes_the_requested_png() {
    let dir = scratch("default");
    let out = pelage(&["render"], &dir);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("wrote pelage.png"), "{stdout}");
    let image = image::open(dir.join("pelage.png")).unwrap();
    assert_eq!((image.width(), image.height()), (800, 600));

    let out = pelage(
        &["render", "-o", "small.png", "--width", "64", "--height", "48", "--layers", "4", "--timings"],
        &dir,
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    // The first frame builds the pipelines it draws with; the steady frame is timed apart.
    let ms = |label: &str| -> f64 {
        let after = stdout.split(label).nth(1).unwrap_or_else(|| panic!("no {label:?} in {stdout}"));
        after.trim_start().split(' ').next().unwrap().parse().unwrap()
    };
    let (first, steady) = (ms("first frame"), ms("steady frame"));
    assert!(steady > 0.0 && steady < first, "steady {steady} ms, first {first} ms: {stdout}");
    let image = image::open(dir.join("small.png")).unwrap();
    assert_eq!((image.width(), image.height()), (64, 48));
    // Only the two outputs: no temporary files left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
}

#[test]
fn a_real_mesh_with_uvs_renders() {
    let mesh = shared_model("spot_triangulated.obj").expect("shipped in assets/models");
    let dir = scratch("mesh");
    let out = pelage(
        &[
            "render",
            mesh.to_str().unwrap(),
            "-o",
            "spot.png",
            "--width",
            "96",
            "--height",
            "96",
            "--layers",
            "4",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("5856 triangles"));
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let dir = scratch("bad");
    let files: &[(&str, &[u8])] = &[
        ("truncated.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/"),
        ("garbage.ply", b"\x89\x00\x13binary garbage that is no ply"),
        ("range.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 7/1\n"),
        ("nan.obj", b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n"),
        ("inf.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 inf 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"),
        ("empty.obj", b"# nothing here\n"),
        ("garbage.obj", b"\x7fELF\x02\x01\x01\x00\x00\x00\xff\xfe binary, not text\n\x00\x00"),
        ("flat.obj", b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"),
        ("mesh.stl", b"solid x\n"),
        ("typo.toml", b"[fur]\nlayres = 8\n"),
        ("twice.toml", b"[fur]\nlayers = 3\n[fur]\nlength = 0.1\n"),
        ("range.toml", b"[shading]\nspecular_exponent = 0\n"),
        ("deluge.toml", b"[wetness]\ninitial_rain = 3600.0\n[wetness.rain]\nrate = 1000000.0\n"),
    ];
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    std::fs::create_dir(dir.join("folder.png")).unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["render", "missing.obj"], "missing.obj"),
        (&["render", "mesh.stl"], "unknown mesh format"),
        (&["render", "truncated.obj"], "truncated.obj: line 5"),
        (&["render", "garbage.ply"], "garbage.ply"),
        (&["render", "range.obj"], "index 7 is out of range"),
        (&["render", "nan.obj"], "non-finite"),
        (&["render", "inf.ply"], "non-finite"),
        (&["render", "empty.obj"], "no triangles"),
        (&["render", "garbage.obj"], "garbage.obj: the mesh has no triangles"),
        // No UVs and nothing to unwrap: every triangle is degenerate.
        (&["render", "flat.obj"], "flat.obj: every triangle is degenerate"),
        // A range error names the flag the user typed (and the preset key); a preset's, its key.
        (
            &["render", "--layers", "0"],
            "--layers 0 is out of range (allowed: 1 to 1024; the preset key fur.layers)",
        ),
        (&["render", "--layers", "1025"], "--layers 1025 is out of range"),
        (&["render", "--length", "-1"], "--length -1 is out of range"),
        (&["render", "--shininess", "0"], "--shininess 0 is out of range"),
        (&["render", "--preset", "range.toml"], "shading.specular_exponent = 0 is out of range"),
        (&["render", "--light", "1e-45,0,0"], "--light 1e-45,0,0 is out of range"),
        (
            &["render", "--preset", "deluge.toml"],
            "the rain (wetness.rain.rate × wetness.initial_rain and rain events) would take about",
        ),
        (
            &["render", "--set", "fur.layres=4"],
            "--set fur.layres=4: `fur.layres` is not a tunable (did you mean `fur.layers`?)",
        ),
        (&["render", "--set", "fur.layers=0"], "fur.layers = 0 is out of range"),
        (&["render", "--preset", "twice.toml"], "twice.toml: line 3: invalid table header: duplicate key"),
        (&["render", "--preset", "typo.toml"], "layres"),
        (&["render", "--preset", "nothere.toml"], "nothere.toml"),
        (&["render", "-o", "picture.jpg"], "must be a .png"),
        (&["render", "-o", "no/such/folder/x.png"], "does not exist"),
        (&["render", "-o", "folder.png"], "folder.png: is a folder"),
        (&["render", "--mask-view", "no/such/m.png", "-o", "fine.png"], "does not exist"),
        (
            &["render", "--color-texture", "typo.toml", "--width", "8", "--height", "8"],
            "typo.toml: cannot read the colour texture",
        ),
        (&["render", "--width", "abc"], "abc"),
    ];
    for (args, expected) in cases {
        let out = pelage(args, &dir);
        if args.contains(&"abc") {
            // clap's own usage error: exit 2 with a hint, several lines by design.
            assert_eq!(out.status.code(), Some(2));
            assert!(String::from_utf8_lossy(&out.stderr).contains(expected));
        } else {
            assert_refused(&out, expected, &format!("{args:?}"));
        }
    }
    assert!(!dir.join("pelage.png").exists(), "a failed run must not write an output");
    assert!(!dir.join("fine.png").exists(), "a bad secondary output stops the run before any work");
}

#[test]
fn help_explains_units_and_defaults() {
    let out = pelage(&["render", "--help"], Path::new("."));
    let help = String::from_utf8_lossy(&out.stdout);
    for needle in
        ["--layers", "[default: 16]", "fraction of the mesh's bounding radius", "--preset", "degrees"]
    {
        assert!(help.contains(needle), "render --help lacks {needle:?}");
    }
}

#[test]
fn help_comes_from_the_declarations_and_agrees_with_print_config() {
    // Every declared flag is in `--help` with its range and the default `--print-config` prints.
    use pelage::core::settings::tunables::{Flag, TABLE};
    let printed =
        String::from_utf8(ok(pelage(&["render", "--print-config"], Path::new("."))).stdout).unwrap();
    let printed = pelage::Config::from_toml(&printed, "print-config").unwrap();
    let render = String::from_utf8(pelage(&["render", "--help"], Path::new(".")).stdout).unwrap();
    let unwrap = String::from_utf8(pelage(&["unwrap", "--help"], Path::new(".")).stdout).unwrap();
    let mut flags = 0;
    for t in TABLE.iter() {
        let name = match t.flag {
            Flag::Value(name) | Flag::Switch(name, _) => name,
            Flag::None => continue,
        };
        flags += 1;
        // The unwrap's flags belong to `pelage unwrap`, every other to the commands that render,
        // and so does where the fur grows (a scene's choice; `pelage unwrap` replaces the UVs).
        let charts = t.key.starts_with("unwrap.") && t.key != "unwrap.fur_uvs";
        let (help, other) = if charts { (&unwrap, &render) } else { (&render, &unwrap) };
        assert!(!other.contains(&format!("      --{name} ")), "--{name} is on the wrong command");
        let block =
            help.split(&format!("      --{name} ")).nth(1).unwrap_or_else(|| panic!("--{name} not in help"));
        let text = block.split("\n      -").next().unwrap().split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(text.contains(&t.facts()), "--{name}: help says {text:?}, the declaration {:?}", t.facts());
        if matches!(t.flag, Flag::Value(_)) && t.example.is_empty() {
            // A switch with a value (`--fins on|off`) says on or off.
            let value = match t.value_text(&printed).as_str() {
                "true" => "on".to_string(),
                "false" => "off".to_string(),
                other => other.to_string(),
            };
            let expected = format!("[default: {value}]");
            assert!(text.contains(&expected), "--{name}: help says {text:?}, --print-config {expected}");
        }
    }
    assert!(flags >= 40, "only {flags} declared flags");
}

#[test]
fn headless_runs_print_no_mesa_wayland_noise() {
    let dir = scratch("quiet");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_pelage"))
        .args(["render", "-o", "q.png", "--width", "32", "--height", "24", "--layers", "2"])
        .current_dir(&dir)
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(!stderr.contains("XDG_RUNTIME_DIR"), "Mesa's device-select noise on stderr: {stderr}");
    // One clean adapter line: no "(Vulkan, Cpu, driver …" echo of the name.
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(!stdout.contains("driver ") && !stdout.contains("Cpu"), "{stdout}");
}

#[test]
fn a_renamed_key_is_read_under_its_old_names_with_a_note() {
    let dir = scratch("renamed-key");
    std::fs::write(dir.join("old.toml"), "[shading]\nshadow = 4.0\n").unwrap();
    for (args, value, old) in [
        (vec!["render", "--shadow", "3", "--print-config"], "3.0", "`--shadow` is now `--k-shadow`"),
        (
            vec!["render", "--preset", "old.toml", "--print-config"],
            "4.0",
            "`shading.shadow` is now `shading.k_shadow`",
        ),
        (vec!["render", "--set", "shading.shadow=5", "--print-config"], "5.0", "`shading.shadow` is now"),
    ] {
        let out = ok(pelage(&args, &dir));
        let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        assert!(stdout.contains(&format!("\nk_shadow = {value}\n")), "{args:?}: {stdout}");
        assert!(!stdout.contains("\nshadow = "), "{args:?} prints the old key");
        assert_eq!(stderr.matches(old).count(), 1, "{args:?}: one note, said {stderr:?}");
    }
    // The new names print no note, and --help shows only the new flag.
    let out = ok(pelage(&["render", "--k-shadow", "6", "--print-config"], &dir));
    assert!(String::from_utf8_lossy(&out.stdout).contains("\nk_shadow = 6.0\n"));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("is now"));
    let help = String::from_utf8(ok(pelage(&["render", "--help"], &dir)).stdout).unwrap();
    assert!(help.contains("--k-shadow") && !help.contains("--shadow "), "{help}");
    // A value out of range is refused in the terms typed.
    let out = pelage(&["render", "--shadow", "0.5"], &dir);
    assert_refused(&out, "--shadow 0.5 is out of range", "--shadow 0.5");
    std::fs::remove_dir_all(&dir).ok();
}
