//! Contact detection: closed forms through the general path, constructed common-normal
//! configurations, a brute-force global check, symmetry, rigid-motion invariance,
//! separation, continuity along trajectories, warm starts, and input errors.

use curvdem_kernels::geom::common_normal::fibonacci_direction;
use curvdem_kernels::geom::{contact, contact_plane, contact_sphere_sphere, ContactStatus, Plane, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Error, Quat, Vec3};
use proptest::prelude::*;

/// Agreement of the general path with closed forms and constructed configurations, relative to
/// the body size: support points carry ~1e-15 relative error, the solver stops at a normal
/// correction of 1e-9 rad (δ error ~ R·1e-18); 1e-11 leaves room for cancellation in δ and
/// the conditioning of near-flat faces.
const LENGTH_REL: f64 = 1e-11;
/// Normal agreement (rad) with a constructed configuration: the Newton stopping criterion is
/// 1e-9 rad, but near-flat regions (ε = 0.3) amplify support-point round-off into the normal.
const NORMAL_ANGLE: f64 = 1e-6;
/// Brute-force global check: no sampled direction may give an overlap smaller than δ by more
/// than this (relative to size); the support points are exact, so any violation would mean a
/// non-global stationary point.
const BRUTE_REL: f64 = 1e-12;
/// Directions of the brute-force check.
const BRUTE_DIRECTIONS: u32 = 4000;

fn unit_quat() -> impl Strategy<Value = Quat> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter_map("non-zero", |(w, x, y, z)| Quat::new(w, x, y, z).try_normalize())
}
fn unit_vec() -> impl Strategy<Value = Vec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_filter_map("non-zero", |(x, y, z)| {
        let v = Vec3::new(x, y, z);
        if v.norm() > 0.1 { v.try_normalize() } else { None }
    })
}
/// The paper's shape range plus margins: ε ∈ [0.3, 1.9], η ∈ [1, 3].
fn paper_shape() -> impl Strategy<Value = Superellipsoid> {
    (0.5f64..1.5, 1.0f64..3.0, 0.3f64..1.9).prop_map(|(r, eta, eps)| Superellipsoid::paper_family(r, eta, eps).unwrap())
}

fn pose(p: Vec3, q: Quat) -> Pose { Pose { position: p, orientation: q } }

/// World support point of a posed superellipsoid (the shape's own support map).
fn support(s: &Superellipsoid, p: &Pose, n: Vec3) -> Vec3 {
    p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n)))
}

/// Places `j` so that its deepest point along `-n` is `delta` behind `i`'s point with
/// normal `n`: a common-normal configuration with overlap `delta` along `n`.
fn construct(si: &Superellipsoid, pi: &Pose, sj: &Superellipsoid, qj: Quat, n: Vec3, delta: f64) -> Pose {
    let a = support(si, pi, n);
    let b_rel = qj.rotate(sj.support_point(qj.inverse_rotate(-n)));
    pose(a - b_rel - n * delta, qj)
}

/// Brute force: the smallest overlap `h_i(n) + h_j(-n)` over a Fibonacci sphere.
fn brute_min_overlap(si: &Superellipsoid, pi: &Pose, sj: &Superellipsoid, pj: &Pose) -> f64 {
    (0..BRUTE_DIRECTIONS)
        .map(|k| {
            let n = fibonacci_direction(k, BRUTE_DIRECTIONS);
            n.dot(support(si, pi, n) - support(sj, pj, -n))
        })
        .fold(f64::INFINITY, f64::min)
}

fn se(s: Superellipsoid) -> Shape { Shape::Superellipsoid(s) }

#[test]
fn spheres_through_the_general_path_match_the_closed_form() {
    let cases = [(1.0, 0.7, Vec3::new(1.6, 0.2, -0.1)), (0.5, 2.0, Vec3::new(-0.3, 2.4, 0.4)), (1.0, 1.0, Vec3::new(0.0, 0.0, 2.0 - 1e-8))];
    for (ri, rj, d) in cases {
        let (ci, cj) = (Vec3::new(0.3, -0.2, 0.1), Vec3::new(0.3, -0.2, 0.1) + d);
        let exact = contact_sphere_sphere(ci, ri, cj, rj).unwrap().unwrap();
        let (a, b) = (Superellipsoid::new(ri, ri, ri, 1.0, 1.0).unwrap(), Superellipsoid::new(rj, rj, rj, 1.0, 1.0).unwrap());
        let qi = Quat::new(0.9, 0.1, -0.3, 0.2).try_normalize().unwrap();
        let qj = Quat::new(0.2, 0.7, 0.1, -0.4).try_normalize().unwrap();
        for (shape_i, shape_j) in [(se(a), se(b)), (Shape::Sphere(Sphere::new(ri).unwrap()), se(b)), (se(a), Shape::Sphere(Sphere::new(rj).unwrap()))] {
            let c = contact(&shape_i, &pose(ci, qi), &shape_j, &pose(cj, qj), &mut WarmStart::default()).unwrap().unwrap();
            let scale = ri.min(rj);
            assert!((c.delta - exact.delta).abs() <= LENGTH_REL * scale, "{} vs {}", c.delta, exact.delta);
            assert!((c.normal - exact.normal).norm() <= NORMAL_ANGLE);
            assert!((c.point_i - exact.point_i).norm() <= LENGTH_REL * scale * 10.0);
            assert!((c.point_j - exact.point_j).norm() <= LENGTH_REL * scale * 10.0);
            assert_eq!(c.status, ContactStatus::Converged);
        }
    }
}

