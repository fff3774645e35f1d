//! Principal curvatures of the superellipsoid: spot values against the 30-digit reference (60-digit working precision),
//! agreement of the implicit and parametric routes, closed-form limits, invariances, the
//! paper's sign convention, singular points and the HM regularisation.

use curvdem_kernels::shape::CurvatureFrame;
use curvdem_kernels::shape::superellipsoid_curvature::{CURVATURE_CEILING_FACTOR, CURVATURE_FLOOR_FACTOR, PARAM_FALLBACK_BAND};
use curvdem_kernels::shape::{curvature_from_gradient_hessian, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Curvature against the reference, relative to ρI. Measured worst case ≈ 3e-13 (implicit)
/// and ≈ 2e-11 (parametric, points 4e-3 from a singular line); 1e-10 is the spec's budget.
const REF_REL: f64 = 1e-10;
/// The two routes agree to this, relative to ρI, away from singular points (the spec).
const ROUTES_REL: f64 = 1e-10;
/// Unit vectors from a few dozen flops: agreement to ~1e-13; directions are ill-conditioned
/// near umbilics (error ∝ round-off / (ρI − ρII)), hence the gap condition where used.
const DIR_TOL: f64 = 1e-8;
/// Minimum relative gap (ρI − ρII)/ρI for comparing principal directions.
const UMBILIC_GAP: f64 = 1e-4;
/// Round-off level for closed-form comparisons (a few hundred ulps).
const ROUNDOFF: f64 = 1e-12;
/// Stay this far (in |cos|, |sin| of θ and φ) from singular parameter lines in route
/// comparisons, as the spec's "away from singular points".
const AWAY: f64 = 0.01;

fn read_reference() -> Vec<Vec<f64>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../reference/vectors/shape_curvature.csv");
    let text = std::fs::read_to_string(path).expect("reference/vectors/shape_curvature.csv");
    text.lines().filter(|l| !l.starts_with('#')).skip(1)
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect()
}

fn dir_agrees(a: Vec3, b: Vec3) -> f64 { 1.0 - a.dot(b).abs() }

#[test]
fn spot_values_against_reference() {
    let rows = read_reference();
    assert!(rows.len() > 100);
    let (mut worst_i, mut worst_p, mut worst_d, mut worst_n) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for r in &rows {
        let s = Superellipsoid::new(r[0], r[1], r[2], r[3], r[4]).unwrap();
        let (t, p) = (r[5], r[6]);
        let x = Vec3::new(r[7], r[8], r[9]);
        let n = Vec3::new(r[10], r[11], r[12]);
        let (rho1, rho2) = (r[13], r[14]);
        let d1 = Vec3::new(r[15], r[16], r[17]);
        let xp = s.point(t, p);
        assert!((xp - x).norm() < ROUNDOFF * x.norm(), "point {xp:?} vs {x:?}");
        worst_n = worst_n.max((s.outward_normal(xp) - n).norm());
        for (route, c) in [("implicit", s.curvature(xp)), ("parametric", s.curvature_parametric(t, p))] {
            let e = ((c.rho1 - rho1).abs()).max((c.rho2 - rho2).abs()) / rho1;
            assert!(e < REF_REL, "{route} {s:?} ({t},{p}): ({},{}) vs ({rho1},{rho2}) rel {e:e}", c.rho1, c.rho2);
            if route == "implicit" { worst_i = worst_i.max(e) } else { worst_p = worst_p.max(e) }
            if (rho1 - rho2) > UMBILIC_GAP * rho1 {
                let de = dir_agrees(c.dir1, d1);
                assert!(de < DIR_TOL, "{route} dir {:?} vs {d1:?}", c.dir1);
                worst_d = worst_d.max(de);
            }
        }
    }
    assert!(worst_n < ROUNDOFF);
    eprintln!("reference: worst rel err implicit {worst_i:.2e}, parametric {worst_p:.2e}, dir 1-|cos| {worst_d:.2e}, normal {worst_n:.2e}");
}

