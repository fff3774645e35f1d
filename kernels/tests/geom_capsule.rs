//! Closed-form capsule contacts (`geom::contact_capsule_capsule`, `geom::contact_capsule_plane`)
//! against an independent computation (nested ternary search over the two axis parameters),
//! their properties (symmetry i ↔ j, frame invariance, the sphere limit), the parallel-flank
//! line contact, the curvatures the HM stiffness receives there, and the dispatcher's routing.

mod common;

use common::SplitMix64;
use curvdem_kernels::geom::{contact, contact_capsule_capsule, contact_capsule_plane, contact_convex_plane, contact_curvatures, contact_plane, contact_sphere_sphere, Plane, Pose, WarmStart};
use curvdem_kernels::phys::{hertz_mindlin_elliptic, relative_curvatures, ElasticMaterial};
use curvdem_kernels::shape::{Capsule, Shape, Sphere, SweptSegment};
use curvdem_kernels::tol;
use curvdem_kernels::{Error, Method, Quat, Vec3};

fn unit(rng: &mut SplitMix64) -> Vec3 {
    loop {
        let v = Vec3::new(2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0);
        if v.norm2() > 0.01 && v.norm2() <= 1.0 {
            return v.try_normalize().unwrap();
        }
    }
}

fn quat(rng: &mut SplitMix64) -> Quat { Quat::from_axis_angle(unit(rng), 6.0 * rng.next()) }

/// Minimum over `t ∈ [−h, h]` of a convex function, by ternary search to the rounding level.
fn ternary(h: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (-h, h);
    for _ in 0..200 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if f(m1) <= f(m2) { hi = m2 } else { lo = m1 }
    }
    f(0.5 * (lo + hi))
}

/// The distance between two axis segments by nested ternary search (the squared distance is
/// jointly convex in (s, t), so its partial minimum over t is convex in s).
fn segment_distance_brute(ci: Vec3, ai: Vec3, hi: f64, cj: Vec3, aj: Vec3, hj: f64) -> f64 {
    ternary(hi, |s| ternary(hj, |t| ((cj + aj * t) - (ci + ai * s)).norm2())).sqrt()
}

struct Case {
    ci: Vec3,
    qi: Quat,
    a: SweptSegment,
    cj: Vec3,
    qj: Quat,
    b: SweptSegment,
}

/// Overlapping random capsule pairs (r in [0.5, 1.5], h in [0, 2]), the centre of `j` placed
/// so that the axes' distance is below the radius sum.
fn cases(seed: u64, n: usize) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::new();
    while out.len() < n {
        let a = SweptSegment { half_length: 2.0 * rng.next(), radius: 0.5 + rng.next() };
        let b = SweptSegment { half_length: 2.0 * rng.next(), radius: 0.5 + rng.next() };
        let (qi, qj) = (quat(&mut rng), quat(&mut rng));
        let ci = Vec3::new(rng.next(), rng.next(), rng.next());
        let cj = ci + unit(&mut rng) * (3.0 * rng.next() * (a.half_length + b.half_length + a.radius + b.radius) / 3.0);
        let (ai, aj) = (qi.rotate(Vec3::Z), qj.rotate(Vec3::Z));
        let d = segment_distance_brute(ci, ai, a.half_length, cj, aj, b.half_length);
        if d > 1e-3 && d < a.radius + b.radius {
            out.push(Case { ci, qi, a, cj, qj, b });
        }
    }
    out
}

fn capsule_contact(c: &Case) -> curvdem_kernels::geom::Contact {
    contact_capsule_capsule(c.ci, c.qi.rotate(Vec3::Z), c.a, c.cj, c.qj.rotate(Vec3::Z), c.b).unwrap().expect("overlapping")
}

