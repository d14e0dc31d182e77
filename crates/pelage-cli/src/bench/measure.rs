//! Drawing the benchmark's variants: a renderer and simulation per variant, frames interleaved
//! between them (GPU times where timestamps exist, else wall with the queue drained), and the
//! strand step's substep against a copy of its state.

use std::time::{Duration, Instant};

use pelage::core::fur::dynamics::FurSimulation;
use pelage::core::shader_interface::ShellShading;
use pelage::{Config, FurAssets, GpuContext, Mesh, OffscreenRenderer};

use super::settings::BenchConfig;
use super::stats::median;

/// One variant's renderer and simulation, drawing a frame at a time.
pub struct Runner<'a> {
    ctx: &'a GpuContext,
    config: &'a Config,
    assets: &'a FurAssets,
    offscreen: OffscreenRenderer,
    simulation: FurSimulation,
    step: bool,
    steps: Vec<Duration>,
    /// The shells the last frame drew.
    pub layers: u32,
}

impl<'a> Runner<'a> {
    pub fn new(
        ctx: &'a GpuContext,
        config: &'a Config,
        assets: &'a FurAssets,
        shading: ShellShading,
        step: bool,
    ) -> Result<Runner<'a>, String> {
        let offscreen = OffscreenRenderer::with_shading(ctx, assets, config, shading)?;
        let mut simulation = FurSimulation::new(assets, config)?;
        simulation.settle(config);
        Ok(Runner { ctx, config, assets, offscreen, simulation, step, steps: Vec::new(), layers: 0 })
    }

    /// One frame (after a strand step when stepping): its time, GPU where timestamps exist.
    pub fn frame(&mut self) -> Result<(Duration, bool), String> {
        if self.step {
            let start = Instant::now();
            self.simulation.advance(self.assets, self.config, 1.0 / 60.0);
            self.steps.push(start.elapsed());
        }
        let drawn = self.offscreen.draw(self.ctx, self.assets, self.config, &mut self.simulation)?;
        self.layers = drawn.layers;
        Ok((drawn.gpu.unwrap_or(drawn.wall), drawn.gpu.is_some()))
    }

    /// What front to back is predicted to save of this variant's shell fragments (after a frame).
    pub fn predicted_saving(&self) -> Option<f64> {
        self.offscreen.predicted_saving(self.config)
    }

    /// The strand steps' times so far, taken out.
    pub fn take_steps(&mut self) -> Vec<Duration> {
        std::mem::take(&mut self.steps)
    }

    /// One more frame with the shells' fragments counted.
    pub fn counted_frame(&mut self) -> Result<Option<u64>, String> {
        self.offscreen.count_shell_fragments(self.ctx);
        let drawn = self.offscreen.draw(self.ctx, self.assets, self.config, &mut self.simulation)?;
        Ok(drawn.shell_fragments)
    }
}

/// Draws the variants in turn — a repetition is one frame of each, A B C A B C … — after
/// `warmup` frames each, until `max_frames` repetitions or the time budget (three at least).
/// Returns each variant's times and whether every time was a GPU time.
pub fn interleave<F>(bench: &BenchConfig, variants: &mut [F]) -> Result<(Vec<Vec<Duration>>, bool), String>
where
    F: FnMut() -> Result<(Duration, bool), String>,
{
    for frame in variants.iter_mut() {
        for _ in 0..bench.warmup_frames {
            frame()?;
        }
    }
    let budget = bench.seconds * variants.len() as f32;
    let (start, mut times, mut gpu_timed) = (Instant::now(), vec![Vec::new(); variants.len()], true);
    while times[0].len() < bench.max_frames as usize
        && (times[0].len() < 3 || start.elapsed().as_secs_f32() < budget)
    {
        for (frame, out) in variants.iter_mut().zip(&mut times) {
            let (time, gpu) = frame()?;
            gpu_timed &= gpu;
            out.push(time);
        }
    }
    Ok((times, gpu_timed))
}

