//! Fuzz target: contact geometry on arbitrary shapes and poses.
//!
//! Bytes → a [`Case`] (two shapes and poses, a plane, a warm-start direction; see
//! `fuzz/src/lib.rs`, and `decode_case` to print one as a test). Checks: no panic;
//! every result is either `Ok(None)`, a finite contact with δ > 0, a unit normal and δ equal
//! to the overlap along that normal, or a named error; swapping the bodies gives the same δ
//! whenever both solves converge without the fallback and the overlap is within the validated
//! depth (δ ≤ 0.1 of the smaller size); a converged contact restarted warm from itself gives
//! the same δ; a warm start from an arbitrary direction gives δ = g(n) and never calls an
//! overlapping pair separated; a plane contact is finite.

#![no_main]

use curvdem_fuzz::{decode, overlap_along, Case};
use curvdem_kernels::geom::{contact, contact_curvatures, contact_plane, ContactStatus, WarmStart};
use libfuzzer_sys::fuzz_target;

/// Swap agreement of δ, relative to the smaller body size: both solves stop at 1e-9 rad, but
/// sharp tips (ε → 1.9) and flat faces amplify round-off; 1e-7 flags real asymmetry only.
/// The normals are not compared: flat face-to-face contacts have an ill-determined normal (δ
/// is stationary in it).
const SWAP_REL: f64 = 1e-7;
/// Swap agreement is asserted for overlaps up to this fraction of the smaller body size, the
/// depth range of the convergence map (δ/r ≤ 0.1) and far beyond any DEM contact. Deeper
/// interpenetrations (one body largely inside the other) can have several stationary
/// overlaps between sharp (ε → 1.9) and flat (ε → 0.3) bodies, and a cold start from either
/// side may stop at a different one (found by this target: δ ≈ 22× the smaller size between
/// ε = 1.83 and ε1 = 0.31 bodies, kept in the corpus). They are still checked for finiteness.
const SWAP_MAX_DEPTH: f64 = 0.1;
/// Agreement of the reported δ with the overlap evaluated at the reported normal, relative to
/// the smaller body size. The support function is well conditioned (its gradient is the
/// support point), so the evaluation carries ~1e-16 × (position / size) ≲ 1e-13; a predicted
/// last Newton step adds `O(|dR/dn| |s|³)`, negligible at `|s| ≤ 1e-6`. A run that stopped on a
/// wrong model (found: 7e-8) is caught.
const DELTA_AT_NORMAL: f64 = 1e-9;

/// An overlap this small (relative to the smaller size) is round-off of g and may be called
/// separated from another start.
const SEPARATION_ROUNDOFF: f64 = 1e-12;

fuzz_target!(|data: &[u8]| {
    let Case { si, sj, pi, pj, plane, warm_dir, scale } = decode(data);
    let mut warm = WarmStart::default();
    let a = contact(&si, &pi, &sj, &pj, &mut warm);
    let r = contact(&sj, &pj, &si, &pi, &mut WarmStart::default());
    for (c, (s1, p1, s2, p2)) in [(&a, (&si, &pi, &sj, &pj)), (&r, (&sj, &pj, &si, &pi))] {
        if let Ok(Some(c)) = c {
            assert!(c.delta > 0.0 && c.delta.is_finite(), "δ = {}", c.delta);
            assert!((c.normal.norm() - 1.0).abs() < 1e-12, "normal {:?}", c.normal);
            assert!(c.point.is_finite() && c.point_i.is_finite() && c.point_j.is_finite());
            // δ is the overlap g(n) = h_i(n) + h_j(−n) at the returned normal, whichever way the
            // run ended (a predicted last step reports the quadratic model's value).
            let g = overlap_along(s1, p1, s2, p2, c.normal);
            assert!((g - c.delta).abs() <= DELTA_AT_NORMAL * scale.max(c.delta), "δ {} but g(n) {}", c.delta, g);
        }
    }
    if let (Ok(Some(x)), Ok(Some(y))) = (&a, &r) {
        let shallow = x.delta.max(y.delta) <= SWAP_MAX_DEPTH * scale;
        if shallow && x.status == ContactStatus::Converged && y.status == ContactStatus::Converged {
            assert!((x.delta - y.delta).abs() <= SWAP_REL * scale.max(x.delta), "swap δ {} vs {}", x.delta, y.delta);
        }
        let k = contact_curvatures(&si, &pi, &sj, &pj, x);
        if let Ok(k) = k {
            assert!(k.omega >= 0.0 && k.omega <= core::f64::consts::FRAC_PI_2 + 1e-15);
            assert!(!k.rho1_i.is_nan() && !k.rho1_j.is_nan());
        }
    }
    if let Ok(Some(x)) = &a {
        // Restarted from its own solution (the warm start the cold solve left), a converged
        // contact within the validated depth must come back with the same δ. (Deeper ones can
        // sit on a cusp of g: a sphere sunk 0.88 of its radius into the flat face of an
        // ε = (0.30, 1.84) body converged cold but not from its own normal; kept in the corpus.)
        if x.status == ContactStatus::Converged && x.delta <= SWAP_MAX_DEPTH * scale {
            match contact(&si, &pi, &sj, &pj, &mut warm.clone()) {
                Ok(Some(y)) => assert!((y.delta - x.delta).abs() <= DELTA_AT_NORMAL * scale.max(x.delta), "warm restart δ {} vs {}", y.delta, x.delta),
                other => panic!("warm restart from a converged contact gave {other:?}"),
            }
        }
    }
    if let Ok(Some(c)) = contact_plane(&si, &pi, &plane) {
        assert!(c.delta > 0.0 && c.delta.is_finite() && c.point.is_finite());
    }
    // A warm start from an arbitrary direction (as after a large jump between steps): any
    // contact it reports satisfies δ = g(n), and it never calls an overlapping pair separated
    // (separation is reported only with a direction of negative overlap).
    let mut arbitrary = WarmStart { normal_body_i: warm_dir, valid: true, ..WarmStart::default() };
    match contact(&si, &pi, &sj, &pj, &mut arbitrary) {
        Ok(Some(c)) => {
            let g = overlap_along(&si, &pi, &sj, &pj, c.normal);
            assert!((g - c.delta).abs() <= DELTA_AT_NORMAL * scale.max(c.delta), "warm from {warm_dir:?}: δ {} but g(n) {}", c.delta, g);
        }
        Ok(None) => {
            if let Ok(Some(x)) = &a {
                assert!(x.delta <= SEPARATION_ROUNDOFF * scale, "overlap δ {} from a cold start, separated from a warm start {warm_dir:?}", x.delta);
            }
        }
        Err(_) => {}
    }
});
