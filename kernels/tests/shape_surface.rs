//! Surface API of the superellipsoid: implicit function, gradient, Hessian, parametric map and
//! its derivatives, inverse map, normal, support point, bounding sphere, rotated AABB.
//!
//! Property tests check analytic quantities against independent identities (finite
//! differences, the implicit equation, the optimality of the support point, dense scans).

use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Quat, Vec3};
use proptest::prelude::*;

/// |F(R(θ, φ))|: F = f − 1 of a parametric point is a sum of a few powers of numbers in
/// [0, 1], each with relative error ≲ 1e-15; 1e-13 leaves room for the `powf` chains.
const SURFACE_RESIDUAL: f64 = 1e-13;
/// Relative agreement of analytic first/second derivatives with central differences of step
/// `FD_STEP`: truncation h² ≈ 1e-10 and round-off 1e-16/h ≈ 1e-10, times conditioning.
const FD_REL: f64 = 1e-6;
/// Central-difference step (relative to the shape size).
const FD_STEP: f64 = 1e-5;
/// Angles, components of unit vectors, and relative lengths computed by a few `powf` calls:
/// agreement to a few hundred ulps.
const ROUNDOFF: f64 = 1e-12;
/// Keep finite-difference checks this far (relative) from coordinate planes and parameter
/// singularities, where derivatives of `|t|^k` vary fast.
const AWAY: f64 = 0.05;

fn shape() -> impl Strategy<Value = Superellipsoid> {
    (0.5f64..2.0, 0.5f64..2.0, 0.5f64..2.0, 0.3f64..1.8, 0.3f64..1.8)
        .prop_map(|(a, b, c, e1, e2)| Superellipsoid::new(a, b, c, e1, e2).unwrap())
}

fn angles() -> impl Strategy<Value = (f64, f64)> { (-3.1f64..3.1, -1.55f64..1.55) }

fn rel(a: f64, b: f64, scale: f64) -> f64 { (a - b).abs() / scale.max(1e-300) }

fn vnear(a: Vec3, b: Vec3, tol: f64, what: &str) {
    let s = a.norm().max(b.norm()).max(1e-300);
    assert!((a - b).norm() <= tol * s, "{what}: {a:?} vs {b:?}");
}

