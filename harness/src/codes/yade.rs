//! YADE (Debian `yade`, 2023.02a): finding the program and running a generated script
//! (`yade -n [-j THREADS] -x SCRIPT`, no GUI, the script's own exit ends the run).
//!
//! Numbers go into the scripts in Rust's shortest round-trip form and come back through
//! Python's `repr`, so no digit is lost either way.

use crate::error::{Error, Result};
use std::path::Path;

/// The program's name on PATH.
pub const PROGRAM: &str = "yade";

/// Finds YADE on PATH, or an error naming it.
pub fn require() -> Result<std::path::PathBuf> {
    crate::run::require(PROGRAM)
}

/// Writes `script` to `<dir>/<file>` and runs it, output captured to `<dir>/<log>`; `threads`
/// is YADE's `-j` (its own default when `None`). Returns the wall time, s.
pub fn run_script(dir: &Path, file: &str, script: &str, log: &str, threads: Option<&str>) -> Result<f64> {
    std::fs::write(dir.join(file), script).map_err(|e| Error::io(&dir.join(file), e))?;
    let mut args = vec!["-n"];
    if let Some(j) = threads {
        args.extend(["-j", j]);
    }
    args.extend(["-x", file]);
    crate::run::memo(dir, file, || crate::run::run_logged(PROGRAM, &args, dir, log))
}
