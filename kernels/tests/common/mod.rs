//! Shared helpers of the reference-vector tests: read a committed CSV (with `#` comments).
#![allow(dead_code)]

use std::collections::HashMap;

/// Rows of `reference/vectors/<name>` as maps from column name to value.
pub fn read_vectors(name: &str) -> Vec<HashMap<String, f64>> {
    let path = format!("{}/../reference/vectors/{}", env!("CARGO_MANIFEST_DIR"), name);
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_path(&path).expect("reference vector file");
    let headers = rdr.headers().unwrap().clone();
    rdr.records()
        .map(|r| {
            let r = r.unwrap();
            headers.iter().zip(r.iter()).map(|(h, v)| (h.to_string(), v.parse::<f64>().unwrap())).collect()
        })
        .collect()
}

/// Relative error `|x − r| / |r|` (absolute when `r = 0`).
pub fn rel(x: f64, r: f64) -> f64 {
    if r == 0.0 { x.abs() } else { ((x - r) / r).abs() }
}