fn far_from_singular(t: f64, p: f64) -> bool {
    t.cos().abs() > AWAY && t.sin().abs() > AWAY && p.cos().abs() > AWAY && p.sin().abs() > AWAY
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_0003), ..ProptestConfig::default() })]

    #[test]
    fn parametric_points_satisfy_the_implicit_equation(s in shape(), (t, p) in angles()) {
        let x = s.point(t, p);
        prop_assert!(s.implicit(x).abs() < SURFACE_RESIDUAL, "F = {}", s.implicit(x));
        prop_assert!(s.implicit_radial(x).abs() < SURFACE_RESIDUAL);
        // Inside / outside.
        prop_assert!(s.implicit(x * 0.9) < 0.0 && s.implicit(x * 1.1) > 0.0);
    }

    #[test]
    fn radial_function_is_distance_ratio(s in shape(), (t, p) in angles(), lam in 0.2f64..3.0) {
        let x = s.point(t, p);
        prop_assert!(rel(s.implicit_radial(x * lam), lam - 1.0, 1.0) < ROUNDOFF);
    }

    #[test]
    fn inverse_map_round_trips(s in shape(), (t, p) in angles()) {
        let x = s.point(t, p);
        let (t2, p2) = s.angles_of(x);
        vnear(s.point(t2, p2), x, ROUNDOFF, "R(angles_of(R))");
        if far_from_singular(t, p) {
            prop_assert!((t2 - t).abs() < ROUNDOFF * 10.0 && (p2 - p).abs() < ROUNDOFF * 10.0);
        }
    }

    #[test]
    fn gradient_and_hessian_match_finite_differences(s in shape(), (t, p) in angles(), r in 0.7f64..1.3) {
        prop_assume!(far_from_singular(t, p));
        let x = s.point(t, p) * r;
        // The step scales with the smallest coordinate: |x_i|^k varies on the scale |x_i|.
        let h = FD_STEP * x.abs().x.min(x.abs().y).min(x.abs().z);
        let g = s.implicit_gradient(x);
        let hm = s.implicit_hessian(x);
        let gs = g.norm();
        let hs = (0..3).map(|i| hm.row(i).norm()).fold(0.0, f64::max);
        for (i, e) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            let fd = (s.implicit(x + e * h) - s.implicit(x - e * h)) / (2.0 * h);
            prop_assert!(rel(g[i], fd, gs) < FD_REL, "df/dx{i}: {} vs {}", g[i], fd);
            let gd = (s.implicit_gradient(x + e * h) - s.implicit_gradient(x - e * h)) / (2.0 * h);
            for j in 0..3 {
                prop_assert!(rel(hm.m[j][i], gd[j], hs) < FD_REL, "H[{j}][{i}]: {} vs {}", hm.m[j][i], gd[j]);
            }
        }
        for i in 0..3 { for j in 0..3 { prop_assert_eq!(hm.m[i][j], hm.m[j][i]); } }
    }

    #[test]
    fn param_derivatives_match_finite_differences(s in shape(), (t, p) in angles()) {
        prop_assume!(far_from_singular(t, p));
        let h = FD_STEP;
        let d = s.param_derivatives(t, p);
        vnear(d.r, s.point(t, p), ROUNDOFF, "r");
        let dt = s.param_derivatives(t + h, p);
        let dtm = s.param_derivatives(t - h, p);
        let dp = s.param_derivatives(t, p + h);
        let dpm = s.param_derivatives(t, p - h);
        vnear(d.r_t, (dt.r - dtm.r) / (2.0 * h), FD_REL, "r_t");
        vnear(d.r_p, (dp.r - dpm.r) / (2.0 * h), FD_REL, "r_p");
        vnear(d.r_tt, (dt.r_t - dtm.r_t) / (2.0 * h), FD_REL, "r_tt");
        vnear(d.r_tp, (dp.r_t - dpm.r_t) / (2.0 * h), FD_REL, "r_tp");
        vnear(d.r_pp, (dp.r_p - dpm.r_p) / (2.0 * h), FD_REL, "r_pp");
    }

    #[test]
    fn normal_is_unit_outward_and_parallel_to_gradient_and_tangent_cross(s in shape(), (t, p) in angles()) {
        let x = s.point(t, p);
        let n = s.outward_normal(x);
        prop_assert!((n.norm() - 1.0).abs() < ROUNDOFF);
        prop_assert!(n.dot(x) > 0.0, "outward: n·x = {}", n.dot(x));
        let g = s.implicit_gradient(x);
        prop_assert!(n.cross(g).norm() < ROUNDOFF * g.norm());
        if far_from_singular(t, p) {
            let d = s.param_derivatives(t, p);
            let c = d.r_t.cross(d.r_p);
            // Paper eq. 36 orientation: R_θ × R_φ is outward.
            prop_assert!(c.dot(n) > 0.0);
            prop_assert!(n.cross(c).norm() < 1e2 * ROUNDOFF * c.norm());
        }
    }

    #[test]
    fn support_point_is_on_surface_with_normal_d_and_maximises_d_dot_x(s in shape(), (t, p) in angles(), (t2, p2) in angles()) {
        let d = Vec3::new(p.cos() * t.cos(), p.cos() * t.sin(), p.sin()) * 3.7;
        let x = s.support_point(d);
        prop_assert!(s.implicit(x).abs() < SURFACE_RESIDUAL);
        let n = s.outward_normal(x);
        prop_assert!(n.cross(d / d.norm()).norm() < 1e-9, "normal {n:?} vs d {d:?}");
        let y = s.point(t2, p2);
        prop_assert!(d.dot(y) <= d.dot(x) * (1.0 + ROUNDOFF));
        vnear(s.point_with_normal(d / d.norm()), x, ROUNDOFF, "point_with_normal");
    }

    #[test]
    fn bounding_radius_bounds_every_point(s in shape(), (t, p) in angles()) {
        prop_assert!(s.point(t, p).norm() <= s.bounding_radius() * (1.0 + ROUNDOFF));
    }

    #[test]
    fn aabb_contains_rotated_points_and_is_tight(s in shape(), (t, p) in angles(), axis in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), ang in -3.0f64..3.0) {
        let a = Vec3::new(axis.0, axis.1, axis.2);
        prop_assume!(a.norm() > 0.1);
        let q = Quat::from_axis_angle(a / a.norm(), ang);
        let hx = s.aabb_half_extents(q);
        let y = q.rotate(s.point(t, p)).abs();
        for i in 0..3 { prop_assert!(y[i] <= hx[i] * (1.0 + ROUNDOFF)); }
        // Tight: the support point along each world axis reaches the box face.
        let m = q.to_mat3();
        for (i, e) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            let w = q.rotate(s.support_point(m.row(i)));
            prop_assert!(rel(w.dot(e), hx[i], hx[i]) < ROUNDOFF);
        }
    }

    #[test]
    fn reflections_of_the_shape(s in shape(), (t, p) in angles()) {
        let x = s.point(t, p) * 1.05;
        let n = s.outward_normal(x);
        for (sx, sy, sz) in [(-1.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, -1.0)] {
            let m = Vec3::new(sx, sy, sz);
            prop_assert_eq!(s.implicit(x.mul_elem(m)), s.implicit(x));
            vnear(s.outward_normal(x.mul_elem(m)), n.mul_elem(m), ROUNDOFF, "reflected normal");
        }
    }
}

