//! The capsule against `reference/vectors/capsule.csv` (mpmath, independent routes: support
//! points by maximising `d·x` over the parametrised caps, curvatures from the fundamental forms,
//! volume and inertia by quadrature; `reference/generate/capsule_reference.py`), and its
//! contacts through the generic routines against closed forms.

use curvdem_kernels::geom::{contact_convex, contact_convex_plane, Plane, Pose, WarmStart};
use curvdem_kernels::shape::capsule::Capsule;
use curvdem_kernels::shape::Sphere;
use curvdem_kernels::tol::{CAPSULE_CURVATURE_REL, CAPSULE_DIRECTION_ABS, CAPSULE_MASS_REL, CAPSULE_SUPPORT_REL};
use curvdem_kernels::{Quat, Vec3};

struct Row {
    kind: String,
    h: f64,
    r: f64,
    x: Vec3,
    out: Vec<f64>,
}

fn rows() -> Vec<Row> {
    let text = include_str!("../../reference/vectors/capsule.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    rdr.records()
        .map(|r| {
            let r = r.unwrap();
            let f = |i: usize| r[i].parse::<f64>().unwrap();
            let out = (6..11).filter(|&i| !r[i].is_empty()).map(f).collect();
            Row { kind: r[0].to_string(), h: f(1), r: f(2), x: Vec3::new(f(3), f(4), f(5)), out }
        })
        .collect()
}

/// Worst errors of a capsule model over the reference rows: support point (|Δp|/(h + r)),
/// curvatures (|Δρ| r), ρI direction (1 − |d·d_ref|, flank rows), mass (relative).
fn worst(support: impl Fn(&Capsule, Vec3) -> Vec3, curvature: impl Fn(&Capsule, Vec3) -> (f64, f64, Vec3), inertia: impl Fn(&Capsule) -> Vec3) -> (f64, f64, f64, f64, usize) {
    let (mut es, mut ec, mut ed, mut em, mut n) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0);
    for row in rows() {
        let c = Capsule::new(row.h, row.r).unwrap();
        let o = &row.out;
        match row.kind.as_str() {
            "support" => es = es.max((support(&c, row.x) - Vec3::new(o[0], o[1], o[2])).norm() / (row.h + row.r)),
            "curvature" => {
                let (rho1, rho2, dir1) = curvature(&c, row.x);
                ec = ec.max(((rho1 - o[0]).abs()).max((rho2 - o[1]).abs()) * row.r);
                let dref = Vec3::new(o[2], o[3], o[4]);
                if dref.norm2() > 0.0 {
                    ed = ed.max(1.0 - dir1.dot(dref).abs());
                }
            }
            "mass" => {
                let i = inertia(&c);
                let rel = |x: f64, y: f64| ((x - y) / y).abs();
                em = em.max(rel(c.volume(), o[0])).max(rel(i.x, o[1])).max(rel(i.y, o[1])).max(rel(i.z, o[2]));
            }
            k => panic!("unknown row kind {k}"),
        }
        n += 1;
    }
    (es, ec, ed, em, n)
}

#[test]
fn capsule_matches_the_high_precision_reference() {
    let (es, ec, ed, em, n) = worst(
        |c, d| c.support_point(d),
        |c, p| {
            let f = c.curvature(p);
            (f.rho1, f.rho2, f.dir1)
        },
        |c| c.inertia_per_density(),
    );
    eprintln!("capsule reference: {n} rows; support {es:.2e}, curvature {ec:.2e}, direction {ed:.2e}, mass {em:.2e}");
    assert!(n >= 150, "only {n} rows");
    assert!(es <= CAPSULE_SUPPORT_REL, "support points off by {es:e} (h + r)");
    assert!(ec <= CAPSULE_CURVATURE_REL, "curvatures off by {ec:e} / r");
    assert!(ed <= CAPSULE_DIRECTION_ABS, "ρI directions off: 1 - |cos| = {ed:e}");
    assert!(em <= CAPSULE_MASS_REL, "mass properties off by {em:e}");
}

