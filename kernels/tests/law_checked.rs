//! The checked entry points of the laws and stiffnesses: the same values as the hot paths bit
//! for bit where the inputs are valid, an error naming the field where they are not. Each
//! refused case was a NaN, an inf or a tensile force before.

use curvdem_kernels::law::tangential::{tangential_update, tangential_update_checked, ContactHistory, TangentialHistory};
use curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use curvdem_kernels::phys::{hertz_mindlin_sphere, ElasticMaterial, LinearSpring};
use curvdem_kernels::tol::UNIT_NORMAL_NORM;
use curvdem_kernels::{Error, Vec3};
use proptest::prelude::*;

#[track_caller]
fn field_of<T: std::fmt::Debug>(r: Result<T, Error>) -> &'static str {
    match r {
        Err(Error::InvalidParameter { name, .. }) => name,
        other => panic!("expected an invalid-parameter error, got {other:?}"),
    }
}

#[test]
fn linear_spring_force_is_compressive_and_finite() {
    let ls = LinearSpring::LS1;
    assert_eq!(field_of(ls.normal_force_checked(f64::NAN)), "delta");
    assert_eq!(field_of(ls.normal_force_checked(-1e-9)), "delta"); // was −3e-4 N (tension)
    assert_eq!(field_of(ls.normal_force_checked(f64::INFINITY)), "delta");
    assert_eq!(field_of(LinearSpring { kn: 1e300, ks: 0.0 }.normal_force_checked(1e10)), "Fn"); // was inf
    assert_eq!(field_of(LinearSpring { kn: f64::NAN, ks: 0.0 }.normal_force_checked(1e-6)), "kn");
    assert_eq!(ls.normal_force_checked(0.0), Ok(0.0));
    assert_eq!(ls.normal_force_checked(2e-7).unwrap().to_bits(), ls.normal_force(2e-7).to_bits());
}

#[test]
fn hm_sphere_refuses_overflow_and_keeps_valid_values() {
    let q = ElasticMaterial::QUARTZ;
    assert_eq!(field_of(hertz_mindlin_sphere(1e300, 1e300, 1e300, &q, &q)), "Fn"); // was inf
    // Radii whose product overflows: R* = 5e199 by the overflow-free form (was NaN = inf/inf).
    let h = hertz_mindlin_sphere(1e200, 1e200, 1e-200, &q, &q).unwrap();
    let r = hertz_mindlin_sphere_unchecked(5e199, 1e-200, &q, &q);
    assert_eq!(h, r);
    // Ordinary radii: the unchanged formula, bit for bit.
    let (ri, rj) = (3e-4, 4.25e-4);
    assert_eq!(hertz_mindlin_sphere(ri, rj, 1e-7, &q, &q).unwrap(), hertz_mindlin_sphere_unchecked(ri * rj / (ri + rj), 1e-7, &q, &q));
}

#[test]
fn tangential_checked_names_each_bad_field_and_leaves_the_history() {
    let f = TangentialHistory::Force;
    let h0 = ContactHistory { h: Vec3::new(0.01, 0.02, 0.0), sliding: true };
    let du = Vec3::new(1e-7, 0.0, 0.0);
    let cases: [(&str, Vec3, Vec3, ContactHistory, f64, f64, f64); 9] = [
        ("normal", Vec3::ZERO, du, h0, 3e5, 1.0, 0.3),
        ("normal", Vec3::new(0.0, 0.0, 1.0 + 2.0 * UNIT_NORMAL_NORM), du, h0, 3e5, 1.0, 0.3),
        ("normal", Vec3::new(0.0, f64::NAN, 1.0), du, h0, 3e5, 1.0, 0.3),
        ("du", Vec3::Z, Vec3::new(0.0, f64::INFINITY, 0.0), h0, 3e5, 1.0, 0.3),
        ("hist.h", Vec3::Z, du, ContactHistory { h: Vec3::new(f64::NAN, 0.0, 0.0), sliding: false }, 3e5, 1.0, 0.3),
        ("ks", Vec3::Z, du, h0, -1.0, 1.0, 0.3),
        ("fn", Vec3::Z, du, h0, 3e5, f64::NAN, 0.3),
        ("mu", Vec3::Z, du, h0, 3e5, 1.0, f64::INFINITY),
        ("Fs", Vec3::Z, Vec3::new(1e300, 0.0, 0.0), h0, 1e300, 1.0, 0.3),
    ];
    for (want, n, d, h, ks, fnn, mu) in cases {
        let mut hist = h;
        assert_eq!(field_of(tangential_update_checked(f, &mut hist, n, d, ks, fnn, mu)), want);
        let bits = |c: &ContactHistory| (c.h.to_array().map(f64::to_bits), c.sliding);
        assert_eq!(bits(&hist), bits(&h), "{want}: the history must be left as it was");
    }
    // Displacement mode: an accumulated displacement that overflows (inf, and Fs = inf·0 =
    // NaN, which is reported first).
    let mut hist = ContactHistory { h: Vec3::new(1.7e308, 0.0, 0.0), sliding: false };
    assert_eq!(field_of(tangential_update_checked(TangentialHistory::Displacement, &mut hist, Vec3::Z, Vec3::new(1.7e308, 0.0, 0.0), 0.0, 1.0, 0.3)), "Fs");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, rng_seed: proptest::test_runner::RngSeed::Fixed(13), ..ProptestConfig::default() })]
    /// Valid inputs: the checked law equals the hot path bit for bit, force and history,
    /// including normals off unit length by up to the stated tolerance (catches a checked twin
    /// that renormalises, reorders or refuses valid input).
    #[test]
    fn checked_equals_unchecked_on_valid_inputs(
        hx in -1.0..1.0f64, hy in -1.0..1.0f64, tx in -0.3..0.3f64, ty in -0.3..0.3f64, scale in -1.0..1.0f64,
        dx in -1e-5..1e-5f64, dy in -1e-5..1e-5f64, ks in 0.0..1e6f64, fnn in 0.0..10.0f64, disp in proptest::bool::ANY,
    ) {
        let mode = if disp { TangentialHistory::Displacement } else { TangentialHistory::Force };
        let n = Vec3::new(tx, ty, 1.0).try_normalize().unwrap() * (1.0 + 0.9 * UNIT_NORMAL_NORM * scale);
        let mut a = ContactHistory { h: Vec3::new(hx, hy, 0.0), sliding: false };
        let mut b = a;
        let du = Vec3::new(dx, dy, 0.0);
        let fa = tangential_update_checked(mode, &mut a, n, du, ks, fnn, 0.3).unwrap();
        let fb = tangential_update(mode, &mut b, n, du, ks, fnn, 0.3);
        prop_assert_eq!(fa.to_array().map(f64::to_bits), fb.to_array().map(f64::to_bits));
        prop_assert_eq!(a.h.to_array().map(f64::to_bits), b.h.to_array().map(f64::to_bits));
        prop_assert_eq!(a.sliding, b.sliding);
    }
}