#[test]
fn capsule_pair_matches_brute_force_minimisation() {
    let (mut worst_delta, mut worst_gap) = (0.0f64, 0.0f64);
    for c in cases(11, 400) {
        let k = capsule_contact(&c);
        let d = segment_distance_brute(c.ci, c.qi.rotate(Vec3::Z), c.a.half_length, c.cj, c.qj.rotate(Vec3::Z), c.b.half_length);
        let scale = c.a.radius.min(c.b.radius);
        worst_delta = worst_delta.max((k.delta - (c.a.radius + c.b.radius - d)).abs() / scale);
        // the surface points are on the surfaces: at distance r from the other's... own axis
        let on_surface = |p: Vec3, centre: Vec3, q: Quat, s: SweptSegment| {
            let z = q.inverse_rotate(p - centre);
            let zc = z.z.max(-s.half_length).min(s.half_length);
            ((z - Vec3::new(0.0, 0.0, zc)).norm() - s.radius).abs() / s.radius
        };
        worst_gap = worst_gap.max(on_surface(k.point_i, c.ci, c.qi, c.a)).max(on_surface(k.point_j, c.cj, c.qj, c.b));
        // the normal and the points agree: point_j − point_i = −δ n
        worst_gap = worst_gap.max(((k.point_j - k.point_i) + k.normal * k.delta).norm() / scale);
    }
    eprintln!("capsule pair vs brute force: δ {worst_delta:.2e} r, surface/normal consistency {worst_gap:.2e} r");
    assert!(worst_delta <= tol::CAPSULE_CONTACT_DELTA_REL, "δ off by {worst_delta:e} r");
    assert!(worst_gap <= tol::CAPSULE_CONTACT_DELTA_REL, "points off the surfaces by {worst_gap:e} r");
}

#[test]
fn capsule_pair_is_symmetric_and_frame_invariant() {
    let mut rng = SplitMix64::new(5);
    let (mut sym, mut frame) = (0.0f64, 0.0f64);
    for c in cases(12, 300) {
        let k = capsule_contact(&c);
        let scale = c.a.radius.min(c.b.radius);
        let sw = contact_capsule_capsule(c.cj, c.qj.rotate(Vec3::Z), c.b, c.ci, c.qi.rotate(Vec3::Z), c.a).unwrap().unwrap();
        sym = sym.max((sw.delta - k.delta).abs() / scale).max((sw.normal + k.normal).norm()).max((sw.point_i - k.point_j).norm() / scale).max((sw.point_j - k.point_i).norm() / scale);
        let (q, t) = (quat(&mut rng), Vec3::new(rng.next(), -rng.next(), rng.next()));
        let m = Case { ci: q.rotate(c.ci) + t, qi: q.mul(c.qi), a: c.a, cj: q.rotate(c.cj) + t, qj: q.mul(c.qj), b: c.b };
        let km = capsule_contact(&m);
        frame = frame.max((km.delta - k.delta).abs() / scale).max((km.normal - q.rotate(k.normal)).norm()).max((km.point - (q.rotate(k.point) + t)).norm() / scale);
    }
    eprintln!("capsule pair: symmetry {sym:.2e}, frame invariance {frame:.2e}");
    assert!(sym <= tol::CAPSULE_CONTACT_PROPERTY, "i ↔ j: {sym:e}");
    assert!(frame <= tol::CAPSULE_CONTACT_PROPERTY, "rigid motion: {frame:e}");
}

