//! A progress bar on stderr for long work: done/total, rate and ETA. On a terminal it redraws one
//! line; elsewhere (logs, CI) it prints a line every tenth of the way.

use std::io::{IsTerminal, Write};
use std::time::Instant;

pub struct Progress {
    label: &'static str,
    what: &'static str,
    total: usize,
    start: Instant,
    terminal: bool,
    last_tenth: usize,
}

impl Progress {
    pub fn new(what: &'static str, total: usize) -> Progress {
        Progress::labelled("", what, total)
    }

    /// A bar whose line starts with `label` (a stage name).
    pub fn labelled(label: &'static str, what: &'static str, total: usize) -> Progress {
        Progress {
            label,
            what,
            total,
            start: Instant::now(),
            terminal: std::io::stderr().is_terminal(),
            last_tenth: 0,
        }
    }

    pub fn update(&mut self, done: usize) {
        let seconds = self.start.elapsed().as_secs_f64();
        let rate = done as f64 / seconds.max(1e-9);
        let eta = (self.total - done) as f64 / rate.max(1e-9);
        let width = 30;
        let filled = done * width / self.total.max(1);
        let bar: String = (0..width)
            .map(|i| {
                if i < filled {
                    '='
                } else if i == filled {
                    '>'
                } else {
                    ' '
                }
            })
            .collect();
        let line = format!(
            "{}[{bar}] {done}/{} {}  {rate:.1} {}/s  ETA {eta:.0} s",
            self.label, self.total, self.what, self.what
        );
        let tenth = done * 10 / self.total.max(1);
        let mut err = std::io::stderr();
        if self.terminal {
            let _ = write!(err, "\r{line}");
            if done == self.total {
                let _ = writeln!(err);
            }
        } else if tenth > self.last_tenth || done == self.total {
            self.last_tenth = tenth;
            let _ = writeln!(err, "{line}");
        }
        let _ = err.flush();
    }
}

/// Progress of a multi-stage load (unwrapping): silent for steps that finish within a second,
/// then a bar per stage (a running count where the stage's total is unknown).
pub struct StepBar {
    state: std::sync::Mutex<StepState>,
}

struct StepState {
    stage: &'static str,
    since: Instant,
    bar: Option<Progress>,
}

impl StepBar {
    pub fn new() -> StepBar {
        StepBar { state: std::sync::Mutex::new(StepState { stage: "", since: Instant::now(), bar: None }) }
    }

    pub fn report(&self, step: pelage::core::input::mesh::LoadStep) {
        let mut state = self.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if state.stage != step.stage {
            *state = StepState { stage: step.stage, since: Instant::now(), bar: None };
        }
        if state.since.elapsed().as_secs_f32() < 1.0 {
            return;
        }
        match step.total {
            Some(total) => {
                let since = state.since;
                // The bar appears a second late; its rate counts from the stage's start.
                let bar = state.bar.get_or_insert_with(|| Progress {
                    start: since,
                    ..Progress::labelled(step.stage, step.unit, total)
                });
                bar.update(step.done.min(total));
            }
            None if std::io::stderr().is_terminal() => {
                eprint!("\r{}{} {} …", step.stage, step.done, step.unit);
            }
            None if state.bar.is_none() => {
                eprintln!("{}…", step.stage);
                state.bar = Some(Progress::new(step.unit, 0));
            }
            None => {}
        }
    }
}
