//! Every C entry refuses non-finite and out-of-range inputs, and results that overflow, with
//! `CURVDEM_INVALID_PARAMETER` naming the field; valid inputs give the Rust API's results bit
//! for bit. Each refusal below was accepted before (the comment says what came out instead), so
//! each assertion fails on an entry point that does not check that field.

use curvdem_c::*;
use curvdem_kernels::law::tangential::{tangential_update, ContactHistory, TangentialHistory};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;

fn field(s: &CurvdemStatus) -> String {
    let n = s.field.iter().position(|&b| b == 0).unwrap_or(s.field.len());
    String::from_utf8_lossy(&s.field[..n]).into_owned()
}

fn range(s: &CurvdemStatus) -> String {
    let n = s.range.iter().position(|&b| b == 0).unwrap_or(s.range.len());
    String::from_utf8_lossy(&s.range[..n]).into_owned()
}

#[track_caller]
fn assert_invalid(s: CurvdemStatus, want_field: &str) {
    assert_eq!((s.code, field(&s).as_str()), (CURVDEM_INVALID_PARAMETER, want_field), "range `{}`, value {}", range(&s), s.value);
    assert!(!range(&s).is_empty(), "the status must state the valid range");
}

const QUARTZ: CurvdemMaterial = ElasticMaterial::QUARTZ;

#[test]
fn linear_spring_refuses_nan_and_negative_overlap_and_overflow() {
    let mut f = -7.0;
    // Before: NaN written with CURVDEM_OK.
    unsafe { assert_invalid(curvdem_linear_spring_normal_force(3e5, 3e5, f64::NAN, &mut f), "delta") };
    // Before: a tensile force −0.3 N with CURVDEM_OK.
    unsafe { assert_invalid(curvdem_linear_spring_normal_force(3e5, 3e5, -1e-6, &mut f), "delta") };
    // Before: inf with CURVDEM_OK.
    unsafe { assert_invalid(curvdem_linear_spring_normal_force(1e300, 3e5, 1e10, &mut f), "Fn") };
    assert_eq!(f, -7.0, "nothing is written on an error");
    // Valid: bit-identical to kn·δ (catches a check that alters the value).
    let s = unsafe { curvdem_linear_spring_normal_force(3e5, 3e5, 2e-7, &mut f) };
    assert_eq!(s.code, CURVDEM_OK);
    assert_eq!(f.to_bits(), (3e5f64 * 2e-7).to_bits());
    // δ = 0 is a touching contact, not an error (catches a strict `delta > 0` check).
    assert_eq!(unsafe { curvdem_linear_spring_normal_force(3e5, 3e5, 0.0, &mut f) }.code, CURVDEM_OK);
}

#[test]
fn hm_sphere_refuses_overflowing_outputs() {
    let mut out = std::mem::MaybeUninit::<CurvdemHmSphere>::uninit();
    // Before: Fn, Kn, kn, ks = inf with CURVDEM_OK.
    unsafe { assert_invalid(curvdem_hm_sphere(1e300, 1e300, 1e300, &QUARTZ, &QUARTZ, out.as_mut_ptr()), "Fn") };
    // Large radii with a small overlap stay valid: R* is formed without overflow (catches
    // R_i R_j/(R_i + R_j), which gives inf/inf = NaN from 1.3e154).
    let s = unsafe { curvdem_hm_sphere(1e200, 1e200, 1e-200, &QUARTZ, &QUARTZ, out.as_mut_ptr()) };
    assert_eq!(s.code, CURVDEM_OK, "{}", field(&s));
    let h = unsafe { out.assume_init() };
    assert!(h.fn_.is_finite() && h.fn_ > 0.0 && h.ks > 0.0);
}

#[test]
fn hm_elliptic_refuses_overflowing_outputs() {
    let c = CurvdemContactCurvatures { rho1_i: 1e-100, rho2_i: 1e-100, rho1_j: 1e-100, rho2_j: 1e-100, omega: 0.0 };
    let mut out = std::mem::MaybeUninit::<CurvdemHmElliptic>::uninit();
    // Before: a, b = sqrt(δ/(A+B)) = inf and the stiffnesses inf, CURVDEM_OK.
    unsafe { assert_invalid(curvdem_hm_elliptic(&c, 1e300, &QUARTZ, &QUARTZ, CURVDEM_METHOD_ACCURATE, out.as_mut_ptr()), "a") };
}

fn tangential(mode: i32, hist: &mut CurvdemTangentialHistory, n: [f64; 3], du: [f64; 3], ks: f64, fn_: f64, mu: f64, fs: &mut [f64; 3]) -> CurvdemStatus {
    unsafe { curvdem_tangential_update(mode, hist, &n, &du, ks, fn_, mu, fs) }
}

