//! `curvdem study scaling` at tiny N (27 and 64 particles, seconds): its deterministic columns
//! are the same bits on a rerun, its contact count is the state's (an independent brute-force
//! count for spheres), the built superellipsoid state is in contact, the heap count covers the
//! arrays it claims, and bad inputs are refused naming the field. The study's numbers at
//! 500–50 000 particles are committed under `reference/charts/scaling_*`.

use curvdem_kernels::dem::{ContactRecord, PairState};
use curvdem_kernels::geom::{self, Pose, WarmStart};
use curvdem_kernels::shape::Shape;
use curvdem_kernels::{Quat, Vec3};
use curvdem_lab::specimen::Group;
use curvdem_lab::study::scaling::{self, ScalingRow, ScalingStudy};
use curvdem_lab::triaxial::ModelName;

fn tiny() -> ScalingStudy {
    ScalingStudy { sizes: vec![27, 64], steps: 5, particle_steps: 640, max_repeats: 3, warmup: 2, quiet: true, ..ScalingStudy::default() }
}

/// The row without its measured columns.
fn deterministic(r: &ScalingRow) -> ScalingRow {
    ScalingRow { timing_cpu_s: 0.0, timing_s_per_step: 0.0, timing_ns_per_particle_step: 0.0, timing_ns_per_contact_step: 0.0, timing_rss_delta_bytes_per_particle: 0.0, timing_vmhwm_bytes: 0, ..r.clone() }
}

/// Two runs of the study give the same deterministic columns, bit for bit. Catches a build
/// drawn from an unseeded source, or a count taken in a hash map's order.
#[test]
fn deterministic_columns_repeat_bit_for_bit() {
    let s = tiny();
    let a = scaling::run(&s).unwrap();
    let b = scaling::run(&s).unwrap();
    assert_eq!(a.rows.len(), 2 * 2 * 2, "groups × models × sizes");
    let da: Vec<ScalingRow> = a.rows.iter().map(deterministic).collect();
    let db: Vec<ScalingRow> = b.rows.iter().map(deterministic).collect();
    assert_eq!(da, db);
    assert_eq!(a.fits.len(), 4);
}

/// Each row's `contacts` is the number of touching pairs of the state the last step detected
/// its contacts on, counted here over all N² / 2 pairs: for spheres by |xi − xj| < ri + rj, for
/// superellipsoids by the pair routine alone (`geom::contact`, cold start, no neighbour list).
/// Catches `contacts` taken as the neighbour-list pairs (run: G3 at 64 grains has 108 contacts
/// and 213 pairs), or the count of a step other than the last.
#[test]
fn contact_count_matches_brute_force() {
    let s = tiny();
    for g in [Group::G1, Group::G3] {
        for n in [27, 64] {
            let row = scaling::run_one(&s, g, ModelName::HM, n).unwrap();
            let mut w = scaling::build(g, ModelName::HM, n, s.seed).unwrap();
            w.step(s.warmup + row.steps - 1).unwrap();
            let (pos, orient, shapes) = (w.positions().to_vec(), w.orientations().to_vec(), w.shapes().to_vec());
            w.step(1).unwrap();
            let mut brute = 0;
            for i in 0..n {
                for j in i + 1..n {
                    let touching = match (&shapes[i], &shapes[j]) {
                        (Shape::Sphere(a), Shape::Sphere(b)) => (pos[i] - pos[j]).norm() < a.radius + b.radius,
                        _ => {
                            let pi = Pose { position: pos[i], orientation: orient[i] };
                            let pj = Pose { position: pos[j], orientation: orient[j] };
                            matches!(geom::contact(&shapes[i], &pi, &shapes[j], &pj, &mut WarmStart::default()).unwrap(), Some(c) if c.delta > 0.0)
                        }
                    };
                    brute += usize::from(touching);
                }
            }
            assert_eq!(row.contacts, brute, "{} N = {n}", g.name());
            assert_eq!(w.contacts().len(), brute, "{} N = {n}", g.name());
            if g == Group::G3 {
                assert!(row.pairs > row.contacts, "N = {n}: the list holds more than the contacts");
            }
            eprintln!("{} N={n}: contacts {} pairs {} Z {:.2}", g.name(), row.contacts, row.pairs, row.z);
        }
    }
}

