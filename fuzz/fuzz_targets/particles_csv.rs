//! Fuzz target: the particle CSV reader of scenes (`src/scene.rs`, `read_particles_csv`).
//!
//! Input: the first byte picks the density (valid, zero, negative, NaN, infinite, huge), the
//! rest is the CSV text, written to a per-process scratch file (the reader takes a path).
//! Checks: no panic; every rejection is an `Err` with a message; every accepted particle has
//! a finite centre, a unit orientation, and a finite positive mass and inertia (no silent
//! overflow of `ρ V`).

#![no_main]

use curvdem_lab::scene::read_particles_csv;
use curvdem_fuzz::assert_named;
use libfuzzer_sys::fuzz_target;

const DENSITIES: [f64; 6] = [2650e6, 0.0, -1.0, f64::NAN, f64::INFINITY, 1e300];

fuzz_target!(|data: &[u8]| {
    let Some((&d, csv)) = data.split_first() else { return };
    let density = DENSITIES[d as usize % DENSITIES.len()];
    let path = scratch_dir().join(format!("curvdem-fuzz-particles-{}.csv", std::process::id()));
    std::fs::write(&path, csv).expect("scratch file");
    match read_particles_csv(&path, density) {
        Ok(specs) => {
            for (row, s) in specs.iter().enumerate() {
                assert!(s.position.is_finite(), "row {}: centre {:?}", row + 1, s.position);
                assert!((s.orientation.norm() - 1.0).abs() <= 1e-12, "row {}: orientation {:?}", row + 1, s.orientation);
                assert!(s.mass > 0.0 && s.mass.is_finite(), "row {}: mass {} (density {density})", row + 1, s.mass);
                let i = s.inertia;
                assert!([i.x, i.y, i.z].iter().all(|v| *v > 0.0 && v.is_finite()), "row {}: inertia {i:?} (density {density})", row + 1);
            }
        }
        Err(e) => assert_named(&e.to_string(), "read_particles_csv"),
    }
});

/// A memory-backed directory when there is one (`/dev/shm`): a file write per input is most of
/// this target's cost on a disk-backed `/tmp`.
fn scratch_dir() -> std::path::PathBuf {
    let shm = std::path::Path::new("/dev/shm");
    if shm.is_dir() { shm.to_path_buf() } else { std::env::temp_dir() }
}
