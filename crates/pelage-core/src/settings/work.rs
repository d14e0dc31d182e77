//! How long a configuration's up-front work will take, estimated before it starts: the fur
//! geometry texture, the raindrops of the initial shower and the scenario's rain, and the
//! procedural torus' mesh. Absurd requests are refused with the estimate (`Config::validate`);
//! long ones are announced.

use crate::fur::scenario::Event;
use crate::settings::config::Config;

/// Texel updates per second drawing the fur texture, and droplets blended per second, measured
/// on a busy 2-core machine (debug build; a release build is faster).
const TEXTURE_WORK_PER_SECOND: f64 = 5e6;
const DROPS_PER_SECOND: f64 = 3e5;
/// Torus triangles prepared per second (frames, thickness, charts, upload): 2000 × 2000 segments,
/// 8 M triangles, took 63 s here.
const TRIANGLES_PER_SECOND: f64 = 1.3e5;

/// Work estimated to take longer than this is refused.
pub const MAX_SECONDS: f64 = 600.0;

/// Each up-front job with its estimated seconds, and the keys that size it.
pub fn estimates(config: &Config) -> Vec<(&'static str, f64)> {
    let t = &config.fur.texture;
    let strand_texels = std::f64::consts::PI * (t.root_radius as f64 + 1.0).powi(2);
    let texture = (t.density as f64 * strand_texels + (t.size as f64).powi(2)) * config.fur.layers as f64;
    let w = &config.wetness;
    let scenario_drops: f64 = config
        .scenario
        .events
        .iter()
        .map(|e| match e {
            Event::Rain { start, end, rate } => {
                rate.unwrap_or(w.rain.rate) as f64 * (end - start).max(0.0) as f64
            }
            _ => 0.0,
        })
        .sum();
    let drops = w.rain.rate as f64 * w.initial_rain as f64 + scenario_drops;
    // A mesh file's size is known once it is read; the torus' from its segments.
    let torus = match config.mesh {
        None => 2.0 * config.torus.major_segments as f64 * config.torus.minor_segments as f64,
        Some(_) => 0.0,
    };
    vec![
        (
            "the fur texture (fur.texture.size, density, root_radius × fur.layers)",
            texture / TEXTURE_WORK_PER_SECOND,
        ),
        ("the rain (wetness.rain.rate × wetness.initial_rain and rain events)", drops / DROPS_PER_SECOND),
        ("the torus (torus.major_segments × torus.minor_segments)", torus / TRIANGLES_PER_SECOND),
    ]
}

/// The refusal for work past `MAX_SECONDS`, naming what asks for it and the estimate.
pub fn check(config: &Config) -> Result<(), String> {
    match estimates(config).into_iter().find(|(_, s)| *s > MAX_SECONDS) {
        Some((what, seconds)) => Err(format!(
            "{what} would take about {} here (at most {MAX_SECONDS:.0} s is allowed); lower those values",
            duration(seconds)
        )),
        None => Ok(()),
    }
}

/// "3.2 h", "12 min", "40 s".
pub fn duration(seconds: f64) -> String {
    if seconds >= 5400.0 {
        format!("{:.1} h", seconds / 3600.0)
    } else if seconds >= 120.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{seconds:.0} s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absurd_work_is_refused_with_an_estimate_and_defaults_are_quick() {
        let config = Config::default();
        assert!(estimates(&config).iter().all(|(_, s)| *s < 1.0), "{:?}", estimates(&config));
        let mut rain = config.clone();
        (rain.wetness.rain.rate, rain.wetness.initial_rain) = (1e6, 3600.0);
        let error = check(&rain).unwrap_err();
        assert!(error.contains("wetness.rain.rate") && error.contains(" h "), "{error}");
        let mut texture = config.clone();
        (texture.fur.texture.size, texture.fur.texture.density, texture.fur.layers) = (2048, 1_000_000, 256);
        assert!(check(&texture).unwrap_err().contains("fur texture"));
        let mut torus = config.clone();
        (torus.torus.major_segments, torus.torus.minor_segments) = (20_000, 20_000);
        assert!(check(&torus).unwrap_err().contains("torus.major_segments"), "800 M triangles");
        let mut scenario = config;
        scenario.scenario.events.push(Event::Rain { start: 0.0, end: 3000.0, rate: Some(1e5) });
        assert!(check(&scenario).is_err(), "rain events count too");
    }
}