/// Wrong variants the reference catches: the support point from the unnormalised direction
/// (`end + r d`), a flank treated as a sphere of radius r (ρII = 1/r), and the caps' inertia
/// with their centroids at the segment ends (no `3hr/4` term).
#[test]
fn capsule_reference_catches_wrong_variants() {
    let exact_curvature = |c: &Capsule, p: Vec3| {
        let f = c.curvature(p);
        (f.rho1, f.rho2, f.dir1)
    };
    let (es, ..) = worst(|c, d| Vec3::new(0.0, 0.0, if d.z > 0.0 { c.half_length } else { -c.half_length }) + d * c.radius, exact_curvature, |c| c.inertia_per_density());
    assert!(es > CAPSULE_SUPPORT_REL, "the unnormalised support point was not caught: {es:e}");
    let (_, ec, ..) = worst(|c, d| c.support_point(d), |c, p| (1.0 / c.radius, 1.0 / c.radius, c.curvature(p).dir1), |c| c.inertia_per_density());
    assert!(ec > CAPSULE_CURVATURE_REL, "the umbilic flank was not caught: {ec:e}");
    let no_offset = |c: &Capsule| {
        let (h, r) = (c.half_length, c.radius);
        let (mc, ms) = (2.0 * std::f64::consts::PI * r * r * h, 4.0 / 3.0 * std::f64::consts::PI * r * r * r);
        let ixx = mc * (r * r / 4.0 + h * h / 3.0) + ms * (0.4 * r * r + h * h);
        Vec3::new(ixx, ixx, c.inertia_per_density().z)
    };
    let (.., em, _) = worst(|c, d| c.support_point(d), exact_curvature, no_offset);
    assert!(em > CAPSULE_MASS_REL, "the cap centroid at the segment end was not caught: {em:e}");
}

/// A sphere pressed on a capsule's cap, through the generic common-normal routine, against the
/// closed form (δ = r_c + r_s − |c_s − e| with `e` the segment end), and a capsule on a plane
/// against `δ = offset − min_± n·(c ± h a) + r`.
#[test]
fn capsule_contacts_through_the_generic_routines() {
    let cap = Capsule::new(0.8, 0.3).unwrap();
    let ball = Sphere::new(0.5).unwrap();
    let q = Quat::from_axis_angle(Vec3::new(1.0, -0.4, 0.3).try_normalize().unwrap(), 0.7);
    let pc = Pose { position: Vec3::new(0.1, -0.2, 0.3), orientation: q };
    let end = pc.position + q.rotate(Vec3::Z) * cap.half_length;
    let mut cases = 0;
    for (k, dir) in [Vec3::new(0.2, 0.1, 1.0), Vec3::new(-0.5, 0.4, 0.8), Vec3::new(0.6, 0.0, 0.5)].into_iter().enumerate() {
        let u = q.rotate(dir.try_normalize().unwrap());
        for delta in [1e-6, 1e-3, 0.05] {
            let ps = Pose { position: end + u * (cap.radius + ball.radius - delta), orientation: Quat::IDENTITY };
            let c = contact_convex(&cap, &pc, &ball, &ps, &mut WarmStart::default()).unwrap().expect("overlapping");
            assert!((c.delta - delta).abs() <= 1e-12, "case {k}, δ = {delta}: got {}", c.delta);
            assert!((c.normal - u).norm() <= 1e-9, "case {k}: normal {:?} vs {u:?}", c.normal);
            let swapped = contact_convex(&ball, &ps, &cap, &pc, &mut WarmStart::default()).unwrap().expect("overlapping");
            assert!((swapped.delta - delta).abs() <= 1e-12 && (swapped.normal + u).norm() <= 1e-9, "case {k} swapped: {swapped:?}");
            cases += 1;
        }
    }
    assert_eq!(cases, 9);
    let a = q.rotate(Vec3::Z);
    for n in [Vec3::Z, Vec3::new(0.3, -0.5, 0.8).try_normalize().unwrap(), Vec3::X] {
        let low = (n.dot(pc.position + a * cap.half_length)).min(n.dot(pc.position - a * cap.half_length)) - cap.radius;
        let plane = Plane { normal: n, offset: low + 0.01 };
        let c = contact_convex_plane(&cap, &pc, &plane).expect("overlapping");
        assert!((c.delta - 0.01).abs() <= 1e-15, "plane {n:?}: δ = {}", c.delta);
        assert!(contact_convex_plane(&cap, &pc, &Plane { normal: n, offset: low - 0.01 }).is_none());
    }
}