/// Two bodies at the same centre: `Error::Degenerate` (centre distance 0) for every shape
/// pair, through the dispatcher and from the generic pair routine itself. Before: spheres gave
/// `None` from `contact_sphere_sphere` (and `Unsupported` from the dispatcher), superellipsoids
/// a "contact" from a cold start along body i's x axis. Catches `Ok(_)` and any other error.
#[test]
fn coincident_centres_are_a_degenerate_error_for_every_pair() {
    use curvdem_kernels::geom::contact_convex;
    let degenerate = |r: Result<Option<curvdem_kernels::geom::Contact>, Error>, what: &str| match r {
        Err(Error::Degenerate { what: w, value, .. }) => assert!(w.contains("centre distance") && value == 0.0, "{what}: {w} = {value}"),
        other => panic!("{what}: expected Error::Degenerate, got {other:?}"),
    };
    let c = Vec3::new(0.3, -0.2, 0.1);
    let (qi, qj) = (Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 0.4), Quat::from_axis_angle(Vec3::X, 1.1));
    let (pi, pj) = (pose(c, qi), pose(c, qj));
    let sph = Shape::Sphere(Sphere::new(1.0).unwrap());
    let small = Shape::Sphere(Sphere::new(0.5).unwrap());
    let a = Superellipsoid::paper_family(1.0, 1.5, 0.8).unwrap();
    let b = Superellipsoid::new(1.0, 2.0, 0.7, 0.4, 1.6).unwrap();
    for (si, sj, name) in [(sph, small, "sphere-sphere"), (sph, se(a), "sphere-superellipsoid"), (se(a), small, "superellipsoid-sphere"), (se(a), se(b), "superellipsoid-superellipsoid"), (se(a), se(a), "identical superellipsoids")] {
        degenerate(contact(&si, &pi, &sj, &pj, &mut WarmStart::default()), name);
        // A warm start does not make the pair less degenerate.
        degenerate(contact(&si, &pi, &sj, &pj, &mut WarmStart { normal_body_i: Vec3::Z, valid: true, previous_body_i: Vec3::ZERO, gap: 0.0 }), name);
    }
    degenerate(contact_sphere_sphere(c, 1.0, c, 0.5), "contact_sphere_sphere");
    let ball = Sphere::new(1.0).unwrap();
    degenerate(contact_convex(&ball, &pi, &a, &pj, &mut WarmStart::default()), "contact_convex sphere-superellipsoid");
    degenerate(contact_convex(&a, &pi, &ball, &pj, &mut WarmStart::default()), "contact_convex superellipsoid-sphere");
    degenerate(contact_convex(&a, &pi, &b, &pj, &mut WarmStart::default()), "contact_convex superellipsoid-superellipsoid");
}

/// Non-finite centres, radii and orientations given straight to the pair routines (which the
/// dispatcher's validation does not guard) are errors naming the argument. Before: NaN
/// centres or radii gave `Ok(None)` from `contact_sphere_sphere` (every compare fails), and a
/// NaN orientation `NotConverged` after 496 iterations. Catches `Ok(None)` and a wrong name.
#[test]
fn non_finite_pair_inputs_name_the_argument() {
    use curvdem_kernels::geom::contact_convex;
    let named = |r: Result<Option<curvdem_kernels::geom::Contact>, Error>, expect: &str| match r {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, expect),
        other => panic!("expected InvalidParameter {expect}, got {other:?}"),
    };
    let (nan, inf) = (f64::NAN, f64::INFINITY);
    let c = Vec3::new(0.3, -0.2, 0.1);
    let far = Vec3::new(10.0, 0.0, 0.0);
    named(contact_sphere_sphere(Vec3::new(nan, 0.0, 0.0), 1.0, c, 1.0), "c_i");
    named(contact_sphere_sphere(c, 1.0, Vec3::new(0.0, inf, 0.0), 1.0), "c_j");
    named(contact_sphere_sphere(c, nan, far, 1.0), "r_i");
    named(contact_sphere_sphere(c, 1.0, c + Vec3::X, inf), "r_j");
    // Finite and separated is still `Ok(None)`, and overlapping is a contact.
    assert_eq!(contact_sphere_sphere(c, 1.0, far, 1.0), Ok(None));
    assert!(contact_sphere_sphere(c, 1.0, c + Vec3::X, 1.0).unwrap().is_some());
    let a = Superellipsoid::paper_family(1.0, 1.5, 0.8).unwrap();
    let ok = pose(c, Quat::IDENTITY);
    let nan_q = pose(c + Vec3::X, Quat::new(nan, 0.0, 0.0, 0.0));
    let nan_p = pose(Vec3::new(0.0, 0.0, nan), Quat::IDENTITY);
    let ball = Sphere::new(1.0).unwrap();
    named(contact_convex(&a, &ok, &a, &nan_p, &mut WarmStart::default()), "pose_b.position");
    named(contact_convex(&a, &nan_p, &a, &ok, &mut WarmStart::default()), "pose_a.position");
    named(contact_convex(&a, &ok, &a, &nan_q, &mut WarmStart::default()), "pose_b.orientation");
    named(contact_convex(&ball, &pose(Vec3::new(inf, 0.0, 0.0), Quat::IDENTITY), &a, &ok, &mut WarmStart::default()), "pose_a.position");
    named(contact_convex(&ball, &pose(c + Vec3::X, Quat::IDENTITY), &a, &pose(c, Quat::new(nan, 0.0, 0.0, 0.0)), &mut WarmStart::default()), "pose_b.orientation");
    named(contact_convex(&a, &nan_q, &ball, &ok, &mut WarmStart::default()), "pose_a.orientation");
    named(contact_convex(&a, &ok, &ball, &pose(Vec3::new(0.0, nan, 0.0), Quat::IDENTITY), &mut WarmStart::default()), "pose_b.position");
}

