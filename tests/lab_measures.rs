//! The packing measures against independent identities.

use curvdem_lab::measures::{contact_stress, full_stress, micro};
use curvdem_kernels::measure::{anisotropy, b_value, eigenvalues, fabric_of as fabric, p_q};
use curvdem_kernels::Mat3;
use curvdem_lab::rng::Rng;
use curvdem_lab::snapshot::{ContactState, ParticleState, Snapshot, WallContactState};
use curvdem_kernels::shape::{Shape, Sphere};
use curvdem_kernels::{Quat, Vec3};

/// A diagonal stress as a matrix.
fn diag(s: [f64; 3]) -> Mat3 { Mat3::diag(Vec3::from_array(s)) }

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
        WallContactState { particle: 0, wall: 0, point: Vec3::new(0.0, 1.0, 1.0), delta: 0.0, force: Vec3::X * f, kn: 0.0, ks: 0.0 },
        WallContactState { particle: 1, wall: 1, point: Vec3::new(4.0, 1.0, 1.0), delta: 0.0, force: -Vec3::X * f, kn: 0.0, ks: 0.0 },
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

// ---- Interior void ratio (sub-box solid volume) against constructed packings ----

use curvdem_lab::measures::{interior_void_ratio, mass_median_diameter, solid_volume_in_box};
use curvdem_kernels::shape::Superellipsoid;

/// Relative error allowed on the solid volume of one grain cut by the sub-box: the midpoint
/// lattice of 16 points per diameter resolves a cut grain's fraction to a few 1e-3
/// (measured worst case over the cases below 5.1e-3, a sphere cut 0.2 r off its centre; see
/// `interior_cut_fractions_of_single_grains`).
const LATTICE_REL_TOL: f64 = 1e-2;

fn grain(shape: Shape, position: Vec3, orientation: Quat) -> ParticleState {
    let volume = curvdem_lab::shapes::volume(&shape);
    ParticleState { shape, position, orientation, velocity: Vec3::ZERO, volume }
}

fn packing(particles: Vec<ParticleState>) -> Snapshot {
    Snapshot { time: 0.0, particles, contacts: vec![], wall_contacts: vec![], lo: Vec3::ZERO, hi: Vec3::splat(10.0), wall_forces: [0.0; 6] }
}

/// Volume of the spherical cap of height `h` (textbook: π h² (3r − h) / 3).
fn cap(r: f64, h: f64) -> f64 { std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0 }

/// The constructed cases: (grain, exact volume inside the sub-box [1, 9]³, name).
fn cases() -> Vec<(ParticleState, f64, &'static str)> {
    let r = 0.5;
    let sph = Shape::Sphere(Sphere { radius: r });
    let v = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
    let mut rng = Rng::new(17);
    let ell = Shape::Superellipsoid(Superellipsoid::new(0.6, 0.45, 0.4, 1.0, 1.0).unwrap());
    let box_ish = Shape::Superellipsoid(Superellipsoid::new(0.5, 0.5, 0.7, 0.6, 0.6).unwrap());
    let round = Shape::Superellipsoid(Superellipsoid::new(0.5, 0.5, 0.6, 1.3, 1.3).unwrap());
    let ve = curvdem_lab::shapes::volume(&ell);
    let vb = curvdem_lab::shapes::volume(&box_ish);
    let vr = curvdem_lab::shapes::volume(&round);
    vec![
        (grain(sph, Vec3::splat(5.0), Quat::IDENTITY), v, "sphere inside"),
        (grain(sph, Vec3::new(0.5, 5.0, 5.0), Quat::IDENTITY), 0.0, "sphere outside (touching the face)"),
        (grain(sph, Vec3::new(1.0, 5.0, 5.0), Quat::IDENTITY), 0.5 * v, "sphere on a face"),
        (grain(sph, Vec3::new(1.0, 1.0, 5.0), Quat::IDENTITY), 0.25 * v, "sphere on an edge"),
        (grain(sph, Vec3::splat(9.0), Quat::IDENTITY), 0.125 * v, "sphere on a corner"),
        // Centre 0.2 inside the face x = 1: the cap of height r − 0.2 lies outside.
        (grain(sph, Vec3::new(1.2, 5.0, 5.0), Quat::IDENTITY), v - cap(r, r - 0.2), "sphere cut off-centre"),
        (grain(sph, Vec3::new(5.0, 8.7, 5.0), Quat::IDENTITY), v - cap(r, r - 0.3), "sphere cut off-centre (y_hi)"),
        // A plane through the centre halves a centrally symmetric body, whatever its orientation.
        (grain(ell, Vec3::new(5.0, 5.0, 9.0), rng.rotation()), 0.5 * ve, "ellipsoid on a face, rotated"),
        (grain(box_ish, Vec3::new(1.0, 5.0, 5.0), rng.rotation()), 0.5 * vb, "superellipsoid eps 0.6 on a face, rotated"),
        (grain(round, Vec3::new(5.0, 1.0, 5.0), rng.rotation()), 0.5 * vr, "superellipsoid eps 1.3 on a face, rotated"),
        (grain(box_ish, Vec3::new(4.0, 4.0, 4.0), rng.rotation()), vb, "superellipsoid inside"),
    ]
}

