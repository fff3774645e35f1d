//! Case 5, the description: a sphere on a flat Hertz–Mindlin floor with EPSD2 rolling
//! resistance (`law::rolling`; LIGGGHTS `rolling_friction epsd2`), and its closed forms.
//!
//! Soft glass-like beads (E = 2.5 GPa, ν = 0.25, ρ = 2500 kg/m³, R = 5 mm) on a floor of the
//! same material, g = 9.81 m/s², friction μ = 0.5, rolling coefficient μr = 0.1, no damping.
//! With the static overlap `δ0` (Hertz under `Fn = m g cos θ`, `R* = R`) and the code's lever
//! arm of the wall's tangential force `Rc = R − k δ0` ([`wall_arm_k`]):
//!
//! * **floor**: rolling without slip at `v0`, the rolling torque at its cap `μr R Fn`: the speed
//!   falls at `a = μr R Fn/(Rc (m + I/Rc²))`;
//! * **incline**: released at rest on a slope `tan θ` (gravity tilted): it holds for
//!   `tan θ ≤ μr R/Rc` (creeping by less than the elastic angles) and above rolls at
//!   `a = g (sin θ − μr cos θ R/Rc)/(1 + I/(m Rc²))`;
//! * **elastic**: a small spin on a frictionless floor rocks on the rolling spring alone,
//!   `kr = kt R²` with Mindlin's `kt = 8 G* √(R δ0)`: the period of a leapfrog / velocity-Verlet
//!   oscillator of `2π √(I/kr)` at the step `h`, `π h / asin(π h/T)`.

use crate::error::{Error, Result};
use std::f64::consts::PI;

/// Young's modulus, Pa.
pub const YOUNG: f64 = 2.5e9;
/// Poisson ratio.
pub const POISSON: f64 = 0.25;
/// Density, kg/m³.
pub const DENSITY: f64 = 2500.0;
/// Radius, m.
pub const RADIUS: f64 = 5e-3;
/// Gravity, m/s².
pub const GRAVITY: f64 = 9.81;
/// Sliding friction of the floor contact.
pub const FRICTION: f64 = 0.5;
/// Coefficient of rolling resistance μr.
pub const MU_R: f64 = 0.1;
/// Rolling speed of the floor run, m/s.
pub const V0: f64 = 0.05;
/// Time step of both codes, s (a fifth of curvdem's critical step, ~110 steps per period of
/// the rolling spring).
pub const DT: f64 = 5e-6;

/// Fitted accelerations against the closed form: the undamped tangential and rolling springs
/// oscillate about the mean motion (periods of ~100 steps) and the fit over 6e3–2e4 steps
/// averages them out; measured 9.4e-6 / 9.5e-6 (floor, curvdem / LIGGGHTS) and 6.4e-6 /
/// 6.2e-6 (incline). The lever arm's `k δ0/R` (2.2e-5 between the two codes' conventions) is
/// in the closed form.
pub const ACCELERATION_REL: f64 = 5e-5;
/// Period of the elastic rolling oscillation against leapfrog's (and velocity Verlet's) period
/// of `2π √(I/kr)`: the normal oscillation modulates `kt`, the zero crossings are interpolated;
/// measured 8.5e-9 (curvdem) and 1.1e-5 (LIGGGHTS, shorter: not explained by the documented
/// law, see `reference/crosscheck/DEFINITIONS.md`).
pub const PERIOD_REL: f64 = 5e-5;

/// One run of the case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollingRun {
    /// Name in the report.
    pub name: &'static str,
    /// What is measured.
    pub kind: Kind,
    /// Slope `tan θ` of the floor (0: level).
    pub slope: f64,
    /// Friction of the floor contact.
    pub friction: f64,
    /// Initial speed along +y, m/s.
    pub v0: f64,
    /// Initial spin about x, rad/s.
    pub omega0: f64,
    /// Steps to run.
    pub steps: usize,
    /// Steps between two samples.
    pub every: usize,
}

/// What a run measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The deceleration of a rolling sphere, fitted over the middle half of the rolling phase.
    Floor,
    /// On an incline: the acceleration (rolling) or the creep (holding).
    Incline,
    /// The period of the elastic rolling oscillation.
    Elastic,
}

