#![cfg(feature = "plot")]
//! `pelage bench` end to end on a tiny configuration: every output written, the ratios present.

mod common;

use common::*;

const TINY: &str = r#"
layers = [2, 4]
resolutions = [[64, 48]]
warmup_frames = 1
max_frames = 3
seconds = 0.1

[sweep]
layers = 4
width = 64
height = 48

[[models]]
paper = "Torus"
paper_triangles = 600
paper_fps = [267.0, 117.0, 90.0, 35.0]

[[models]]
paper = "Missing"
paper_triangles = 900
file = "not-there.obj"
paper_fps = [1.0, 1.0, 1.0, 1.0]
"#;

#[test]
fn a_tiny_benchmark_writes_every_output() {
    let dir = scratch("bench");
    let Some(wuson) = shared_model("wuson_skinned.glb") else { return };
    let skinned = format!(
        "{TINY}\n[[skinned]]\nfile = {:?}\nclip = \"Wuson_Run\"\n\n[[skinned]]\nfile = \"not-there.glb\"\nbones = 2\n",
        wuson.display().to_string()
    );
    std::fs::write(dir.join("tiny.toml"), skinned).unwrap();
    let out = ok(pelage(&["bench", "--config", "tiny.toml", "--output-dir", "r", "--models", "."], &dir));
    let table = std::fs::read_to_string(dir.join("r/skinned.md")).unwrap();
    assert!(
        table.contains("| wuson_skinned.glb (Wuson_Run) | 3732 | 37 |")
            || table.contains("wuson_skinned.glb (Wuson_Run) | 3732 | 37 |"),
        "{table}"
    );
    assert!(!table.contains("not-there"), "a missing skinned mesh is skipped: {table}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("not-there.glb: not found"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("P1 full/plain") && !stdout.contains("t(64)/t(16)"), "{stdout}");
    for name in ["results.md", "results.csv", "results.json", "fps_vs_triangles.png"] {
        assert!(dir.join("r").join(name).is_file(), "{name} missing");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("r/results.json")).unwrap()).unwrap();
    let cases = json["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 4, "2 models × 2 layer counts × 1 resolution");
    assert!(cases.iter().all(|c| c["beyond"]["fins"]["median"].as_f64().unwrap() > 0.0));
    let beyond = std::fs::read_to_string(dir.join("r/beyond.md")).unwrap();
    assert!(
        beyond.contains("| fins on/off | shadows (vertex) on/off | shadows (fragment) on/off | LOD on/off |"),
        "{beyond}"
    );
    assert!(
        ["vertex", "fragment"].iter().any(|r| beyond.contains(&format!("`auto` picks {r} here"))),
        "the report says what the adapter's shadows are read by: {beyond}"
    );
    assert_eq!(beyond.matches("| 4× |").count(), 1, "the LOD sweep reaches a quarter of the size: {beyond}");
    assert!(
        beyond.contains("| case | P6 front/back |") && beyond.contains("plush coat"),
        "front to back's P6: {beyond}"
    );
    for case in cases {
        let e = &case["front_to_back"];
        let (back, front) = (e["fragments_back_to_front"].as_u64(), e["fragments_front_to_back"].as_u64());
        assert!(e["p6"]["median"].as_f64().unwrap() > 0.0 && e["predicted"].as_f64().is_some(), "{e}");
        assert!(back.unwrap() > 0 && front.unwrap() <= back.unwrap(), "fragments counted each way: {e}");
    }
    assert!(cases.iter().all(|c| c["full"]["median_ms"].as_f64().unwrap() > 0.0));
    assert!(
        cases[2]["source"].as_str().unwrap().contains("not-there.obj not found"),
        "a missing mesh is replaced, and said so"
    );
    let ratios = json["summary"]["ratios"].as_array().unwrap();
    assert!(ratios.iter().all(|r| r["p1_full_over_plain"].as_f64().unwrap() > 0.0
        && r["p3_substep_over_memcpy"].as_f64().unwrap() > 0.0
        && r["p4"]["median"].as_f64().unwrap() > 0.0));
    assert!(stdout.contains("P4 maps on/off"), "the groom's cost is reported: {stdout}");
    let markdown = std::fs::read_to_string(dir.join("r/results.md")).unwrap();
    assert!(markdown.contains("Adapter: ") && markdown.contains("| Torus |"));
    assert_eq!(std::fs::read_to_string(dir.join("r/results.csv")).unwrap().lines().count(), 5);
    let plot = image::open(dir.join("r/fps_vs_triangles.png")).unwrap();
    assert_eq!((plot.width(), plot.height()), (960, 640));
}

#[test]
fn a_bad_benchmark_configuration_is_one_line() {
    let dir = scratch("bench-bad");
    std::fs::write(dir.join("bad.toml"), "layers = []\n").unwrap();
    std::fs::write(dir.join("typo.toml"), "layres = [16]\n").unwrap();
    assert_refused(&pelage(&["bench", "--config", "bad.toml"], &dir), "at least one model", "empty lists");
    assert_refused(&pelage(&["bench", "--config", "typo.toml"], &dir), "layres", "unknown key");
    assert_refused(&pelage(&["bench", "--config", "none.toml"], &dir), "none.toml", "missing file");
    std::fs::write(dir.join("sweep.toml"), "[sweep]\nlayers = 0\n").unwrap();
    assert_refused(
        &pelage(&["bench", "--config", "sweep.toml"], &dir),
        "[sweep] (0L 800×600): fur.layers = 0 is out of range",
        "no layers",
    );
}