/// The built superellipsoid state is packing-like: every grain inside the box, Z above 1, and
/// every contact between grains whose bounding spheres overlap. Catches a build that only makes
/// the bounding spheres overlap (random orientations, bounding radius (a + o)/2; run: Z = 0.01
/// at 500 grains), or grains placed outside the walls.
#[test]
fn superellipsoid_state_is_in_contact() {
    let s = tiny();
    let row = scaling::run_one(&s, Group::G3, ModelName::HM, 64).unwrap();
    assert!(row.z > 1.0, "Z = {}", row.z);
    assert!(row.solves > 0);
    let mut w = scaling::build(Group::G3, ModelName::HM, 64, s.seed).unwrap();
    let (lo, hi) = w.box_extent();
    for p in w.positions() {
        for a in 0..3 {
            assert!(p[a] > lo[a] && p[a] < hi[a], "{p:?} outside {lo:?} {hi:?}");
        }
    }
    assert!(w.orientations().iter().any(|q| *q != Quat::IDENTITY));
    w.step(1).unwrap();
    let (pos, rb) = (w.positions().to_vec(), w.bounding_radii().to_vec());
    w.step(1).unwrap();
    for c in w.contacts() {
        let (i, j) = (c.i as usize, c.j as usize);
        assert!((pos[i] - pos[j]).norm() < rb[i] + rb[j]);
    }
}

/// `heap_bytes` covers at least the arrays it names at their lengths (per-particle arrays,
/// pair list and states, contact records) and at most four times them (capacities up to twice
/// the length, scratch copies). Catches a count of elements instead of bytes, or one that
/// leaves out the pair states.
#[test]
fn heap_bytes_cover_the_named_arrays() {
    use std::mem::size_of;
    let s = tiny();
    for g in [Group::G1, Group::G3] {
        let mut w = scaling::build(g, ModelName::HM, 64, s.seed).unwrap();
        w.step(3).unwrap();
        let n = w.len();
        let per_particle = size_of::<Shape>() + 1 + 3 * 8 + 5 * size_of::<Vec3>() + size_of::<Quat>();
        let pairs = w.neighbour_list().pairs.len();
        let lower = n * per_particle + pairs * (8 + size_of::<PairState>()) + w.contacts().len() * size_of::<ContactRecord>();
        let h = w.heap_bytes();
        assert!(h >= lower && h <= 4 * lower, "{}: heap {h}, arrays {lower}", g.name());
    }
}

/// Bad inputs are refused before anything is built, naming the field and its range.
#[test]
fn bad_inputs_are_refused_naming_the_field() {
    let d = ScalingStudy::default();
    assert!(d.validate().is_ok());
    let e = ScalingStudy { sizes: vec![500, 5], ..d.clone() }.validate().unwrap_err().to_string();
    assert!(e.contains("sizes") && e.contains("8 <= N <= 200000"), "{e}");
    let e = ScalingStudy { sizes: vec![300_000], ..d.clone() }.validate().unwrap_err().to_string();
    assert!(e.contains("sizes") && e.contains("300000"), "{e}");
    let e = ScalingStudy { max_repeats: 0, ..d.clone() }.validate().unwrap_err().to_string();
    assert!(e.contains("max_repeats") && e.contains("1 <= max_repeats <= 10000"), "{e}");
    let e = ScalingStudy { steps: 0, ..d.clone() }.validate().unwrap_err().to_string();
    assert!(e.contains("steps") && e.contains("1 <= steps"), "{e}");
    let e = ScalingStudy { warmup: 0, ..d.clone() }.validate().unwrap_err().to_string();
    assert!(e.contains("warmup"), "{e}");
    let e = ScalingStudy { sizes: vec![], ..d }.validate().unwrap_err().to_string();
    assert!(e.contains("sizes"), "{e}");
}