fn shape() -> impl Strategy<Value = Superellipsoid> {
    (0.5f64..2.0, 0.5f64..2.0, 0.5f64..2.0, 0.3f64..1.8, 0.3f64..1.8)
        .prop_map(|(a, b, c, e1, e2)| Superellipsoid::new(a, b, c, e1, e2).unwrap())
}

fn angles() -> impl Strategy<Value = (f64, f64)> { (-3.1f64..3.1, -1.55f64..1.55) }

fn away(t: f64, p: f64) -> bool {
    t.cos().abs() > AWAY && t.sin().abs() > AWAY && p.cos().abs() > AWAY && p.sin().abs() > AWAY
}

fn check_frame(s: &Superellipsoid, x: Vec3, c: &CurvatureFrame) -> Result<(), TestCaseError> {
    let n = s.outward_normal(x);
    prop_assert!(c.rho1 >= c.rho2 && c.rho2 >= -ROUNDOFF * c.rho1, "convex: {c:?}");
    prop_assert!((c.dir1.norm() - 1.0).abs() < ROUNDOFF && c.dir1.dot(n).abs() < 1e3 * ROUNDOFF, "dir1 {:?} n {n:?}", c.dir1);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_0004), ..ProptestConfig::default() })]

    #[test]
    fn implicit_and_parametric_routes_agree(s in shape(), (t, p) in angles()) {
        prop_assume!(away(t, p));
        let x = s.point(t, p);
        let a = s.curvature(x);
        let b = s.curvature_parametric(t, p);
        check_frame(&s, x, &a)?;
        check_frame(&s, x, &b)?;
        let e = (a.rho1 - b.rho1).abs().max((a.rho2 - b.rho2).abs()) / a.rho1;
        prop_assert!(e < ROUTES_REL, "{a:?} vs {b:?}: {e:e}");
        if a.rho1 - a.rho2 > UMBILIC_GAP * a.rho1 {
            prop_assert!(dir_agrees(a.dir1, b.dir1) < DIR_TOL, "{:?} vs {:?}", a.dir1, b.dir1);
        }
    }

    #[test]
    fn paper_second_fundamental_form_is_negative_with_outward_normal_and_m_vanishes(s in shape(), (t, p) in angles()) {
        prop_assume!(away(t, p));
        let (l, m, n) = s.second_fundamental_form_paper(t, p);
        let d = s.param_derivatives(t, p);
        let scale = (d.r_tt.norm() * d.r_pp.norm()).sqrt();
        prop_assert!(l < 0.0 && n < 0.0, "L = {l}, N = {n}");
        prop_assert!(m.abs() < ROUNDOFF * scale, "M = {m}, scale {scale}");
    }

    #[test]
    fn rotation_of_the_body_rotates_the_frame(s in shape(), (t, p) in angles(), axis in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), ang in -3.0f64..3.0) {
        let a = Vec3::new(axis.0, axis.1, axis.2);
        prop_assume!(a.norm() > 0.1 && away(t, p));
        let q = Quat::from_axis_angle(a / a.norm(), ang);
        let x = s.point(t, p);
        let c = s.curvature(x);
        // Rotated implicit function G(y) = F(Qᵀ y): ∇G = Q ∇F, ∇∇G = Q H Qᵀ.
        let rm = q.to_mat3();
        let g = rm.mul_vec(s.implicit_gradient(x));
        let h = rm.mul_mat(&s.implicit_hessian(x)).mul_mat(&rm.transpose());
        let cw = curvature_from_gradient_hessian(g, &h);
        prop_assert!((cw.rho1 - c.rho1).abs() < 1e2 * ROUNDOFF * c.rho1 && (cw.rho2 - c.rho2).abs() < 1e2 * ROUNDOFF * c.rho1);
        if c.rho1 - c.rho2 > UMBILIC_GAP * c.rho1 {
            prop_assert!(dir_agrees(cw.dir1, q.rotate(c.dir1)) < DIR_TOL);
        }
    }

    #[test]
    fn reflections_of_the_shape_preserve_curvature(s in shape(), (t, p) in angles()) {
        let x = s.point(t, p);
        let c = s.curvature(x);
        for m in [Vec3::new(-1.0, 1.0, 1.0), Vec3::new(1.0, -1.0, 1.0), Vec3::new(1.0, 1.0, -1.0)] {
            let cm = s.curvature(x.mul_elem(m));
            prop_assert!((cm.rho1 - c.rho1).abs() <= ROUNDOFF * c.rho1 && (cm.rho2 - c.rho2).abs() <= ROUNDOFF * c.rho1);
            if c.rho1 - c.rho2 > UMBILIC_GAP * c.rho1 {
                prop_assert!(dir_agrees(cm.dir1, c.dir1.mul_elem(m)) < DIR_TOL);
            }
        }
    }

    #[test]
    fn ellipsoid_gaussian_curvature_closed_form(a in 0.5f64..2.0, b in 0.5f64..2.0, cc in 0.5f64..2.0, (t, p) in angles()) {
        let s = Superellipsoid::new(a, b, cc, 1.0, 1.0).unwrap();
        let x = s.point(t, p);
        let k = 1.0 / (a * b * cc * ((x.x / (a * a)).powi(2) + (x.y / (b * b)).powi(2) + (x.z / (cc * cc)).powi(2))).powi(2);
        for c in [s.curvature(x), s.curvature_implicit(x)] {
            prop_assert!((c.rho1 * c.rho2 - k).abs() < ROUNDOFF * k, "{c:?} vs K = {k}");
        }
        // Near-ellipsoid general path is continuous with the fast path.
        let s2 = Superellipsoid::new(a, b, cc, 1.0 + 1e-9, 1.0 - 1e-9).unwrap();
        let c2 = s2.curvature(s2.point(t, p));
        prop_assert!((c2.rho1 * c2.rho2 - k).abs() < 1e-7 * k);
    }

    #[test]
    fn finite_everywhere_including_singular_bands(s in shape(), (t, p) in angles(), k in 0usize..6, off in -20i32..0) {
        // Move the angles onto or next to a singular line.
        let delta = if off == -1 { 0.0 } else { 10f64.powi(off) };
        let (t, p) = match k { 0 => (delta, p), 1 => (FRAC_PI_2 + delta, p), 2 => (t, FRAC_PI_2 - delta), 3 => (t, delta), 4 => (PI - delta, -FRAC_PI_2 + delta), _ => (t, p) };
        let x = s.point(t, p);
        for c in [s.curvature(x), s.curvature_parametric(t, p), s.curvature_regularized(x)] {
            prop_assert!(c.rho1.is_finite() && c.rho2.is_finite() && c.dir1.is_finite(), "{c:?} at ({t},{p})");
            prop_assert!(c.rho1 >= c.rho2 && c.rho2 >= 0.0);
            prop_assert!((c.dir1.norm() - 1.0).abs() < ROUNDOFF);
        }
        let lim = s.curvature_limits();
        let r = s.curvature_regularized(x);
        prop_assert!(r.rho2 >= lim.rho_min && r.rho1 <= lim.rho_max);
    }
}

