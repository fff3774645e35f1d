//! Maximum-likelihood fits of the paper's distributions and their goodness of fit.
//!
//! * Fig. 6, Gaussian `f(x; μ, σ) = exp(−(x − μ)²/(2σ²))/(√(2π) σ)`: the MLE is closed form,
//!   `μ̂ = x̄`, `σ̂² = (1/n) Σ (x − x̄)²` (the `1/n`, not `1/(n − 1)`, estimator).
//! * Fig. 6, Weibull `f(x; λ, k) = (k/λ)(x/λ)^(k−1) exp(−(x/λ)^k)`, `x > 0`: see
//!   [`fit_weibull`] for the profile-likelihood equation in `k` and its solution.
//! * Fig. 8, eq. 10 of the paper, `PDF ∝ exp(α1 x)` above the mean (`x = fn/⟨fn⟩ > 1`) and
//!   `∝ x^β1` below it: each branch is fitted by maximum likelihood *conditional on its range*
//!   ([`fit_eq10`]): on `x > 1` the normalised density `λ e^(−λ(x − 1))` with `α1 = −λ`,
//!   `λ̂ = 1/mean(x − 1)`; on `0 < x < 1` the normalised density `(β1 + 1) x^β1` (`β1 > −1`),
//!   `β̂1 = −1 − n/Σ ln x`. The paper does not say how it fitted (a straight line through the
//!   log histogram, presumably); the conditional MLE uses every contact once, needs no bins,
//!   and its sampling error is known (`se(λ̂) = λ/√n`, `se(β̂1) = (β1 + 1)/√n`).
//! * Goodness of fit: the Kolmogorov–Smirnov distance `D = sup |F_n(x) − F(x)|` of the sample
//!   against the fitted CDF ([`ks_distance`]). With parameters fitted to the same sample, the
//!   classical critical values (`1.36/√n` at 5 %) are conservative (Lilliefors 1967): `D` is
//!   reported as a measure to compare the two fits of one sample, not as a test.
//!
//! Verified on synthetic samples drawn by inversion from the project's seeded stream
//! ([`crate::rng::SplitMix`]): every parameter is recovered within the tolerances of
//! [`super::tol`], stated in standard errors of the estimator; the wrong variants named there
//! fail them.

use statrs::distribution::{ContinuousCDF, Normal, Weibull};

use super::tol;

/// A Gaussian fit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct GaussianFit {
    /// μ̂.
    pub mu: f64,
    /// σ̂ (the `1/n` estimator).
    pub sigma: f64,
    /// Kolmogorov–Smirnov distance of the sample to the fit.
    pub ks_distance: f64,
}

/// A Weibull fit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct WeibullFit {
    /// Shape k̂.
    pub shape: f64,
    /// Scale λ̂.
    pub scale: f64,
    /// Mean of the fitted distribution, `λ Γ(1 + 1/k)`.
    pub mean: f64,
    /// Kolmogorov–Smirnov distance of the sample to the fit.
    pub ks_distance: f64,
    /// Iterations of the safeguarded Newton solve.
    pub iterations: usize,
}

/// The two fits of eq. 10 to `x = fn/⟨fn⟩`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Eq10Fit {
    /// Contacts with `x < 1` (power-law branch).
    pub n_below: usize,
    /// Contacts with `x > 1` (exponential branch).
    pub n_above: usize,
    /// Power-law exponent β1 (`PDF ∝ x^β1` for `x < 1`).
    pub beta1: f64,
    /// Exponential rate α1 (`PDF ∝ e^(α1 x)` for `x > 1`; negative).
    pub alpha1: f64,
    /// KS distance of the branch `x < 1` to its conditional fit.
    pub ks_below: f64,
    /// KS distance of the branch `x > 1` to its conditional fit.
    pub ks_above: f64,
}

impl Eq10Fit {
    /// The fitted PDF of `x` over the whole range: each branch's conditional density times the
    /// share of contacts in it.
    pub fn pdf(&self, x: f64) -> f64 {
        let n = (self.n_below + self.n_above) as f64;
        if x <= 0.0 || n == 0.0 {
            0.0
        } else if x < 1.0 {
            self.n_below as f64 / n * (self.beta1 + 1.0) * x.powf(self.beta1)
        } else {
            let lam = -self.alpha1;
            self.n_above as f64 / n * lam * (-lam * (x - 1.0)).exp()
        }
    }
}

