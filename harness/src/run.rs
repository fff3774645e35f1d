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

/// Whether [`memo`] reuses the outputs of an identical earlier run (off by default: a plain
/// `curvdem crosscheck` always runs the programs).
static REUSE_IDENTICAL_RUNS: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Turns on (or off) the reuse of identical external runs for this process: the perturbation
/// study ([`crate::perturb::study`]) runs the suite once per curvdem variant, and YADE's and
/// LIGGGHTS's decks, which do not depend on curvdem's variant, then run once.
pub fn set_reuse_identical_runs(on: bool) {
    REUSE_IDENTICAL_RUNS.store(on, std::sync::atomic::Ordering::Relaxed);
}

/// FNV-1a (64 bit) of `bytes`: the key of a deck in [`memo`].
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Runs `run` (an external program on the deck already written as `<dir>/<file>`) and records
/// its success in `<dir>/<file>.done` (the deck's FNV-1a hash and the wall time). When reuse is
/// on ([`set_reuse_identical_runs`]) and that record matches the deck byte for byte, the
/// program is not run again: its outputs beside the deck are those of the same deck (the
/// data files a deck reads are written from the same inputs) and the recorded wall time is
/// returned. A failed run leaves no record.
pub fn memo(dir: &Path, file: &str, run: impl FnOnce() -> Result<f64>) -> Result<f64> {
    let deck = dir.join(file);
    let bytes = std::fs::read(&deck).map_err(|e| Error::io(&deck, e))?;
    let key = format!("{:016x}", fnv1a(&bytes));
    let marker = dir.join(format!("{file}.done"));
    if REUSE_IDENTICAL_RUNS.load(std::sync::atomic::Ordering::Relaxed) {
        if let Ok(text) = std::fs::read_to_string(&marker) {
            let mut it = text.split_whitespace();
            if it.next() == Some(key.as_str()) {
                if let Some(secs) = it.next().and_then(|s| s.parse::<f64>().ok()) {
                    eprintln!("crosscheck:   {file} in {}: same deck as the recorded run, outputs reused", dir.display());
                    return Ok(secs);
                }
            }
        }
    }
    let _ = std::fs::remove_file(&marker);
    let secs = run()?;
    std::fs::write(&marker, format!("{key} {secs:e}\n")).map_err(|e| Error::io(&marker, e))?;
    Ok(secs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memo_reuses_only_an_identical_deck_and_only_when_asked() {
        let dir = std::env::temp_dir().join(format!("curvdem-memo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("a.in"), "deck 1").unwrap();
        let mut runs = 0;
        let go = |runs: &mut i32| memo(&dir, "a.in", || { *runs += 1; Ok(1.5) }).unwrap();
        go(&mut runs);
        go(&mut runs); // reuse off: runs again
        assert_eq!(runs, 2);
        set_reuse_identical_runs(true);
        assert_eq!(go(&mut runs), 1.5); // same deck: the recorded time, no run
        assert_eq!(runs, 2);
        std::fs::write(dir.join("a.in"), "deck 2").unwrap();
        go(&mut runs); // another deck: runs
        set_reuse_identical_runs(false);
        assert_eq!(runs, 3);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
