//! The benchmark's statistics: frame times' quantiles, ratios taken per repetition, one median.

use std::fmt;
use std::time::Duration;

use serde::Serialize;

/// The value at quantile `q` of `sorted` (nearest rank, rounded; the upper middle of an even
/// count at 0.5).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

fn sorted(mut values: Vec<f64>) -> Vec<f64> {
    values.sort_by(f64::total_cmp);
    values
}

fn milliseconds(times: &[Duration]) -> Vec<f64> {
    times.iter().map(|d| d.as_secs_f64() * 1e3).collect()
}

/// Minimum, median, 95th percentile and maximum of a set of times, milliseconds.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Stats {
    pub min_ms: f64,
    pub median_ms: f64,
    pub p95_ms: f64,
    pub max_ms: f64,
    pub frames: usize,
}

impl Stats {
    pub fn of(times: &[Duration]) -> Stats {
        let ms = sorted(milliseconds(times));
        let at = |q: f64| quantile(&ms, q);
        Stats { min_ms: at(0.0), median_ms: at(0.5), p95_ms: at(0.95), max_ms: at(1.0), frames: ms.len() }
    }

    pub fn fps(&self) -> f64 {
        1e3 / self.median_ms.max(1e-9)
    }
}

/// A ratio measured once per repetition: its median and interquartile range.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Interval {
    pub median: f64,
    pub q1: f64,
    pub q3: f64,
}

impl Interval {
    pub fn of(values: Vec<f64>) -> Interval {
        let values = sorted(values);
        let at = |q: f64| quantile(&values, q);
        Interval { median: at(0.5), q1: at(0.25), q3: at(0.75) }
    }

    /// The interquartile range is wider than ±10 % of the median: load moved it; no exact number.
    pub fn noisy(&self) -> bool {
        (self.q3 - self.q1) > 0.2 * self.median.abs()
    }
}

/// "1.15 (1.10–1.20)", and " noisy" after it where the range is wide (`noisy`).
impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:.2} ({:.2}–{:.2})", self.median, self.q1, self.q3)?;
        if self.noisy() {
            write!(f, " noisy")?;
        }
        Ok(())
    }
}

/// a[k] ÷ b[k] for each repetition k.
pub fn per_repetition(a: &[Duration], b: &[Duration]) -> Interval {
    Interval::of(a.iter().zip(b).map(|(x, y)| x.as_secs_f64() / y.as_secs_f64().max(1e-12)).collect())
}

/// The benchmark's one median (the upper middle of an even count; 0 for none).
pub fn median(values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    quantile(&sorted(values), 0.5)
}

/// The median of a set of times, in milliseconds.
pub fn median_ms(times: &[Duration]) -> f64 {
    median(milliseconds(times))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_come_from_the_sorted_values() {
        let i = Interval::of(vec![5.0, 1.0, 4.0, 2.0, 3.0]);
        assert_eq!((i.median, i.q1, i.q3), (3.0, 2.0, 4.0));
        assert_eq!(i.to_string(), "3.00 (2.00–4.00) noisy");
        let tight = Interval::of(vec![1.02, 0.98, 1.0, 0.99, 1.01]);
        assert_eq!(tight.to_string(), "1.00 (0.99–1.01)");
        let ms = |v: u64| Duration::from_millis(v);
        let s = Stats::of(&[ms(30), ms(10), ms(20)]);
        assert_eq!((s.min_ms, s.median_ms, s.max_ms, s.frames), (10.0, 20.0, 30.0, 3));
    }

    #[test]
    fn the_median_of_an_even_count_is_its_upper_middle_and_of_none_zero() {
        assert_eq!(median(vec![4.0, 1.0, 3.0, 2.0]), 3.0);
        assert_eq!(median(Vec::new()), 0.0);
        assert_eq!(median_ms(&[Duration::from_millis(7)]), 7.0);
        let r = per_repetition(&[Duration::from_millis(20); 3], &[Duration::from_millis(10); 3]);
        assert_eq!(r.median, 2.0);
    }
}