#[test]
fn invalid_input_names_the_field() {
    let s = se(Superellipsoid::paper_family(1.0, 1.5, 0.8).unwrap());
    let bad_q = pose(Vec3::ZERO, Quat::new(1.0, 0.1, 0.0, 0.0));
    let ok = pose(Vec3::new(1.0, 0.0, 0.0), Quat::IDENTITY);
    match contact(&s, &bad_q, &s, &ok, &mut WarmStart::default()) {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "pose_i.orientation"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
    let nan_p = pose(Vec3::new(f64::NAN, 0.0, 0.0), Quat::IDENTITY);
    match contact(&s, &ok, &s, &nan_p, &mut WarmStart::default()) {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "pose_j.position"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
    let bad_shape = Shape::Superellipsoid(Superellipsoid { rx: 1.0, ry: 1.0, rz: 1.0, eps1: 2.5, eps2: 1.0 });
    match contact(&bad_shape, &ok, &s, &Pose::default(), &mut WarmStart::default()) {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "eps1"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
    let plane = Plane { normal: Vec3::new(0.0, 0.0, 2.0), offset: 0.0 };
    match contact_plane(&s, &ok, &plane) {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "plane.normal"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn superellipsoid_plane_matches_dense_surface_scan() {
    // Brute force: the lowest of 721 × 361 parametric surface points below the plane z = 0.
    let s = Superellipsoid::new(1.0, 0.7, 1.8, 0.4, 1.5).unwrap();
    let q = Quat::new(0.8, 0.3, -0.5, 0.1).try_normalize().unwrap();
    let p = pose(Vec3::new(0.1, 0.2, 0.3), q);
    let plane = Plane { normal: Vec3::Z, offset: 0.0 };
    let c = contact_plane(&se(s), &p, &plane).unwrap().unwrap();
    let mut lowest = f64::INFINITY;
    for a in 0..=720 {
        for b in 0..=360 {
            let (t, ph) = (-std::f64::consts::PI + a as f64 * std::f64::consts::PI / 360.0, -std::f64::consts::FRAC_PI_2 + b as f64 * std::f64::consts::PI / 360.0);
            lowest = lowest.min((p.position + q.rotate(s.point(t, ph))).z);
        }
    }
    // Grid spacing 0.5° on a body of size ~2: the scan is within 2·(size·dθ)²/R of the minimum.
    const SCAN_REL: f64 = 1e-3;
    assert!(c.delta >= -lowest - LENGTH_REL, "kernel δ {} < scanned {}", c.delta, -lowest);
    assert!(c.delta <= -lowest + SCAN_REL, "kernel δ {} vs scanned {}", c.delta, -lowest);
    assert_eq!(c.normal, -Vec3::Z);
    assert!(c.point_j.z.abs() <= LENGTH_REL);
    // Lifted clear of the plane: no contact.
    let lifted = pose(p.position + Vec3::new(0.0, 0.0, c.delta * 1.0001), q);
    assert!(contact_plane(&se(s), &lifted, &plane).unwrap().is_none());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, rng_seed: proptest::test_runner::RngSeed::Fixed(0xc0_47ac7), ..ProptestConfig::default() })]

    /// Constructed common-normal configurations: δ and n recovered, and no direction of a dense
    /// sample gives a smaller overlap (the stationary point found is the global minimum).
    #[test]
    fn constructed_contacts_are_recovered_and_global(si in paper_shape(), sj in paper_shape(), qi in unit_quat(), qj in unit_quat(),
                                                     n in unit_vec(), log_d in -8.0f64..-1.0, shift in unit_vec()) {
        let pi = pose(shift * 3.0, qi);
        let scale = si.bounding_radius().min(sj.bounding_radius()).min(si.rx).min(sj.rx);
        let delta = 10f64.powf(log_d) * scale;
        let pj = construct(&si, &pi, &sj, qj, n, delta);
        let c = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default());
        let c = c.unwrap();
        // A constructed configuration may have a smaller global minimum elsewhere (then it is
        // still an overlap); the brute force decides which δ is right.
        let brute = brute_min_overlap(&si, &pi, &sj, &pj).min(delta);
        let c = c.expect("overlapping pair reported as separated");
        prop_assert!(c.delta <= brute + BRUTE_REL * scale + LENGTH_REL * scale, "δ {} brute {}", c.delta, brute);
        if brute >= delta - LENGTH_REL * scale {
            prop_assert!((c.delta - delta).abs() <= LENGTH_REL * scale, "δ {} vs constructed {}", c.delta, delta);
        }
        prop_assert!(c.delta > 0.0 && c.normal.is_finite() && (c.normal.norm() - 1.0).abs() < 1e-14);
    }

    /// Swapping i and j gives the same δ and the reversed normal; the surface points swap.
    #[test]
    fn swapping_bodies_reverses_the_normal(si in paper_shape(), sj in paper_shape(), qi in unit_quat(), qj in unit_quat(),
                                            n in unit_vec(), log_d in -6.0f64..-1.0) {
        let pi = pose(Vec3::new(0.2, -0.4, 0.9), qi);
        let scale = si.rx.min(sj.rx);
        let pj = construct(&si, &pi, &sj, qj, n, 10f64.powf(log_d) * scale);
        let a = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default()).unwrap().unwrap();
        let b = contact(&se(sj), &pj, &se(si), &pi, &mut WarmStart::default()).unwrap().unwrap();
        prop_assert!((a.delta - b.delta).abs() <= LENGTH_REL * scale, "{} vs {}", a.delta, b.delta);
        prop_assert!((a.normal + b.normal).norm() <= NORMAL_ANGLE);
        prop_assert!((a.point_i - b.point_j).norm() <= NORMAL_ANGLE * scale * 10.0);
    }

    /// A rigid motion of the pair moves the normal and points and leaves δ unchanged.
    #[test]
    fn rigid_motion_invariance(si in paper_shape(), sj in paper_shape(), qi in unit_quat(), qj in unit_quat(),
                               n in unit_vec(), log_d in -6.0f64..-1.0, rot in unit_quat(), t in unit_vec()) {
        let pi = pose(Vec3::new(-0.3, 0.1, 0.4), qi);
        let scale = si.rx.min(sj.rx);
        let pj = construct(&si, &pi, &sj, qj, n, 10f64.powf(log_d) * scale);
        let a = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default()).unwrap().unwrap();
        let tr = t * 5.0;
        let mv = |p: &Pose| pose(rot.rotate(p.position) + tr, rot.mul(p.orientation));
        let b = contact(&se(si), &mv(&pi), &se(sj), &mv(&pj), &mut WarmStart::default()).unwrap().unwrap();
        prop_assert!((a.delta - b.delta).abs() <= LENGTH_REL * scale * 10.0, "{} vs {}", a.delta, b.delta);
        prop_assert!((rot.rotate(a.normal) - b.normal).norm() <= NORMAL_ANGLE);
        prop_assert!((rot.rotate(a.point) + tr - b.point).norm() <= NORMAL_ANGLE * scale * 10.0);
    }

    /// Constructed gaps (the normal is a separating axis) give no contact.
    #[test]
    fn separated_pairs_give_no_contact(si in paper_shape(), sj in paper_shape(), qi in unit_quat(), qj in unit_quat(),
                                       n in unit_vec(), log_gap in -8.0f64..0.0) {
        let pi = pose(Vec3::ZERO, qi);
        let pj = construct(&si, &pi, &sj, qj, n, -(10f64.powf(log_gap)) * si.rx.min(sj.rx));
        let mut w = WarmStart::default();
        prop_assert!(contact(&se(si), &pi, &se(sj), &pj, &mut w).unwrap().is_none());
        // Sphere–superellipsoid too.
        let sph = Sphere::new(sj.rx).unwrap();
        let ps = pose(support(&si, &pi, n) + n * (sj.rx + 10f64.powf(log_gap) * sj.rx), Quat::IDENTITY);
        prop_assert!(contact(&se(si), &pi, &Shape::Sphere(sph), &ps, &mut WarmStart::default()).unwrap().is_none());
    }
}