/// Why a sample cannot be fitted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Too few values (`need` at least).
    #[error("{what}: {n} value(s): need at least {need}")]
    TooFew {
        /// The fit.
        what: &'static str,
        /// Values given.
        n: usize,
        /// The minimum.
        need: usize,
    },
    /// A value outside the distribution's support.
    #[error("{what}: value {value} at index {index}: valid range is {range}")]
    OutOfSupport {
        /// The fit.
        what: &'static str,
        /// The value.
        value: f64,
        /// Its index in the sample.
        index: usize,
        /// The support.
        range: &'static str,
    },
    /// Every value equal: no spread to fit.
    #[error("{what}: all {n} values equal {value}: no spread to fit")]
    Degenerate {
        /// The fit.
        what: &'static str,
        /// Values.
        n: usize,
        /// The common value.
        value: f64,
    },
}

fn check_finite(what: &'static str, x: &[f64], positive: bool) -> Result<(), FitError> {
    for (index, &value) in x.iter().enumerate() {
        if !value.is_finite() || (positive && value <= 0.0) {
            return Err(FitError::OutOfSupport { what, value, index, range: if positive { "0 < x < inf" } else { "finite" } });
        }
    }
    Ok(())
}

fn spread(what: &'static str, x: &[f64]) -> Result<(), FitError> {
    if x.iter().all(|&v| v == x[0]) {
        return Err(FitError::Degenerate { what, n: x.len(), value: x[0] });
    }
    Ok(())
}

/// `D = sup_x |F_n(x) − F(x)|` for the empirical CDF `F_n` of `x` and a continuous CDF `cdf`:
/// with the sample sorted, `max_i max(i/n − F(x_(i)), F(x_(i)) − (i − 1)/n)` (the supremum of
/// the step function's distance is reached at a sample point, on one side of its jump).
pub fn ks_distance(x: &[f64], cdf: impl Fn(f64) -> f64) -> f64 {
    let mut s: Vec<f64> = x.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len() as f64;
    s.iter().enumerate().fold(0.0, |d, (i, &v)| {
        let f = cdf(v);
        d.max((i as f64 + 1.0) / n - f).max(f - i as f64 / n)
    })
}

/// Gaussian maximum likelihood (`μ̂ = x̄`, `σ̂² = mean (x − x̄)²`) and its KS distance.
/// Needs two or more finite values, not all equal.
pub fn fit_gaussian(x: &[f64]) -> Result<GaussianFit, FitError> {
    const WHAT: &str = "Gaussian fit";
    if x.len() < 2 {
        return Err(FitError::TooFew { what: WHAT, n: x.len(), need: 2 });
    }
    check_finite(WHAT, x, false)?;
    spread(WHAT, x)?;
    let n = x.len() as f64;
    let mu = x.iter().sum::<f64>() / n;
    let sigma = (x.iter().map(|v| (v - mu) * (v - mu)).sum::<f64>() / n).sqrt();
    let d = Normal::new(mu, sigma).expect("finite mu, positive sigma");
    Ok(GaussianFit { mu, sigma, ks_distance: ks_distance(x, |v| d.cdf(v)) })
}

