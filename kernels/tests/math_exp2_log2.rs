//! The crate's own `exp2` and `log2` (`kernels/src/math/exp2_log2.rs`) against 60-digit mpmath
//! values at 5 006 doubles (`reference/vectors/exp2_log2.csv`, generator
//! `reference/generate/exp2_log2_reference.py`), with the bounds of `tol.rs`; and the powers
//! `exp2(k log2 a)` that the superellipsoid support map takes.

use curvdem_kernels::math::{exp2, log2};
use curvdem_kernels::tol;

/// One ulp of the double nearest `v` (normal range).
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    if a < f64::MIN_POSITIVE { f64::from_bits(1) } else { f64::from_bits(a.to_bits() & 0x7ff0_0000_0000_0000) * f64::EPSILON }
}

struct Row {
    kind: String,
    x: f64,
    k: f64,
    /// The reference value, and its low part beyond f64 (as far as the 25 digits carry it).
    value: f64,
    lo: f64,
}

fn rows() -> Vec<Row> {
    let text = include_str!("../../reference/vectors/exp2_log2.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    rdr.records()
        .map(|r| {
            let r = r.unwrap();
            let value: f64 = r[3].parse().unwrap();
            // Residual of the 25-digit decimal beyond the double (for errors below one ulp).
            let lo = residual(&r[3], value);
            Row { kind: r[0].to_string(), x: r[1].parse().unwrap(), k: if r[2].is_empty() { 0.0 } else { r[2].parse().unwrap() }, value, lo }
        })
        .collect()
}

/// `decimal − value` to about 1e-9 relative of an ulp: the decimal's digits past the double,
/// by splitting it into a leading 15-digit part (exact in f64 arithmetic up to one rounding)
/// and the rest.
fn residual(decimal: &str, value: f64) -> f64 {
    // Parse the mantissa digits and the exponent, then compute decimal - value as
    // (head - value) + tail, with head the first 15 significant digits.
    let (mant, exp) = match decimal.find(['e', 'E']) { Some(i) => (&decimal[..i], decimal[i + 1..].parse::<i32>().unwrap()), None => (decimal, 0) };
    let neg = mant.starts_with('-');
    let mant = mant.trim_start_matches('-');
    let (ip, fp) = match mant.find('.') { Some(i) => (&mant[..i], &mant[i + 1..]), None => (mant, "") };
    let digits: String = format!("{ip}{fp}");
    let lead = digits.len() - digits.trim_start_matches('0').len();
    let sig = &digits[lead..];
    if sig.is_empty() { return 0.0; }
    let point = ip.len() as i32 - lead as i32 + exp; // value = 0.sig × 10^point
    let n = sig.len().min(15);
    let head: f64 = format!("0.{}e{point}", &sig[..n]).parse().unwrap();
    let tail: f64 = if sig.len() > n { format!("0.{}e{}", &sig[n..], point - n as i32).parse().unwrap() } else { 0.0 };
    let r = (head - value.abs()) + tail;
    if neg { -r } else { r }
}

#[test]
fn exp2_log2_and_powers_match_the_high_precision_reference() {
    let (mut n_exp, mut n_log, mut n_pow) = (0, 0, 0);
    // (error in the unit of its bound, argument)
    let (mut worst_exp, mut worst_log, mut worst_pow) = ((0.0f64, 0.0), (0.0f64, 0.0), (0.0f64, 0.0, 0.0));
    for r in rows() {
        match r.kind.as_str() {
            "exp2" => {
                let got = exp2(r.x);
                if r.value < f64::MIN_POSITIVE {
                    // Subnormal results: two roundings, within one unit of the last place.
                    assert!((got - r.value).abs() <= f64::from_bits(1), "exp2({:e}) = {got:e} vs {:e}", r.x, r.value);
                    continue;
                }
                let e = ((got - r.value) - r.lo).abs() / ulp(r.value);
                if e > worst_exp.0 { worst_exp = (e, r.x); }
                n_exp += 1;
            }
            "log2" => {
                let got = log2(r.x);
                let e = ((got - r.value) - r.lo).abs() / r.value.abs().max(1.0);
                if e > worst_log.0 { worst_log = (e, r.x); }
                n_log += 1;
            }
            "pow" => {
                let y = r.k * log2(r.x);
                let got = exp2(y);
                let e = (((got - r.value) - r.lo) / r.value).abs() / (1.0 + y.abs());
                if e > worst_pow.0 { worst_pow = (e, r.x, r.k); }
                n_pow += 1;
            }
            k => panic!("unknown kind {k}"),
        }
    }
    eprintln!(
        "exp2: {n_exp} rows, max {:.3} ulp (y = {:e}); log2: {n_log} rows, max {:.3e}·max(1, |log2 x|) (x = {:e}); pow: {n_pow} rows, max {:.3e}·(1 + |k log2 a|) relative ({:e}^{})",
        worst_exp.0, worst_exp.1, worst_log.0, worst_log.1, worst_pow.0, worst_pow.1, worst_pow.2
    );
    assert!(n_exp > 1000 && n_log > 1000 && n_pow > 1000, "{n_exp} exp2, {n_log} log2, {n_pow} pow rows");
    assert!(worst_exp.0 <= tol::EXP2_ULP, "exp2({:e}): {:.3} ulp", worst_exp.1, worst_exp.0);
    assert!(worst_log.0 <= tol::LOG2_ABS, "log2({:e}): {:.3e}", worst_log.1, worst_log.0);
    assert!(worst_pow.0 <= tol::POW2_REL_PER_LOG, "{:e}^{}: {:.3e}", worst_pow.1, worst_pow.2, worst_pow.0);
}

/// The check can fail: the naive `exp(y ln 2)` (the rounding of `y ln 2` amplified by the
/// exponential, `|y| ln 2` ulp) misses the `exp2` bound on the same rows.
#[test]
fn the_reference_check_catches_the_naive_exp2() {
    let worst = rows()
        .iter()
        .filter(|r| r.kind == "exp2" && r.value >= f64::MIN_POSITIVE)
        .map(|r| (((r.x * core::f64::consts::LN_2).exp() - r.value) - r.lo).abs() / ulp(r.value))
        .fold(0.0, f64::max);
    assert!(worst > 10.0 * tol::EXP2_ULP, "naive exp2: {worst:.2} ulp");
}

/// The paired forms (two lanes of one SIMD register in the support map) are the scalar ones bit
/// for bit, on the reference arguments, on each other's lanes and across the fast-path limits.
#[test]
fn paired_forms_are_the_scalar_ones_bit_for_bit() {
    use curvdem_kernels::math::{exp2_pair, log2_pair};
    let rows = rows();
    let xs: Vec<f64> = rows.iter().filter(|r| r.kind != "exp2").map(|r| r.x).chain([0.0, -1.0, f64::INFINITY, f64::NAN, 1e-310]).collect();
    let ys: Vec<f64> = rows.iter().filter(|r| r.kind == "exp2").map(|r| r.x).chain([f64::NEG_INFINITY, -1019.9, 1019.9, -1021.0, 1500.0, f64::NAN]).collect();
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    for w in xs.windows(2) {
        let (a, b) = log2_pair(w[0], w[1]);
        assert!(same(a, log2(w[0])) && same(b, log2(w[1])), "log2_pair({:e}, {:e})", w[0], w[1]);
    }
    for w in ys.windows(2) {
        let (a, b) = exp2_pair(w[0], w[1]);
        assert!(same(a, exp2(w[0])) && same(b, exp2(w[1])), "exp2_pair({:e}, {:e})", w[0], w[1]);
    }
}
