//! Grain size distributions (GSD): a mass-passing curve and sampling of particle sizes from it.
//!
//! The curve is piecewise linear in the diameter `d` (the volume-equivalent diameter for
//! non-spherical particles, as in the paper), `P(d)` = mass fraction finer than `d`.
//! Particles are drawn one by one from the *number* distribution implied by the mass curve:
//! with mass density `p(d) = dP/dd`, the number density is `n(d) ∝ p(d)/d³`. On a linear
//! segment `p` is a constant `c`, so the number CDF inside it is `c/2 (1/a² − 1/d²)` and is
//! inverted in closed form — no tabulation error.
//!
//! [`Gsd::ottawa_20_30`] is the curve used for the paper's Fig. 2 analogue: Ottawa 20–30 sand
//! (ASTM C778) passes the #20 sieve (0.850 mm) and is retained on the #30 sieve (0.600 mm); we take
//! the mass passing linear in `d` between these two sieves (`D10 = 0.625 mm`, `D50 = 0.725 mm`,
//! `D60 = 0.75 mm`, uniformity coefficient `Cu = 1.20`).

use crate::error::{Error, Result};
use crate::rng::Rng;

/// A grain size distribution: mass-passing curve through `(d, P)` knots, `d` in metres,
/// `P` from 0 at the first knot to 1 at the last, non-decreasing.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Gsd {
    /// `(diameter m, mass fraction passing)` knots, strictly increasing in `d`.
    pub knots: Vec<(f64, f64)>,
}

impl Gsd {
    /// The paper's sand: Ottawa 20–30, mass passing linear between 0.60 mm and 0.85 mm.
    pub fn ottawa_20_30() -> Self { Gsd { knots: vec![(0.60e-3, 0.0), (0.85e-3, 1.0)] } }

    /// A validated curve. Errors name `knots` and say what is wrong.
    pub fn new(knots: Vec<(f64, f64)>) -> Result<Self> {
        let g = Gsd { knots };
        g.validate()?;
        Ok(g)
    }

    /// Checks: at least two knots; `0 < d` finite and strictly increasing; `P` non-decreasing
    /// from exactly 0 to exactly 1.
    pub fn validate(&self) -> Result<()> {
        let k = &self.knots;
        if k.len() < 2 {
            return Err(Error::input("gsd.knots", format!("need at least 2 (d, passing) knots, got {}", k.len())));
        }
        for (i, &(d, p)) in k.iter().enumerate() {
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::range(format!("gsd.knots[{i}].d"), d, "0 < d < inf (metres)"));
            }
            if !(0.0..=1.0).contains(&p) {
                return Err(Error::range(format!("gsd.knots[{i}].passing"), p, "0 <= passing <= 1"));
            }
            if i > 0 && !(d > k[i - 1].0) {
                return Err(Error::value(format!("gsd.knots[{i}].d"), d, "diameters must increase strictly"));
            }
            if i > 0 && p < k[i - 1].1 {
                return Err(Error::value(format!("gsd.knots[{i}].passing"), p, "passing must not decrease"));
            }
        }
        if k[0].1 != 0.0 || k[k.len() - 1].1 != 1.0 {
            return Err(Error::input("gsd.knots", "passing must run from 0 at the first knot to 1 at the last"));
        }
        Ok(())
    }

    /// Smallest and largest diameter, m.
    pub fn range(&self) -> (f64, f64) { (self.knots[0].0, self.knots[self.knots.len() - 1].0) }

    /// Mass fraction finer than `d` (linear interpolation; 0 below, 1 above the curve).
    pub fn passing(&self, d: f64) -> f64 {
        let k = &self.knots;
        if d <= k[0].0 { return 0.0; }
        for w in k.windows(2) {
            let ((a, pa), (b, pb)) = (w[0], w[1]);
            if d <= b { return pa + (pb - pa) * (d - a) / (b - a); }
        }
        1.0
    }

    /// The diameter with mass fraction `p` finer (`D10` is `diameter_at(0.1)`).
    pub fn diameter_at(&self, p: f64) -> f64 {
        let k = &self.knots;
        for w in k.windows(2) {
            let ((a, pa), (b, pb)) = (w[0], w[1]);
            if p <= pb && pb > pa { return a + (b - a) * (p - pa) / (pb - pa); }
        }
        k[k.len() - 1].0
    }

    /// Per segment: its relative number weight `∫ c/d³ dd = c/2 (1/a² − 1/b²)`, `c = ΔP/Δd`.
    fn segment_number_weights(&self) -> Vec<f64> {
        self.knots
            .windows(2)
            .map(|w| {
                let ((a, pa), (b, pb)) = (w[0], w[1]);
                let c = (pb - pa) / (b - a);
                0.5 * c * (1.0 / (a * a) - 1.0 / (b * b))
            })
            .collect()
    }

    /// Number-weighted mean diameter, m (closed form per segment: `∫ d c/d³ = c (1/a − 1/b)`).
    pub fn number_mean_diameter(&self) -> f64 {
        let w = self.segment_number_weights();
        let total: f64 = w.iter().sum();
        let m: f64 = self
            .knots
            .windows(2)
            .map(|s| {
                let ((a, pa), (b, pb)) = (s[0], s[1]);
                (pb - pa) / (b - a) * (1.0 / a - 1.0 / b)
            })
            .sum();
        m / total
    }

    /// Draws one diameter from the number distribution (inverse CDF, closed form).
    pub fn sample(&self, rng: &mut Rng) -> f64 {
        let w = self.segment_number_weights();
        let total: f64 = w.iter().sum();
        let mut u = rng.uniform() * total;
        for (i, &wi) in w.iter().enumerate() {
            if u < wi || i == w.len() - 1 {
                if wi <= 0.0 { continue; }
                let (a, b) = (self.knots[i].0, self.knots[i + 1].0);
                // Inside the segment: F(d) = (1/a² − 1/d²)/(1/a² − 1/b²) = u/wi.
                let f = (u / wi).clamp(0.0, 1.0);
                let inv2 = 1.0 / (a * a) - f * (1.0 / (a * a) - 1.0 / (b * b));
                return (1.0 / inv2.sqrt()).clamp(a, b);
            }
            u -= wi;
        }
        self.range().1
    }

    /// Draws `n` diameters.
    pub fn sample_n(&self, n: usize, rng: &mut Rng) -> Vec<f64> { (0..n).map(|_| self.sample(rng)).collect() }
}

/// The mass-passing curve of a set of diameters (equal density): sorted `(d, P)` points, for
/// plotting the generated specimen against the target curve.
pub fn empirical_passing(diameters: &[f64]) -> Vec<(f64, f64)> {
    let mut d: Vec<f64> = diameters.to_vec();
    d.sort_by(|a, b| a.total_cmp(b));
    let total: f64 = d.iter().map(|x| x * x * x).sum();
    let mut acc = 0.0;
    d.iter()
        .map(|&x| {
            acc += x * x * x;
            (x, acc / total)
        })
        .collect()
}