/// δ is continuous along a smooth trajectory (MTD is 1-Lipschitz in a translation, and moves
/// by at most `R_bound · angle` under a rotation), and the warm start keeps the iteration
/// count low.
#[test]
fn delta_is_continuous_along_a_trajectory_and_warm_starts_are_cheap() {
    for (eps_i, eps_j) in [(0.5, 1.4), (1.0, 1.0), (0.3, 1.9), (1.2, 0.8)] {
        let si = Superellipsoid::paper_family(1.0, 1.5, eps_i).unwrap();
        let sj = Superellipsoid::paper_family(0.8, 1.2, eps_j).unwrap();
        let pi = pose(Vec3::ZERO, Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 0.3));
        let n0 = Vec3::new(0.5, 0.5, 0.70710678118654757);
        let pj0 = construct(&si, &pi, &sj, Quat::IDENTITY, n0, 0.02);
        let mut warm = WarmStart::default();
        let mut prev: Option<(f64, Pose)> = None;
        let steps = 2000;
        let mut warm_iters = 0u32;
        for k in 0..=steps {
            let s = k as f64 / steps as f64;
            let pj = pose(pj0.position + Vec3::new(0.1 * (6.0 * s).sin(), 0.05 * s, -0.02 * s), Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.8 * s));
            let c = contact(&se(si), &pi, &se(sj), &pj, &mut warm).unwrap();
            let d = c.map_or(0.0, |c| c.delta);
            if let Some(c) = c { if k > 0 { warm_iters = warm_iters.max(c.iterations); } }
            if let Some((dp, pp)) = prev {
                let moved = (pj.position - pp.position).norm() + sj.bounding_radius() * 0.8 / steps as f64;
                assert!((d - dp).abs() <= moved + LENGTH_REL, "ε=({eps_i},{eps_j}) step {k}: δ {dp} → {d}, bound {moved}");
            }
            prev = Some((d, pj));
        }
        assert!(warm_iters <= 6, "ε=({eps_i},{eps_j}): warm-started solve took {warm_iters} iterations");
    }
}

