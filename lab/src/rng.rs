//! The project's seeded pseudo-random generators, both from `rand_xoshiro` (Blackman & Vigna
//! 2018): [`Rng`], xoshiro256** seeded through SplitMix64, for specimens and scenes; and
//! [`SplitMix`], SplitMix64 used directly as a stream, for benchmark and test configurations.
//! Deterministic across platforms: the same seed gives the same specimen bit for bit. The
//! tests pin the first outputs of both streams, so that committed specimens, packings and
//! benchmark samples stay reproducible.

use curvdem_kernels::{Quat, Vec3};
use rand_xoshiro::rand_core::{Rng as _, SeedableRng};
use rand_xoshiro::{SplitMix64, Xoshiro256StarStar};

/// `(x >> 11) · 2⁻⁵³`: 53 random bits as a uniform in [0, 1).
fn unit_interval(x: u64) -> f64 { (x >> 11) as f64 * (1.0 / (1u64 << 53) as f64) }

/// xoshiro256** whose state is the first four outputs of SplitMix64 from the seed.
#[derive(Clone, Debug)]
pub struct Rng(Xoshiro256StarStar);

impl Rng {
    /// A generator from a 64-bit seed.
    pub fn new(seed: u64) -> Self { Rng(Xoshiro256StarStar::seed_from_u64(seed)) }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 { self.0.next_u64() }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 { unit_interval(self.next_u64()) }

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

    /// The first outputs of both streams for three seeds, recorded from the generators as they
    /// were written before `rand_xoshiro` replaced them: specimens, grid scenes and benchmark
    /// samples keep exactly their particles.
    #[test]
    fn streams_are_the_recorded_ones() {
        let rng: [(u64, [u64; 8], [u64; 4]); 3] = [
            (
                0,
                [0x99ec5f36cb75f2b4, 0xbf6e1f784956452a, 0x1a5f849d4933e6e0, 0x6aa594f1262d2d2c, 0xbba5ad4a1f842e59, 0xffef8375d9ebcaca, 0x6c160deed2f54c98, 0x8920ad648fc30a3f],
                [0x3fe33d8be6d96ebe, 0x3fe7edc3ef092ac8, 0x3fba5f849d4933e0, 0x3fdaa9653c498b4a],
            ),
            (
                42,
                [0x15780b2e0c2ec716, 0x6104d9866d113a7e, 0xae17533239e499a1, 0xecb8ad4703b360a1, 0xfde6dc7fe2ec5e64, 0xc50da53101795238, 0xb82154855a65ddb2, 0xd99a2743ebe60087],
                [0x3fb5780b2e0c2ec0, 0x3fd84136619b444e, 0x3fe5c2ea66473c93, 0x3fed9715a8e0766c],
            ),
            (
                0x5eed_0013,
                [0xc9807e7cc18077ab, 0xbafcabdb625e3dcf, 0xdd5fe58704faf619, 0x190f6244cee0f07a, 0x5b6f1a67388de695, 0xbc2d1fd9780884a3, 0xb11161d98fbbb88a, 0xe4ba81dbde0e4457],
                [0x3fe9300fcf98300e, 0x3fe75f957b6c4bc7, 0x3febabfcb0e09f5e, 0x3fb90f6244cee0f0],
            ),
        ];
        for (seed, bits, uniforms) in rng {
            let mut r = Rng::new(seed);
            assert_eq!(bits.map(|_| r.next_u64()), bits, "Rng::new({seed:#x}).next_u64()");
            let mut r = Rng::new(seed);
            assert_eq!(uniforms.map(|_| r.uniform().to_bits()), uniforms, "Rng::new({seed:#x}).uniform()");
        }
        let splitmix: [(u64, [u64; 8]); 3] = [
            (0, [0x3fec4415072f63b9, 0x3fdb9e279aa86e58, 0x3f9b117462002500, 0x3fef1177150e4990, 0x3fbb39896a51a870, 0x3fd4f2e7c31d1fa8, 0x3fc6414d5f0fa298, 0x3fe8b082675922d5]),
            (42, [0x3fe7bae644c5fd6d, 0x3fc477f199d93378, 0x3fd1d499d5c4c3e6, 0x3fd607387fc392b8, 0x3fa378b0b4489040, 0x3febc8863f47901b, 0x3fcbf4b38e229bb4, 0x3fe99ec6bdd3d3c5]),
            (0x5eed_0013, [0x3fe5e5c61b5363d6, 0x3fea97e000b3e4a1, 0x3fd1cdaa6b2f8826, 0x3faf7162dcbe3f60, 0x3fd04154a00e8772, 0x3fee07fb2183911e, 0x3fe011e2818119d3, 0x3fdb8c5befcb9e24]),
        ];
        for (seed, uniforms) in splitmix {
            let mut m = SplitMix::new(seed);
            assert_eq!(uniforms.map(|_| m.next().to_bits()), uniforms, "SplitMix::new({seed:#x}).next()");
        }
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
/// contact benchmarks, the convergence map, grid scenes and the tests draw their
/// configurations from. Kept apart from [`Rng`] so that those samples stay reproducible.
#[derive(Clone, Debug)]
pub struct SplitMix(SplitMix64);

impl SplitMix {
    /// A stream whose state starts at `seed` (the first output mixes `seed + φ·2⁶⁴`).
    pub fn new(seed: u64) -> Self { SplitMix(SplitMix64::seed_from_u64(seed)) }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn next(&mut self) -> f64 { unit_interval(self.0.next_u64()) }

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

