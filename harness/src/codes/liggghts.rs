//! LIGGGHTS (Debian `liggghts`, 3.8.0): finding the program and running a generated deck
//! (`liggghts -in DECK -log none`; the screen output goes to the run's log).
//!
//! Traps every deck handles: `hard_particles yes` is needed for Young's moduli above 1e9 Pa in
//! SI; numbers are written as literals in Rust's shortest round-trip form (LIGGGHTS' variable
//! substitution keeps only 15 digits); dumps are written with `%.17g`.

use std::path::Path;

/// The program's name on PATH.
pub const PROGRAM: &str = "liggghts";

/// Finds LIGGGHTS on PATH, or an error naming it.
pub fn require() -> Result<std::path::PathBuf, String> {
    crate::run::require(PROGRAM)
}

/// Writes `deck` to `<dir>/<file>` and runs it, screen output captured to `<dir>/<log>`.
/// Returns the wall time, s.
pub fn run_deck(dir: &Path, file: &str, deck: &str, log: &str) -> Result<f64, String> {
    std::fs::write(dir.join(file), deck).map_err(|e| e.to_string())?;
    run_written_deck(dir, file, log)
}

/// Runs a deck already written as `<dir>/<file>` (with its data files beside it).
pub fn run_written_deck(dir: &Path, file: &str, log: &str) -> Result<f64, String> {
    crate::run::run_logged(PROGRAM, &["-in", file, "-log", "none"], dir, log)
}
