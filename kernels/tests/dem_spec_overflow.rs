//! Particle constructors refuse masses and inertias that overflow, instead of returning them.

use curvdem_kernels::dem::{ParticleSpec, PAPER_DENSITY};
use curvdem_kernels::{Error, Vec3};

/// Found by the `particles_csv` fuzz target (`fuzz/corpus/particles_csv/sphere-mass-overflow`):
/// a sphere of radius 1e110 m got mass = inf from `ParticleSpec::sphere` (the radius and the
/// density are each valid; their product is not), refused only later by `World::add_particle`.
/// Catches `Ok` with an infinite (or zero) mass or inertia.
#[test]
fn sphere_mass_and_inertia_overflow_are_named() {
    match ParticleSpec::sphere(1e110, Vec3::ZERO, PAPER_DENSITY) {
        Err(Error::InvalidParameter { name: "mass", value, .. }) => assert!(value.is_infinite()),
        other => panic!("expected an error naming mass, got {other:?}"),
    }
    // Mass finite (10 · 4.2e300 kg), inertia 2/5 m r² overflows.
    match ParticleSpec::sphere(1e100, Vec3::ZERO, 10.0) {
        Err(Error::InvalidParameter { name: "inertia", value, .. }) => assert!(value.is_infinite()),
        other => panic!("expected an error naming inertia, got {other:?}"),
    }
    // Underflow to zero mass.
    match ParticleSpec::sphere(1e-110, Vec3::ZERO, 1e-300) {
        Err(Error::InvalidParameter { name: "mass", value, .. }) => assert_eq!(value, 0.0),
        other => panic!("expected an error naming mass, got {other:?}"),
    }
    let ok = ParticleSpec::sphere(3e-4, Vec3::ZERO, PAPER_DENSITY).unwrap();
    assert!(ok.mass > 0.0 && ok.mass.is_finite() && ok.inertia.x > 0.0 && ok.inertia.x.is_finite());
}