/// Regression: face-to-face contact of two cube-like bodies (ε = 0.3) along a body axis. The
/// support map jumps across the flat faces, so a brute-force direction sample never reaches
/// the exact normal; the kernel must still return δ exactly (it once made a global check
/// in the tests fail, not the kernel: kept to pin the flat-face behaviour).
#[test]
fn regression_face_to_face_cubes_eps_0_3() {
    let s = Superellipsoid::paper_family(0.5, 1.0, 0.3).unwrap();
    let q = Quat::new(0.0, 0.0, 0.0, -1.0);
    let pi = pose(Vec3::new(0.0, 0.0, 0.0), q);
    let pj = construct(&s, &pi, &s, q, Vec3::Z, 0.05);
    let c = contact(&se(s), &pi, &se(s), &pj, &mut WarmStart::default()).unwrap().unwrap();
    assert!((c.delta - 0.05).abs() <= LENGTH_REL, "δ = {}", c.delta);
    assert!((c.normal - Vec3::Z).norm() <= NORMAL_ANGLE);
}

/// The warm start is stored in body i's frame, so a rigid rotation of the whole pair leaves it
/// converged: zero Newton iterations on the rotated pair.
#[test]
fn warm_start_survives_a_rigid_rotation_of_the_pair() {
    let si = Superellipsoid::paper_family(1.0, 1.5, 0.5).unwrap();
    let sj = Superellipsoid::paper_family(0.9, 1.2, 1.4).unwrap();
    let pi = pose(Vec3::ZERO, Quat::IDENTITY);
    let pj = construct(&si, &pi, &sj, Quat::from_axis_angle(Vec3::X, 0.4), Vec3::new(0.6, 0.0, 0.8), 1e-3);
    let mut warm = WarmStart::default();
    let a = contact(&se(si), &pi, &se(sj), &pj, &mut warm).unwrap().unwrap();
    let rot = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 1.0);
    let mv = |p: &Pose| pose(rot.rotate(p.position), rot.mul(p.orientation));
    let b = contact(&se(si), &mv(&pi), &se(sj), &mv(&pj), &mut warm).unwrap().unwrap();
    assert!((a.delta - b.delta).abs() <= LENGTH_REL);
    assert_eq!(b.iterations, 0, "warm start in body i's frame should already be converged");
}

/// Directions of the dense brute-force check of the G3 regression: spacing ≈ 8e-3 rad.
const BRUTE_DIRECTIONS_DENSE: u32 = 200_000;

/// Regression: a pair of the paper's G3 specimen (ε ≈ 0.64, η ≈ 1.45) during gas compression
/// (`curvdem triaxial --group G3 --particles 200`, step 28448, particles 118 and 175). The
/// common normal lies next to a symmetry plane of a body, where the support point moves as
/// `|n_⊥|^(ε/(2−ε))`: plain Newton overshot across the plane by the factor (2 − 2ε)/ε > 1
/// and bounced until the budget and the fallback ran out ("did not converge, residual 5e-4").
/// Warm and cold starts must both converge to the same δ, never above a dense brute force.
#[test]
fn regression_g3_pair_near_a_symmetry_plane_eps_0_64() {
    let si = Superellipsoid::new(0.0002700216460648624, 0.0002700216460648624, 0.00040263052479481347, 0.6439152606337833, 0.6439152606337833).unwrap();
    let pi = pose(
        Vec3::new(0.004297630982689355, 0.004800937132936962, 0.004935507724484607),
        Quat::new(-0.5492439748627548, -0.46129957868815563, -0.5415588035345154, 0.4384607360908798),
    );
    let sj = Superellipsoid::new(0.00032616210653639376, 0.00032616210653639376, 0.0004661667365003409, 0.648215633001769, 0.648215633001769).unwrap();
    let pj = pose(
        Vec3::new(0.00451102044839009, 0.004736542492167616, 0.004321749838963478),
        Quat::new(-0.6842465738098576, 0.6143257430030585, -0.3085617315662936, -0.24331084136557055),
    );
    let warm_in = WarmStart { normal_body_i: Vec3::new(0.9660378877910808, 0.25363588734708925, 0.049392671539430055), valid: true, previous_body_i: Vec3::ZERO, gap: 0.0 };
    let scale = si.rx.min(sj.rx);
    let brute = (0..BRUTE_DIRECTIONS_DENSE)
        .map(|k| {
            let n = fibonacci_direction(k, BRUTE_DIRECTIONS_DENSE);
            n.dot(support(&si, &pi, n) - support(&sj, &pj, -n))
        })
        .fold(f64::INFINITY, f64::min);
    let warm = contact(&se(si), &pi, &se(sj), &pj, &mut warm_in.clone()).unwrap().unwrap();
    let cold = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default()).unwrap().unwrap();
    for c in [warm, cold] {
        assert_eq!(c.status, ContactStatus::Converged);
        assert!(c.delta > 0.0 && c.delta <= brute + BRUTE_REL * scale, "δ {} brute {}", c.delta, brute);
        // The common-normal condition: p_i − p_j ∥ n, and both points are the support points.
        let w = c.point_i - c.point_j;
        assert!((w - c.normal * w.dot(c.normal)).norm() <= LENGTH_REL * scale, "p_i − p_j not along n");
        assert!((support(&si, &pi, c.normal) - c.point_i).norm() <= LENGTH_REL * scale);
    }
    assert!((warm.delta - cold.delta).abs() <= LENGTH_REL * scale, "warm δ {} cold δ {}", warm.delta, cold.delta);
    assert!(warm.iterations <= 6, "warm-started solve took {} iterations", warm.iterations);
}

/// Surface points of the predicted last Newton step (moved to first order by the radius of
/// curvature, not evaluated): against the support points evaluated at the returned normal.
/// The step is ≤ 1e-6 rad, so the first-order update leaves ≲ |dR/dn| 1e-12 body sizes.
const PREDICTED_POINT_REL: f64 = 1e-9;

