//! Studies of accuracy against cost at the level of a whole triaxial test (`curvdem study`):
//! one specimen prepared once, sheared again with one choice varied, each curve compared with
//! a reference run of the same specimen. Measured in one run on one machine; the costs are the
//! thread's CPU time ([`cpu_seconds`]), so that other processes on the machine do not enter.

pub mod dt;
pub mod method;
pub mod scaling;
pub mod solver;

/// CPU time of the calling thread, s: the first field of `/proc/thread-self/schedstat` (ns on
/// the CPU, Linux); where that file is missing, `None` (the caller falls back to wall time).
pub fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// A clock of CPU time (wall time where CPU time is not available).
#[derive(Clone, Copy, Debug)]
pub struct CpuClock {
    cpu0: Option<f64>,
    wall0: std::time::Instant,
}

impl CpuClock {
    /// Starts the clock.
    pub fn start() -> Self { CpuClock { cpu0: cpu_seconds(), wall0: std::time::Instant::now() } }
    /// Seconds since [`Self::start`]: CPU time of this thread, or wall time.
    pub fn seconds(&self) -> f64 {
        match (self.cpu0, cpu_seconds()) {
            (Some(a), Some(b)) => b - a,
            _ => self.wall0.elapsed().as_secs_f64(),
        }
    }
}