/// Weibull maximum likelihood. Needs two or more positive finite values, not all equal.
///
/// **Derivation.** With `n` values `x_i > 0`, the log-likelihood is
/// `ℓ(k, λ) = n ln k − n k ln λ + (k − 1) Σ ln x_i − Σ (x_i/λ)^k`.
/// `∂ℓ/∂λ = (k/λ)(Σ (x_i/λ)^k − n) = 0` gives `λ^k = (1/n) Σ x_i^k`; putting it into
/// `∂ℓ/∂k = n/k − n ln λ + Σ ln x_i − Σ (x_i/λ)^k ln(x_i/λ) = 0` leaves one equation in `k`:
///
/// `g(k) = Σ x_i^k ln x_i / Σ x_i^k − 1/k − (1/n) Σ ln x_i = 0`.
///
/// The first term is the mean of `ln x` under the weights `w_i ∝ x_i^k`; its derivative is
/// their variance `Var_w(ln x) ≥ 0`, so `g'(k) = Var_w(ln x) + 1/k² > 0`: `g` increases
/// strictly from `−∞` (k → 0⁺) to `max ln x − mean ln x > 0` (k → ∞, values not all equal),
/// and the root is unique. `g` is unchanged when every `x` is scaled (both means shift by
/// the log of the factor), so it is evaluated on `y = x / max x ≤ 1`, where `y^k` cannot
/// overflow; `λ = max x · ((1/n) Σ y^k)^(1/k)`.
///
/// **Solve.** Newton's step `k − g/g'` safeguarded by a bracket: starting from `[k_lo, k_hi]`
/// grown until `g(k_lo) < 0 < g(k_hi)`, a Newton iterate outside the bracket is replaced by
/// the bisection point, and the bracket shrinks to the sign change each time; stops when the
/// step is below [`tol::WEIBULL_SHAPE_REL`] of `k` (4–5 iterations on the synthetic samples from the moment
/// start `k0 = 1.2/cv`, `cv` the coefficient of variation).
pub fn fit_weibull(x: &[f64]) -> Result<WeibullFit, FitError> {
    const WHAT: &str = "Weibull fit";
    if x.len() < 2 {
        return Err(FitError::TooFew { what: WHAT, n: x.len(), need: 2 });
    }
    check_finite(WHAT, x, true)?;
    spread(WHAT, x)?;
    let n = x.len() as f64;
    let xmax = x.iter().cloned().fold(0.0, f64::max);
    let ly: Vec<f64> = x.iter().map(|v| (v / xmax).ln()).collect();
    let mean_ly = ly.iter().sum::<f64>() / n;
    // g and g' at k
    let g = |k: f64| -> (f64, f64) {
        let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
        for &l in &ly {
            let w = (k * l).exp();
            s0 += w;
            s1 += w * l;
            s2 += w * l * l;
        }
        let m1 = s1 / s0;
        (m1 - 1.0 / k - mean_ly, (s2 / s0 - m1 * m1).max(0.0) + 1.0 / (k * k))
    };
    // moment start: cv ≈ 1.2/k for the Weibull over 1 ≲ k ≲ 10
    let mu = x.iter().sum::<f64>() / n;
    let sd = (x.iter().map(|v| (v - mu) * (v - mu)).sum::<f64>() / n).sqrt();
    let mut k = (1.2 * mu / sd).clamp(0.05, 1e3);
    let (mut lo, mut hi) = (k, k);
    while g(lo).0 >= 0.0 {
        lo *= 0.5;
    }
    while g(hi).0 <= 0.0 {
        hi *= 2.0;
    }
    let mut iterations = 0;
    loop {
        iterations += 1;
        let (gk, dk) = g(k);
        if gk < 0.0 {
            lo = k;
        } else {
            hi = k;
        }
        let mut next = k - gk / dk;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let step = (next - k).abs();
        k = next;
        if step <= tol::WEIBULL_SHAPE_REL * k || iterations >= tol::WEIBULL_MAX_ITERATIONS {
            break;
        }
    }
    let mean_yk = ly.iter().map(|&l| (k * l).exp()).sum::<f64>() / n;
    let scale = xmax * mean_yk.powf(1.0 / k);
    let d = Weibull::new(k, scale).expect("positive shape and scale");
    Ok(WeibullFit { shape: k, scale, mean: scale * statrs::function::gamma::gamma(1.0 + 1.0 / k), ks_distance: ks_distance(x, |v| d.cdf(v)), iterations })
}

