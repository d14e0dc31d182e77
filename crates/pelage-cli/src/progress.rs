//! A progress bar on stderr for long work: done/total, rate and ETA. On a terminal it redraws one
//! line; elsewhere (logs, CI) it prints a line every tenth of the way.

use std::io::{IsTerminal, Write};
use std::time::Instant;

pub struct Progress {
    what: &'static str,
    total: usize,
    start: Instant,
    terminal: bool,
    last_tenth: usize,
}

impl Progress {
    pub fn new(what: &'static str, total: usize) -> Progress {
        Progress {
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
        let line =
            format!("[{bar}] {done}/{} {}  {rate:.1} {}/s  ETA {eta:.0} s", self.total, self.what, self.what);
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
