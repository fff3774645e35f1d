//! Measures against known answers: fabric and anisotropy of constructed contact sets, eq. 6
//! stress of a two-sphere contact, strains (eq. 8), coordination and force statistics.

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::measure::{self, FabricOf};
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::{Mat3, Vec3};

/// Sums of a few products of O(1) numbers: round-off only.
const ROUNDOFF: f64 = 1e-12;
const R: f64 = 3e-4;

/// A world whose single step records the contacts of spheres placed at `centres`.
fn world(centres: &[Vec3]) -> World {
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-0.01), Vec3::splat(0.01)).unwrap();
    for c in centres {
        w.add_particle(ParticleSpec::sphere(R, *c, PAPER_DENSITY).unwrap()).unwrap();
    }
    w.set_dt_fraction(0.1).unwrap();
    w.step(1).unwrap();
    w
}

fn close(a: &Mat3, b: &Mat3, tol: f64) -> bool { (0..3).all(|i| (0..3).all(|j| (a.m[i][j] - b.m[i][j]).abs() <= tol)) }

#[test]
fn fabric_of_the_six_axis_neighbours_is_isotropic() {
    let d = 1.99 * R;
    let mut c = vec![Vec3::ZERO];
    for e in [Vec3::X, Vec3::Y, Vec3::Z] {
        c.push(e * d);
        c.push(e * -d);
    }
    let w = world(&c);
    assert_eq!(w.contacts().len(), 6);
    let phi = measure::fabric_tensor(&w, FabricOf::Normal, true);
    assert!(close(&phi, &Mat3::IDENTITY.scale(1.0 / 3.0), ROUNDOFF), "{phi:?}");
    assert!(measure::anisotropy(&phi) < ROUNDOFF);
    let phib = measure::fabric_tensor(&w, FabricOf::Branch, false);
    assert!(measure::anisotropy(&phib) < ROUNDOFF);
    assert!((phib.trace() - d * d).abs() < ROUNDOFF * d * d);
    assert_eq!(measure::coordination_number(&w), 2.0 * 6.0 / 7.0);
}

#[test]
fn parallel_contacts_have_unit_anisotropy() {
    let d = 1.99 * R;
    let w = world(&[Vec3::ZERO, Vec3::X * d, Vec3::X * (2.0 * d)]);
    for of in [FabricOf::Normal, FabricOf::Branch, FabricOf::Force] {
        for unit in [true, false] {
            let a = measure::anisotropy(&measure::fabric_tensor(&w, of, unit));
            assert!((a - 1.0).abs() < ROUNDOFF, "{of:?} unit={unit}: A = {a}");
        }
    }
}

#[test]
fn contact_stress_of_one_pair_is_f_outer_l_over_v() {
    let d = 1.99 * R;
    let w = world(&[Vec3::ZERO, Vec3::X * d]);
    let f = LinearSpring::LS1.kn * (2.0 * R - d);
    let s = measure::stress_from_contacts(&w);
    let v = 0.02f64.powi(3);
    assert!((s.m[0][0] - f * d / v).abs() < ROUNDOFF * f * d / v, "{} vs {}", s.m[0][0], f * d / v);
    assert_eq!(s.m[1][1], 0.0);
    assert!((measure::mean_stress(&s) - f * d / v / 3.0).abs() < ROUNDOFF * f * d / v);
    // uniaxial: q = |σ1 − σ3| = σ_xx
    assert!((measure::deviatoric_stress(&s) - f * d / v).abs() < 1e-9 * f * d / v);
    let samples = measure::contact_samples(&w);
    assert_eq!(measure::mean_normal_force(&samples), w.contacts()[0].fn_);
    assert_eq!(measure::sliding_fraction(&samples), 0.0);
    assert_eq!(measure::weak_fraction(&samples), 0.0);
}

#[test]
fn log_strain_is_eq_8() {
    assert_eq!(measure::log_strain(2.0, 2.0), 0.0);
    assert!((measure::log_strain(1.0, 0.9) - 0.9f64.ln()).abs() < ROUNDOFF);
    // additivity of logarithmic strain: ε(a→c) = ε(a→b) + ε(b→c)
    let (a, b, c) = (1.3, 1.1, 0.7);
    assert!((measure::log_strain(a, c) - measure::log_strain(a, b) - measure::log_strain(b, c)).abs() < ROUNDOFF);
}

/// The micro-measures of a world's contact samples are the world-level measures, bit for bit:
/// one formula whichever side (a world, a laboratory snapshot) supplies the contacts.
#[test]
fn micro_of_a_world_matches_the_world_measures() {
    let d = 1.99 * R;
    let w = world(&[Vec3::ZERO, Vec3::X * d, Vec3::X * (2.0 * d), Vec3::Y * (1.98 * R)]);
    let samples = measure::contact_samples(&w);
    assert!(samples.len() >= 3, "{} contacts", samples.len());
    let m = measure::micro(&samples, w.len());
    assert_eq!(m.contacts, w.contacts().len());
    assert_eq!(m.z, measure::coordination_number(&w));
    assert_eq!(m.mean_fn, measure::mean_normal_force(&samples));
    assert_eq!(m.a_c, measure::anisotropy(&measure::fabric_tensor(&w, FabricOf::Normal, false)));
    assert_eq!(m.a_bv, measure::anisotropy(&measure::fabric_tensor(&w, FabricOf::Branch, true)));
    assert_eq!(m.a_f, measure::anisotropy(&measure::fabric_tensor(&w, FabricOf::Force, false)));
    assert!(m.a_c > 0.1, "an anisotropic set: A = {}", m.a_c);
    let mean_kn = w.contacts().iter().map(|c| c.kn_secant).sum::<f64>() / w.contacts().len() as f64;
    assert_eq!(m.mean_kn, mean_kn);
    assert_eq!(measure::micro(&[], w.len()), measure::Micro::default());
}

/// Eigenvalues of a symmetric matrix: descending, with its trace, and `b` of a diagonal stress.
#[test]
fn eigenvalues_and_b_of_a_rotated_diagonal_stress() {
    let q = curvdem_kernels::Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0) / 14f64.sqrt(), 0.7);
    let r = q.to_mat3();
    let s = r.mul_mat(&Mat3::diag(Vec3::new(1.0, 3.0, 2.0))).mul_mat(&r.transpose());
    let e = measure::eigenvalues(&s);
    for (x, y) in e.iter().zip([3.0, 2.0, 1.0]) {
        assert!((x - y).abs() < ROUNDOFF, "{e:?}");
    }
    assert!((measure::b_value(&s) - 0.5).abs() < ROUNDOFF);
    assert_eq!(measure::b_value(&Mat3::IDENTITY), 0.0);
    assert_eq!(measure::inertial_number(1e-2, 1e-3, 4e6, 1e5), 1e-2 * 1e-3 * 40f64.sqrt());
    assert_eq!(measure::inertial_number(1e-2, 1e-3, 4e6, 0.0), f64::INFINITY);
}
