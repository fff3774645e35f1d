//! A progress bar on stderr: phase, bar, fraction, step rate and ETA. On a terminal it redraws
//! one line at most 5 times a second; otherwise it prints a plain line every 10 s.

use crate::protocol::Progress;
use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// A rate is shown once the phase has run this long, s (before that it is noise).
const MIN_RATE_SECONDS: f64 = 0.5;

/// The progress printer.
pub struct ProgressBar {
    tty: bool,
    quiet: bool,
    start: Instant,
    phase: String,
    phase_start: Instant,
    last: Instant,
    every: Duration,
}

impl ProgressBar {
    /// A bar on stderr; `quiet` prints nothing.
    pub fn new(quiet: bool) -> Self {
        let tty = std::io::stderr().is_terminal();
        let now = Instant::now();
        ProgressBar { tty, quiet, start: now, phase: String::new(), phase_start: now, last: now - Duration::from_secs(60), every: if tty { Duration::from_millis(200) } else { Duration::from_secs(10) } }
    }

    /// Formats seconds as `1h02m`, `3m05s` or `12s`.
    pub fn hms(s: f64) -> String {
        if !s.is_finite() { return "?".into(); }
        let s = s.max(0.0).round() as u64;
        if s >= 3600 { format!("{}h{:02}m", s / 3600, (s % 3600) / 60) } else if s >= 60 { format!("{}m{:02}s", s / 60, s % 60) } else { format!("{s}s") }
    }

    /// The line for a progress report after `elapsed` seconds in the phase.
    pub fn line(label: &str, p: &Progress, elapsed: f64) -> String {
        let rate = p.steps as f64 / elapsed;
        let rate = if !(elapsed > MIN_RATE_SECONDS) { "-- steps/s".to_string() } else if rate >= 1e3 { format!("{:.1}k steps/s", rate / 1e3) } else { format!("{rate:.0} steps/s") };
        match p.fraction {
            Some(f) => {
                const W: usize = 24;
                let n = ((f.clamp(0.0, 1.0) * W as f64).round() as usize).min(W);
                let eta = if f > 0.0 { elapsed * (1.0 - f) / f } else { f64::INFINITY };
                format!("{label} {:<12} [{}{}] {:5.1}% {rate} ETA {} {}", p.phase, "#".repeat(n), "-".repeat(W - n), 100.0 * f, Self::hms(eta), p.status)
            }
            None => format!("{label} {:<12} step {} {rate} {}", p.phase, p.steps, p.status),
        }
    }

    /// Reports progress for the run `label`.
    pub fn report(&mut self, label: &str, p: &Progress) {
        if self.quiet { return; }
        let now = Instant::now();
        if p.phase != self.phase {
            self.phase = p.phase.to_string();
            self.phase_start = now;
        }
        let finished = p.fraction.is_some_and(|f| f >= 1.0);
        if now.duration_since(self.last) < self.every && !finished { return; }
        self.last = now;
        let line = Self::line(label, p, now.duration_since(self.phase_start).as_secs_f64());
        let mut e = std::io::stderr().lock();
        let _ = if self.tty { write!(e, "\r\x1b[2K{line}") } else { writeln!(e, "{line}") };
        let _ = e.flush();
    }

    /// Ends the current line (terminal only) and prints a message.
    pub fn message(&mut self, msg: &str) {
        if self.quiet { return; }
        let mut e = std::io::stderr().lock();
        let _ = if self.tty { writeln!(e, "\r\x1b[2K{msg}") } else { writeln!(e, "{msg}") };
        self.last = Instant::now() - Duration::from_secs(60);
    }

    /// Wall-clock seconds since the bar was created.
    pub fn elapsed(&self) -> f64 { self.start.elapsed().as_secs_f64() }
}
