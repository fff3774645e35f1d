//! Case descriptions shared by all codes: one description generates the YADE script, the
//! LIGGGHTS deck and the reference (closed-form kernels and the documented history rules).
//!
//! Geometry convention of the two-sphere cases: sphere 1 (radius `r1`) starts at the origin and
//! can translate along +x (the contact normal); sphere 2 (radius `r2`) sits at
//! `x = r1 + r2 − delta0` and can spin about +z, which slides its surface past sphere 1 along −y
//! at the contact while the contact normal stays exactly along x. The reported tangential force
//! is the y component of the force on sphere 2.

use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};

/// The contact model under test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactModel {
    /// No-slip Hertz–Mindlin between two spheres of one material.
    Hm(ElasticMaterial),
    /// Linear spring with constant kn, ks.
    Ls(LinearSpring),
}

impl ContactModel {
    /// Short tag used in file names and tables.
    pub fn tag(&self) -> &'static str {
        match self {
            ContactModel::Hm(_) => "HM",
            ContactModel::Ls(_) => "LS",
        }
    }
}

/// One stage of a kinematic path: `steps` steps with sphere 1 moving at `v1` (m/s, +x increases
/// the overlap) and sphere 2 spinning at `omega2` (rad/s about +z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// Number of time steps.
    pub steps: usize,
    /// Normal velocity of sphere 1, m/s.
    pub v1: f64,
    /// Spin of sphere 2 about z, rad/s.
    pub omega2: f64,
}

/// Two spheres driven along a kinematic path (tangential ramp, hold, load–unload–reload).
#[derive(Clone, Debug, PartialEq)]
pub struct PathCase {
    /// Case name (file stem).
    pub name: String,
    /// Contact model.
    pub model: ContactModel,
    /// Radius of sphere 1, m.
    pub r1: f64,
    /// Radius of sphere 2, m.
    pub r2: f64,
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Time step, s.
    pub dt: f64,
    /// Initial overlap, m.
    pub delta0: f64,
    /// The path.
    pub stages: Vec<Stage>,
}

/// Independent pairs at fixed overlaps, stepped once with a small spin of sphere 2 so that the
/// tangential force measures the tangential stiffness.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepCase {
    /// Case name (file stem).
    pub name: String,
    /// Contact model.
    pub model: ContactModel,
    /// Radius of sphere 1, m.
    pub r1: f64,
    /// Radius of sphere 2, m.
    pub r2: f64,
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Time step, s.
    pub dt: f64,
    /// Overlaps, m (one pair each).
    pub deltas: Vec<f64>,
    /// Tangential displacement of the single step as a fraction of the overlap (keeps the
    /// contact far from sliding).
    pub spin_fraction: f64,
}

impl SweepCase {
    /// The spin of sphere 2 in pair `i`: a tangential displacement `spin_fraction · δ` in one step
    /// at the lever arm `r2`.
    pub fn omega(&self, i: usize) -> f64 {
        self.spin_fraction * self.deltas[i] / (self.dt * self.r2)
    }
    /// Pair spacing along y, m (well beyond contact and neighbour skin).
    pub fn spacing(&self) -> f64 {
        4.0 * (self.r1 + self.r2)
    }
}

/// Log-spaced overlaps from `lo` to `hi` (inclusive), `n >= 2` points.
pub fn log_space(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..n).map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp()).collect()
}

/// Young's modulus and Poisson ratio that YADE and LIGGGHTS take for a material given as
/// (G, ν): `E = 2 G (1 + ν)`.
pub fn young(mat: &ElasticMaterial) -> f64 {
    2.0 * mat.shear_modulus * (1.0 + mat.poisson)
}

/// Radii of the cases (unequal, so that R* = r1 r2/(r1 + r2) is exercised): 0.4 and 0.6 mm,
/// inside the paper's 0.60–0.85 mm diameter grading scaled to a unit ratio of 1.5.
pub const R1: f64 = 0.4e-3;
/// See [`R1`].
pub const R2: f64 = 0.6e-3;
/// Friction coefficient of the two-sphere cases (the paper's interparticle μ = 0.5).
pub const MU: f64 = 0.5;

/// The normal sweep δ = 1e-8 … 1e-5 m for a model.
pub fn normal_sweep(model: ContactModel, n: usize) -> SweepCase {
    SweepCase {
        name: format!("sweep_{}", model.tag()),
        model,
        r1: R1,
        r2: R2,
        mu: MU,
        dt: 1e-7,
        deltas: log_space(1e-8, 1e-5, n),
        spin_fraction: 1e-3,
    }
}

/// The tangential path at δ0 = 1e-6 m: ramp up to sliding, hold the tangential state while δ
/// goes up to 2 δ0 and down to δ0/2 and back, then unload (reverse spin) and reload.
pub fn tangential_path(model: ContactModel, steps_per_stage: usize) -> PathCase {
    let dt = 1e-7;
    let delta0 = 1e-6;
    let n = steps_per_stage;
    // Ramp: the slip displacement of a Mindlin contact is of order μ Fn/ks ≈ 0.4 δ0; spread
    // 0.8 δ0 over one stage so that sliding starts about half way.
    let omega = 0.8 * delta0 / (n as f64 * dt * R2);
    let vn = delta0 / (n as f64 * dt);
    let stages = vec![
        Stage { steps: n, v1: 0.0, omega2: omega },          // ramp to sliding
        Stage { steps: n / 4, v1: 0.0, omega2: -omega },     // partial unload to about μFn/2
        Stage { steps: n, v1: vn, omega2: 0.0 },             // hold, δ up to 2 δ0
        Stage { steps: 3 * n / 2, v1: -vn, omega2: 0.0 },    // hold, δ down to δ0/2
        Stage { steps: n / 2, v1: vn, omega2: 0.0 },         // hold, δ back to δ0
        Stage { steps: 2 * n, v1: 0.0, omega2: -omega },     // unload through zero to reverse sliding
        Stage { steps: 2 * n, v1: 0.0, omega2: omega },      // reload
    ];
    PathCase { name: format!("path_{}", model.tag()), model, r1: R1, r2: R2, mu: MU, dt, delta0, stages }
}