/// Mass, kg.
pub fn mass() -> f64 { 4.0 / 3.0 * PI * RADIUS.powi(3) * DENSITY }
/// Moment of inertia, kg m².
pub fn inertia() -> f64 { 0.4 * mass() * RADIUS * RADIUS }
/// `E* = E/(2(1 − ν²))` of two bodies of the material.
pub fn e_star() -> f64 { YOUNG / (2.0 * (1.0 - POISSON * POISSON)) }
/// Mindlin's `G* = G/(2(2 − ν))` of two bodies of the material.
pub fn g_star() -> f64 { YOUNG / (2.0 * (1.0 + POISSON)) / (2.0 * (2.0 - POISSON)) }

/// The lever arm of the wall's tangential force, `R − k δ`: curvdem applies it at the contact
/// point on the plane (`k = 1`), LIGGGHTS on the overlap's mid-plane (`k = 1/2`; measured by the
/// oblique impacts of case 2).
pub fn wall_arm_k(code: &str) -> f64 {
    if code == "liggghts" { 0.5 } else { 1.0 }
}

impl RollingRun {
    /// Angle of the slope, rad.
    pub fn theta(&self) -> f64 { self.slope.atan() }
    /// Normal force at rest, `m g cos θ`, N.
    pub fn normal_force(&self) -> f64 { mass() * GRAVITY * self.theta().cos() }
    /// Static Hertz overlap under [`RollingRun::normal_force`], m.
    pub fn overlap(&self) -> f64 { (self.normal_force() / (4.0 / 3.0 * e_star() * RADIUS.sqrt())).powf(2.0 / 3.0) }
    /// Gravity vector (the slope descends along +y), m/s².
    pub fn gravity(&self) -> [f64; 3] { [0.0, GRAVITY * self.theta().sin(), -GRAVITY * self.theta().cos()] }
    /// The rolling stiffness at rest, `8 G* √(R δ0) R²`, N m/rad.
    pub fn rolling_stiffness(&self) -> f64 { 8.0 * g_star() * (RADIUS * self.overlap()).sqrt() * RADIUS * RADIUS }
    /// Whether the incline holds the sphere (`tan θ ≤ μr R/Rc`) for `code`'s lever arm.
    pub fn holds(&self, code: &str) -> bool { self.slope <= MU_R * RADIUS / self.arm(code) }
    /// The lever arm `Rc = R − k δ0`, m.
    pub fn arm(&self, code: &str) -> f64 { RADIUS - wall_arm_k(code) * self.overlap() }

    /// The closed form of what the run measures for `code`: the deceleration (floor), the
    /// acceleration down the slope (rolling incline), m/s²; the period (elastic), s; for a
    /// holding incline the elastic bound on the creep, m.
    pub fn theory(&self, code: &str) -> f64 {
        let (m, i, rc) = (mass(), inertia(), self.arm(code));
        match self.kind {
            Kind::Floor => MU_R * RADIUS * self.normal_force() / (rc * (m + i / (rc * rc))),
            Kind::Incline if self.holds(code) => {
                let fn_ = self.normal_force();
                let kt = 8.0 * g_star() * (RADIUS * self.overlap()).sqrt();
                2.0 * MU_R * RADIUS * fn_ / self.rolling_stiffness() * rc + 2.0 * FRICTION * fn_ / kt
            }
            Kind::Incline => GRAVITY * (self.theta().sin() - MU_R * self.theta().cos() * RADIUS / rc) / (1.0 + i / (m * rc * rc)),
            Kind::Elastic => {
                let t = 2.0 * PI * (i / self.rolling_stiffness()).sqrt();
                PI * DT / (PI * DT / t).asin()
            }
        }
    }
}

