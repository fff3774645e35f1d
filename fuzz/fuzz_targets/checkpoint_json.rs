//! Fuzz target: the checkpoint loader (`src/checkpoint.rs`, `from_json`) and the first steps of
//! the world it restores.
//!
//! Checks: no panic; every rejection is an `Err` with a message; a restored world either steps
//! or stops with a `StepError`, and re-serialises to a checkpoint that restores it (exact
//! round trip). The corpus keeps a checkpoint with `mass` shorter than `pos`, which loaded and
//! then panicked in the step before `World::validate_restored` (now refused naming `mass`).

#![no_main]

use curvdem_lab::checkpoint::{from_json, to_json};
use curvdem_fuzz::assert_named;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut w = match from_json(text) {
        Ok(w) => w,
        Err(e) => return assert_named(&e.to_string(), "from_json"),
    };
    let json = to_json(&w).unwrap_or_else(|e| panic!("restored world does not serialise: {e}"));
    let again = from_json(&json).unwrap_or_else(|e| panic!("a checkpoint written from a restored world does not load: {e}"));
    assert_eq!(to_json(&again).ok(), Some(json), "checkpoint round trip changed the world");
    if let Err(e) = w.step(2) {
        assert_named(&e.to_string(), "step");
    }
});