/// Spheres: 1/r on both fast paths; the general path (ε a hair from 1) agrees.
#[test]
fn sphere_limit() {
    let s = Superellipsoid::new(1.7, 1.7, 1.7, 1.0, 1.0).unwrap();
    let near = Superellipsoid::new(1.7, 1.7, 1.7, 1.0 + 1e-10, 1.0 - 1e-10).unwrap();
    for (t, p) in [(0.3, 0.2), (2.0, -1.0), (0.0, FRAC_PI_2), (-1.0, 0.0)] {
        let c = s.curvature_at(t, p);
        assert_eq!((c.rho1, c.rho2), (1.0 / 1.7, 1.0 / 1.7));
        let c2 = near.curvature_at(t, p);
        assert!((c2.rho1 - 1.0 / 1.7).abs() < 1e-8 && (c2.rho2 - 1.0 / 1.7).abs() < 1e-8, "{c2:?}");
    }
    let sp = Sphere::new(0.5).unwrap().curvature(Vec3::new(0.0, 0.0, 0.5));
    assert_eq!((sp.rho1, sp.rho2), (2.0, 2.0));
    assert!(sp.dir1.z.abs() < ROUNDOFF);
}

/// Ellipsoid vertices: ρ along axis j at the vertex on axis i is r_i / r_j².
#[test]
fn ellipsoid_vertices_closed_form() {
    let (a, b, c) = (1.0, 2.0, 3.0);
    let s = Superellipsoid::new(a, b, c, 1.0, 1.0).unwrap();
    let cases = [(Vec3::new(a, 0.0, 0.0), a / (b * b), a / (c * c), Vec3::Y), (Vec3::new(0.0, b, 0.0), b / (a * a), b / (c * c), Vec3::X), (Vec3::new(0.0, 0.0, c), c / (a * a), c / (b * b), Vec3::X)];
    for (x, r1, r2, d) in cases {
        let k = s.curvature(x);
        assert!((k.rho1 - r1).abs() < ROUNDOFF && (k.rho2 - r2).abs() < ROUNDOFF, "{x:?}: {k:?}");
        assert!(dir_agrees(k.dir1, d) < ROUNDOFF);
    }
}