/// A dense (θ, φ) scan: the closed-form bounding radius equals the largest sampled |R|.
#[test]
fn bounding_radius_equals_dense_scan_maximum() {
    for &(a, b, c, e1, e2) in &[(1.0, 1.0, 1.0, 0.5, 0.5), (1.0, 2.0, 0.5, 0.3, 0.8), (1.0, 1.0, 1.5, 1.4, 1.4), (2.0, 1.0, 1.0, 0.7, 1.6), (1.0, 1.2, 1.3, 1.0, 0.6)] {
        let s = Superellipsoid::new(a, b, c, e1, e2).unwrap();
        let n = 400;
        let mut best: f64 = 0.0;
        for i in 0..=n { for j in 0..=n {
            let t = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            let p = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * j as f64 / n as f64;
            best = best.max(s.point(t, p).norm());
        } }
        let r = s.bounding_radius();
        // A grid of spacing π/400 samples the smooth maximum to O(h²) ≈ 6e-5 relative.
        assert!(r >= best * (1.0 - ROUNDOFF) && r <= best * (1.0 + 1e-4), "{s:?}: {r} vs scan {best}");
    }
    // Cube-like limit check: ε1 = ε2 = ε → max |R|² = (r^(2k)·3)^(1/k) for equal axes.
    let eps: f64 = 0.5;
    let s = Superellipsoid::new(1.0, 1.0, 1.0, eps, eps).unwrap();
    let k = 1.0 / (1.0 - eps);
    let expected = (2f64.powf(1.0 / k) * 1f64).powf(1.0); // x–y section: (1 + 1)^(1/k)
    let expected = ((expected.powf(k) + 1.0).powf(1.0 / k)).sqrt();
    assert!(rel(s.bounding_radius(), expected, 1.0) < ROUNDOFF);
}

/// Sphere and ellipsoid limits against closed forms.
#[test]
fn sphere_and_ellipsoid_closed_forms() {
    let e = Superellipsoid::new(1.0, 2.0, 3.0, 1.0, 1.0).unwrap();
    let x = e.point(0.7, -0.3);
    let n = e.outward_normal(x);
    let g = Vec3::new(x.x, x.y / 4.0, x.z / 9.0);
    vnear(n, g / g.norm(), ROUNDOFF, "ellipsoid normal");
    let d = Vec3::new(0.3, -0.5, 0.8);
    let dd = Vec3::new(d.x, 4.0 * d.y, 9.0 * d.z);
    vnear(e.support_point(d), dd / (d.x * d.x + 4.0 * d.y * d.y + 9.0 * d.z * d.z).sqrt(), ROUNDOFF, "ellipsoid support");
    // The general path, exponents a hair away from 1, agrees with the ellipsoid fast path.
    let e2 = Superellipsoid::new(1.0, 2.0, 3.0, 1.0 + 1e-12, 1.0 - 1e-12).unwrap();
    vnear(e2.support_point(d), e.support_point(d), 1e-10, "support near ellipsoid");
    vnear(e2.outward_normal(x), n, 1e-10, "normal near ellipsoid");
    let s = Superellipsoid::new(1.5, 1.5, 1.5, 1.0, 1.0).unwrap();
    assert_eq!(s.bounding_radius(), 1.5);
    let q = Quat::from_axis_angle(Vec3::new(0.6, 0.0, 0.8), 0.9);
    vnear(s.aabb_half_extents(q), Vec3::splat(1.5), ROUNDOFF, "sphere AABB");
}