/// Regression for the Newton run that ends on a predicted step (no support evaluation at its
/// end): along a warm-started trajectory, the returned points and δ must be those of the
/// support map at the returned normal.
#[test]
fn warm_started_contacts_are_consistent_with_the_support_map_at_their_normal() {
    let world = |s: &Superellipsoid, p: &Pose, n: Vec3| p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n)));
    for (eps_i, eps_j) in [(0.5, 1.4), (0.5, 0.5), (1.4, 1.4), (1.2, 0.8)] {
        let si = Superellipsoid::paper_family(1.0, 1.5, eps_i).unwrap();
        let sj = Superellipsoid::paper_family(0.8, 1.2, eps_j).unwrap();
        let pi = pose(Vec3::ZERO, Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 0.3));
        let n0 = Vec3::new(0.5, 0.5, std::f64::consts::FRAC_1_SQRT_2);
        let pj0 = construct(&si, &pi, &sj, Quat::IDENTITY, n0, 0.02);
        let mut warm = WarmStart::default();
        let mut checked = 0;
        for k in 0..=200 {
            let s = k as f64 / 200.0;
            let pj = pose(pj0.position + Vec3::new(0.01 * (6.0 * s).sin(), 0.005 * s, -0.002 * s), Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 0.05 * s));
            let Some(c) = contact(&se(si), &pi, &se(sj), &pj, &mut warm).unwrap() else { continue };
            let (qa, qb) = (world(&si, &pi, c.normal), world(&sj, &pj, -c.normal));
            let ep = (c.point_i - qa).norm().max((c.point_j - qb).norm()) / 0.8;
            assert!(ep <= PREDICTED_POINT_REL, "ε=({eps_i},{eps_j}) step {k}: points off the support map by {ep:e}");
            let d = c.normal.dot(qa - qb);
            assert!((c.delta - d).abs() <= PREDICTED_POINT_REL * 0.8, "ε=({eps_i},{eps_j}) step {k}: δ {} vs {d}", c.delta);
            checked += 1;
        }
        assert!(checked > 100, "ε=({eps_i},{eps_j}): only {checked} contacts");
    }
}

/// Regression found by the contact-geometry fuzz target (`fuzz/corpus/contact_geometry/`,
/// `flat-face-sharp-edge`): a boxy body (ε = 0.30) against one that is boxy in z and sharp in
/// its xy section (ε = (0.30, 1.88)), touching at the nearly straight edge of the sharp body.
/// From j's side the Newton steps shrank 400× in one step because the radius of curvature
/// jumped 20× (not quadratic convergence), the run ended on a predicted step with the support
/// points still 0.5 apart tangentially, and δ came out 6.6e-6 (9e-5 relative) too large.
/// Both orders must now give the same δ and the common-normal condition.
#[test]
fn shortcut_not_taken_where_curvature_jumps() {
    let si = Superellipsoid::new(4.775085173552345, 5.965126201812646, 1.4325255520657034, 0.3000004768371866, 0.3000004768371866).unwrap();
    let sj = Superellipsoid::new(3.004078594093239, 1.4403405714343795, 0.9012235782279716, 0.3000080108647353, 1.8812256801858949).unwrap();
    let pi = pose(Vec3::ZERO, Quat::new(-0.39230145019743895, -0.5310697866856843, -0.5310697866856843, -0.5310643421584902));
    let pj = pose(
        Vec3::new(-2.6566640926472305, -3.976694182164033, -3.994751006774884),
        Quat::new(-0.48983627875540775, -0.4298729769001647, 0.47236784458830966, -0.5934123887694286),
    );
    let scale = sj.rz;
    let a = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default()).unwrap().unwrap();
    let b = contact(&se(sj), &pj, &se(si), &pi, &mut WarmStart::default()).unwrap().unwrap();
    for (c, (s, p)) in [(a, (&si, &pi)), (b, (&sj, &pj))] {
        assert_eq!(c.status, ContactStatus::Converged);
        let w = c.point_i - c.point_j;
        // Tangential gap of a converged common normal: at most the stopping angle (1e-9 rad)
        // times the summed radius of curvature at this contact (≈ 1.6e3 m, from the Newton
        // model), 1.8e-6 sizes; measured 8e-8 and 4e-16. The shortcut left 0.5 m.
        let gap = (w - c.normal * w.dot(c.normal)).norm();
        assert!(gap <= 2e-6 * scale, "tangential gap {gap:e}");
        assert!((support(s, p, c.normal) - c.point_i).norm() <= PREDICTED_POINT_REL * scale, "point_i is not the support point");
    }
    assert!((a.delta - b.delta).abs() <= LENGTH_REL * scale, "δ {} from i, {} from j", a.delta, b.delta);
}

