//! The curvature regularisation is a loop choice (`Params::curvature`): its floor and ceiling
//! factors reach the HM stiffness of particle pairs and of Hertz–Mindlin walls, with the effect
//! the formula predicts, and leave spheres and the default run unchanged.
//!
//! Where both bodies' principal curvatures are clamped (flat faces pressed together, or a
//! pointed tip on a wall), `A + B` is proportional to the factor, `R* = 1/(A + B)` to its
//! inverse, and the Hertz normal force `(4/3) E* sqrt(R*) δ^{3/2}` (circular contact, α = 1) at
//! a given overlap to `factor^{-1/2}`: a factor 4 halves the force.

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{CurvatureRegularisation, Superellipsoid};
use curvdem_kernels::tol::CURVATURE_FACTOR_FORCE_RATIO;
use curvdem_kernels::{Quat, Vec3};

const R: f64 = 3e-4;

fn hm(curvature: CurvatureRegularisation) -> Params {
    Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), friction: 0.0, local_damping: 0.0, curvature, ..Params::default() }
}

/// Normal force of two blocky superellipsoids (ε = 0.4, flat faces: curvature below the
/// floor at the face centre) pressed face to face at overlap 1e-3 R, after one step.
fn face_to_face(curvature: CurvatureRegularisation) -> f64 {
    let mut w = World::new(hm(curvature), Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let se = Superellipsoid::new(R, R, R, 0.4, 0.4).unwrap();
    let d = 0.5e-3 * R;
    for x in [-(R - d), R - d] {
        w.add_particle(ParticleSpec::superellipsoid(se, Vec3::new(x, 0.0, 0.0), Quat::IDENTITY, PAPER_DENSITY).unwrap()).unwrap();
    }
    w.set_dt_fraction(0.05).unwrap();
    w.step(1).unwrap();
    assert_eq!(w.contacts().len(), 1);
    w.contacts()[0].fn_
}

/// Normal force of a pointed superellipsoid (ε = 1.8: infinite curvature at the tip, clamped
/// by the ceiling) with its tip on a Hertz–Mindlin floor at overlap 1e-4 R, after one step.
fn tip_on_wall(curvature: CurvatureRegularisation) -> f64 {
    let p = Params { wall: WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.0 }, ..hm(curvature) };
    let mut w = World::new(p, Vec3::splat(-1e-3), Vec3::splat(1e-3)).unwrap();
    let se = Superellipsoid::new(R, R, R, 1.8, 1.8).unwrap();
    // body z (the tip) along world z: the tip sits 1e-4 R below the floor at z = -1e-3.
    w.add_particle(ParticleSpec::superellipsoid(se, Vec3::new(0.0, 0.0, -1e-3 + R - 1e-4 * R), Quat::IDENTITY, PAPER_DENSITY).unwrap()).unwrap();
    w.set_dt_fraction(0.05).unwrap();
    w.step(1).unwrap();
    assert_eq!(w.wall_contacts().len(), 1);
    w.wall_contacts()[0].fn_
}

/// A floor factor 4× the default halves the face-to-face force. Fails if the factor does not
/// reach the pair curvatures (ratio 1), or enters as `floor` instead of through `R*` (0.25).
#[test]
fn the_floor_factor_reaches_face_to_face_pairs() {
    let d = CurvatureRegularisation::DEFAULT;
    let f1 = face_to_face(d);
    let f4 = face_to_face(CurvatureRegularisation { floor: 4.0 * d.floor, ..d });
    assert!(f1 > 0.0);
    let r = f4 / f1;
    assert!((r - 0.5).abs() < CURVATURE_FACTOR_FORCE_RATIO, "F(4 floor)/F(floor) = {r}");
    // The ceiling does not act on flat faces.
    let c = face_to_face(CurvatureRegularisation { ceiling: 4.0 * d.ceiling, ..d });
    assert_eq!(c.to_bits(), f1.to_bits());
}

/// A ceiling factor 4× the default halves the force of a pointed tip on an HM wall. Fails if
/// the factor does not reach the wall curvatures (ratio 1).
#[test]
fn the_ceiling_factor_reaches_wall_contacts() {
    let d = CurvatureRegularisation::DEFAULT;
    let f1 = tip_on_wall(d);
    let f4 = tip_on_wall(CurvatureRegularisation { ceiling: 4.0 * d.ceiling, ..d });
    assert!(f1 > 0.0);
    let r = f4 / f1;
    assert!((r - 0.5).abs() < CURVATURE_FACTOR_FORCE_RATIO, "F(4 ceiling)/F(ceiling) = {r}");
    let f = tip_on_wall(CurvatureRegularisation { floor: 0.5, ..d });
    assert_eq!(f.to_bits(), f1.to_bits(), "the floor does not act on a tip");
}

/// Spheres are outside both bounds for every valid factor: `floor = ceiling = 1` (the
/// tightest) changes no bit of a sphere pair's step.
#[test]
fn spheres_are_unchanged_by_any_valid_factors() {
    let run = |c: CurvatureRegularisation| {
        let mut w = World::new(hm(c), Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
        for x in [-0.999 * R, 0.999 * R] {
            w.add_particle(ParticleSpec::sphere(R, Vec3::new(x, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
        }
        w.set_dt_fraction(0.1).unwrap();
        w.step(50).unwrap();
        w.positions()[0].x.to_bits()
    };
    assert_eq!(run(CurvatureRegularisation::DEFAULT), run(CurvatureRegularisation { floor: 1.0, ceiling: 1.0 }));
}

/// Out-of-range factors are refused naming the field and its range.
#[test]
fn bad_factors_are_refused_naming_the_field() {
    let d = CurvatureRegularisation::DEFAULT;
    for (c, name) in [
        (CurvatureRegularisation { floor: 0.0, ..d }, "curvature.floor"),
        (CurvatureRegularisation { floor: 1.5, ..d }, "curvature.floor"),
        (CurvatureRegularisation { floor: f64::NAN, ..d }, "curvature.floor"),
        (CurvatureRegularisation { ceiling: 0.5, ..d }, "curvature.ceiling"),
        (CurvatureRegularisation { ceiling: f64::INFINITY, ..d }, "curvature.ceiling"),
    ] {
        let e = hm(c).validate().unwrap_err().to_string();
        assert!(e.contains(name) && e.contains("<="), "{c:?}: {e}");
    }
    assert!(hm(d).validate().is_ok());
}