#[test]
fn tangential_update_refuses_nan_and_non_unit_normals_and_keeps_the_history() {
    let good = [0.0, 0.0, 1.0];
    let du = [1e-7, 0.0, 0.0];
    for mode in [CURVDEM_HISTORY_FORCE, CURVDEM_HISTORY_DISPLACEMENT] {
        let h0 = CurvdemTangentialHistory { h: [0.01, -0.02, 0.0], sliding: 0 };
        let mut fs = [5.0; 3];
        let mut h = h0;
        // Before: NaN forces and a NaN history kept, CURVDEM_OK.
        assert_invalid(tangential(mode, &mut h, good, [f64::NAN, 0.0, 0.0], 3e5, 1.0, 0.3, &mut fs), "du");
        let mut nan_hist = CurvdemTangentialHistory { h: [f64::NAN, 0.0, 0.0], sliding: 0 };
        assert_invalid(tangential(mode, &mut nan_hist, good, du, 3e5, 1.0, 0.3, &mut fs), "hist.h");
        // Before: a zero normal dropped nothing and returned a force, CURVDEM_OK.
        assert_invalid(tangential(mode, &mut h, [0.0; 3], du, 3e5, 1.0, 0.3, &mut fs), "normal");
        // Before: a normal of length 2 accepted (history projected off by 4× the normal part).
        assert_invalid(tangential(mode, &mut h, [0.0, 0.0, 2.0], du, 3e5, 1.0, 0.3, &mut fs), "normal");
        // Just beyond the stated tolerance 1e-9 (catches a looser check, e.g. 1e-6).
        assert_invalid(tangential(mode, &mut h, [0.0, 0.0, 1.0 + 3e-9], du, 3e5, 1.0, 0.3, &mut fs), "normal");
        assert_invalid(tangential(mode, &mut h, [f64::NAN, 0.0, 1.0], du, 3e5, 1.0, 0.3, &mut fs), "normal");
        assert_invalid(tangential(mode, &mut h, good, du, f64::NAN, 1.0, 0.3, &mut fs), "ks");
        assert_invalid(tangential(mode, &mut h, good, du, 3e5, -1.0, 0.3, &mut fs), "fn");
        // Before: ks·du = inf, then inf·0 = NaN force, CURVDEM_OK.
        assert_invalid(tangential(mode, &mut h, good, [1e300, 0.0, 0.0], 1e300, 1.0, 0.3, &mut fs), "Fs");
        assert_eq!((h.h, h.sliding), (h0.h, h0.sliding), "history unchanged after refusals");
        assert_eq!(fs, [5.0; 3], "no force written after refusals");

        // Valid, with a normal within the tolerance: bit-identical to the unchecked law.
        let n = [0.0, 0.0, 1.0 + 4e-10];
        let s = tangential(mode, &mut h, n, du, 3e5, 1.0, 0.3, &mut fs);
        assert_eq!(s.code, CURVDEM_OK, "{}", field(&s));
        let kmode = if mode == CURVDEM_HISTORY_FORCE { TangentialHistory::Force } else { TangentialHistory::Displacement };
        let mut kh = ContactHistory { h: Vec3::from_array(h0.h), sliding: false };
        let kf = tangential_update(kmode, &mut kh, Vec3::from_array(n), Vec3::from_array(du), 3e5, 1.0, 0.3);
        assert_eq!(fs.map(f64::to_bits), kf.to_array().map(f64::to_bits));
        assert_eq!(h.h.map(f64::to_bits), kh.h.to_array().map(f64::to_bits));
    }
}

fn sphere_body(r: f64, x: f64) -> CurvdemBody {
    CurvdemBody {
        kind: CURVDEM_SHAPE_SPHERE,
        shape: CurvdemSuperellipsoid { rx: r, ry: r, rz: r, eps1: 1.0, eps2: 1.0 },
        position: [x, 0.0, 0.0],
        orientation: [1.0, 0.0, 0.0, 0.0],
    }
}

fn se_body(r: f64, x: f64) -> CurvdemBody {
    CurvdemBody { kind: CURVDEM_SHAPE_SUPERELLIPSOID, shape: CurvdemSuperellipsoid { rx: r, ry: 0.8 * r, rz: 0.6 * r, eps1: 0.7, eps2: 0.9 }, ..sphere_body(r, x) }
}

fn contact_of(i: &CurvdemBody, j: &CurvdemBody) -> CurvdemContact {
    let mut c = CurvdemContact::default();
    let s = unsafe { curvdem_contact(i, j, std::ptr::null_mut(), &mut c) };
    assert_eq!(s.code, CURVDEM_OK, "{}", field(&s));
    assert_eq!(c.touching, 1);
    c
}

