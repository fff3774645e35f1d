//! Running the external programs. A missing program is an error that names it.

use crate::error::{Error, Result};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Finds `program` on PATH, or an error naming it.
pub fn require(program: &str) -> Result<std::path::PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    for dir in std::env::split_paths(&path) {
        let p = dir.join(program);
        if p.is_file() {
            return Ok(p);
        }
    }
    Err(Error::CodeMissing { program: program.to_string() })
}

/// Runs `program args…` in `dir` on one core, with stdout and stderr captured to
/// `<dir>/<log>`; returns the wall time in seconds, or an error with the log's tail.
pub fn run_logged(program: &str, args: &[&str], dir: &Path, log: &str) -> Result<f64> {
    let exe = require(program)?;
    let log_path = dir.join(log);
    let file = std::fs::File::create(&log_path).map_err(|e| Error::io(&log_path, e))?;
    let err = file.try_clone().map_err(|e| Error::io(&log_path, e))?;
    eprintln!("crosscheck:   {program} {} in {} (log {log}) ...", args.join(" "), dir.display());
    let t0 = Instant::now();
    let status = Command::new(exe)
        .args(args)
        .current_dir(dir)
        .env("OMP_NUM_THREADS", "1")
        .stdout(file)
        .stderr(err)
        .status()
        .map_err(|source| Error::CodeStart { program: program.to_string(), source })?;
    let secs = t0.elapsed().as_secs_f64();
    eprintln!("crosscheck:   {program} finished in {secs:.1} s ({status})");
    if !status.success() {
        let text = std::fs::read_to_string(&log_path).unwrap_or_default();
        let tail: Vec<&str> = text.lines().rev().take(15).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        return Err(Error::CodeFailed { program: program.to_string(), status, dir: dir.to_path_buf(), log_tail: tail.join("\n") });
    }
    Ok(secs)
}
