//! A small seeded pseudo-random generator for specimen generation (SplitMix64 seeding a
//! xoshiro256** state; Blackman & Vigna 2018). Deterministic across platforms: the same seed
//! gives the same specimen bit for bit.

use curvdem_kernels::{Quat, Vec3};

/// xoshiro256** seeded through SplitMix64.
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator from a 64-bit seed.
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let s = [splitmix64(&mut x), splitmix64(&mut x), splitmix64(&mut x), splitmix64(&mut x)];
        Rng { s }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 { (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64) }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 { lo + (hi - lo) * self.uniform() }

    /// A uniformly distributed rotation (Shoemake 1992, "Uniform random rotations").
    pub fn rotation(&mut self) -> Quat {
        let (u1, u2, u3) = (self.uniform(), self.uniform(), self.uniform());
        let tau = 2.0 * std::f64::consts::PI;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        Quat::new(a * (tau * u2).sin(), a * (tau * u2).cos(), b * (tau * u3).sin(), b * (tau * u3).cos())
    }

    /// A point uniform in the axis-aligned box `[lo, hi)`.
    pub fn in_box(&mut self, lo: Vec3, hi: Vec3) -> Vec3 {
        Vec3::new(self.range(lo.x, hi.x), self.range(lo.y, hi.y), self.range(lo.z, hi.z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Statistical tolerance on the mean of `N` uniforms: 5 standard errors (1/√(12 N)).
    const N: usize = 20_000;
    const MEAN_TOL: f64 = 5.0 / 489.9; // 5 / sqrt(12 * 20000)
    /// A quaternion assembled from a few sqrt/sin/cos values is unit to a few ulps.
    const UNIT_TOL: f64 = 16.0 * f64::EPSILON;

    #[test]
    fn same_seed_same_stream_and_different_seeds_differ() {
        let (mut a, mut b, mut c) = (Rng::new(7), Rng::new(7), Rng::new(8));
        let va: Vec<u64> = (0..16).map(|_| a.next_u64()).collect();
        let vb: Vec<u64> = (0..16).map(|_| b.next_u64()).collect();
        let vc: Vec<u64> = (0..16).map(|_| c.next_u64()).collect();
        assert_eq!(va, vb);
        assert_ne!(va, vc);
    }

    #[test]
    fn uniform_mean_and_range() {
        let mut r = Rng::new(1);
        let mut s = 0.0;
        for _ in 0..N {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            s += u;
        }
        assert!((s / N as f64 - 0.5).abs() < MEAN_TOL);
    }

    #[test]
    fn rotations_are_unit_and_isotropic() {
        // For uniform rotations, the rotated z axis is uniform on the sphere: E[z_i] = 0.
        let mut r = Rng::new(3);
        let mut m = Vec3::ZERO;
        for _ in 0..N {
            let q = r.rotation();
            assert!((q.norm() - 1.0).abs() < UNIT_TOL);
            m += q.rotate(Vec3::Z);
        }
        // Each component of a uniform unit vector has variance 1/3: 5 standard errors.
        let tol = 5.0 * (1.0_f64 / 3.0 / N as f64).sqrt();
        let m = m / N as f64;
        assert!(m.x.abs() < tol && m.y.abs() < tol && m.z.abs() < tol, "{m:?}");
    }
}

/// SplitMix64 used directly as a stream (Steele, Lea & Flood 2014), with the samplers the
/// contact benchmarks and the convergence map draw their configurations from. Kept apart from
/// [`Rng`] so that those programs' committed samples stay reproducible.
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Uniform in [0, 1) with 53 random bits.
    pub fn next(&mut self) -> f64 { (splitmix64(&mut self.0) >> 11) as f64 / (1u64 << 53) as f64 }

    /// A unit vector, uniform on the sphere (rejection from the cube, shell 0.1 < |v| < 1).
    pub fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0);
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return v / v.norm();
            }
        }
    }

    /// A rotation about a uniform axis by a uniform angle in [0, 2π).
    pub fn quat(&mut self) -> Quat { Quat::from_axis_angle(self.unit(), std::f64::consts::TAU * self.next()) }
}