/// Face centres (ε < 1): zero curvature; tips (ε > 1): curvature far beyond the ceiling.
#[test]
fn face_centres_flat_and_tips_sharp() {
    let boxy = Superellipsoid::paper_family(1.0, 1.5, 0.5).unwrap();
    for x in [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, -1.0, 0.0), Vec3::new(0.0, 0.0, 1.5)] {
        let c = boxy.curvature(x);
        // Zero up to the floor: the value 1e-12 (relative) off the centre, O(1e-24).
        assert!(c.rho1 < 1e-20 && c.rho2 >= 0.0, "face centre {x:?}: {c:?}");
        let r = boxy.curvature_regularized(x);
        assert_eq!((r.rho1, r.rho2), (CURVATURE_FLOOR_FACTOR / 1.5, CURVATURE_FLOOR_FACTOR / 1.5));
    }
    let pointy = Superellipsoid::paper_family(1.0, 1.5, 1.4).unwrap();
    for x in [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.5)] {
        let c = pointy.curvature(x);
        assert!(c.rho2 > CURVATURE_CEILING_FACTOR * 1e3, "tip {x:?}: {c:?}");
        let r = pointy.curvature_regularized(x);
        assert_eq!((r.rho1, r.rho2), (CURVATURE_CEILING_FACTOR, CURVATURE_CEILING_FACTOR));
    }
    // Along the meridian x = 0 of an ε1 > 1 shape one curvature diverges, the other stays finite.
    let c = pointy.curvature(pointy.point(FRAC_PI_2, 0.6));
    assert!(c.rho1 > 1e6 && c.rho2 > 0.1 && c.rho2 < 10.0, "{c:?}");
}