/// The pair of the fuzz input `fuzz/corpus/contact_geometry/warm-restart-sharp-ridge`: a nearly
/// octahedral body (ε = 1.89) against the sharp equatorial ridge (ε2 = 1.75) of a body that is
/// boxy in its xy section (ε1 = 0.30). Along the ridge the Weingarten map has κmax = 1.1e10/m
/// and κmin = 7e-7/m; from the 2×2 alone κmin was round-off, the radius tensor came out
/// negative definite (−1.4e6 m) at some normals, and Newton restarted at the converged normal
/// stalled (`NotConverged`, 496 iterations). Both cold solves converged (11 and 10 iterations)
/// with their contact points 2.3e-4 apart.
fn sharp_ridge_pair() -> (Superellipsoid, Pose, Superellipsoid, Pose) {
    let si = Superellipsoid::new(1.8869138769456077, 2.217725544623645, 2.4840978991157887, 1.8883824341525097, 1.8883824341525097).unwrap();
    let sj = Superellipsoid::new(2.805900860184482, 7.811846640484164, 0.8417707096161265, 0.3000435829188575, 1.7535734089358692).unwrap();
    let pi = pose(Vec3::ZERO, Quat::new(-0.9488290299073202, -0.3094997842135094, 0.04434319697960583, 0.044351284745230674));
    let pj = pose(
        Vec3::new(0.09005935058514858, 0.09002759375792468, -4.5930268798426015),
        Quat::new(-0.6469073089206985, 0.3361281055198625, -0.6468930422081183, -0.22373694886480844),
    );
    (si, pi, sj, pj)
}

/// Regression (fuzz: warm restart from a converged contact gave `NotConverged`). Now: both
/// cold solves converge (6 iterations each, measured), the restart from the cold solution
/// converges at once with the same δ (measured difference 1.4e-17 m), and the two orders give
/// the same contact points (measured 2e-16 m; before: 2.3e-4 m). Fails on the 2×2-determinant
/// radius tensor: the warm restart returns `Err(NotConverged)`.
#[test]
fn warm_restart_at_a_sharp_ridge_of_a_boxy_body() {
    let (si, pi, sj, pj) = sharp_ridge_pair();
    let scale = sj.rz;
    let mut warm = WarmStart::default();
    let a = contact(&se(si), &pi, &se(sj), &pj, &mut warm).unwrap().unwrap();
    let b = contact(&se(sj), &pj, &se(si), &pi, &mut WarmStart::default()).unwrap().unwrap();
    let w = contact(&se(si), &pi, &se(sj), &pj, &mut warm.clone()).unwrap().unwrap();
    for c in [&a, &b, &w] {
        assert_eq!(c.status, ContactStatus::Converged);
    }
    assert!(w.iterations <= 1, "warm restart took {} iterations", w.iterations);
    assert!((w.delta - a.delta).abs() <= LENGTH_REL * scale, "warm δ {} vs cold {}", w.delta, a.delta);
    assert!((b.delta - a.delta).abs() <= LENGTH_REL * scale, "swap δ {} vs {}", b.delta, a.delta);
    let dp = (a.point_i - b.point_j).norm().max((a.point_j - b.point_i).norm());
    assert!(dp <= LENGTH_REL * 10.0 * scale, "contact points from the two orders {dp:e} apart");
}

/// The radius-of-curvature tensor of the support map (`dp/dn` in the tangent plane) against
/// central differences of the support point, along the sharp ridge of the pair above (j's
/// side, normals within 1e-3 rad of the contact normal): the larger radius (up to 1e7 m here)
/// within 3e-4 relative (differences with a step of 1e-12 rad: measured worst 3.3e-5, the
/// differencing error), and the tensor positive definite (the smaller radius, ~1e-10 m, is
/// below the tensor's round-off, so only `λmin ≥ −1e-15 λmax` is asserted).
#[test]
fn radius_tensor_at_a_sharp_ridge_matches_finite_differences() {
    use curvdem_kernels::shape::superellipsoid_posed::SuperellipsoidSupport;
    use curvdem_kernels::shape::support_map::SupportMap;
    let (si, pi, sj, pj) = sharp_ridge_pair();
    let c = contact(&se(si), &pi, &se(sj), &pj, &mut WarmStart::default()).unwrap().unwrap();
    let map = SuperellipsoidSupport::new(&sj, pj.position, pj.orientation, sj.rz);
    let mut worst = 0.0f64;
    for k in 0..40 {
        let t = c.normal.any_orthonormal();
        let (s, co) = (k as f64 * 0.157).sin_cos();
        let n = (-c.normal + (t * co + c.normal.cross(t) * s) * (1e-3 * k as f64 / 40.0)).try_normalize().unwrap();
        let t1 = n.any_orthonormal();
        let t2 = n.cross(t1);
        let r = map.support_radii(n, t1, t2).unwrap().radii;
        let (lmax, lmin) = r.eigenvalues();
        assert!(lmax > 0.0 && lmin >= -1e-15 * lmax, "normal {k}: radii ({lmax:e}, {lmin:e})");
        // The direction of the larger radius, and dp/dn along it by central differences.
        let (ax, ay) = if r.b.abs() > 0.0 { (r.b, lmax - r.a) } else if r.a >= r.c { (1.0, 0.0) } else { (0.0, 1.0) };
        let e = (t1 * ax + t2 * ay).try_normalize().unwrap();
        let h = 1e-12;
        let dp = (map.support((n + e * h).try_normalize().unwrap()).unwrap() - map.support((n - e * h).try_normalize().unwrap()).unwrap()) / (2.0 * h);
        let fd = e.dot(dp);
        let rel = (fd - lmax).abs() / lmax;
        worst = worst.max(rel);
        assert!(rel <= 3e-4, "normal {k}: largest radius {lmax:e}, finite differences {fd:e}");
    }
    eprintln!("worst relative difference of the largest radius: {worst:e}");
}

