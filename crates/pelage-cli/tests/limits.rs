//! Every tunable at its declared maximum, alone and a few at once: `pelage render`
//! either refuses up front, in one line, or finishes within its own work estimate (what
//! `pelage::core::settings::work::estimates` says, plus a fixed allowance for starting up). A maximum that
//! crashes, runs for ever or runs far past what the program announced fails here.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use common::*;
use pelage_core::settings::tunables::{Rule, Slot, TABLE};
use pelage_core::Config;

/// Starting up, loading, one small frame and writing it: what no estimate counts.
const ALLOWANCE: Duration = Duration::from_secs(45);
/// A refusal up front comes at once.
const REFUSAL: Duration = Duration::from_secs(20);
/// The picture every case renders, small: the tunable under test is what costs.
const BASE: [&str; 3] = ["output.width=16", "output.height=16", "fur.layers=1"];

/// `key=value` with every component of the tunable at its maximum, or None for tunables with no
/// maximum (seeds, switches, names, files, directions).
fn at_maximum(key: &str) -> Option<String> {
    let t = TABLE.iter().find(|t| t.key == key).unwrap();
    let mut config = Config::default();
    let components = match (t.field)(&mut config) {
        Slot::Vector(_) => 3,
        Slot::Span(_) => 2,
        Slot::Float(_) | Slot::Count(_) | Slot::MaybeFloat(_) => 1,
        Slot::Text(_) => {
            return Some(format!("{key}={}", "W".repeat(pelage_core::fur::wetness::MAX_TEXT_CHARACTERS)))
        }
        _ => return None,
    };
    let max = match t.rule {
        Rule::Range { max, .. } => max,
        Rule::OneOf(values) => *values.iter().max()? as f64,
        _ => return None,
    };
    let value = vec![max.to_string(); components].join(", ");
    Some(match components {
        1 => format!("{key}={value}"),
        _ => format!("{key}=[{value}]"),
    })
}

/// What the configuration's estimates add up to, or None when it is refused before any work.
fn estimate(sets: &[String]) -> Option<Duration> {
    let mut config = Config::default();
    for set in BASE.iter().map(|s| s.to_string()).chain(sets.iter().cloned()) {
        config.set_key(&set).ok()?;
    }
    config.validate().ok()?;
    let seconds: f64 = pelage_core::settings::work::estimates(&config).iter().map(|(_, s)| s).sum();
    Some(Duration::from_secs_f64(seconds))
}

/// Runs one case; Err says how it broke the property.
fn run_case(dir: &Path, index: usize, sets: &[String]) -> Result<String, String> {
    let output = format!("case{index}.png");
    let mut args = vec!["render".to_string(), "-o".into(), output.clone()];
    for set in BASE.iter().map(|s| s.to_string()).chain(sets.iter().cloned()) {
        args.extend(["--set".to_string(), set]);
    }
    let expected = estimate(sets);
    let limit = expected.map_or(REFUSAL, |e| e * 2 + ALLOWANCE);
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_pelage"))
        .args(&args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > limit {
            child.kill().unwrap();
            return Err(format!("{sets:?}: still running after {limit:?} (estimated {expected:?})"));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    let said: Vec<&str> = stderr.lines().filter(|l| !l.starts_with("note: ")).collect();
    match out.status.code() {
        Some(0) if dir.join(&output).is_file() => Ok(format!("{sets:?}: rendered in {:?}", start.elapsed())),
        Some(2) if said.len() == 1 && !stderr.contains("panicked") => {
            // Refused: at once, or after the mesh or the device said no (the GPU plan).
            if expected.is_none() && start.elapsed() > REFUSAL {
                return Err(format!("{sets:?}: refused only after {:?}", start.elapsed()));
            }
            Ok(format!("{sets:?}: refused: {}", said[0]))
        }
        code => Err(format!("{sets:?}: exit {code:?}: {stderr}")),
    }
}

#[test]
fn every_tunable_at_its_maximum_finishes_within_its_estimate_or_is_refused() {
    let dir = scratch("limits");
    let mut cases: Vec<Vec<String>> =
        TABLE.iter().filter_map(|t| at_maximum(t.key)).map(|s| vec![s]).collect();
    assert!(cases.len() > 50, "only {} tunables have a maximum", cases.len());
    for together in [
        &["torus.major_segments", "torus.minor_segments"][..],
        &["fur.texture.size", "fur.texture.density", "fur.layers"],
        &["output.width", "output.height"],
        &["wetness.rain.rate", "wetness.initial_rain"],
        &["output.width", "fur.layers", "wetness.mask_size", "shading.specular_exponent"],
    ] {
        cases.push(together.iter().map(|k| at_maximum(k).unwrap()).collect());
    }
    let next = Mutex::new(0usize);
    let results = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| loop {
                let index = {
                    let mut n = next.lock().unwrap();
                    *n += 1;
                    *n - 1
                };
                let Some(sets) = cases.get(index) else { break };
                let result = run_case(&dir, index, sets);
                results.lock().unwrap().push(result);
            });
        }
    });
    let results = results.into_inner().unwrap();
    for line in results.iter().flatten() {
        eprintln!("{line}");
    }
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases broke the property:\n{failures:#?}",
        failures.len(),
        cases.len()
    );
    assert!(results.iter().flatten().any(|r| r.contains("refused")), "some maximum is refused up front");
    assert!(results.iter().flatten().any(|r| r.contains("rendered")), "some maximum renders");
}