/// Regularisation: with both bodies clamped, A + B = ρ_s/2 is bounded away from 0 and ∞, so
/// the HM stiffness stays finite and non-zero at face-to-face and tip-to-tip contacts. Also
/// measures how much surface area the limits act on for the paper's Table 1 shapes.
#[test]
fn regularisation_bounds_relative_curvatures_and_acts_on_little_area() {
    let boxy = Superellipsoid::paper_family(1.0, 1.0, 0.5).unwrap();
    let pointy = Superellipsoid::paper_family(1.0, 1.5, 1.4).unwrap();
    let face = boxy.curvature_regularized(Vec3::new(1.0, 0.0, 0.0));
    let tip = pointy.curvature_regularized(Vec3::new(0.0, 0.0, 1.5));
    for (ci, cj) in [(face, face), (tip, tip), (face, tip)] {
        let a_plus_b = 0.5 * (ci.rho1 + ci.rho2 + cj.rho1 + cj.rho2);
        assert!(a_plus_b.is_finite() && a_plus_b >= 2.0 * boxy.curvature_limits().rho_min.min(pointy.curvature_limits().rho_min));
        assert!(a_plus_b <= 2.0 * CURVATURE_CEILING_FACTOR);
        // Stiffness ∝ sqrt(R*) with R* = 1/(A + B): within a factor 10 of two unit spheres (R* = 1/2).
        let ratio = (1.0 / a_plus_b / 0.5).sqrt();
        assert!(ratio <= 10.0 * (1.0 + ROUNDOFF) && ratio >= 0.1 / 1.5f64.sqrt(), "{ratio}");
    }
    // Fraction of surface area (|R_θ × R_φ| dθ dφ on a midpoint grid) where a bound acts.
    let n = 200;
    for &(eta, eps, max_frac) in &[(1.0, 0.5, 0.03), (1.5, 0.5, 0.01), (1.0, 1.0, 0.0), (1.5, 1.4, 1e-4), (1.25, 0.8, 0.0), (1.0, 1.2, 0.0)] {
        let s = Superellipsoid::paper_family(1.0, eta, eps).unwrap();
        let lim = s.curvature_limits();
        let (mut total, mut acted) = (0.0, 0.0);
        for i in 0..n { for j in 0..n {
            let t = -PI + 2.0 * PI * (i as f64 + 0.5) / n as f64;
            let p = -FRAC_PI_2 + PI * (j as f64 + 0.5) / n as f64;
            let d = s.param_derivatives(t, p);
            let da = d.r_t.cross(d.r_p).norm();
            total += da;
            if lim.acts_on(&s.curvature(d.r)) { acted += da; }
        } }
        let frac = acted / total;
        eprintln!("eta {eta} eps {eps}: regularisation acts on {:.3} % of the area", 100.0 * frac);
        assert!(frac <= max_frac, "eta {eta} eps {eps}: {frac}");
    }
}

/// Regression: with ε = 1 ± 1e-10 on the equator (z = 0), |Z|^(p2 − 2) with p2 − 2 = 2e-10
/// evaluated at Z = 0 gave ρII = 0 instead of ≈ 1/r (the coordinate floor now applies to all
/// coordinates, so the result is continuous in ε).
#[test]
fn regression_near_sphere_equator_rho2_was_zero() {
    let s = Superellipsoid::new(1.7, 1.7, 1.7, 1.0 + 1e-10, 1.0 - 1e-10).unwrap();
    let c = s.curvature_at(-1.0, 0.0);
    assert!((c.rho2 - 1.0 / 1.7).abs() < 1e-8, "{c:?}");
}

/// Regression: the parametric route computed ρ = H ± sqrt(H² − K), which at an umbilic loses
/// half the digits (2e-8 on the unit sphere at (θ, φ) = (−2.026, −1.162)); it now
/// diagonalises the symmetric shape operator on an orthonormal tangent basis.
#[test]
fn regression_parametric_route_at_umbilic_lost_half_the_digits() {
    let s = Superellipsoid::new(1.0, 1.0, 1.0, 1.0, 1.0).unwrap();
    let c = s.curvature_parametric(-2.025910169183911, -1.1621505843914393);
    assert!((c.rho1 - 1.0).abs() < ROUNDOFF && (c.rho2 - 1.0).abs() < ROUNDOFF, "{c:?}");
}