#[test]
fn contact_curvatures_refuse_a_corrupted_contact() {
    let (i, j) = (se_body(1e-3, 0.0), se_body(1e-3, 1.3e-3));
    let c = contact_of(&i, &j);
    let mut k = CurvdemContactCurvatures::default();
    assert_eq!(unsafe { curvdem_contact_curvatures(&i, &j, &c, &mut k) }.code, CURVDEM_OK);
    assert!(k.rho1_i > 0.0 && k.rho1_j > 0.0);
    // Before: a NaN normal gave ρ = 0 with CURVDEM_OK.
    let bad = CurvdemContact { normal: [f64::NAN, 0.0, 0.0], ..c };
    unsafe { assert_invalid(curvdem_contact_curvatures(&i, &j, &bad, &mut k), "contact.normal") };
    let bad = CurvdemContact { normal: c.normal.map(|x| 3.0 * x), ..c };
    unsafe { assert_invalid(curvdem_contact_curvatures(&i, &j, &bad, &mut k), "contact.normal") };
    let bad = CurvdemContact { delta: -1e-6, ..c };
    unsafe { assert_invalid(curvdem_contact_curvatures(&i, &j, &bad, &mut k), "contact.delta") };
    let bad = CurvdemContact { point_i: [f64::INFINITY, 0.0, 0.0], ..c };
    unsafe { assert_invalid(curvdem_contact_curvatures(&i, &j, &bad, &mut k), "contact.point_i") };
    // Before: the poses were not checked by this entry.
    let moved = CurvdemBody { position: [f64::NAN, 0.0, 0.0], ..j };
    unsafe { assert_invalid(curvdem_contact_curvatures(&i, &moved, &c, &mut k), "pose_j.position") };
    let spun = CurvdemBody { orientation: [2.0, 0.0, 0.0, 0.0], ..i };
    unsafe { assert_invalid(curvdem_contact_curvatures(&spun, &j, &c, &mut k), "pose_i.orientation") };
}

#[test]
fn contact_refuses_non_finite_poses_and_a_bad_warm_start() {
    let (i, j) = (sphere_body(1e-3, 0.0), sphere_body(1e-3, 1.9e-3));
    let mut c = CurvdemContact::default();
    // (Checked before too; kept so that the names stay those of the kernel.)
    let bad = CurvdemBody { position: [f64::NAN, 0.0, 0.0], ..i };
    unsafe { assert_invalid(curvdem_contact(&bad, &j, std::ptr::null_mut(), &mut c), "pose_i.position") };
    let bad = CurvdemBody { orientation: [f64::NAN, 0.0, 0.0, 0.0], ..j };
    unsafe { assert_invalid(curvdem_contact(&i, &bad, std::ptr::null_mut(), &mut c), "pose_j.orientation") };
    // A warm start marked valid must hold a unit normal (before: a NaN seed was iterated on).
    let (si, sj) = (se_body(1e-3, 0.0), se_body(1e-3, 1.3e-3));
    let mut w = CurvdemWarmStart { normal_body_i: [f64::NAN, 0.0, 0.0], valid: 1, previous_body_i: [0.0; 3], gap: 0.0 };
    unsafe { assert_invalid(curvdem_contact(&si, &sj, &mut w, &mut c), "warm.normal_body_i") };
    // So must a non-zero previous normal.
    let mut w = CurvdemWarmStart { normal_body_i: [1.0, 0.0, 0.0], valid: 1, previous_body_i: [2.0, 0.0, 0.0], gap: 0.0 };
    unsafe { assert_invalid(curvdem_contact(&si, &sj, &mut w, &mut c), "warm.previous_body_i") };
    // An invalid (cold) warm start may hold anything.
    let mut w = CurvdemWarmStart { normal_body_i: [f64::NAN, 0.0, 0.0], valid: 0, previous_body_i: [0.0; 3], gap: 0.0 };
    assert_eq!(unsafe { curvdem_contact(&si, &sj, &mut w, &mut c) }.code, CURVDEM_OK);
    assert_eq!(w.valid, 1);
}

#[test]
fn superellipsoid_curvature_refuses_semi_axes_outside_the_measured_range() {
    let mut out = CurvdemSurfaceCurvature::default();
    // Before: ρI = 1.8e308, ρII = 0 with CURVDEM_OK (semi-axes 1e-80).
    let tiny = CurvdemSuperellipsoid { rx: 1e-80, ry: 2e-80, rz: 1e-80, eps1: 0.7, eps2: 0.8 };
    unsafe { assert_invalid(curvdem_superellipsoid_curvature(&tiny, 0.3, 0.4, &mut out), "shape") };
    // Before: ρ = 0 (underflow) with CURVDEM_OK (semi-axes 1e80).
    let huge = CurvdemSuperellipsoid { rx: 1e80, ry: 1.5e80, rz: 0.7e80, eps1: 0.5, eps2: 0.5 };
    unsafe { assert_invalid(curvdem_superellipsoid_curvature(&huge, 0.3, 0.4, &mut out), "shape") };
    // The ends of the stated range are valid (catches a range narrower than stated).
    for r in [1e-50, 1e50] {
        let s = CurvdemSuperellipsoid { rx: r, ry: r, rz: r, eps1: 0.7, eps2: 0.8 };
        assert_eq!(unsafe { curvdem_superellipsoid_curvature(&s, 0.3, 0.4, &mut out) }.code, CURVDEM_OK, "r = {r}");
        assert!(out.rho1.is_finite() && out.rho1 > 0.0 && out.rho2 > 0.0);
    }
}