/// Every surface function is finite at the singular parameter values and coordinate planes.
#[test]
fn finite_at_singular_points() {
    use std::f64::consts::{FRAC_PI_2, PI};
    let thetas = [0.0, FRAC_PI_2, PI, -FRAC_PI_2, -PI, 1e-300, FRAC_PI_2 + 1e-16];
    let phis = [0.0, FRAC_PI_2, -FRAC_PI_2, 1e-300, FRAC_PI_2 - 1e-16];
    for &(e1, e2) in &[(0.2, 0.2), (0.5, 1.4), (1.4, 0.5), (1.0, 1.9), (1.9, 1.9), (1.0, 1.0), (0.5, 0.5), (1.5, 1.5)] {
        let s = Superellipsoid::new(1.0, 1.3, 0.8, e1, e2).unwrap();
        for &t in &thetas { for &p in &phis {
            let d = s.param_derivatives(t, p);
            for v in [d.r, d.r_t, d.r_p, d.r_tt, d.r_tp, d.r_pp] { assert!(v.is_finite(), "{s:?} ({t},{p}): {d:?}"); }
            let x = s.point(t, p);
            assert!(s.implicit(x).abs() < SURFACE_RESIDUAL);
            let n = s.outward_normal(x);
            assert!(n.is_finite() && (n.norm() - 1.0).abs() < ROUNDOFF && n.dot(x) > 0.0, "{s:?} ({t},{p}) n={n:?}");
            let h = s.implicit_hessian(x);
            for i in 0..3 { assert!(h.row(i).is_finite(), "{s:?} ({t},{p}) H={h:?}"); }
            let (t2, p2) = s.angles_of(x);
            assert!(t2.is_finite() && p2.is_finite());
            vnear(s.point(t2, p2), x, ROUNDOFF, "inverse at singular point");
        } }
        for d in [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::Z, Vec3::new(1.0, 1.0, 0.0), Vec3::ZERO, Vec3::splat(f64::NAN)] {
            let x = s.support_point(d);
            assert!(x.is_finite() && s.implicit(x).abs() < SURFACE_RESIDUAL, "{s:?} d={d:?} x={x:?}");
        }
        assert!(s.outward_normal(Vec3::ZERO).is_finite());
        assert!(s.bounding_radius().is_finite());
    }
}

/// Invalid parameters name the field and its valid range.
#[test]
fn invalid_parameters_are_named() {
    use curvdem_kernels::Error;
    for (args, name) in [((0.0, 1.0, 1.0, 1.0, 1.0), "rx"), ((1.0, -1.0, 1.0, 1.0, 1.0), "ry"), ((1.0, 1.0, f64::NAN, 1.0, 1.0), "rz"), ((1.0, 1.0, 1.0, 2.0, 1.0), "eps1"), ((1.0, 1.0, 1.0, 1.0, 0.0), "eps2")] {
        match Superellipsoid::new(args.0, args.1, args.2, args.3, args.4) {
            Err(Error::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("expected error naming {name}, got {other:?}"),
        }
    }
}

/// Measures the support map's accuracy on a grid: the outward normal at `support_point(d)`
/// against `d` (angle) and the implicit residual.
#[test]
fn support_point_accuracy_measured() {
    let (mut worst_ang, mut worst_res): (f64, f64) = (0.0, 0.0);
    for &(a, b, c, e1, e2) in &[(1.0, 1.0, 1.5, 0.5, 0.5), (1.0, 1.0, 1.0, 1.4, 1.4), (0.7, 1.3, 2.0, 0.3, 1.8), (2.0, 0.6, 1.1, 1.7, 0.4), (1.0, 1.2, 0.9, 1.9, 1.9)] {
        let s = Superellipsoid::new(a, b, c, e1, e2).unwrap();
        for i in 0..40 { for j in 0..20 {
            let t = -std::f64::consts::PI + 2.0 * std::f64::consts::PI * (i as f64 + 0.3) / 40.0;
            let p = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * (j as f64 + 0.6) / 20.0;
            let d = Vec3::new(p.cos() * t.cos(), p.cos() * t.sin(), p.sin());
            let x = s.support_point(d);
            worst_ang = worst_ang.max(s.outward_normal(x).cross(d).norm());
            worst_res = worst_res.max(s.implicit(x).abs());
        } }
    }
    eprintln!("support: worst normal angle {worst_ang:.2e} rad, worst |F| {worst_res:.2e}");
    assert!(worst_ang < 1e-12 && worst_res < SURFACE_RESIDUAL);
}

/// `ConvexShape::validate` (a fast path on the bits, then the constructor) accepts exactly what
/// the constructor accepts, field by field, at the edges of the ranges: zero of both signs,
/// subnormals, the largest finite, infinities, NaN and the neighbours of 2 for the exponents.
#[test]
fn validate_agrees_with_the_constructor_at_the_range_edges() {
    use curvdem_kernels::shape::ConvexShape;
    let edges = [0.0, -0.0, f64::from_bits(1), 1e-300, 0.5, 1.0, 1.9999999999999998, 2.0, 2.0000000000000004, 3.0, f64::MAX, f64::INFINITY, -1.0, f64::NEG_INFINITY, f64::NAN];
    let mut checked = 0;
    for field in 0..5 {
        for &v in &edges {
            let mut p = [1.0, 0.9, 1.2, 0.7, 1.3];
            p[field] = v;
            let s = Superellipsoid { rx: p[0], ry: p[1], rz: p[2], eps1: p[3], eps2: p[4] };
            let by_new = Superellipsoid::new(p[0], p[1], p[2], p[3], p[4]).map(|_| ());
            assert_eq!(format!("{:?}", s.validate()), format!("{by_new:?}"), "field {field} = {v:e}");
            checked += usize::from(by_new.is_err());
        }
    }
    assert!(checked >= 30, "{checked} rejected cases");
}