/// A sphere on a capsule's flank (normal ⊥ axis): the generic solve cannot converge onto the
/// kink of the capsule's support map there (see `CapsuleSupport`), and must say so —
/// `NotConverged`, or else a contact that matches the closed form — never a wrong contact.
#[test]
fn flank_contacts_are_reported_not_wrong() {
    let cap = Capsule::new(0.8, 0.3).unwrap();
    let ball = Sphere::new(0.5).unwrap();
    let q = Quat::from_axis_angle(Vec3::new(1.0, -0.4, 0.3).try_normalize().unwrap(), 0.7);
    let pc = Pose { position: Vec3::new(0.1, -0.2, 0.3), orientation: q };
    for (z, phi) in [(0.0, 0.3f64), (0.4, 1.0), (-0.7, 2.0)] {
        let u = q.rotate(Vec3::new(phi.cos(), phi.sin(), 0.0));
        for delta in [1e-6, 1e-3, 0.05] {
            let ps = Pose { position: pc.position + q.rotate(Vec3::Z) * z + u * (cap.radius + ball.radius - delta), orientation: Quat::IDENTITY };
            match contact_convex(&cap, &pc, &ball, &ps, &mut WarmStart::default()) {
                Err(curvdem_kernels::Error::NotConverged { .. }) => {}
                Ok(Some(c)) => assert!((c.delta - delta).abs() <= 1e-12 && (c.normal - u).norm() <= 1e-9, "z {z}, δ {delta}: wrong contact {c:?}"),
                other => panic!("z {z}, δ {delta}: {other:?}"),
            }
        }
    }
}

/// `contains` against the closed-form volume: the fraction of a lattice over the bounding box
/// inside the capsule, times the box volume (midpoint rule, 80³ points; error ~ surface cells).
/// Also the mass properties: the volume and inertia per density times the density.
#[test]
fn capsule_contains_and_mass_properties() {
    use curvdem_kernels::shape::ConvexShape;
    for (h, r) in [(1.0, 0.5), (0.2, 1.0), (3.0, 0.25)] {
        let cap = Capsule::new(h, r).unwrap();
        let n = 80;
        let half = Vec3::new(r, r, h + r);
        let mut inside = 0usize;
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let f = |m: usize| (m as f64 + 0.5) / n as f64 * 2.0 - 1.0;
                    if cap.contains(Vec3::new(f(i) * half.x, f(j) * half.y, f(k) * half.z)) {
                        inside += 1;
                    }
                }
            }
        }
        let v = inside as f64 / (n * n * n) as f64 * 8.0 * half.x * half.y * half.z;
        let err = (v / cap.volume() - 1.0).abs();
        eprintln!("capsule h {h}, r {r}: lattice volume error {err:.2e}");
        assert!(err <= curvdem_kernels::tol::CAPSULE_LATTICE_VOLUME_REL, "h {h}, r {r}: lattice volume {v} vs {} ({err:e})", cap.volume());
        let (m, i) = cap.mass_properties(2.0).unwrap();
        assert_eq!((m, i), (cap.volume() * 2.0, cap.inertia_per_density() * 2.0));
    }
}