/// Named regression cases.
#[test]
fn regressions() {
    // The parametric route's fallback band: just inside it the result is the implicit one.
    let s = Superellipsoid::new(1.0, 1.3, 0.8, 0.5, 1.4).unwrap();
    let t = FRAC_PI_2 - 0.5 * PARAM_FALLBACK_BAND;
    assert_eq!(s.curvature_parametric(t, 0.4), s.curvature_implicit(s.point(t, 0.4)));
    // z axis with ε1 ≠ ε2 (u = 0 in the Hessian): finite, no NaN.
    for (e1, e2) in [(0.5, 1.4), (1.4, 0.5), (0.3, 1.0), (1.8, 1.8)] {
        let s = Superellipsoid::new(1.0, 1.0, 1.0, e1, e2).unwrap();
        let c = s.curvature(Vec3::new(0.0, 0.0, 1.0));
        assert!(c.rho1.is_finite() && c.rho2.is_finite() && c.dir1.is_finite(), "{e1},{e2}: {c:?}");
    }
    // Extreme exponents do not overflow into NaN (ε = (0.02, 1.98) at the pole gave a NaN
    // direction: u underflowed to 0 and was divided by).
    for (e1, e2) in [(0.02, 0.02), (1.98, 1.98), (0.02, 1.98)] {
        let s = Superellipsoid::new(1.0, 2.0, 0.5, e1, e2).unwrap();
        for (t, p) in [(0.3, 0.4), (1e-9, 0.2), (0.7, 1e-12), (0.0, 0.0), (0.4, FRAC_PI_2)] {
            let c = s.curvature_at(t, p);
            assert!(c.rho1.is_finite() && c.rho2.is_finite() && c.dir1.is_finite(), "{e1},{e2} ({t},{p}): {c:?}");
        }
    }
}

/// Measures the disagreement of the two routes on a deterministic grid of shapes and angles,
/// and as a function of the distance from a singular parameter line (which sets
/// `PARAM_FALLBACK_BAND`).
#[test]
fn route_agreement_measured() {
    let mut worst: f64 = 0.0;
    let shapes = [(1.0, 1.0, 1.5, 0.5, 0.5), (1.0, 1.0, 1.25, 0.8, 0.8), (1.0, 1.0, 1.0, 1.4, 1.4), (0.7, 1.3, 2.0, 0.3, 1.8), (2.0, 0.6, 1.1, 1.7, 0.4), (1.0, 2.0, 3.0, 1.0, 1.0)];
    for &(a, b, c, e1, e2) in &shapes {
        let s = Superellipsoid::new(a, b, c, e1, e2).unwrap();
        for i in 0..60 { for j in 0..30 {
            let t = -PI + 2.0 * PI * (i as f64 + 0.37) / 60.0;
            let p = -FRAC_PI_2 + PI * (j as f64 + 0.41) / 30.0;
            if !away(t, p) { continue; }
            let (x, y) = (s.curvature(s.point(t, p)), s.curvature_parametric(t, p));
            worst = worst.max((x.rho1 - y.rho1).abs().max((x.rho2 - y.rho2).abs()) / x.rho1);
        } }
    }
    eprintln!("routes: worst relative disagreement on the grid {worst:.2e}");
    assert!(worst < ROUTES_REL);
    // Distance from each singular parameter line: the Appendix 4 route stays accurate up to
    // the derivative floor; measured here down to 10·PARAM_FALLBACK_BAND (1e-5).
    let mut at_band: f64 = 0.0;
    for &(e1, e2) in &[(0.5, 1.4), (1.4, 0.5), (0.3, 1.8)] {
        let s = Superellipsoid::new(1.0, 1.3, 0.8, e1, e2).unwrap();
        for line in 0..4 {
            let mut msg = format!("eps ({e1},{e2}) line {line}:");
            for k in [1e-2, 1e-3, 1e-4, 10.0 * PARAM_FALLBACK_BAND] {
                let (t, p) = match line { 0 => (FRAC_PI_2 - k, 0.4), 1 => (k, 0.4), 2 => (0.6, k), _ => (0.6, FRAC_PI_2 - k) };
                let x = s.curvature(s.point(t, p));
                let y = s.curvature_parametric(t, p);
                let e = (x.rho1 - y.rho1).abs().max((x.rho2 - y.rho2).abs()) / x.rho1;
                if k == 10.0 * PARAM_FALLBACK_BAND { at_band = at_band.max(e); }
                msg += &format!(" {k:.0e}: {e:.1e}");
            }
            eprintln!("{msg}");
        }
    }
    assert!(at_band < ROUTES_REL);
}