/// Draws still (unstepped) variants of one fur in turn (`interleave`): each variant's runner
/// (to read back from) and times.
pub fn interleave_still<'a, const N: usize>(
    (ctx, bench): (&'a GpuContext, &BenchConfig),
    assets: &'a FurAssets,
    configs: [&'a Config; N],
) -> Result<([Runner<'a>; N], Vec<Vec<Duration>>), String> {
    let runners: Vec<Runner> = configs
        .iter()
        .map(|c| Runner::new(ctx, c, assets, ShellShading::Full, false))
        .collect::<Result<_, _>>()?;
    let mut runners: [Runner; N] = runners.try_into().map_err(|_| "one runner per configuration")?;
    let (times, _) = {
        let mut frames: Vec<_> = runners.iter_mut().map(|r| move || r.frame()).collect();
        interleave(bench, &mut frames)?
    };
    Ok((runners, times))
}

/// Seconds of one substep of the case's strands with gravity, gusty wind and rotation all on.
pub fn substep_seconds(mesh: &Mesh, config: &Config) -> f64 {
    use pelage::core::fur::dynamics::{Forcing, StrandSystem};
    use pelage::glam::Vec3;
    let mut strands = StrandSystem::new(mesh, 0.05, Vec3::ZERO, &config.dynamics.wind);
    let forcing = Forcing::benchmark();
    median(
        (0..15)
            .map(|_| {
                let start = Instant::now();
                strands.substep(&config.dynamics, config.dynamics.substep, &forcing);
                start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

/// Seconds to copy the strand state of `strands` strands (72 bytes each: q, dq/dt, n, the rest tip
/// and the gust coefficients, what a substep reads), median of several runs, one thread: the
/// streaming floor P3 compares the substep with.
pub fn memcpy_seconds(strands: usize) -> f64 {
    let bytes = strands.max(1) * 72;
    let source = vec![1u8; bytes];
    let mut target = vec![0u8; bytes];
    target.copy_from_slice(&source); // fault the pages in before timing
    median(
        (0..15)
            .map(|_| {
                let start = Instant::now();
                target.copy_from_slice(std::hint::black_box(&source));
                std::hint::black_box(&target);
                start.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::super::stats::per_repetition;
    use super::*;
    use std::cell::Cell;

    /// A variant whose frame takes `base` ms times the machine's load, which rises with every
    /// frame anyone draws (another job ramping up between the variants).
    fn variant<'a>(base: f64, calls: &'a Cell<u32>) -> impl FnMut() -> Result<(Duration, bool), String> + 'a {
        move || {
            calls.set(calls.get() + 1);
            let load = 1.0 + 0.05 * calls.get() as f64;
            Ok((Duration::from_secs_f64(base * load * 1e-3), true))
        }
    }

    #[test]
    fn interleaved_ratios_ignore_a_load_that_changes_between_variants() {
        let bench = BenchConfig { warmup_frames: 1, max_frames: 20, seconds: 1e6, ..BenchConfig::default() };
        let calls = Cell::new(0);
        let mut variants = [variant(1.2, &calls), variant(1.0, &calls), variant(0.8, &calls)];
        let (times, gpu) = interleave(&bench, &mut variants).unwrap();
        assert!(gpu && times.iter().all(|t| t.len() == 20));
        let p1 = per_repetition(&times[0], &times[1]);
        let p2 = per_repetition(&times[0], &times[2]);
        // Within a repetition the load moves by one step only: the ratios stay within 5 %.
        assert!((p1.median - 1.2).abs() < 0.06 && !p1.noisy(), "{p1:?}");
        assert!((p2.median - 1.5).abs() < 0.08 && !p2.noisy(), "{p2:?}");
        // The same load, one variant after another: the ratio of medians is far off.
        let calls = Cell::new(0);
        let sequential: Vec<f64> = [1.2, 1.0]
            .map(|base| {
                let mut frame = variant(base, &calls);
                let mut t: Vec<f64> = (0..20).map(|_| frame().unwrap().0.as_secs_f64()).collect();
                t.sort_by(f64::total_cmp);
                t[10]
            })
            .into();
        assert!((sequential[0] / sequential[1] - 1.2).abs() > 0.12, "sequential {:?}", sequential);
    }
}
