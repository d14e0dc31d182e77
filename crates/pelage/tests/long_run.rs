//! Memory that stays flat however many frames are drawn: `pelage animate`'s loop —
//! advance the simulation, draw, read back — through the built-in demo scenario (spin, shake,
//! wind) with wet fur and the light's shadow passes on, measured in this process. It grew by
//! 2.4 MB a frame on lavapipe: Mesa 22.3 compiled and kept a new shader variant at each frame for
//! every branch on a uniform alone (the shadow receivers' `enabled`, whether the groom has maps):
//! both are pipeline constants now.

mod common;

use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::fur::scenario::Scenario;
use pelage::core::input::mesh::torus;
use pelage::{Config, FurAssets, OffscreenRenderer};

/// This process's resident memory, in MiB (Linux), or None where /proc is not there.
fn resident_mib() -> Option<f64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: f64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096.0 / (1 << 20) as f64)
}

#[test]
fn memory_after_300_frames_is_within_a_few_mb_of_memory_after_30() {
    let Some(ctx) = common::gpu() else { return };
    let Some(start) = resident_mib() else {
        eprintln!("skipping: no /proc/self/statm to measure memory with");
        return;
    };
    let mut config = Config::default();
    (config.output.width, config.output.height) = (48, 36);
    config.fur.layers = 8;
    config.scenario = Scenario::demo();
    config.wetness.initial_rain = 1.0;
    assert!(config.shadows.enabled, "the shadow passes are part of what is measured");
    let assets = FurAssets::prepare(torus(&config.torus).unwrap(), &config).unwrap();
    let mut offscreen = OffscreenRenderer::new(ctx, &assets, &config).unwrap();
    let mut simulation = FurSimulation::new(&assets, &config).unwrap();
    simulation.settle(&config);
    let mut frames = Vec::new();
    // Resident memory after every frame: it swings by one 12.6 MiB block from frame to frame (a
    // buffer released and taken again), so each end of the run is judged by its least over ten frames.
    let mut resident = Vec::new();
    for frame in 0..300 {
        if frame > 0 {
            simulation.advance(&assets, &config, 1.0 / 30.0);
        }
        let (rgba, _) = offscreen.render(ctx, &assets, &config, &mut simulation).unwrap();
        if frame % 100 == 0 {
            frames.push(rgba);
        }
        resident.push(resident_mib().unwrap());
    }
    let least = |range: std::ops::Range<usize>| resident[range].iter().copied().fold(f64::MAX, f64::min);
    let (after_30, after_300) = (least(20..30), least(290..300));
    let every_tenth: Vec<u32> = resident.iter().step_by(10).map(|m| m.round() as u32).collect();
    eprintln!("resident: start {start:.1} MiB, after 30 frames {after_30:.1}, after 300 {after_300:.1}");
    eprintln!("every tenth frame, MiB: {every_tenth:?}");
    // The run animates: the frames differ (the test measures a moving, raining scene).
    assert!(frames.windows(2).all(|w| w[0] != w[1]), "the demo scenario moves the torus");
    assert!(
        after_300 - after_30 < 8.0,
        "memory grew by {:.1} MiB from frame 30 to frame 300 ({:.2} MiB a frame); every tenth frame: {every_tenth:?}",
        after_300 - after_30,
        (after_300 - after_30) / 270.0
    );
}