/// A pair whose normal turns and whose body `j` spins at constant rates (2e-5 and 1e-5 rad per
/// step, about what a contact of the superellipsoid bench packing turns per step), solved step
/// after step from its warm start. With the extrapolated start (the warm start keeps the last
/// two normals) every solve agrees with a cold solve of the same pose — δ within 1e-12 of the
/// size, the normal within 1e-9 rad — and the run takes fewer iterations than from the last
/// normal alone (`previous_body_i` zeroed before each solve). Measured over steps 2–199: 98 vs
/// 198 iterations at ε = 0.5, 99 vs 198 at ε = 1.4. A start extrapolated the wrong way
/// (`2 n_previous − n`) takes 198 and fails the count.
#[test]
fn extrapolated_warm_start_follows_a_smooth_motion_in_fewer_iterations() {
    for eps in [0.5, 1.4] {
        let s = Superellipsoid::paper_family(1.0, 1.5, eps).unwrap();
        let pi = pose(Vec3::ZERO, Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 0.3));
        let (mut extrapolated, mut plain) = (WarmStart::default(), WarmStart::default());
        let (mut it_ex, mut it_plain) = (0u32, 0u32);
        for k in 0..200 {
            let t = k as f64;
            let n = Quat::from_axis_angle(Vec3::new(1.0, -0.3, 0.2).try_normalize().unwrap(), 2e-5 * t).rotate(Vec3::new(0.5, 0.5, 0.70710678118654757));
            let qj = Quat::from_axis_angle(Vec3::new(0.1, 0.9, -0.4).try_normalize().unwrap(), 1e-5 * t);
            let pj = construct(&s, &pi, &s, qj, n, 1e-3);
            let cold = contact(&se(s), &pi, &se(s), &pj, &mut WarmStart::default()).unwrap().unwrap();
            let ex = contact(&se(s), &pi, &se(s), &pj, &mut extrapolated).unwrap().unwrap();
            plain.previous_body_i = Vec3::ZERO;
            let pl = contact(&se(s), &pi, &se(s), &pj, &mut plain).unwrap().unwrap();
            for (name, c) in [("extrapolated", ex), ("plain", pl)] {
                assert!((c.delta - cold.delta).abs() <= 1e-12, "ε={eps} step {k} {name}: δ {} vs cold {}", c.delta, cold.delta);
                let angle = c.normal.cross(cold.normal).norm();
                assert!(angle <= 1e-9, "ε={eps} step {k} {name}: normal {angle:e} rad from the cold solve");
            }
            if k > 1 {
                it_ex += ex.iterations;
                it_plain += pl.iterations;
            }
        }
        eprintln!("ε = {eps}: iterations extrapolated {it_ex}, last normal {it_plain}");
        assert!(it_ex < it_plain, "ε={eps}: extrapolated start took {it_ex} iterations, the last normal alone {it_plain}");
    }
}

/// The joint evaluation of two ε1 = ε2 superellipsoids (`SupportMap::support_radii_pair`,
/// powers of both bodies in paired lanes) gives bit for bit the two separate
/// `support_radii` calls, for paper shapes, an ellipsoid and an ε1 ≠ ε2 body (which take the
/// separate calls), over random poses and normals. A joint path with any changed operation
/// (another order of the products, a different power) fails here.
#[test]
fn joint_support_evaluation_is_the_two_separate_ones_bit_for_bit() {
    use curvdem_kernels::shape::superellipsoid_posed::SuperellipsoidSupport;
    use curvdem_kernels::shape::support_map::{SupportMap, SupportPoint};
    let shapes = [
        Superellipsoid::paper_family(1.0, 1.5, 0.5).unwrap(),
        Superellipsoid::paper_family(0.8, 1.2, 1.4).unwrap(),
        Superellipsoid::paper_family(1.1, 1.0, 0.3).unwrap(),
        Superellipsoid::paper_family(1.0, 1.3, 1.0).unwrap(),
        Superellipsoid::new(1.0, 0.9, 1.2, 0.6, 1.1).unwrap(),
    ];
    let bits = |p: &SupportPoint| [p.point.x, p.point.y, p.point.z, p.radii.a, p.radii.b, p.radii.c].map(f64::to_bits);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || { state ^= state << 13; state ^= state >> 7; state ^= state << 17; (state >> 11) as f64 / (1u64 << 53) as f64 };
    let mut joint = 0;
    for sa in &shapes {
        for sb in &shapes {
            for _ in 0..200 {
                let mut q = || Quat::new(next() - 0.5, next() - 0.5, next() - 0.5, next() - 0.5).try_normalize().unwrap();
                let (qa, qb) = (q(), q());
                let n = Vec3::new(next() - 0.5, next() - 0.5, next() - 0.5).try_normalize().unwrap();
                let (ma, mb) = (SuperellipsoidSupport::new(sa, Vec3::ZERO, qa, 0.8), SuperellipsoidSupport::new(sb, Vec3::new(1.5, 0.2, -0.3), qb, 0.8));
                let t1 = n.any_orthonormal();
                let t2 = n.cross(t1);
                let (pa, pb) = ma.support_radii_pair(&mb, n, t1, t2).unwrap();
                assert_eq!(bits(&pa), bits(&ma.support_radii(n, t1, t2).unwrap()), "{sa:?} / {sb:?}, n = {n:?}");
                assert_eq!(bits(&pb), bits(&mb.support_radii(-n, t1, t2).unwrap()), "{sa:?} / {sb:?}, n = {n:?}");
                joint += usize::from(ma.as_equal_eps_superellipsoid().is_some() && mb.as_equal_eps_superellipsoid().is_some());
            }
        }
    }
    assert_eq!(joint, 9 * 200, "pairs that took the joint path");
}
