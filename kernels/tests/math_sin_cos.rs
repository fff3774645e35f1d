//! The crate's small-angle `sin_cos_small` and the DLM rotation pair `sin_cos_half`
//! (`kernels/src/math/sin_cos.rs`) against 60-digit mpmath values at 3 911 angles
//! (`reference/vectors/sin_cos_half.csv`, generator
//! `reference/generate/sin_cos_half_reference.py`), with the bounds of `tol.rs`.

use curvdem_kernels::math::{sin_cos_half, SIN_COS_POLY_MAX};
use curvdem_kernels::tol;

/// One ulp of the double nearest `v`.
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    if a < f64::MIN_POSITIVE { f64::from_bits(1) } else { f64::from_bits(a.to_bits() & 0x7ff0_0000_0000_0000) * f64::EPSILON }
}

/// (value, low part) of a reference column pair: the double nearest the 60-digit value and the
/// double nearest the remainder.
fn parse(r: &csv::StringRecord, i: usize) -> (f64, f64) { (r[i].parse().unwrap(), r[i + 1].parse().unwrap()) }

#[test]
fn sin_cos_half_matches_the_high_precision_reference() {
    let text = include_str!("../../reference/vectors/sin_cos_half.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    let (mut worst_half, mut worst_sin, mut worst_cos) = ((0.0f64, 0.0), (0.0f64, 0.0), (0.0f64, 0.0));
    // The same three on the polynomial's range only (the DEM's).
    let mut worst_poly = [0.0f64; 3];
    let (mut n, mut n_poly) = (0, 0);
    for r in rdr.records() {
        let r = r.unwrap();
        let theta: f64 = r[0].parse().unwrap();
        let ((sh, ch), (s, c)) = sin_cos_half(theta);
        let (rsh, rch, rs, rc) = (parse(&r, 1), parse(&r, 3), parse(&r, 5), parse(&r, 7));
        let err = |got: f64, (v, lo): (f64, f64)| ((got - v) - lo).abs();
        // The half angle: relative, in ulp of the value (subnormal sines: within one unit).
        for (got, want) in [(sh, rsh), (ch, rch)] {
            let e = err(got, want) / ulp(want.0);
            if e > worst_half.0 { worst_half = (e, theta); }
        }
        // sin θ relative in ulp; cos θ absolute in units of 2^-53 (its rounding near 1; the
        // rotation needs c² + s² = 1 to rounding, not cos θ's relative accuracy near π/2).
        let e = err(s, rs) / ulp(rs.0);
        if e > worst_sin.0 { worst_sin = (e, theta); }
        let e = err(c, rc) / (0.5 * f64::EPSILON);
        if e > worst_cos.0 { worst_cos = (e, theta); }
        n += 1;
        if (0.5 * theta).abs() <= SIN_COS_POLY_MAX {
            n_poly += 1;
            let e = [err(sh, rsh) / ulp(rsh.0), err(ch, rch) / ulp(rch.0), err(s, rs) / ulp(rs.0), err(c, rc) / (0.5 * f64::EPSILON)];
            worst_poly = [worst_poly[0].max(e[0]).max(e[1]), worst_poly[1].max(e[2]), worst_poly[2].max(e[3])];
        }
    }
    println!("polynomial range |θ| <= 1/8: half angle {:.3} ulp, sin θ {:.3} ulp, cos θ {:.3} × 2^-53", worst_poly[0], worst_poly[1], worst_poly[2]);
    println!(
        "{n} angles ({n_poly} on the polynomial): half angle {:.3} ulp at θ = {:e}; sin θ {:.3} ulp at {:e}; cos θ {:.3} × 2^-53 at {:e}",
        worst_half.0, worst_half.1, worst_sin.0, worst_sin.1, worst_cos.0, worst_cos.1
    );
    assert!(n == 3911 && n_poly > 3700, "{n} rows, {n_poly} on the polynomial");
    assert!(worst_half.0 <= tol::SIN_COS_HALF_ULP, "half angle: {:.3} ulp at θ = {:e}", worst_half.0, worst_half.1);
    assert!(worst_sin.0 <= tol::SIN_COS_DOUBLE_ULP, "sin θ: {:.3} ulp at θ = {:e}", worst_sin.0, worst_sin.1);
    assert!(worst_cos.0 <= tol::SIN_COS_DOUBLE_ULP, "cos θ: {:.3} × 2^-53 at θ = {:e}", worst_cos.0, worst_cos.1);
    assert!(worst_poly.iter().all(|&e| e <= tol::SIN_COS_POLY_ULP), "polynomial range: {worst_poly:?}");
}

/// The rotation pairs stay on the unit circle to rounding: `c² + s² − 1` within a few 2^-53
/// for both (what keeps the DLM sub-rotations exact rotations).
#[test]
fn both_pairs_stay_on_the_unit_circle() {
    let mut worst = 0.0f64;
    for i in 0..=20_000 {
        let theta = -0.125 + 0.25 * i as f64 / 20_000.0;
        let ((sh, ch), (s, c)) = sin_cos_half(theta);
        for (a, b) in [(sh, ch), (s, c)] {
            worst = worst.max(((a * a + b * b) - 1.0).abs() / f64::EPSILON);
        }
    }
    println!("max |s² + c² − 1| = {worst:.2} × 2^-52");
    assert!(worst <= 2.0, "{worst}");
}
