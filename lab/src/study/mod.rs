//! Studies of accuracy against cost at the level of a whole triaxial test (`curvdem study`):
//! one specimen prepared once, sheared again with one choice varied, each curve compared with
//! a reference run of the same specimen. Measured in one run on one machine; the costs are the
//! thread's CPU time ([`cpu_seconds`]), so that other processes on the machine do not enter.

use std::path::{Path, PathBuf};

use curvdem_output::plot::Chart;

use crate::error::{Error, Result};
use crate::io_util::write_atomic;

pub mod dt;
pub mod method;
pub mod models;
pub mod scaling;
pub mod solver;
pub mod stability;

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

/// Writes a study's outputs into `dir` (created if missing), each atomically: its CSV tables
/// (file name, bytes) and then its charts as SVG. Returns the paths in the order written.
pub fn write_outputs(dir: &Path, tables: Vec<(&str, Vec<u8>)>, charts: Vec<(&'static str, Chart)>) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io("creating", dir, e))?;
    let mut written = Vec::with_capacity(tables.len() + charts.len());
    let svgs = charts.into_iter().map(|(name, c)| (name, c.to_svg().into_bytes()));
    for (name, bytes) in tables.into_iter().chain(svgs) {
        let p = dir.join(name);
        write_atomic(&p, &bytes).map_err(Error::Write)?;
        written.push(p);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use curvdem_output::plot::{Axis, Series, Style};

    /// Every table and chart lands in `dir` with its bytes, tables first, and the paths come
    /// back in that order. Fails for a table or chart left out, written under another name or
    /// with other bytes (e.g. the chart's title in place of its SVG).
    #[test]
    fn write_outputs_writes_tables_then_charts() {
        let dir = std::env::temp_dir().join(format!("curvdem-study-write-{}", std::process::id()));
        let chart = Chart::new("t", Axis::linear("x"), Axis::linear("y")).with(Series::new("s", vec![(0.0, 1.0), (1.0, 2.0)], Style::LinePoints));
        let svg = chart.to_svg();
        let paths = write_outputs(&dir, vec![("a.csv", b"x\n1\n".to_vec()), ("b.csv", b"y\n".to_vec())], vec![("c.svg", chart)]).unwrap();
        let names: Vec<_> = paths.iter().map(|p| p.file_name().unwrap().to_str().unwrap().to_string()).collect();
        assert_eq!(names, ["a.csv", "b.csv", "c.svg"]);
        assert_eq!(std::fs::read(dir.join("a.csv")).unwrap(), b"x\n1\n");
        assert_eq!(std::fs::read(dir.join("b.csv")).unwrap(), b"y\n");
        assert_eq!(std::fs::read_to_string(dir.join("c.svg")).unwrap(), svg);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
