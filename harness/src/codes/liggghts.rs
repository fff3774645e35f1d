//! LIGGGHTS (Debian `liggghts`, 3.8.0): finding the program and running a generated deck
//! (`liggghts -in DECK -log none`; the screen output goes to the run's log).
//!
//! Traps every deck handles: `hard_particles yes` is needed for Young's moduli above 1e9 Pa in
//! SI; numbers are written as literals in Rust's shortest round-trip form (LIGGGHTS' variable
//! substitution keeps only 15 digits); dumps are written with `%.17g`.

use crate::error::{Error, Result};
use std::path::Path;

/// The program's name on PATH.
pub const PROGRAM: &str = "liggghts";

/// Finds LIGGGHTS on PATH, or an error naming it.
pub fn require() -> Result<std::path::PathBuf> {
    crate::run::require(PROGRAM)
}

/// Writes `deck` to `<dir>/<file>` and runs it, screen output captured to `<dir>/<log>`.
/// Returns the wall time, s.
pub fn run_deck(dir: &Path, file: &str, deck: &str, log: &str) -> Result<f64> {
    std::fs::write(dir.join(file), deck).map_err(|e| Error::io(&dir.join(file), e))?;
    run_written_deck(dir, file, log)
}

/// Runs a deck already written as `<dir>/<file>` (with its data files beside it).
pub fn run_written_deck(dir: &Path, file: &str, log: &str) -> Result<f64> {
    crate::run::memo(dir, file, || crate::run::run_logged(PROGRAM, &["-in", file, "-log", "none"], dir, log))
}

/// One frame of a `dump custom` file: its time step and one row of numbers per atom.
#[derive(Clone, Debug, PartialEq)]
pub struct DumpFrame {
    /// The frame's time step.
    pub step: u64,
    /// The atom rows, in the file's order, each with the dump's columns.
    pub rows: Vec<Vec<f64>>,
}

/// Parses a `dump custom` file whose atom columns begin with `columns` (e.g. `"id x vx"`):
/// every frame in the file's order, with as many rows as its `NUMBER OF ATOMS`, each row of
/// exactly as many numbers as `columns` names. Errors name the truncation, the columns found or
/// the row.
pub fn parse_dump(text: &str, columns: &str) -> Result<Vec<DumpFrame>> {
    let want = format!("ITEM: ATOMS {columns}");
    let ncol = columns.split_whitespace().count();
    let mut frames = Vec::new();
    let mut lines = text.lines();
    while let Some(l) = lines.next() {
        if !l.starts_with("ITEM: TIMESTEP") {
            continue;
        }
        let step: u64 = lines.next().ok_or_else(|| Error::parse("dump", "truncated after TIMESTEP"))?.trim().parse().map_err(|e| Error::number("dump timestep", e))?;
        let _ = lines.next(); // ITEM: NUMBER OF ATOMS
        let n: usize = lines.next().ok_or_else(|| Error::parse("dump", "truncated"))?.trim().parse().map_err(|e| Error::number("dump atom count", e))?;
        for _ in 0..4 {
            lines.next(); // box bounds header + 3 lines
        }
        let head = lines.next().ok_or_else(|| Error::parse("dump", "truncated before ATOMS"))?;
        if !head.starts_with(&want) {
            return Err(Error::parse("dump", format!("unexpected columns `{head}`")));
        }
        let mut rows = Vec::with_capacity(n);
        for _ in 0..n {
            let row = lines.next().ok_or_else(|| Error::parse("dump", "truncated frame"))?;
            let v: Vec<f64> = row.split_whitespace().map(str::parse).collect::<Result<_, _>>().map_err(|e| Error::number(format!("dump row `{row}`"), e))?;
            if v.len() != ncol {
                return Err(Error::parse(format!("dump row `{row}`"), format!("expected {ncol} columns")));
            }
            rows.push(v);
        }
        frames.push(DumpFrame { step, rows });
    }
    Ok(frames)
}
