//! Fuzz target: the scene file of `curvdem run` (`src/scene.rs`): TOML text → `RunScene` →
//! parameters → world (walls, particles, wall control) → time step → one step.
//!
//! Checks: no panic anywhere on that path; every rejection is an `Err` with a message (the
//! decoders return `curvdem_lab::Error`: a non-empty message is the named error); an accepted
//! scene builds a world whose state is finite and whose first step either runs or stops with
//! a `StepError` (never a panic, never a non-finite state).
//!
//! Resource bounds of the harness (not of the decoder): a particle CSV is read only from
//! `reference/scenes/superellipsoids_8.csv` (any other path is skipped: the fuzzer must not
//! read arbitrary files), and grids are built only up to 512 particles.

#![no_main]

use curvdem_lab::scene::RunScene;
use curvdem_fuzz::assert_named;
use libfuzzer_sys::fuzz_target;

/// The only particle CSV a fuzzed scene may name (relative to `reference/scenes/`).
const SEED_CSV: &str = "superellipsoids_8.csv";
/// Largest grid built per input.
const MAX_GRID: usize = 512;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let scene: RunScene = match toml::from_str(text) {
        Ok(s) => s,
        Err(e) => return assert_named(&e.to_string(), "toml"),
    };
    if let Err(e) = scene.params() {
        return assert_named(&e.to_string(), "params");
    }
    if let Some(csv) = &scene.particles.csv {
        if csv.as_os_str() != SEED_CSV {
            return;
        }
    }
    if let Some(g) = &scene.particles.grid {
        if g.n.iter().try_fold(1usize, |a, &n| a.checked_mul(n)).map_or(true, |c| c > MAX_GRID) {
            return;
        }
    }
    let base = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../reference/scenes"));
    let mut w = match scene.build(base) {
        Ok(w) => w,
        Err(e) => return assert_named(&e.to_string(), "build"),
    };
    if let Err(e) = scene.set_dt(&mut w) {
        return assert_named(&e.to_string(), "set_dt");
    }
    assert!(w.dt() > 0.0 && w.dt().is_finite(), "accepted scene with dt = {}", w.dt());
    assert!(w.positions().iter().all(|p| p.is_finite()), "accepted scene with a non-finite position");
    match w.step(1) {
        Ok(_) => assert!(w.positions().iter().all(|p| p.is_finite()), "a step that succeeded left a non-finite position"),
        Err(e) => assert_named(&e.to_string(), "step"),
    }
});