#[test]
fn interior_cut_fractions_of_single_grains() {
    let (lo, hi) = (Vec3::splat(1.0), Vec3::splat(9.0));
    for (p, exact, name) in cases() {
        let got = solid_volume_in_box(&packing(vec![p]), lo, hi);
        eprintln!("{name}: relative error {:.2e}", (got - exact) / p.volume);
        assert!((got - exact).abs() <= LATTICE_REL_TOL * p.volume, "{name}: {got} vs exact {exact} (grain volume {})", p.volume);
    }
}

#[test]
fn interior_void_ratio_of_a_constructed_packing() {
    let cs = cases();
    let exact_solid: f64 = cs.iter().map(|c| c.1).sum();
    let total: f64 = cs.iter().map(|c| c.0.volume).sum();
    let s = packing(cs.into_iter().map(|c| c.0).collect());
    // Margin 1 in a box of side 10: the sub-box [1, 9]³.
    let e = interior_void_ratio(&s, 1.0).unwrap();
    let exact = 512.0 / exact_solid - 1.0;
    assert!((e / exact - 1.0).abs() <= LATTICE_REL_TOL * total / exact_solid, "e_interior {e} vs exact {exact}");
    // The whole box (margin 0) holds every grain: the paper's box void ratio exactly.
    let e_box = interior_void_ratio(&s, 0.0).unwrap();
    assert!((e_box - (1000.0 / total - 1.0)).abs() <= TOL * (1000.0 / total), "{e_box}");
    // A margin past the centre leaves no sub-box.
    assert_eq!(interior_void_ratio(&s, 5.0), None);
}

#[test]
fn interior_volumes_of_complementary_boxes_add_up() {
    // Random spheres and superellipsoids; the box [0, 10]³ split by the plane x = c into two:
    // the two solid volumes add up to the total (each straddling grain is split by one plane).
    let mut rng = Rng::new(23);
    let mut ps = Vec::new();
    for k in 0..60 {
        let shape = if k % 2 == 0 {
            Shape::Sphere(Sphere { radius: rng.range(0.3, 0.6) })
        } else {
            Shape::Superellipsoid(Superellipsoid::new(rng.range(0.3, 0.6), rng.range(0.3, 0.6), rng.range(0.3, 0.8), rng.range(0.5, 1.4), rng.range(0.5, 1.4)).unwrap())
        };
        ps.push(grain(shape, rng.in_box(Vec3::splat(1.0), Vec3::splat(9.0)), rng.rotation()));
    }
    let s = packing(ps);
    let total = s.solid_volume();
    for c in [3.1, 5.0, 6.77] {
        let a = solid_volume_in_box(&s, Vec3::ZERO, Vec3::new(c, 10.0, 10.0));
        let b = solid_volume_in_box(&s, Vec3::new(c, 0.0, 0.0), Vec3::splat(10.0));
        assert!(((a + b) / total - 1.0).abs() < LATTICE_REL_TOL, "split at {c}: {a} + {b} vs {total}");
    }
}

#[test]
fn mass_median_diameter_weights_by_volume() {
    // One sphere of diameter 2 outweighs seven of diameter 1 (volume 8 against 7).
    let mut ps = vec![grain(Shape::Sphere(Sphere { radius: 1.0 }), Vec3::splat(5.0), Quat::IDENTITY)];
    for k in 0..7 {
        ps.push(grain(Shape::Sphere(Sphere { radius: 0.5 }), Vec3::new(1.0 + k as f64, 1.0, 1.0), Quat::IDENTITY));
    }
    assert!((mass_median_diameter(&packing(ps)) - 2.0).abs() < TOL);
}
