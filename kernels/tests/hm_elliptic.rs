//! Hertz–Mindlin stiffness (sphere and elliptical) against the Boussinesq/Cerruti quadrature
//! reference, the paper's bounds, and identities.

mod common;
use common::{read_vectors, rel};
use curvdem_kernels::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic_unchecked, hm_elliptic_factors_unchecked, hm_from_factors, relative_curvatures_unchecked};
use curvdem_kernels::phys::{hertz_mindlin_elliptic, hertz_mindlin_sphere, relative_curvatures, ContactCurvatures, ElasticMaterial, HmElliptic};
use curvdem_kernels::tol::{ACCURATE_STIFFNESS_REL, PAPER_ALPHA_ABS, SPHERE_LIMIT_REL};
use curvdem_kernels::{Error, Method};
use proptest::prelude::*;

/// Relative error allowed for the paper method's stiffness: α within 5.86e-6 absolute of
/// ≥ 3e-5 (6e-6 relative measured), K, E within 3e-5 and 4e-5 absolute of ≥ 1 (so ≤ 4e-5
/// relative), entering Fn, kn, kx, ky through products and square roots with unit exponents:
/// 1e-4 relative.
const PAPER_STIFFNESS_REL: f64 = 1e-4;

fn mat(g: f64, nu: f64) -> ElasticMaterial { ElasticMaterial::new(g, nu).unwrap() }

