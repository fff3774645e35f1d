//! `Shape` dispatch: a sphere given as `Shape::Sphere` and as a superellipsoid with equal axes
//! and ε1 = ε2 = 1 agree on every property (two independent code paths).

use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// Closed forms evaluated along different paths: a few ulps.
const ROUNDOFF: f64 = 1e-13;

#[test]
fn sphere_two_ways() {
    let r = 0.35;
    let a = Shape::Sphere(Sphere::new(r).unwrap());
    let b = Shape::Superellipsoid(Superellipsoid::new(r, r, r, 1.0, 1.0).unwrap());
    let near = Shape::Superellipsoid(Superellipsoid::new(r, r, r, 1.0 + 1e-12, 1.0 - 1e-12).unwrap());
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    for s in [b, near] {
        assert!(rel(s.volume(), a.volume()) < 1e-10);
        assert!((s.inertia_per_density() - a.inertia_per_density()).norm() < 1e-10 * a.inertia_per_density().norm());
        assert!(rel(s.equivalent_diameter(), a.equivalent_diameter()) < 1e-10);
        assert!(rel(s.bounding_radius(), a.bounding_radius()) < 1e-10);
        let q = Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 1.1);
        assert!((s.aabb_half_extents(q) - a.aabb_half_extents(q)).norm() < 1e-10 * r);
        for d in [Vec3::new(0.3, -0.4, 0.5), Vec3::Z, Vec3::ZERO] {
            assert!((s.support_point(d) - a.support_point(d)).norm() < 1e-10 * r, "{d:?}");
        }
        let p = a.support_point(Vec3::new(0.3, -0.4, 0.5));
        let (ca, cb) = (a.curvature(p), s.curvature(p));
        assert!(rel(cb.rho1, ca.rho1) < 1e-9 && rel(cb.rho2, ca.rho2) < 1e-9, "{ca:?} {cb:?}");
        assert_eq!(a.curvature_limits(), b.curvature_limits());
        let reg = a.curvature_regularized(p);
        assert!(rel(reg.rho1, 1.0 / r) < ROUNDOFF && rel(reg.rho2, 1.0 / r) < ROUNDOFF);
    }
}
