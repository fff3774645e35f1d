//! Degenerate pairs inside a step: two particles at the same centre are an error of the step
//! naming both particles and the degenerate quantity, never a run that finds no contact.

use curvdem_kernels::dem::{Other, ParticleSpec, Params, StepError, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Error, Quat, Vec3};

const R: f64 = 3e-4;

fn world(model: ContactLaw) -> World { World::new(Params { model, ..Params::default() }, Vec3::splat(-1e-2), Vec3::splat(1e-2)).unwrap() }

/// The step's error for a world whose particles 1 and 2 share a centre (particle 0 is apart).
fn coincident_error(mut w: World) -> StepError {
    w.set_dt_fraction(0.1).unwrap();
    match w.step(10) {
        Ok(s) => panic!("coincident particles stepped without error: {s:?}"),
        Err(e) => e,
    }
}

fn assert_names_the_pair(e: &StepError) {
    match e {
        StepError::Kernel { step: 0, particle: 1, other: Some(Other::Particle { j: 2, .. }), error: Error::Degenerate { value, .. }, .. } => {
            assert_eq!(*value, 0.0);
        }
        e => panic!("expected a kernel error naming particles 1 and 2 with Error::Degenerate, got {e:?}"),
    }
    let msg = e.to_string();
    assert!(msg.contains("particle 1") && msg.contains("particle 2") && msg.contains("centre distance"), "{msg}");
}

/// Before: `contact_sphere_sphere` returned `None` at distance 0 and the step ran on with no
/// contact (the run finished, "contacts 0"). Catches that (the step returns `Ok`), and an
/// error without the pair or of another kind (`Unsupported`, `InvalidParameter`).
#[test]
fn coincident_spheres_are_a_step_error_naming_both() {
    let mut w = world(ContactLaw::LinearSpring(LinearSpring::LS2));
    let c = Vec3::new(1e-3, 0.0, 0.0);
    w.add_particle(ParticleSpec::sphere(R, Vec3::new(-1e-3, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
    w.add_particle(ParticleSpec::sphere(R, c, PAPER_DENSITY).unwrap()).unwrap();
    w.add_particle(ParticleSpec::sphere(0.5 * R, c, PAPER_DENSITY).unwrap()).unwrap();
    assert_names_the_pair(&coincident_error(w));
}

/// Before: the common-normal solve started from body i's x axis and reported a "contact"
/// (`curvdem eval contact`: touching, curvatures ~1e-6 for unit bodies). Catches that (the
/// step returns `Ok` or a watchdog trip on the bogus overlap) and an error without the pair.
#[test]
fn coincident_superellipsoids_are_a_step_error_naming_both() {
    for model in [ContactLaw::LinearSpring(LinearSpring::LS2), ContactLaw::hertz_mindlin(curvdem_kernels::phys::ElasticMaterial::QUARTZ)] {
        let mut w = world(model);
        let s = Superellipsoid::paper_family(R, 1.25, 0.8).unwrap();
        let c = Vec3::new(1e-3, 0.0, 0.0);
        let q = Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 0.4);
        w.add_particle(ParticleSpec::superellipsoid(s, Vec3::new(-1e-3, 0.0, 0.0), Quat::IDENTITY, PAPER_DENSITY).unwrap()).unwrap();
        w.add_particle(ParticleSpec::superellipsoid(s, c, Quat::IDENTITY, PAPER_DENSITY).unwrap()).unwrap();
        w.add_particle(ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()).unwrap();
        assert_names_the_pair(&coincident_error(w));
    }
}

/// A sphere at the centre of a superellipsoid (the mixed pair, in the order the list holds it).
#[test]
fn sphere_at_the_centre_of_a_superellipsoid_is_a_step_error_naming_both() {
    let mut w = world(ContactLaw::LinearSpring(LinearSpring::LS2));
    let s = Superellipsoid::paper_family(R, 1.25, 0.8).unwrap();
    let c = Vec3::new(1e-3, 0.0, 0.0);
    w.add_particle(ParticleSpec::sphere(R, Vec3::new(-1e-3, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
    w.add_particle(ParticleSpec::superellipsoid(s, c, Quat::IDENTITY, PAPER_DENSITY).unwrap()).unwrap();
    w.add_particle(ParticleSpec::sphere(0.3 * R, c, PAPER_DENSITY).unwrap()).unwrap();
    assert_names_the_pair(&coincident_error(w));
}