/// The eq. 10 fits of `x = fn/⟨fn⟩` (see the module documentation): values `x == 1` belong
/// to neither branch. Needs two or more positive finite values in each branch.
pub fn fit_eq10(x: &[f64]) -> Result<Eq10Fit, FitError> {
    const WHAT: &str = "eq. 10 fit";
    check_finite(WHAT, x, true)?;
    let below: Vec<f64> = x.iter().copied().filter(|&v| v < 1.0).collect();
    let above: Vec<f64> = x.iter().copied().filter(|&v| v > 1.0).collect();
    if below.len() < 2 || above.len() < 2 {
        return Err(FitError::TooFew { what: "eq. 10 fit (each side of the mean)", n: below.len().min(above.len()), need: 2 });
    }
    // power law on (0, 1): (β + 1) x^β, ℓ = n ln(β + 1) + β Σ ln x → β + 1 = −n / Σ ln x
    let a = -(below.len() as f64) / below.iter().map(|v| v.ln()).sum::<f64>();
    let beta1 = a - 1.0;
    // exponential on (1, ∞): λ e^{−λ(x − 1)} → λ = 1 / mean(x − 1)
    let lam = above.len() as f64 / above.iter().map(|v| v - 1.0).sum::<f64>();
    let ks_below = ks_distance(&below, |v| v.powf(a));
    let ks_above = ks_distance(&above, |v| 1.0 - (-lam * (v - 1.0)).exp());
    Ok(Eq10Fit { n_below: below.len(), n_above: above.len(), beta1, alpha1: -lam, ks_below, ks_above })
}