#[test]
fn capsule_sphere_limit() {
    let mut rng = SplitMix64::new(7);
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let (ri, rj) = (0.5 + rng.next(), 0.5 + rng.next());
        let ci = Vec3::new(rng.next(), rng.next(), rng.next());
        let cj = ci + unit(&mut rng) * ((ri + rj) * (0.2 + 0.79 * rng.next()));
        let (ai, aj) = (quat(&mut rng).rotate(Vec3::Z), quat(&mut rng).rotate(Vec3::Z));
        let sphere = contact_sphere_sphere(ci, ri, cj, rj).unwrap().unwrap();
        // h = 0: the sphere–sphere closed form, bit for bit
        let zero = contact_capsule_capsule(ci, ai, SweptSegment { half_length: 0.0, radius: ri }, cj, aj, SweptSegment { half_length: 0.0, radius: rj }).unwrap().unwrap();
        assert_eq!(zero, sphere, "h = 0 differs from sphere–sphere");
        // h → 0: within h of it
        let h = 1e-9;
        let small = contact_capsule_capsule(ci, ai, SweptSegment { half_length: h, radius: ri }, cj, aj, SweptSegment { half_length: h, radius: rj }).unwrap().unwrap();
        worst = worst.max((small.delta - sphere.delta).abs() / h).max((small.point - sphere.point).norm() / h);
    }
    eprintln!("capsule h = 1e-9 vs sphere: {worst:.2e} h");
    assert!(worst <= tol::CAPSULE_SPHERE_LIMIT_H, "h → 0: {worst:e} h");
}

/// Two parallel flanks: a line contact, reported at the middle of the axes' overlap with the
/// flank overlap `r_i + r_j − D` (D the axes' distance).
#[test]
fn parallel_flanks_contact_at_the_middle_of_the_overlap() {
    let q = Quat::from_axis_angle(Vec3::new(0.3, -0.5, 0.8).try_normalize().unwrap(), 1.1);
    let axis = q.rotate(Vec3::Z);
    let side = axis.any_orthonormal();
    let (a, b) = (SweptSegment { half_length: 2.0, radius: 0.5 }, SweptSegment { half_length: 1.0, radius: 0.7 });
    for shift in [0.0, 0.6, 2.5, -2.9] {
        let ci = Vec3::new(0.1, 0.2, 0.3);
        let cj = ci + side * 1.1 + axis * shift;
        let k = contact_capsule_capsule(ci, axis, a, cj, axis, b).unwrap().unwrap();
        let (lo, hi) = ((shift - b.half_length).max(-a.half_length), (shift + b.half_length).min(a.half_length));
        let mid = ci + axis * (0.5 * (lo + hi)) + side * (a.radius - 0.5 * (1.2 - 1.1));
        let err = (k.delta - 0.1).abs().max((k.point - mid).norm()).max((k.normal - side).norm());
        assert!(err <= 1e-14, "shift {shift}: {k:?} vs midpoint {mid:?} ({err:e})");
        // axes θ = 1e-7 rad apart (1 − b² ≈ 1e-14): parallel within tol::CAPSULE_PARALLEL_SIN2,
        // the same contact up to the tilt's own motion of the points, θ (D + L) ≤ 4e-7 (the
        // exact closest points would be at an axis end, ~1 away)
        let tilted = Quat::from_axis_angle(side.cross(axis), 1e-7).rotate(axis);
        let kt = contact_capsule_capsule(ci, axis, a, cj, tilted, b).unwrap().unwrap();
        assert!((kt.point - k.point).norm() <= 4e-7 && (kt.delta - k.delta).abs() <= 4e-7, "shift {shift}, near-parallel: {kt:?} vs {k:?}");
        // antiparallel axes: the same line contact
        let ka = contact_capsule_capsule(ci, axis, a, cj, -axis, b).unwrap().unwrap();
        assert!((ka.point - k.point).norm() <= 1e-14 && (ka.delta - k.delta).abs() <= 1e-15, "antiparallel: {ka:?}");
    }
}

