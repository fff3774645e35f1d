//! The packing measures against independent identities.

use curvdem::lab::measures::{anisotropy, b_value, contact_stress, diag, eigenvalues, fabric, full_stress, micro, p_q};
use curvdem::lab::rng::Rng;
use curvdem::lab::snapshot::{ContactState, ParticleState, Snapshot, WallContactState};
use curvdem_kernels::shape::{Shape, Sphere};
use curvdem_kernels::{Quat, Vec3};

/// Round-off on O(1) stress combinations.
const TOL: f64 = 1e-12;

#[test]
fn p_q_of_axisymmetric_state() {
    // σ1 = 3, σ2 = σ3 = 1: p = 5/3, q = σ1 − σ3 = 2 (textbook identity).
    let (p, q) = p_q(&diag([1.0, 1.0, 3.0]));
    assert!((p - 5.0 / 3.0).abs() < TOL && (q - 2.0).abs() < TOL);
    assert!((b_value(&diag([3.0, 2.0, 1.0])) - 0.5).abs() < TOL);
    assert_eq!(b_value(&diag([1.0, 1.0, 1.0])), 0.0);
}

#[test]
fn eigenvalues_and_invariants_are_rotation_invariant() {
    let mut rng = Rng::new(9);
    for _ in 0..200 {
        let d = [rng.range(-1.0, 3.0), rng.range(-1.0, 3.0), rng.range(-1.0, 3.0)];
        let r = rng.rotation().to_mat3();
        // M = R D Rᵀ
        let mut m = curvdem_kernels::Mat3::ZERO;
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    m.m[i][j] += r.m[i][k] * d[k] * r.m[j][k];
                }
            }
        }
        let mut ds = d;
        ds.sort_by(|a, b| b.total_cmp(a));
        let e = eigenvalues(&m);
        for k in 0..3 {
            assert!((e[k] - ds[k]).abs() < 10.0 * TOL, "{e:?} vs {ds:?}");
        }
        let (p0, q0) = p_q(&diag(d));
        let (p1, q1) = p_q(&m);
        assert!((p0 - p1).abs() < 10.0 * TOL && (q0 - q1).abs() < 10.0 * TOL);
    }
}

#[test]
fn anisotropy_limits() {
    let axes = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
    assert!(anisotropy(&fabric(axes).unwrap()) < TOL);
    // All along z: Φ = diag(0, 0, 1), A = sqrt(3/2 · 6/9) = 1.
    assert!((anisotropy(&fabric([Vec3::Z, -Vec3::Z]).unwrap()) - 1.0).abs() < TOL);
    // Scale invariance of the force-weighted definition.
    let f = [Vec3::new(1.0, 0.2, 3.0), Vec3::new(-0.5, 1.0, 2.0)];
    let a = anisotropy(&fabric(f).unwrap());
    let b = anisotropy(&fabric(f.map(|v| v * 1e3)).unwrap());
    assert!((a - b).abs() < TOL);
    assert!(fabric(std::iter::empty()).is_none());
}

fn two_spheres(fn_: f64) -> Snapshot {
    let sph = Shape::Sphere(Sphere { radius: 1.0 });
    let p = |x| ParticleState { shape: sph, position: Vec3::new(x, 1.0, 1.0), orientation: Quat::IDENTITY, velocity: Vec3::ZERO, volume: 1.0 };
    Snapshot {
        time: 0.0,
        particles: vec![p(0.5), p(2.5)],
        contacts: vec![ContactState { i: 0, j: 1, point: Vec3::new(1.5, 1.0, 1.0), normal: Vec3::X, delta: 0.0, fn_, ft: Vec3::ZERO, kn: 5.0, ks: 4.0, sliding: true }],
        wall_contacts: vec![],
        lo: Vec3::ZERO,
        hi: Vec3::new(4.0, 2.0, 2.0),
        wall_forces: [0.0; 6],
    }
}

#[test]
fn full_stress_equals_wall_stress_in_equilibrium() {
    // A chain wall | A | B | wall along x, every contact carrying F: the wall stress is F/A_x.
    // Love–Weber with the wall contacts: (2F + F·1 + F·1)/V = F/A_x exactly; eq. 6 alone gives
    // half of it (the boundary layer is missing).
    let f = 3.0;
    let mut s = two_spheres(f);
    s.particles[0].position.x = 1.0;
    s.particles[1].position.x = 3.0;
    s.wall_contacts = vec![
        WallContactState { particle: 0, wall: 0, point: Vec3::new(0.0, 1.0, 1.0), force: Vec3::X * f },
        WallContactState { particle: 1, wall: 1, point: Vec3::new(4.0, 1.0, 1.0), force: -Vec3::X * f },
    ];
    s.wall_forces = [f, f, 0.0, 0.0, 0.0, 0.0];
    let full = full_stress(&s);
    let wall = s.wall_stress();
    assert!((full.m[0][0] - wall[0]).abs() < TOL, "{} vs {}", full.m[0][0], wall[0]);
    assert!((contact_stress(&s).m[0][0] - 0.5 * wall[0]).abs() < TOL);
}

#[test]
fn contact_stress_of_one_contact() {
    // σxx = f l / V = 3 · 2 / 16.
    let s = two_spheres(3.0);
    let m = contact_stress(&s);
    assert!((m.m[0][0] - 6.0 / 16.0).abs() < TOL);
    assert!(m.m[1][1].abs() < TOL && m.m[0][1].abs() < TOL);
    let mi = micro(&s);
    assert_eq!(mi.contacts, 1);
    assert!((mi.z - 1.0).abs() < TOL && (mi.mean_fn - 3.0).abs() < TOL);
    assert!((mi.zeta_s - 1.0).abs() < TOL && mi.zeta_w == 0.0);
    assert!((mi.a_c - 1.0).abs() < TOL && (mi.a_bv - 1.0).abs() < TOL);
    assert!((mi.mean_kn - 5.0).abs() < TOL && (mi.mean_ks - 4.0).abs() < TOL);
}

#[test]
fn no_contacts_gives_zeros_not_nan() {
    let mut s = two_spheres(1.0);
    s.contacts.clear();
    let m = micro(&s);
    assert_eq!(m.z, 0.0);
    assert!(m.mean_fn == 0.0 && m.a_c == 0.0);
}