#[test]
fn regularise_curvatures_clamps_like_the_loop_and_refuses_bad_factors() {
    // se_body(1e-3): semi-axes 1e-3, 0.8e-3, 0.6e-3 m → defaults [0.01 / 1e-3, 100 / 0.6e-3] 1/m;
    // sphere_body(5e-4): [0.01 / 5e-4, 100 / 5e-4]
    let (i, j) = (se_body(1e-3, 0.0), sphere_body(5e-4, 1.4e-3));
    let pair = CurvdemContactCurvatures { rho1_i: 1e6, rho2_i: 0.0, rho1_j: f64::INFINITY, rho2_j: 1.0, omega: 0.3 };
    let mut k = pair;
    let s = unsafe { curvdem_regularise_curvatures(&i, &j, std::ptr::null(), &mut k) };
    assert_eq!(s.code, CURVDEM_OK, "{}", field(&s));
    assert_eq!([k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j, k.omega], [100.0 / 0.6e-3, 0.01 / 1e-3, 100.0 / 5e-4, 0.01 / 5e-4, 0.3]);
    assert_eq!((CURVDEM_CURVATURE_FLOOR_FACTOR, CURVDEM_CURVATURE_CEILING_FACTOR), (0.01, 100.0));
    // inside the bounds: unchanged, bit for bit
    let inside = CurvdemContactCurvatures { rho1_i: 1500.0, rho2_i: 300.0, rho1_j: 2000.0, rho2_j: 2000.0, omega: 1.0 };
    let mut k = inside;
    assert_eq!(unsafe { curvdem_regularise_curvatures(&i, &j, std::ptr::null(), &mut k) }.code, CURVDEM_OK);
    assert_eq!([k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j], [inside.rho1_i, inside.rho2_i, inside.rho1_j, inside.rho2_j]);
    // explicit factors: floor 0.5 → 0.5 / 1e-3 on body i
    let r = CurvdemCurvatureRegularisation { floor: 0.5, ceiling: 100.0 };
    let mut k = inside;
    assert_eq!(unsafe { curvdem_regularise_curvatures(&i, &j, &r, &mut k) }.code, CURVDEM_OK);
    assert_eq!(k.rho2_i, 0.5 / 1e-3);
    // refusals leave the pair unchanged
    for (r, want) in [
        (CurvdemCurvatureRegularisation { floor: 0.0, ceiling: 100.0 }, "curvature.floor"),
        (CurvdemCurvatureRegularisation { floor: 1.5, ceiling: 100.0 }, "curvature.floor"),
        (CurvdemCurvatureRegularisation { floor: f64::NAN, ceiling: 100.0 }, "curvature.floor"),
        (CurvdemCurvatureRegularisation { floor: 0.01, ceiling: 0.5 }, "curvature.ceiling"),
        (CurvdemCurvatureRegularisation { floor: 0.01, ceiling: f64::INFINITY }, "curvature.ceiling"),
    ] {
        let mut k = pair;
        unsafe { assert_invalid(curvdem_regularise_curvatures(&i, &j, &r, &mut k), want) };
        assert_eq!(k.rho1_i.to_bits(), pair.rho1_i.to_bits());
    }
    for (bad, want) in [
        (CurvdemContactCurvatures { rho2_i: f64::NAN, ..inside }, "pair.rho2_i"),
        (CurvdemContactCurvatures { rho1_j: -1.0, ..inside }, "pair.rho1_j"),
    ] {
        let mut k = bad;
        unsafe { assert_invalid(curvdem_regularise_curvatures(&i, &j, std::ptr::null(), &mut k), want) };
        assert_eq!(k.rho1_i, bad.rho1_i);
    }
    let bad_body = CurvdemBody { shape: CurvdemSuperellipsoid { eps1: 2.5, ..i.shape }, ..i };
    let mut k = inside;
    assert_eq!(unsafe { curvdem_regularise_curvatures(&bad_body, &j, std::ptr::null(), &mut k) }.code, CURVDEM_INVALID_PARAMETER);
    let s = unsafe { curvdem_regularise_curvatures(&i, &j, std::ptr::null(), std::ptr::null_mut()) };
    assert_eq!((s.code, field(&s).as_str()), (CURVDEM_NULL_POINTER, "pair"));
}