/// The curvatures at a flank contact: ρI = 1/r around the axis, ρII = 0 along it. Crossed
/// flanks (ω = π/2) make an elliptical contact that the checked HM kernel accepts; parallel
/// flanks make B = 0 (β infinite): the checked kernel refuses it naming `beta`, and the
/// shapes' curvature floor (the DEM's regularisation) makes it finite.
#[test]
fn flank_curvatures_and_the_hm_kernel() {
    let cap = Shape::Capsule(Capsule::new(1.0, 0.5).unwrap());
    let mat = ElasticMaterial::QUARTZ;
    let pi = Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY };
    // crossed: j's axis along x, above along y
    let pj = Pose { position: Vec3::new(0.0, 0.95, 0.0), orientation: Quat::from_axis_angle(Vec3::Y, core::f64::consts::FRAC_PI_2) };
    let c = contact(&cap, &pi, &cap, &pj, &mut WarmStart::default()).unwrap().unwrap();
    assert_eq!(c.iterations, 0, "closed form");
    let k = contact_curvatures(&cap, &pi, &cap, &pj, &c).unwrap();
    assert_eq!((k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j), (2.0, 0.0, 2.0, 0.0));
    assert!((k.omega - core::f64::consts::FRAC_PI_2).abs() <= 1e-15, "ω = {}", k.omega);
    let (a, b) = relative_curvatures(&k).unwrap();
    assert!((a - 1.0).abs() <= 1e-15 && (b - 1.0).abs() <= 1e-15, "crossed equal flanks: A = B = 1/(2r)·2: {a}, {b}");
    hertz_mindlin_elliptic(&k, 1e-3, &mat, &mat, Method::Accurate).unwrap();
    // parallel
    let pj = Pose { position: Vec3::new(0.0, 0.95, 0.0), orientation: Quat::IDENTITY };
    let c = contact(&cap, &pi, &cap, &pj, &mut WarmStart::default()).unwrap().unwrap();
    let k = contact_curvatures(&cap, &pi, &cap, &pj, &c).unwrap();
    assert_eq!((k.rho2_i, k.rho2_j, k.omega), (0.0, 0.0, 0.0));
    match hertz_mindlin_elliptic(&k, 1e-3, &mat, &mat, Method::Accurate) {
        Err(Error::InvalidParameter { name: "beta", .. }) => {}
        other => panic!("parallel flanks (B = 0) must be refused naming beta: {other:?}"),
    }
    let kr = k.regularised(&cap, &cap);
    let floor = curvdem_kernels::shape::superellipsoid_curvature::CURVATURE_FLOOR_FACTOR / 1.5;
    assert_eq!((kr.rho2_i, kr.rho2_j), (floor, floor), "ρII floored at CURVATURE_FLOOR_FACTOR/(h + r)");
    let (a, b) = relative_curvatures(&kr).unwrap();
    assert!((a / b - 2.0 / floor).abs() <= 1e-12 * (2.0 / floor), "β = ρI/ρII_floor = {}", a / b);
    let hm = hertz_mindlin_elliptic(&kr, 1e-3, &mat, &mat, Method::Accurate).unwrap();
    assert!(hm.kn > 0.0 && hm.kn.is_finite());
}

