//! The named tolerances of the micro-structure analysis, each with its reason.

/// Relative step of the Weibull shape's Newton solve at which it stops: the root is then
/// known to ~1e-12 relative after one more (quadratically converging) step, far below the
/// sampling error of k̂ (≈ 0.8 k/√n, 0.4 % for n = 40 000 contacts).
pub const WEIBULL_SHAPE_REL: f64 = 1e-12;

/// Iteration cap of the Weibull solve (bisection halves the bracket each step, so 200 steps
/// reach any double-precision bracket); measured 5–7 iterations on the synthetic samples and
/// on the laboratory's stiffness samples (see `fit::fit_weibull`).
pub const WEIBULL_MAX_ITERATIONS: usize = 200;

/// Synthetic sample size of the recovery tests: n = 20 000 (≈ 1.5 × the contacts of one
/// 5000-sphere specimen), so a standard error is 0.7 % of σ for a Gaussian mean.
pub const RECOVERY_N: usize = 20_000;

/// A fitted parameter of a synthetic sample must lie within this many standard errors of the
/// estimator (asymptotic: σ/√n, σ/√(2n) for the Gaussian; the inverse Fisher information for
/// the Weibull; `λ/√n`, `(β1 + 1)/√n` for the eq. 10 branches) of its true value. A 4-σ bound
/// fails by chance with probability 6e-5 per parameter; the samples are drawn from fixed seeds,
/// so the test is deterministic. Measured |z| on the seeds of the tests: Gaussian μ 1.85,
/// σ 1.40; Weibull (k, λ) = (1.5: 0.01, 1.11), (3.5: 0.25, 0.06), (8: 0.49, 0.95); eq. 10 β1
/// 0.36, α1 0.56 (largest 1.85, 2.2× below the bound). The wrong variants of the tests give
/// z from 20.6 (Weibull λ as the sample mean, k = 1.5) to 88.7.
pub const RECOVERY_Z: f64 = 4.0;

/// `√n D` of a sample against its own fitted distribution must stay below this: the 0.1 %
/// critical value of the Kolmogorov distribution is 1.95 (and parameters fitted to the sample
/// only lower D, Lilliefors 1967). Measured √n D: Gaussian 0.46, Weibull 0.59–0.66, eq. 10
/// 0.75 and 0.62 (largest 0.75, 2.6× below).
pub const KS_TRUE_SQRT_N: f64 = 1.95;

/// A snapshot's quaternion whose norm is within this of 1 is taken as written (the world's
/// own orientation, unit to rounding after integration: measured |‖q‖ − 1| ≤ 4e-16), so
/// that the rebuilt contacts see the step's orientation bit for bit; any other is normalised.
pub const UNIT_QUATERNION: f64 = 1e-12;

/// Largest deviation of the sphere's sampled heights from the spherical Fibonacci lattice's
/// `z_k/r = 2(k + ½)/n − 1`: the marginal `cos φ` is inverted piecewise linearly on cells of
/// `π/64`, whose interpolation error within a cell is `≈ Δ²/8 |sin''|`, 3e-4 at most; measured 2.9e-4.
pub const FIBONACCI_Z: f64 = 1e-3;

/// Residual `|F|` of the implicit function at a posed surface sample: the parametric point and
/// a rotation there and back, each a few ulp; measured 4e-15.
pub const SURFACE_RESIDUAL: f64 = 1e-13;

/// rms relative error of the set-Voronoi cells of a simple-cubic lattice of spheres against
/// `a³` at 100 points per grain: measured 7.9e-4.
pub const LATTICE_RMS_100: f64 = 2e-3;

/// Smallest accepted convergence order `p` (error ∝ n^(−p)) from 50 to 200 points: measured 1.6.
pub const LATTICE_ORDER_MIN: f64 = 1.2;

/// Largest relative difference of the set-Voronoi cells of a random monodisperse packing from
/// its Laguerre cells at 100 points per grain: measured 1.3e-3.
pub const LAGUERRE_LIMIT_100: f64 = 4e-3;

/// Tiling error of the point cells and eq. 9's relative error (an identity once they tile):
/// a sum of ≈ 10⁴ cell volumes, each to rounding; measured ≤ 4e-15 on the test packing. (On
/// the 5000-grain specimens, 0.25–1 million cells: tiling ≤ 6e-14, and eq. 9's relative error,
/// the tiling error times `(1 + e)/e`, ≤ 1.7e-13; `reference/lab/analyse/fig7_voids.csv`.)
pub const TILING: f64 = 1e-13;

/// |Δ sd| of the solid-weighted `e_i` between 100 and 200 points per grain on the test
/// superellipsoid packing (e = 2.17, sd 0.413 at 200 points): measured 4.1e-3 (1.3e-2 from 50
/// to 200: about first order in n on these loose, partly sharp-edged grains).
pub const SD_CONVERGENCE_100: f64 = 1e-2;

/// rms of the per-grain `Δe_i` between 100 and 200 points per grain, same packing: measured
/// 7.5e-3.
pub const EI_CONVERGENCE_100: f64 = 2e-2;
