//! Shared helpers of the kernel tests: read a committed reference CSV (with `#` comments),
//! and the pressed grid of the kinematic-reuse scenes ([`pressed_grid`]).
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

/// 4³ bodies on a grid of pitch 1.9996, 1.9196, 1.8596 `r0` pressed into each other by ~1e-4
/// semi-axes: superellipsoids of semi-axes 1, 0.96, 0.93 `r0` (ε 0.6–1.4, jittered by 1e-4 `r0`,
/// turned by up to 5e-4 rad), or a sphere of radius `sphere(i, j, l)` where that is `Some`; the
/// walls touching the outer grains, the top wall moving down at 1e-4 m/s, the time step 0.4 of
/// the critical one. After ~400 steps the grains turn by ~1e-6 rad per step against each
/// other, as in the laboratory's sheared G3 specimen (1.5e-6).
pub fn pressed_grid(params: curvdem_kernels::dem::Params, r0: f64, sphere: impl Fn(usize, usize, usize) -> Option<f64>) -> curvdem_kernels::dem::World {
    use curvdem_kernels::dem::{ParticleSpec, WallControl, World, PAPER_DENSITY};
    use curvdem_kernels::shape::Superellipsoid;
    use curvdem_kernels::{Quat, Vec3};
    let weyl = |k: usize, a: f64| (k as f64 * a).fract();
    let m = 4;
    let pitch = Vec3::new(1.9996, 1.9196, 1.8596) * r0;
    // walls touching the outer grains, so that the pressed packing stays together
    let half = Vec3::new(0.9999, 0.9599, 0.9299) * r0;
    let lo = Vec3::splat(2.0 * r0) + pitch * 0.5 - half;
    let hi = Vec3::splat(2.0 * r0) + pitch * (m as f64 - 0.5) + half;
    let mut w = World::new(params, lo, hi).unwrap();
    let mut k = 0;
    for i in 0..m {
        for j in 0..m {
            for l in 0..m {
                let c = Vec3::new((i as f64 + 0.5) * pitch.x, (j as f64 + 0.5) * pitch.y, (l as f64 + 0.5) * pitch.z) + Vec3::splat(2.0 * r0)
                    + Vec3::new(weyl(k, 0.618_033_988_7) - 0.5, weyl(k, 0.414_213_562_3) - 0.5, weyl(k, 0.732_050_807_5) - 0.5) * (1e-4 * r0);
                let spec = match sphere(i, j, l) {
                    Some(r) => ParticleSpec::sphere(r, c, PAPER_DENSITY).unwrap(),
                    None => {
                        let eps = 0.6 + 0.8 * weyl(k, 0.302_775_637_7);
                        let s = Superellipsoid::new(r0, 0.96 * r0, 0.93 * r0, eps, 1.0 + 0.3 * (eps - 1.0)).unwrap();
                        let q = Quat { w: 1.0, x: 1e-3 * (weyl(k, 0.162_277_660_2) - 0.5), y: 1e-3 * (weyl(k, 0.605_551_275_5) - 0.5), z: 1e-3 * (weyl(k, 0.872_983_346_2) - 0.5) }.try_normalize().unwrap();
                        ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()
                    }
                };
                w.add_particle(spec).unwrap();
                k += 1;
            }
        }
    }
    w.set_dt_fraction(0.4).unwrap();
    w.set_wall_control(5, WallControl::Velocity(-1e-4)).unwrap();
    w
}