#[test]
fn capsule_plane_closed_form() {
    let mut rng = SplitMix64::new(9);
    let mut worst = 0.0f64;
    let cap = Capsule::new(1.2, 0.4).unwrap();
    let s = SweptSegment { half_length: 1.2, radius: 0.4 };
    for _ in 0..300 {
        let q = quat(&mut rng);
        let n = unit(&mut rng);
        let c = Vec3::new(rng.next(), rng.next(), rng.next());
        let axis = q.rotate(Vec3::Z);
        // one end below the plane by δ0, the other clear of it (|n·axis| h > r)
        if (n.dot(axis) * 1.2).abs() <= 0.45 { continue; }
        let low = n.dot(c) - 1.2 * n.dot(axis).abs() - 0.4;
        let plane = Plane { normal: n, offset: low + 0.02 };
        let k = contact_capsule_plane(c, axis, s, &plane).unwrap();
        let g = contact_convex_plane(&cap, &Pose { position: c, orientation: q }, &plane).unwrap();
        worst = worst.max((k.delta - g.delta).abs()).max((k.point_i - g.point_i).norm()).max((k.point - g.point).norm());
        assert!(contact_capsule_plane(c, axis, s, &Plane { normal: n, offset: low - 0.01 }).is_none());
    }
    eprintln!("capsule–plane, one end: vs the support point {worst:.2e} m");
    assert!(worst <= tol::CAPSULE_CONTACT_DELTA_REL * 0.4, "{worst:e}");
    // lying flat, rotated about the vertical: the middle of the flank, δ the flank overlap
    for tilt in [0.0, 1e-3, -1e-3] {
        let q = Quat::from_axis_angle(Vec3::Y, core::f64::consts::FRAC_PI_2 + tilt);
        let axis = q.rotate(Vec3::Z);
        let plane = Plane { normal: Vec3::Z, offset: -0.39 };
        let k = contact_capsule_plane(Vec3::ZERO, axis, s, &plane).unwrap();
        let (dp, dm) = (0.01 - 1.2 * axis.z, 0.01 + 1.2 * axis.z);
        let x = if dp > 0.0 && dm > 0.0 { (axis * 1.2 * dp - axis * 1.2 * dm) / (dp + dm) } else if dp > dm { axis * 1.2 } else { -axis * 1.2 };
        // the overlaps' rounding (~1e-17 m) is amplified by h/δ in the point's position
        assert!((k.point_i - (x - Vec3::Z * 0.4)).norm() <= 1e-13, "tilt {tilt}: {k:?}");
        if tilt == 0.0 {
            assert!((k.delta - 0.01).abs() <= 1e-15 && k.point_i.x.abs() <= 1e-13, "flat: the middle, {k:?}");
        } else {
            // the point leans to the deeper end (the restoring side)
            assert!(k.point_i.x * (axis.x * (dp - dm)) > 0.0, "tilt {tilt}: {k:?}");
        }
    }
}

/// The dispatcher takes the closed forms for capsules (iterations 0, warm start untouched),
/// including the flank contacts the generic solver cannot converge on.
#[test]
fn dispatcher_routes_capsules_to_closed_forms() {
    let cap = Shape::Capsule(Capsule::new(1.0, 0.5).unwrap());
    let ball = Shape::Sphere(Sphere::new(0.3).unwrap());
    let pc = Pose { position: Vec3::ZERO, orientation: Quat::from_axis_angle(Vec3::X, 0.4) };
    let axis = pc.orientation.rotate(Vec3::Z);
    let side = axis.any_orthonormal();
    for z in [0.0, 0.5, -0.9] {
        let ps = Pose { position: axis * z + side * 0.75, orientation: Quat::IDENTITY };
        let mut warm = WarmStart::default();
        let c = contact(&cap, &pc, &ball, &ps, &mut warm).unwrap().expect("overlapping");
        assert_eq!((c.iterations, warm), (0, WarmStart::default()));
        assert!((c.delta - 0.05).abs() <= 1e-15 && (c.normal - side).norm() <= 1e-15, "flank at z = {z}: {c:?}");
        let sw = contact(&ball, &ps, &cap, &pc, &mut warm).unwrap().unwrap();
        assert!((sw.delta - c.delta).abs() <= 1e-15 && (sw.normal + c.normal).norm() <= 1e-15);
    }
    let plane = Plane { normal: Vec3::Z, offset: -1.0 };
    let flat = Quat::from_axis_angle(Vec3::X, core::f64::consts::FRAC_PI_2);
    assert_eq!(contact_plane(&cap, &Pose { position: Vec3::ZERO, orientation: flat }, &plane).unwrap(), None);
    let low = Pose { position: Vec3::new(0.0, 0.0, -0.6), orientation: flat };
    let c = contact_plane(&cap, &low, &plane).unwrap().unwrap();
    assert!((c.delta - 0.1).abs() <= 1e-15 && (c.point_i - Vec3::new(0.0, 0.0, -1.1)).norm() <= 1e-14, "flat on the plane: the flank's middle, {c:?}");
    // two capsules on the same centre: degenerate, as for every shape pair
    assert!(matches!(contact(&cap, &pc, &cap, &pc, &mut WarmStart::default()), Err(Error::Degenerate { .. })));
}
