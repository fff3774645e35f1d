//! Shared helpers of the reference-vector tests: read a committed CSV (with `#` comments).
#![allow(dead_code)]

use std::collections::HashMap;

/// Rows of `reference/vectors/<name>` as maps from column name to value.
pub fn read_vectors(name: &str) -> Vec<HashMap<String, f64>> {
    let path = format!("{}/../reference/vectors/{}", env!("CARGO_MANIFEST_DIR"), name);
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_path(&path).expect("reference vector file");
    let headers = rdr.headers().unwrap().clone();
    let rows: Vec<HashMap<String, f64>> = rdr
        .records()
        .map(|r| {
            let r = r.unwrap();
            headers.iter().zip(r.iter()).map(|(h, v)| (h.to_string(), v.parse::<f64>().unwrap())).collect()
        })
        .collect();
    let expected = VECTOR_ROWS.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("{name}: no row count in VECTOR_ROWS")).1;
    assert_eq!(rows.len(), expected, "{name}: {} rows, the generator wrote {expected} (truncated or regenerated file?)", rows.len());
    rows
}

/// The number of rows each reference vector file read by [`read_vectors`] holds as generated:
/// an emptied or truncated file fails instead of passing with nothing checked.
pub const VECTOR_ROWS: &[(&str, usize)] = &[("elliptic.csv", 74), ("ellipse_ratio.csv", 58), ("hm_elliptic.csv", 18), ("hm_sphere.csv", 4)];

/// Relative error `|x − r| / |r|` (absolute when `r = 0`).
pub fn rel(x: f64, r: f64) -> f64 {
    if r == 0.0 { x.abs() } else { ((x - r) / r).abs() }
}

/// SplitMix64 (Steele, Lea & Flood 2014; `rand_xoshiro`), seeded, as uniform f64 in [0, 1):
/// the random source of the tests, the same stream as the laboratory's `SplitMix`.
pub struct SplitMix64(rand_xoshiro::SplitMix64);

impl SplitMix64 {
    /// A stream whose state starts at `seed`.
    pub fn new(seed: u64) -> Self {
        use rand_xoshiro::rand_core::SeedableRng;
        SplitMix64(rand_xoshiro::SplitMix64::seed_from_u64(seed))
    }

    /// The next uniform in [0, 1) (53 random bits).
    pub fn next(&mut self) -> f64 {
        use rand_xoshiro::rand_core::Rng;
        (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}