/// The runs (the same in the quick suite: ~5 s in all, most of it LIGGGHTS' start-up; the
/// fits need thousands of steps to average the springs' oscillation out).
pub fn runs() -> Vec<RollingRun> {
    let level = RollingRun { name: "", kind: Kind::Floor, slope: 0.0, friction: FRICTION, v0: 0.0, omega0: 0.0, steps: 0, every: 1 };
    let rc = RADIUS - level.overlap();
    let a = level.theory("curvdem");
    let floor_steps = (0.9 * V0 / a / DT) as usize;
    let incline_steps = 40_000;
    let elastic = RollingRun { name: "elastic", kind: Kind::Elastic, friction: 0.0, steps: 0, ..level };
    let period = elastic.theory("curvdem");
    // a tenth of the cap: ω0 √(I kr) = 0.1 μr R Fn
    let omega0 = 0.1 * MU_R * RADIUS * elastic.normal_force() / (inertia() * elastic.rolling_stiffness()).sqrt();
    vec![
        RollingRun { name: "floor", v0: V0, omega0: -V0 / rc, steps: floor_steps, every: 10, ..level },
        RollingRun { name: "incline_hold", kind: Kind::Incline, slope: 0.8 * MU_R, steps: incline_steps, every: 10, ..level },
        RollingRun { name: "incline_roll", kind: Kind::Incline, slope: 1.25 * MU_R, steps: incline_steps, every: 10, ..level },
        RollingRun { omega0, steps: (10.5 * period / DT) as usize, ..elastic },
    ]
}

/// One sample of a run: time, position and speed along y, spin about x.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time since the start, s.
    pub t: f64,
    /// Position along y, m.
    pub y: f64,
    /// Speed along y, m/s.
    pub vy: f64,
    /// Spin about x, rad/s.
    pub wx: f64,
}

/// Least-squares slope of `v` against `t` over `samples`.
pub fn slope(samples: &[(f64, f64)]) -> f64 {
    let n = samples.len() as f64;
    let (mt, mv) = samples.iter().fold((0.0, 0.0), |(a, b), &(t, v)| (a + t / n, b + v / n));
    let (num, den) = samples.iter().fold((0.0, 0.0), |(a, b), &(t, v)| (a + (t - mt) * (v - mv), b + (t - mt) * (t - mt)));
    num / den
}

/// What a run measured, comparable with [`RollingRun::theory`]: the deceleration of the speed
/// over the middle half of the run (floor), the acceleration over its second half (rolling
/// incline), the largest creep `|y|` (holding incline), the mean period between the downward
/// zero crossings of the spin (elastic).
pub fn measure(run: &RollingRun, code: &str, s: &[Sample]) -> Result<f64> {
    let n = s.len();
    if n < 8 {
        return Err(Error::measure(format!("{} samples", n)));
    }
    let fit = |a: usize, b: usize| slope(&s[a..b].iter().map(|p| (p.t, p.vy)).collect::<Vec<_>>());
    match run.kind {
        Kind::Floor => Ok(-fit(n / 4, 3 * n / 4)),
        Kind::Incline if run.holds(code) => Ok(s.iter().map(|p| p.y.abs()).fold(0.0, f64::max)),
        Kind::Incline => Ok(fit(n / 2, n)),
        Kind::Elastic => {
            let mut cross = Vec::new();
            for w in s.windows(2) {
                if w[0].wx > 0.0 && w[1].wx <= 0.0 {
                    cross.push(w[0].t + (w[1].t - w[0].t) * w[0].wx / (w[0].wx - w[1].wx));
                }
            }
            if cross.len() < 3 {
                return Err(Error::measure(format!("{} zero crossings of the spin", cross.len())));
            }
            Ok((cross[cross.len() - 1] - cross[0]) / (cross.len() - 1) as f64)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inclines_straddle_the_holding_angle_and_the_floor_decelerates_at_five_sevenths() {
        let r = runs();
        assert!(r[1].holds("curvdem") && r[1].holds("liggghts"));
        assert!(!r[2].holds("curvdem") && !r[2].holds("liggghts"));
        // δ0 → 0: a = 5/7 μr g
        let a = r[0].theory("curvdem") / (5.0 / 7.0 * MU_R * GRAVITY);
        assert!((a - 1.0).abs() < 1e-4, "{a}");
    }

    #[test]
    fn slope_of_a_line_is_exact_to_rounding() {
        let pts: Vec<(f64, f64)> = (0..100).map(|k| (k as f64 * 0.5, 3.0 - 0.25 * k as f64 * 0.5)).collect();
        assert!((slope(&pts) + 0.25).abs() < crate::tol::CLOSED_FORM_REL);
    }
}
