//! Fuzz target: the laboratory scene (`src/lab/triaxial.rs`, `Scene::from_toml`, which
//! validates): TOML text → scene → kernel parameters of every model it names.
//!
//! Checks: no panic; every rejection is an `Err` with a message; an accepted scene gives
//! kernel parameters that the kernel accepts for each of its models (a scene that validates
//! but cannot run would be a setting checked too late), and its TOML form parses back to the
//! same scene (no setting silently lost on the way out).

#![no_main]

use curvdem_lab::triaxial::TriaxialScene;
use curvdem_fuzz::assert_named;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let scene = match TriaxialScene::from_toml(text) {
        Ok(s) => s,
        Err(e) => return assert_named(&e.to_string(), "from_toml"),
    };
    for &m in &scene.models {
        if let Err(e) = scene.params(m).validate() {
            panic!("scene accepted, but the kernel refuses the parameters of {m:?}: {e}");
        }
    }
    let back = TriaxialScene::from_toml(&scene.to_toml()).unwrap_or_else(|e| panic!("accepted scene does not re-read from its own TOML: {e}"));
    assert_eq!(back, scene, "scene changed through its TOML form");
});
