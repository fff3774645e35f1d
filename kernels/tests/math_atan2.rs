//! The crate's first-quadrant `atan2` (`kernels/src/math/atan.rs`) against 60-digit mpmath
//! values at 5 561 pairs (`reference/vectors/atan2.csv`, generator
//! `reference/generate/atan2_reference.py`), with the bound of `tol.rs`.

use curvdem_kernels::math::atan2_first_quadrant;
use curvdem_kernels::tol;

/// One ulp of the double nearest `v`.
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    if a < f64::MIN_POSITIVE { f64::from_bits(1) } else { f64::from_bits(a.to_bits() & 0x7ff0_0000_0000_0000) * f64::EPSILON }
}

#[test]
fn atan2_first_quadrant_matches_the_high_precision_reference() {
    let text = include_str!("../../reference/vectors/atan2.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    let (mut worst, mut at, mut n) = (0.0f64, (0.0, 0.0), 0);
    for r in rdr.records() {
        let r = r.unwrap();
        let (y, x): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        let (v, lo): (f64, f64) = (r[2].parse().unwrap(), r[3].parse().unwrap());
        let got = atan2_first_quadrant(y, x);
        // Results below 1e-290 (ratios near the underflow of y/x): within one unit absolute.
        let e = ((got - v) - lo).abs() / if v < 1e-290 { f64::from_bits(1).max(ulp(v)) } else { ulp(v) };
        if e > worst { worst = e; at = (y, x); }
        n += 1;
    }
    println!("{n} pairs: max error {worst:.3} ulp at (y, x) = ({:e}, {:e})", at.0, at.1);
    assert_eq!(n, 5561);
    assert!(worst <= tol::ATAN2_ULP, "{worst:.3} ulp at ({:e}, {:e})", at.0, at.1);
}