/// The share of `x` within `[lo, hi]`.
pub fn share_within(x: &[f64], lo: f64, hi: f64) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    x.iter().filter(|&&v| v >= lo && v <= hi).count() as f64 / x.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;
    use statrs::distribution::{ContinuousCDF, Normal, Weibull};

    /// `n` uniforms in (0, 1) (never 0 or 1) from the project's seeded stream.
    fn uniforms(seed: u64, n: usize) -> Vec<f64> {
        let mut r = SplitMix::new(seed);
        (0..n).map(|_| (r.next() + 0.5 / (1u64 << 53) as f64).min(1.0 - f64::EPSILON)).collect()
    }

    /// `|estimate − truth| / se`.
    fn z(est: f64, truth: f64, se: f64) -> f64 { (est - truth).abs() / se }

    /// Gaussian recovery: μ within `tol::RECOVERY_Z` standard errors `σ/√n`, σ within as many
    /// of `σ/√(2n)`. Measured z (seed 11, n = 20 000): see `tol::RECOVERY_Z`. Wrong variant
    /// caught: σ̂ from the mean absolute deviation without its √(π/2) (a 20 % low σ, z ≈ 40).
    #[test]
    fn gaussian_recovers_its_parameters() {
        let (mu, sigma, n) = (3.2e5, 0.8e5, tol::RECOVERY_N);
        let d = Normal::new(mu, sigma).unwrap();
        let x: Vec<f64> = uniforms(11, n).into_iter().map(|u| d.inverse_cdf(u)).collect();
        let f = fit_gaussian(&x).unwrap();
        let nf = n as f64;
        let (zm, zs) = (z(f.mu, mu, sigma / nf.sqrt()), z(f.sigma, sigma, sigma / (2.0 * nf).sqrt()));
        eprintln!("Gaussian: z(μ) {zm:.2}, z(σ) {zs:.2}, √n D {:.2}", f.ks_distance * nf.sqrt());
        assert!(zm < tol::RECOVERY_Z && zs < tol::RECOVERY_Z, "z {zm} {zs}");
        assert!(f.ks_distance < tol::KS_TRUE_SQRT_N / nf.sqrt(), "D {}", f.ks_distance);
        // wrong variant: mean absolute deviation as σ
        let mad = x.iter().map(|v| (v - f.mu).abs()).sum::<f64>() / nf;
        eprintln!("  wrong σ = MAD: z {:.1}", z(mad, sigma, sigma / (2.0 * nf).sqrt()));
        assert!(z(mad, sigma, sigma / (2.0 * nf).sqrt()) > tol::RECOVERY_Z);
    }

    /// Weibull recovery for k = 1.5, 3.5 and 8 (the spread of HM stiffness samples and
    /// beyond): k̂ within `tol::RECOVERY_Z` asymptotic standard errors `√(6/π²) k/√n`, λ̂ within
    /// as many of `√(1 + 6(1 − γ)²/π²) λ/(k √n)` (the inverse Fisher information); `g(k̂) = 0`.
    /// Wrong variant caught: λ̂ taken as the sample mean, without `Γ(1 + 1/k)` (z ≥ 15 for
    /// every k here).
    #[test]
    fn weibull_recovers_its_parameters() {
        let n = tol::RECOVERY_N;
        let nf = n as f64;
        let euler = 0.577_215_664_901_532_9_f64;
        for (seed, k, lam) in [(21u64, 1.5, 4.0e5), (22, 3.5, 3.3e5), (23, 8.0, 1.0)] {
            let d = Weibull::new(k, lam).unwrap();
            let x: Vec<f64> = uniforms(seed, n).into_iter().map(|u| d.inverse_cdf(u)).collect();
            let f = fit_weibull(&x).unwrap();
            let se_k = (6.0 / core::f64::consts::PI.powi(2)).sqrt() * k / nf.sqrt();
            let se_l = (1.0 + 6.0 * (1.0 - euler).powi(2) / core::f64::consts::PI.powi(2)).sqrt() * lam / (k * nf.sqrt());
            let (zk, zl) = (z(f.shape, k, se_k), z(f.scale, lam, se_l));
            eprintln!("Weibull k {k}: z(k) {zk:.2}, z(λ) {zl:.2}, √n D {:.2}, {} iterations", f.ks_distance * nf.sqrt(), f.iterations);
            assert!(zk < tol::RECOVERY_Z && zl < tol::RECOVERY_Z, "k {k}: z {zk} {zl}");
            assert!(f.iterations <= 12, "{} iterations", f.iterations);
            assert!(f.ks_distance < tol::KS_TRUE_SQRT_N / nf.sqrt(), "D {}", f.ks_distance);
            // the root: g(k̂) = 0 at the solve's tolerance (g evaluated here on the raw ln x)
            let ly: Vec<f64> = x.iter().map(|v| v.ln()).collect();
            let (m, top) = (ly.iter().sum::<f64>() / nf, ly.iter().cloned().fold(f64::MIN, f64::max));
            let (s0, s1) = ly.iter().fold((0.0, 0.0), |(a, b), &l| {
                let w = (f.shape * (l - top)).exp();
                (a + w, b + w * l)
            });
            let g = s1 / s0 - 1.0 / f.shape - m;
            assert!(g.abs() * f.shape < 1e-9, "g(k) {g}");
            // wrong variant: λ̂ as the sample mean (forgetting Γ(1 + 1/k))
            let mean = x.iter().sum::<f64>() / nf;
            eprintln!("  wrong λ = mean: z {:.1}", z(mean, lam, se_l));
            assert!(z(mean, lam, se_l) > tol::RECOVERY_Z, "k {k}: the sample mean is not λ");
        }
    }

    /// The eq. 10 conditional fits recover β1 (power law below the mean) and α1 (exponential
    /// above it) of a synthetic `fn/⟨fn⟩` sample built from the two branches: within
    /// `tol::RECOVERY_Z` standard errors `(β1 + 1)/√n_below`, `λ/√n_above`. Wrong variants
    /// caught: `β1 = −n/Σ ln x` (the exponent of the unnormalised density taken as β + 1: off
    /// by one) and `λ = 1/mean(x)` (the offset of the branch start forgotten).
    #[test]
    fn eq10_recovers_alpha_and_beta() {
        let (beta1, lam) = (0.6, 1.4);
        let n = tol::RECOVERY_N;
        let u = uniforms(31, 2 * n);
        // half below (x = u^(1/(β+1))), half above (x = 1 − ln(1 − u)/λ)
        let x: Vec<f64> = u[..n].iter().map(|&v| v.powf(1.0 / (beta1 + 1.0))).chain(u[n..].iter().map(|&v| 1.0 - (1.0 - v).ln() / lam)).collect();
        let f = fit_eq10(&x).unwrap();
        let nf = n as f64;
        let (zb, za) = (z(f.beta1, beta1, (beta1 + 1.0) / nf.sqrt()), z(-f.alpha1, lam, lam / nf.sqrt()));
        eprintln!("eq. 10: z(β1) {zb:.2}, z(α1) {za:.2}, √n D {:.2} {:.2}", f.ks_below * nf.sqrt(), f.ks_above * nf.sqrt());
        assert!(zb < tol::RECOVERY_Z && za < tol::RECOVERY_Z, "z {zb} {za}");
        assert!(f.ks_below < tol::KS_TRUE_SQRT_N / nf.sqrt() && f.ks_above < tol::KS_TRUE_SQRT_N / nf.sqrt());
        // wrong variants
        let below: Vec<f64> = x.iter().copied().filter(|&v| v < 1.0).collect();
        let above: Vec<f64> = x.iter().copied().filter(|&v| v > 1.0).collect();
        let wrong_beta = -(below.len() as f64) / below.iter().map(|v| v.ln()).sum::<f64>();
        let wrong_lam = above.len() as f64 / above.iter().sum::<f64>();
        eprintln!("  wrong β1 z {:.1}, wrong λ z {:.1}", z(wrong_beta, beta1, (beta1 + 1.0) / nf.sqrt()), z(wrong_lam, lam, lam / nf.sqrt()));
        assert!(z(wrong_beta, beta1, (beta1 + 1.0) / nf.sqrt()) > tol::RECOVERY_Z);
        assert!(z(wrong_lam, lam, lam / nf.sqrt()) > tol::RECOVERY_Z);
        // the PDF integrates to 1 (midpoint rule on (0, 30))
        let m = 300_000;
        let h = 30.0 / m as f64;
        let integral: f64 = (0..m).map(|i| f.pdf((i as f64 + 0.5) * h) * h).sum();
        assert!((integral - 1.0).abs() < 1e-3, "∫ pdf {integral}");
    }

    /// The KS distance against a brute-force supremum over a fine grid (the step function's
    /// both sides at every sample), and its power: a Gaussian fitted to a strongly skewed
    /// Weibull sample (k = 1.2) is far worse than the Weibull fit (the discrimination Fig. 6
    /// relies on). Wrong variant caught: only `i/n − F` (one side of each jump) misses the
    /// supremum on a sample whose empirical CDF lies above the model.
    #[test]
    fn ks_distance_is_the_supremum_and_discriminates() {
        let x = [0.1, 0.15, 0.2, 0.8];
        let cdf = |v: f64| v.clamp(0.0, 1.0);
        let brute = (0..=100_000).map(|i| i as f64 / 100_000.0).map(|t| {
            let fn_ = x.iter().filter(|&&v| v <= t).count() as f64 / 4.0;
            let fl = x.iter().filter(|&&v| v < t).count() as f64 / 4.0;
            (fn_ - cdf(t)).abs().max((fl - cdf(t)).abs())
        }).fold(0.0, f64::max);
        let d = ks_distance(&x, cdf);
        assert!((d - brute).abs() < 1e-4, "{d} vs {brute}");
        // wrong variant: one side of each jump only; on a sample above the model CDF it
        // reports 0.01 where the distance is 0.65 (at x = 0.9, F − (i − 1)/n)
        let x2 = [0.5, 0.9, 0.95, 0.99];
        let one_sided = x2.iter().enumerate().map(|(i, &v)| (i as f64 + 1.0) / 4.0 - cdf(v)).fold(0.0, f64::max);
        assert!((ks_distance(&x2, cdf) - 0.65).abs() < 1e-15 && (one_sided - 0.01).abs() < 1e-12);
        let w = Weibull::new(1.2, 2.0).unwrap();
        let s: Vec<f64> = uniforms(41, 5000).into_iter().map(|u| w.inverse_cdf(u)).collect();
        let (g, wf) = (fit_gaussian(&s).unwrap(), fit_weibull(&s).unwrap());
        assert!(g.ks_distance > 4.0 * wf.ks_distance, "Gaussian D {} vs Weibull D {}", g.ks_distance, wf.ks_distance);
    }

    /// Bad samples are errors naming the fit, the value and its index or the count.
    #[test]
    fn bad_samples_are_errors() {
        assert!(matches!(fit_gaussian(&[1.0]), Err(FitError::TooFew { need: 2, .. })));
        assert!(matches!(fit_weibull(&[1.0, -2.0]), Err(FitError::OutOfSupport { index: 1, .. })));
        assert!(matches!(fit_weibull(&[3e5, 3e5, 3e5]), Err(FitError::Degenerate { n: 3, .. })));
        assert!(matches!(fit_gaussian(&[1.0, f64::NAN]), Err(FitError::OutOfSupport { index: 1, .. })));
        assert!(matches!(fit_eq10(&[0.5, 2.0, 3.0]), Err(FitError::TooFew { .. })));
        let e = fit_weibull(&[1.0, 0.0]).unwrap_err().to_string();
        assert!(e.contains("Weibull") && e.contains("index 1") && e.contains("0 < x < inf"), "{e}");
    }
}