fn outputs(h: &HmElliptic) -> [(&'static str, f64); 9] {
    [("alpha", h.alpha), ("a", h.a), ("b", h.b), ("Fn", h.fn_), ("Kn", h.kn_secant), ("kn", h.kn), ("kx", h.kx), ("ky", h.ky), ("ks", h.ks)]
}

#[test]
fn elliptic_matches_quadrature_reference() {
    for method in [Method::Accurate, Method::Paper] {
        let tol = if method == Method::Accurate { ACCURATE_STIFFNESS_REL } else { PAPER_STIFFNESS_REL };
        let mut worst = 0.0f64;
        let mut worst_ab = 0.0f64;
        for r in read_vectors("hm_elliptic.csv") {
            let c = ContactCurvatures { rho1_i: r["rho1_i"], rho2_i: r["rho2_i"], rho1_j: r["rho1_j"], rho2_j: r["rho2_j"], omega: r["omega"] };
            let (a, b) = relative_curvatures(&c).unwrap();
            worst_ab = worst_ab.max(rel(a, r["A"])).max(rel(b, r["B"]));
            let h = hertz_mindlin_elliptic(&c, r["delta"], &mat(r["G_i"], r["nu_i"]), &mat(r["G_j"], r["nu_j"]), method).unwrap();
            for (name, x) in outputs(&h) {
                let e = rel(x, r[name]);
                worst = worst.max(e);
                assert!(e <= tol, "{method:?} {name} = {x:e}, reference {:e}, rel {e:e}, case {c:?}", r[name]);
            }
        }
        println!("{method:?}: max rel err over alpha,a,b,Fn,Kn,kn,kx,ky,ks = {worst:.2e}; A, B max rel err {worst_ab:.2e}");
    }
}

#[test]
fn sphere_matches_quadrature_reference() {
    let mut worst = 0.0f64;
    for r in read_vectors("hm_sphere.csv") {
        let (mi, mj) = (mat(r["G_i"], r["nu_i"]), mat(r["G_j"], r["nu_j"]));
        let h = hertz_mindlin_sphere(r["R_i"], r["R_j"], r["delta"], &mi, &mj).unwrap();
        for (name, x) in [("Fn", h.fn_), ("Kn", h.kn_secant), ("kn", h.kn), ("ks", h.ks)] {
            let e = rel(x, r[name]);
            worst = worst.max(e);
            assert!(e <= ACCURATE_STIFFNESS_REL, "sphere {name}: {x:e} vs {:e}", r[name]);
        }
        // the elliptical formula on the same spheres
        let c = ContactCurvatures { rho1_i: 1.0 / r["R_i"], rho2_i: 1.0 / r["R_i"], rho1_j: 1.0 / r["R_j"], rho2_j: 1.0 / r["R_j"], omega: 0.3 };
        let he = hertz_mindlin_elliptic(&c, r["delta"], &mi, &mj, Method::Accurate).unwrap();
        assert!(rel(he.kn, r["kn"]) <= ACCURATE_STIFFNESS_REL && rel(he.ks, r["ks"]) <= ACCURATE_STIFFNESS_REL);
    }
    println!("sphere: max rel err {worst:.2e}");
}

#[test]
fn flat_faces_and_ridges_are_errors() {
    let m = ElasticMaterial::QUARTZ;
    let flat = ContactCurvatures { rho1_i: 0.0, rho2_i: 0.0, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    assert!(matches!(hertz_mindlin_elliptic(&flat, 1e-6, &m, &m, Method::Accurate), Err(Error::InvalidParameter { name: "rho_sum", .. })));
    let ridge = ContactCurvatures { rho1_i: 1e3, rho2_i: 0.0, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    assert!(matches!(hertz_mindlin_elliptic(&ridge, 1e-6, &m, &m, Method::Paper), Err(Error::InvalidParameter { name: "beta", .. })));
    let bad = ContactCurvatures { rho1_i: 1e3, rho2_i: 2e3, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    assert!(matches!(hertz_mindlin_elliptic(&bad, 1e-6, &m, &m, Method::Paper), Err(Error::InvalidParameter { name: "rho2_i", .. })));
    let ok = ContactCurvatures { rho1_i: 1e3, rho2_i: 1e3, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    assert!(matches!(hertz_mindlin_elliptic(&ok, -1e-9, &m, &m, Method::Paper), Err(Error::InvalidParameter { name: "delta", .. })));
    assert!(matches!(hertz_mindlin_elliptic(&ok, f64::NAN, &m, &m, Method::Paper), Err(Error::InvalidParameter { name: "delta", .. })));
    let badm = ElasticMaterial { shear_modulus: 1e9, poisson: 0.6 };
    assert!(matches!(hertz_mindlin_elliptic(&ok, 1e-6, &m, &badm, Method::Paper), Err(Error::InvalidParameter { name: "nu_j", .. })));
}

/// Regression: δ = 0 gave 0/0 in an earlier draft (Fn/δ); it must give zeros and finite α.
#[test]
fn regression_zero_overlap_is_zero_not_nan() {
    let m = ElasticMaterial::QUARTZ;
    let c = ContactCurvatures { rho1_i: 3e3, rho2_i: 1e3, rho1_j: 2e3, rho2_j: 2e3, omega: 0.4 };
    for method in [Method::Accurate, Method::Paper] {
        let h = hertz_mindlin_elliptic(&c, 0.0, &m, &m, method).unwrap();
        assert!(h.alpha > 0.0 && h.alpha < 1.0);
        assert_eq!((h.a, h.b, h.fn_, h.kn, h.kx, h.ky), (0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
    }
}

/// Regression: near-circular contacts (β − 1 ~ 1e-12) lost all digits of kx, ky through the
/// 0/0 of (K − E)/e² in eq. 23–24; they must agree with the sphere formula to 1e-11.
#[test]
fn regression_near_circular_is_continuous() {
    let m = ElasticMaterial::QUARTZ;
    let r = 1e-3;
    let s = hertz_mindlin_sphere(r, r, 1e-6, &m, &m).unwrap();
    for method in [Method::Accurate, Method::Paper] {
        let c = ContactCurvatures { rho1_i: 1.0 / r * (1.0 + 1e-12), rho2_i: 1.0 / r, rho1_j: 1.0 / r, rho2_j: 1.0 / r, omega: 0.0 };
        let h = hertz_mindlin_elliptic(&c, 1e-6, &m, &m, method).unwrap();
        let tol = if method == Method::Accurate { SPHERE_LIMIT_REL } else { PAPER_STIFFNESS_REL };
        for (x, y) in [(h.kn, s.kn), (h.kx, s.ks), (h.ky, s.ks), (h.fn_, s.fn_)] {
            assert!(rel(x, y) <= tol, "{method:?}: {x:e} vs sphere {y:e}");
        }
    }
}

/// Very elongated contacts (β = 1e8) stay finite and ordered.
#[test]
fn elongated_contact_is_finite() {
    let m = ElasticMaterial::QUARTZ;
    let c = ContactCurvatures { rho1_i: 1e5, rho2_i: 1e-3, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    for method in [Method::Accurate, Method::Paper] {
        let h = hertz_mindlin_elliptic(&c, 1e-9, &m, &m, method).unwrap();
        assert!(h.alpha > 0.0 && h.alpha < 1e-4 && h.kx.is_finite() && h.kx >= h.ky && h.ky > 0.0);
    }
}

fn any_material() -> impl Strategy<Value = ElasticMaterial> {
    (1e8f64..1e12, 0.0f64..=0.5).prop_map(|(g, nu)| ElasticMaterial { shear_modulus: g, poisson: nu })
}

fn any_curvatures() -> impl Strategy<Value = ContactCurvatures> {
    (1e1f64..1e5, 0.0f64..=1.0, 0.0f64..1e5, 0.0f64..=1.0, -7.0f64..7.0)
        .prop_map(|(r1i, fi, r1j, fj, omega)| ContactCurvatures { rho1_i: r1i, rho2_i: r1i * (0.02 + 0.98 * fi), rho1_j: r1j, rho2_j: r1j * fj, omega })
}

/// Derivative step for the finite-difference check of kn = dFn/dδ (relative).
const FD_STEP: f64 = 1e-5;
/// Central-difference tolerance: truncation (h²/8 for δ^{3/2}) plus round-off (eps/h).
const FD_REL: f64 = 1e-8;

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(1949), ..ProptestConfig::default() })]

    /// Paper, after eq. 4: ks/kn ∈ [2/3, 1] for spheres, 0 ≤ ν ≤ 0.5 (any two materials).
    #[test]
    fn sphere_ks_over_kn_in_bounds(ri in 1e-5f64..1e-2, rj in 1e-5f64..1e-2, d in 1e-9f64..1e-6, mi in any_material(), mj in any_material()) {
        let h = hertz_mindlin_sphere(ri, rj, d, &mi, &mj).unwrap();
        let q = h.ks / h.kn;
        prop_assert!(q >= 2.0 / 3.0 * (1.0 - 4.0 * f64::EPSILON) && q <= 1.0 * (1.0 + 4.0 * f64::EPSILON), "ks/kn = {q}");
    }

    /// Paper, after eq. 2: kx/ky ∈ [1, 2]; also kx ≥ ky (force along the minor axis is stiffer).
    #[test]
    fn kx_over_ky_in_bounds(c in any_curvatures(), d in 1e-9f64..1e-5, mi in any_material(), mj in any_material()) {
        prop_assume!({ let (a, b) = relative_curvatures_unchecked(&c); a <= 1e8 * b });
        for method in [Method::Accurate, Method::Paper] {
            let h = hertz_mindlin_elliptic(&c, d, &mi, &mj, method).unwrap();
            let q = h.kx / h.ky;
            prop_assert!(q >= 1.0 - 1e-12 && q <= 2.0, "{:?} kx/ky = {}", method, q);
        }
    }

    /// Swapping the bodies (curvatures and materials) changes nothing.
    #[test]
    fn symmetric_in_i_and_j(c in any_curvatures(), d in 1e-9f64..1e-5, mi in any_material(), mj in any_material()) {
        prop_assume!({ let (a, b) = relative_curvatures_unchecked(&c); a <= 1e8 * b });
        let sw = ContactCurvatures { rho1_i: c.rho1_j, rho2_i: c.rho2_j, rho1_j: c.rho1_i, rho2_j: c.rho2_i, omega: -c.omega };
        let h1 = hertz_mindlin_elliptic(&c, d, &mi, &mj, Method::Accurate).unwrap();
        let h2 = hertz_mindlin_elliptic(&sw, d, &mj, &mi, Method::Accurate).unwrap();
        for ((n, x), (_, y)) in outputs(&h1).into_iter().zip(outputs(&h2)) {
            prop_assert!(rel(x, y) <= ACCURATE_STIFFNESS_REL, "{} {:e} vs {:e}", n, x, y);
        }
    }

    /// Sphere limit: the elliptical path equals eq. 3–4 within 1e-12 (any ω, two materials).
    #[test]
    fn sphere_limit(ri in 1e-5f64..1e-2, rj in 1e-5f64..1e-2, om in -4.0f64..4.0, d in 1e-10f64..1e-6, mi in any_material(), mj in any_material()) {
        let s = hertz_mindlin_sphere(ri, rj, d, &mi, &mj).unwrap();
        let c = ContactCurvatures { rho1_i: 1.0 / ri, rho2_i: 1.0 / ri, rho1_j: 1.0 / rj, rho2_j: 1.0 / rj, omega: om };
        let h = hertz_mindlin_elliptic(&c, d, &mi, &mj, Method::Accurate).unwrap();
        for (x, y) in [(h.fn_, s.fn_), (h.kn_secant, s.kn_secant), (h.kn, s.kn), (h.kx, s.ks), (h.ky, s.ks), (h.ks, s.ks)] {
            prop_assert!(rel(x, y) <= SPHERE_LIMIT_REL, "{:e} vs {:e}", x, y);
        }
    }

    /// kn = dFn/dδ by central differences; Kn = Fn/δ = 2kn/3.
    #[test]
    fn kn_is_derivative_of_fn(c in any_curvatures(), d in 1e-9f64..1e-5, mi in any_material()) {
        prop_assume!({ let (a, b) = relative_curvatures_unchecked(&c); a <= 1e8 * b });
        let f = |x: f64| hertz_mindlin_elliptic(&c, x, &mi, &mi, Method::Accurate).unwrap();
        let h = d * FD_STEP;
        let fd = (f(d + h).fn_ - f(d - h).fn_) / (2.0 * h);
        prop_assert!(rel(fd, f(d).kn) <= FD_REL, "fd {:e} kn {:e}", fd, f(d).kn);
    }

    /// A, B are frame quantities: ω → ω + π and ω → −ω leave them unchanged, A + B = ρs/2.
    #[test]
    fn relative_curvatures_invariance(c in any_curvatures()) {
        let (a, b) = relative_curvatures_unchecked(&c);
        let rho_s = c.rho1_i + c.rho2_i + c.rho1_j + c.rho2_j;
        prop_assert!(rel(a + b, rho_s / 2.0) <= 4.0 * f64::EPSILON);
        for om in [c.omega + core::f64::consts::PI, -c.omega] {
            let (a2, b2) = relative_curvatures_unchecked(&ContactCurvatures { omega: om, ..c });
            prop_assert!(rel(a2, a) <= 1e-12 && rel(b2, b) <= 1e-9 * (a / b).max(1.0));
        }
    }

    /// The overlap-independent factors of one contact's curvatures and materials give, at
    /// every overlap, the checked kernel's result bit for bit: what a kept contact
    /// (`dem::ContactReuse::factors`) relies on when its overlap changes and its curvatures do
    /// not. Fails for a factor that depends on δ (it would match at one overlap only) or that
    /// drops body `j`'s material (`mi ≠ mj` here).
    #[test]
    fn cached_factors_equal_checked_at_any_overlap(c in any_curvatures(), d in 1e-9f64..1e-5, mi in any_material(), mj in any_material()) {
        prop_assume!({ let (a, b) = relative_curvatures_unchecked(&c); a <= 1e8 * b });
        for method in [Method::Accurate, Method::Paper] {
            let f = hm_elliptic_factors_unchecked(&c, &mi, &mj, method);
            for delta in [d, 0.37 * d, 2.9 * d, 0.0] {
                prop_assert_eq!(hertz_mindlin_elliptic(&c, delta, &mi, &mj, method).unwrap(), hm_from_factors(&f, delta));
            }
        }
    }

    /// The unchecked hot path returns exactly what the checked one does.
    #[test]
    fn unchecked_equals_checked(c in any_curvatures(), d in 1e-9f64..1e-5, mi in any_material()) {
        prop_assume!({ let (a, b) = relative_curvatures_unchecked(&c); a <= 1e8 * b });
        for method in [Method::Accurate, Method::Paper] {
            prop_assert_eq!(hertz_mindlin_elliptic(&c, d, &mi, &mi, method).unwrap(), hertz_mindlin_elliptic_unchecked(&c, d, &mi, &mi, method));
        }
    }
}

#[test]
fn paper_alpha_within_bound_in_hm() {
    // α enters HmElliptic unchanged from the ellipse-ratio kernel
    let m = ElasticMaterial::QUARTZ;
    let c = ContactCurvatures { rho1_i: 4000.0, rho2_i: 1000.0, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
    let a = hertz_mindlin_elliptic(&c, 1e-6, &m, &m, Method::Accurate).unwrap().alpha;
    let p = hertz_mindlin_elliptic(&c, 1e-6, &m, &m, Method::Paper).unwrap().alpha;
    assert!((a - p).abs() <= PAPER_ALPHA_ABS);
}
