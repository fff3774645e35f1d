//! Scenes from data: `curvdem run SCENE.toml`.
//!
//! ```toml
//! [box]                      # the six walls
//! lo = [0.0, 0.0, 0.0]
//! hi = [4e-3, 4e-3, 4e-3]
//!
//! [particles]
//! csv = "packing.csv"        # relative to the scene file: x,y,z,radius for spheres, plus
//!                            # rx,ry,rz,eps1,eps2,qw,qx,qy,qz for superellipsoids
//! # or: grid = { n = [6, 6, 6], r0 = 3e-4, seed = 1 }   (jittered grid, radii 0.8–1 r0)
//! density = 2650e6           # kg/m³ (the paper's scaled density)
//!
//! [model]
//! kind = "hm"                # "hm" (shear_modulus, poisson) or "ls" (kn, ks)
//! shear_modulus = 29e9
//! poisson = 0.31
//! friction = 0.5
//! history = "force"          # or "displacement"
//! method = "accurate"        # HM elliptical kernel: or "paper" (the paper's approximations)
//! # rolling = 0.1            # EPSD2 rolling resistance μr >= 0 (default: none)
//! # curvature_floor = 0.01   # HM curvature regularisation: floor factor in (0, 1] ...
//! # curvature_ceiling = 100  # ... and ceiling factor in [1, inf) (defaults as shown)
//!
//! [solver]                   # the common-normal contact solver (non-spherical pairs)
//! # tolerance = 1e-9         # stopping angle, rad, in [1e-14, 1e-2]
//! # max_iterations = 40      # Newton iterations before the fallback, in [1, 10000]
//! # warm_start = true        # false: every solve from a cold start
//! # reuse_angle = 0          # > 0: reuse a solved contact while its normal is within
//! #                          # this angle, rad, in [0, 1e-4] (defaults as shown)
//!
//! [damping]
//! local = 0.3
//! normal = 0.0
//!
//! [walls]
//! kn = 1e6                   # law = "linear" (default): linear, frictionless
//! # or: law = "hm", shear_modulus = 29e9, poisson = 0.31, friction = 0.0 (Hertz–Mindlin
//! # walls, an elastic half-space; needs model.kind = "hm")
//! control = ["stress:1e5", "stress:1e5", "stress:1e5", "stress:1e5", "velocity:0.01", "fixed"]
//! servo_alpha = 0.5
//! servo_max_velocity = 0.01
//! servo_integral = 0.0       # integral gain per step (0: proportional servo)
//! # damping = 0.0            # viscous damping of wall contacts (default: damping.normal)
//!
//! [run]
//! steps = 10000
//! dt_fraction = 0.5          # or dt = 1e-5 (refused above the critical step unless force_dt)
//! output = "final.csv"       # final particle state, written atomically
//! checkpoint = "run.ckpt.json"
//! checkpoint_every = 1000
//! ```
//!
//! Every field is checked; an error names it (`section.field`) and its valid range. A field
//! that would have no effect with the other choices (`model.kn` with `kind = "hm"`,
//! `walls.servo_alpha` without a stress-controlled wall, `run.force_dt` without `run.dt`,
//! `run.checkpoint_every` without `run.checkpoint`, a CSV column the reader does not use) is
//! refused, naming it. Particle sizes must lie in [`PARTICLE_SIZE_MIN`, `PARTICLE_SIZE_MAX`]
//! with a largest/smallest ratio of at most [`PARTICLE_SIZE_RATIO_MAX`].

use std::path::{Path, PathBuf};

use serde::Deserialize;

use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, WallControl, World};
use curvdem_kernels::law::{ContactLaw, RollingResistance, TangentialHistory, WallLaw};
use curvdem_kernels::geom::SolverSettings;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::{Capsule, CurvatureRegularisation, Shape, Superellipsoid};
use curvdem_kernels::{Method, Quat, Vec3};

use crate::error::{Error, Result};
use crate::rng::SplitMix;

/// A scene for `curvdem run`: one DEM world (walls, particles, model, damping) and how long
/// to step it. The laboratory's scene, which describes a whole triaxial experiment (specimen
/// generation, preparation, shear), is `lab::triaxial::TriaxialScene`; the two share no
/// section.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunScene {
    /// Box walls.
    #[serde(rename = "box")]
    pub box_: BoxSpec,
    /// Particles.
    pub particles: ParticlesSpec,
    /// Contact model.
    pub model: ModelSpec,
    /// Damping.
    #[serde(default)]
    pub damping: DampingSpec,
    /// Walls.
    #[serde(default)]
    pub walls: WallsSpec,
    /// The contact solver (absent: the validated default).
    #[serde(default)]
    pub solver: SolverSpec,
    /// Run control.
    pub run: RunSpec,
}

/// `[solver]`: the common-normal contact solver of the non-spherical pairs
/// (`geom::SolverSettings`); every key absent takes the default.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    /// Stopping angle, rad, in [1e-14, 1e-2] (default 1e-9).
    pub tolerance: Option<f64>,
    /// Newton iterations before the fallback, in [1, 10000] (default 40).
    pub max_iterations: Option<u32>,
    /// Start each solve from the pair's last normal (default true).
    pub warm_start: Option<bool>,
    /// Kinematic contact reuse angle, rad, in [0, 1e-4] (default 0: none).
    pub reuse_angle: Option<f64>,
}

/// `[box]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Lower corner, m.
    pub lo: [f64; 3],
    /// Upper corner, m.
    pub hi: [f64; 3],
}

/// `[particles]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticlesSpec {
    /// CSV file of particles (relative to the scene file).
    pub csv: Option<PathBuf>,
    /// Or a generated jittered grid.
    pub grid: Option<GridSpec>,
    /// Density, kg/m³.
    pub density: f64,
}

/// A jittered grid of spheres, radii uniform in [0.8, 1] r0, pitch 2.2 r0, seeded.
#[derive(Debug, Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// Cells per axis.
    pub n: [usize; 3],
    /// Largest radius, m.
    pub r0: f64,
    /// RNG seed.
    pub seed: u64,
}

/// `[model]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// "hm" or "ls".
    pub kind: String,
    /// LS normal stiffness, N/m.
    pub kn: Option<f64>,
    /// LS tangential stiffness, N/m.
    pub ks: Option<f64>,
    /// HM shear modulus, Pa.
    pub shear_modulus: Option<f64>,
    /// HM Poisson ratio.
    pub poisson: Option<f64>,
    /// Friction coefficient.
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// "force" or "displacement".
    #[serde(default)]
    pub history: Option<String>,
    /// HM elliptical kernel: "accurate" (default) or "paper" (the paper's printed
    /// approximations of K, E and the ellipse ratio).
    #[serde(default)]
    pub method: Option<String>,
    /// Coefficient μr of the EPSD2 rolling resistance (`law::rolling`), in [0, inf);
    /// absent: none.
    #[serde(default)]
    pub rolling: Option<f64>,
    /// Curvature floor factor of the HM stiffness (`shape::CurvatureRegularisation`), in
    /// (0, 1]; absent: 0.01. `kind = "hm"` only.
    #[serde(default)]
    pub curvature_floor: Option<f64>,
    /// Curvature ceiling factor, in [1, inf); absent: 100. `kind = "hm"` only.
    #[serde(default)]
    pub curvature_ceiling: Option<f64>,
}

fn default_friction() -> f64 { Params::default().friction }

/// `[damping]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// Cundall local damping α.
    #[serde(default = "default_local")]
    pub local: f64,
    /// Viscous normal damping ratio β.
    #[serde(default)]
    pub normal: f64,
}
fn default_local() -> f64 { Params::default().local_damping }
impl Default for DampingSpec {
    fn default() -> Self { DampingSpec { local: default_local(), normal: 0.0 } }
}

/// `[walls]`.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct WallsSpec {
    /// Wall normal stiffness, N/m (`law = "linear"`).
    pub kn: Option<f64>,
    /// "linear" (default) or "hm".
    pub law: Option<String>,
    /// HM wall shear modulus, Pa (`law = "hm"`; default the particles').
    pub shear_modulus: Option<f64>,
    /// HM wall Poisson ratio (`law = "hm"`; default the particles').
    pub poisson: Option<f64>,
    /// Particle–wall friction coefficient (`law = "hm"`; default 0).
    pub friction: Option<f64>,
    /// Six entries: "fixed", "velocity:V" (m/s inward), "stress:S" (Pa).
    pub control: Option<Vec<String>>,
    /// Servo relaxation factor.
    pub servo_alpha: Option<f64>,
    /// Servo speed limit, m/s.
    pub servo_max_velocity: Option<f64>,
    /// Servo integral gain per step, in [0, 1] (default 0: proportional).
    pub servo_integral: Option<f64>,
    /// Viscous normal damping ratio of the wall contacts, in [0, 1) (default: `damping.normal`).
    pub damping: Option<f64>,
}

/// `[run]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Steps to run.
    pub steps: u64,
    /// Time step, s.
    pub dt: Option<f64>,
    /// Or the fraction of the critical step.
    pub dt_fraction: Option<f64>,
    /// Accept a step above the critical one.
    #[serde(default)]
    pub force_dt: bool,
    /// Final-state CSV (relative to the scene file).
    pub output: Option<PathBuf>,
    /// Checkpoint file (relative to the scene file).
    pub checkpoint: Option<PathBuf>,
    /// Checkpoint period, steps.
    pub checkpoint_every: Option<u64>,
}

/// The scene key (within its section) of a kernel parameter name.
fn scene_key(name: &str) -> &str {
    match name {
        "G" | "wall.G" => "shear_modulus",
        "nu" | "wall.nu" => "poisson",
        "local_damping" => "local",
        "normal_damping" => "normal",
        "wall.kn" => "kn",
        "wall.friction" => "friction",
        "servo.alpha" => "servo_alpha",
        "servo.max_velocity" => "servo_max_velocity",
        "servo.integral" => "servo_integral",
        "wall_normal_damping" => "damping",
        "rolling.coefficient" => "rolling",
        "curvature.floor" => "curvature_floor",
        "curvature.ceiling" => "curvature_ceiling",
        "solver.tolerance" => "tolerance",
        "solver.max_iterations" => "max_iterations",
        "solver.reuse_angle" => "reuse_angle",
        "box" => "lo/hi",
        other => other,
    }
}

/// A kernel error in the scene's terms: `section.key = value: valid range is …` with the
/// kernel's parameter name replaced by the scene key (`model.poisson`, not `nu`).
fn field(section: &str, e: curvdem_kernels::Error) -> Error {
    match e {
        curvdem_kernels::Error::InvalidParameter { name, value, range } => {
            let key = scene_key(name);
            let range = if key != name { range.replace(name, key) } else { range.to_string() };
            Error::range(format!("{section}.{key}"), value, range)
        }
        other => Error::kernel_at(section, other),
    }
}

/// Smallest particle size (sphere radius, superellipsoid semi-axis, grid `r0`), m: 1 nm. A
/// grain of a few atoms is outside both contact laws (Hertz's continuum, a spring between
/// grains), and the critical step, which scales as `r^{3/2}` (LS) or `r^{5/4}` (HM), is already
/// below 1e-12 s there: a radius of 1e-30 m gave `dt = 3e-44 s`.
pub const PARTICLE_SIZE_MIN: f64 = 1e-9;

/// Largest particle size, m: 10 km (rubble-pile asteroid boulders are below 1 km).
pub const PARTICLE_SIZE_MAX: f64 = 1e4;

/// Largest ratio of the largest to the smallest particle size (bounding radii) in one scene.
/// The time step follows the smallest grain and the neighbour grid the largest: a ratio of
/// 1e3 already costs 3e4 times the steps of the largest grain alone (LS, `dt ∝ r^{3/2}`); the
/// paper's grain size distributions span 1.4 (Ottawa 20–30).
pub const PARTICLE_SIZE_RATIO_MAX: f64 = 1e3;

/// Parses a wall control word. `stress:S` needs `0 <= S < inf` (Pa, compressive: a wall
/// pushes and cannot pull; `S = 0` is a free wall).
pub fn parse_control(s: &str) -> Result<WallControl> {
    let bad = || Error::input("walls.control", format!("`{s}` is not `fixed`, `velocity:V` or `stress:S` with a finite number"));
    if s == "fixed" {
        return Ok(WallControl::Fixed);
    }
    let (kind, v) = s.split_once(':').ok_or_else(bad)?;
    let v: f64 = v.trim().parse().map_err(|_| bad())?;
    if !v.is_finite() {
        return Err(bad());
    }
    match kind.trim() {
        "velocity" => Ok(WallControl::Velocity(v)),
        "stress" if v >= 0.0 => Ok(WallControl::Stress(v)),
        "stress" => Err(Error::input("walls.control", format!("`{s}`: valid range is stress:S with 0 <= S < inf Pa (compressive; a wall cannot pull)"))),
        _ => Err(bad()),
    }
}

impl RunScene {
    /// Reads, parses and checks a scene file ([`RunScene::validate`]).
    pub fn load(path: &Path) -> Result<RunScene> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io("reading", path, e))?;
        let scene: RunScene = toml::from_str(&text).map_err(|e| Error::parse_file(path, e))?;
        scene.validate()?;
        Ok(scene)
    }

    /// Checks every section without reading the particles: the loop parameters
    /// ([`RunScene::params`], which also refuses model and wall fields that do not apply), the
    /// wall controls, and the `[run]` fields that only apply together.
    pub fn validate(&self) -> Result<()> {
        self.params()?;
        if let Some(c) = &self.walls.control {
            for w in c {
                parse_control(w)?;
            }
        }
        if self.run.force_dt && self.run.dt.is_none() {
            return Err(Error::input("run.force_dt", "applies only with run.dt (a dt_fraction <= 1 is never above the critical step); remove it"));
        }
        if self.run.checkpoint_every.is_some() && self.run.checkpoint.is_none() {
            return Err(Error::input("run.checkpoint_every", "applies only with run.checkpoint (no checkpoint file given); add run.checkpoint or remove it"));
        }
        Ok(())
    }

    /// The loop parameters.
    pub fn params(&self) -> Result<Params> {
        let m = &self.model;
        let unused = |kind: &str, fields: &[(&str, bool)], takes: &str| -> Result<()> {
            let given: Vec<String> = fields.iter().filter(|f| f.1).map(|f| format!("model.{}", f.0)).collect();
            if given.is_empty() { Ok(()) } else { Err(Error::input(given.join(", "), format!("do not apply to kind = \"{kind}\" (it takes {takes}); remove them or change model.kind"))) }
        };
        match m.kind.as_str() {
            "hm" => unused("hm", &[("kn", m.kn.is_some()), ("ks", m.ks.is_some())], "shear_modulus, poisson, method, curvature_floor, curvature_ceiling")?,
            "ls" => unused(
                "ls",
                &[("shear_modulus", m.shear_modulus.is_some()), ("poisson", m.poisson.is_some()), ("method", m.method.is_some()), ("curvature_floor", m.curvature_floor.is_some()), ("curvature_ceiling", m.curvature_ceiling.is_some())],
                "kn, ks",
            )?,
            _ => {}
        }
        let model = match m.kind.as_str() {
            "ls" => {
                let kn = m.kn.ok_or_else(|| Error::input("model.kn", "required for kind = \"ls\" (0 < kn < inf, N/m)"))?;
                let ks = m.ks.unwrap_or(kn);
                ContactLaw::LinearSpring(LinearSpring::new(kn, ks).map_err(|e| field("model", e))?)
            }
            "hm" => {
                let g = m.shear_modulus.ok_or_else(|| Error::input("model.shear_modulus", "required for kind = \"hm\" (0 < G < inf, Pa)"))?;
                let nu = m.poisson.ok_or_else(|| Error::input("model.poisson", "required for kind = \"hm\" (0 <= nu <= 0.5)"))?;
                let method = match m.method.as_deref() {
                    None | Some("accurate") => Method::Accurate,
                    Some("paper") => Method::Paper,
                    Some(x) => return Err(Error::input("model.method", format!("`{x}` is not `accurate` or `paper`"))),
                };
                ContactLaw::hertz_mindlin(ElasticMaterial::new(g, nu).map_err(|e| field("model", e))?).with_method(method)
            }
            k => return Err(Error::input("model.kind", format!("`{k}` is not `hm` or `ls`"))),
        };
        let history = match m.history.as_deref() {
            None | Some("force") => TangentialHistory::Force,
            Some("displacement") => TangentialHistory::Displacement,
            Some(h) => return Err(Error::input("model.history", format!("`{h}` is not `force` or `displacement`"))),
        };
        let d = Params::default();
        let wall = match self.walls.law.as_deref() {
            None | Some("linear") => {
                if self.walls.shear_modulus.is_some() || self.walls.poisson.is_some() || self.walls.friction.is_some() {
                    return Err(Error::input("walls", "shear_modulus, poisson and friction need law = \"hm\""));
                }
                let WallLaw::LinearSpring { kn: kn0 } = d.wall else { unreachable!("the default wall is linear") };
                WallLaw::LinearSpring { kn: self.walls.kn.unwrap_or(kn0) }
            }
            Some("hm") => {
                if self.walls.kn.is_some() {
                    return Err(Error::input("walls.kn", "only for law = \"linear\" (HM walls take shear_modulus, poisson)"));
                }
                let Some(pm) = model.material() else {
                    return Err(Error::input("walls.law", "\"hm\" needs model.kind = \"hm\""));
                };
                WallLaw::HertzMindlin {
                    wall: ElasticMaterial { shear_modulus: self.walls.shear_modulus.unwrap_or(pm.shear_modulus), poisson: self.walls.poisson.unwrap_or(pm.poisson) },
                    friction: self.walls.friction.unwrap_or(0.0),
                }
            }
            Some(l) => return Err(Error::input("walls.law", format!("`{l}` is not `linear` or `hm`"))),
        };
        let servo_used = self.walls.control.as_ref().is_some_and(|c| c.iter().any(|w| w.trim_start().starts_with("stress")));
        if !servo_used {
            for (name, given) in [("servo_alpha", self.walls.servo_alpha.is_some()), ("servo_max_velocity", self.walls.servo_max_velocity.is_some()), ("servo_integral", self.walls.servo_integral.is_some())] {
                if given {
                    return Err(Error::input(format!("walls.{name}"), "applies only to walls with control \"stress:S\" (none is stress-controlled); remove it or add a stress control"));
                }
            }
        }
        let p = Params {
            model,
            friction: m.friction,
            history,
            local_damping: self.damping.local,
            normal_damping: self.damping.normal,
            wall_normal_damping: self.walls.damping,
            wall,
            rolling: m.rolling.map_or(RollingResistance::None, |coefficient| RollingResistance::Epsd2 { coefficient }),
            curvature: CurvatureRegularisation { floor: m.curvature_floor.unwrap_or(d.curvature.floor), ceiling: m.curvature_ceiling.unwrap_or(d.curvature.ceiling) },
            solver: SolverSettings {
                tolerance: self.solver.tolerance.unwrap_or(d.solver.tolerance),
                max_iterations: self.solver.max_iterations.unwrap_or(d.solver.max_iterations),
                warm_start: self.solver.warm_start.unwrap_or(d.solver.warm_start),
                reuse_angle: self.solver.reuse_angle.unwrap_or(d.solver.reuse_angle),
            },
            servo: ServoParams {
                alpha: self.walls.servo_alpha.unwrap_or(d.servo.alpha),
                max_velocity: self.walls.servo_max_velocity.unwrap_or(d.servo.max_velocity),
                integral: self.walls.servo_integral.unwrap_or(d.servo.integral),
            },
            ..d
        };
        p.validate().map_err(|e| {
            let sec = match &e {
                curvdem_kernels::Error::InvalidParameter { name, .. } if name.contains("damping") && !name.starts_with("wall") => "damping",
                curvdem_kernels::Error::InvalidParameter { name, .. } if name.starts_with("servo") || name.starts_with("wall") => "walls",
                curvdem_kernels::Error::InvalidParameter { name, .. } if name.starts_with("solver") => "solver",
                _ => "model",
            };
            field(sec, e)
        })?;
        Ok(p)
    }

    /// Builds the world (particles and walls; the time step is set by [`RunScene::set_dt`]).
    pub fn build(&self, base: &Path) -> Result<World> {
        let p = self.params()?;
        let lo = Vec3::new(self.box_.lo[0], self.box_.lo[1], self.box_.lo[2]);
        let hi = Vec3::new(self.box_.hi[0], self.box_.hi[1], self.box_.hi[2]);
        let mut w = World::new(p, lo, hi).map_err(|e| field("box", e))?;
        let rho = self.particles.density;
        if !(rho > 0.0 && rho.is_finite()) {
            return Err(Error::range("particles.density", rho, "0 < density < inf"));
        }
        let specs = match (&self.particles.csv, &self.particles.grid) {
            (Some(csv), None) => {
                let specs = read_particles_csv(&base.join(csv), rho)?;
                check_particle_sizes(&specs)?;
                specs
            }
            (None, Some(g)) => {
                if !(g.r0 >= PARTICLE_SIZE_MIN && g.r0 <= PARTICLE_SIZE_MAX) {
                    return Err(Error::range("particles.grid.r0", format!("{:e}", g.r0), "1e-9 <= r0 <= 1e4 m"));
                }
                jittered_grid(*g, lo, rho)?
            }
            _ => return Err(Error::input("particles", "give exactly one of `csv` or `grid`")),
        };
        for (row, s) in specs.into_iter().enumerate() {
            let inside = (0..3).all(|a| s.position[a] > lo[a] && s.position[a] < hi[a]);
            if !inside {
                return Err(Error::input(format!("particles row {}", row + 1), "centre outside the box"));
            }
            w.add_particle(s).map_err(|e| Error::kernel_at(format!("particles row {}", row + 1), e))?;
        }
        if let Some(c) = &self.walls.control {
            if c.len() != 6 {
                return Err(Error::input("walls.control", format!("{} entries given, 6 required (x-min, x-max, y-min, y-max, z-min, z-max)", c.len())));
            }
            for (k, s) in c.iter().enumerate() {
                w.set_wall_control(k, parse_control(s)?).map_err(|e| field("walls", e))?;
            }
        }
        Ok(w)
    }

    /// Sets the time step from `run.dt` or `run.dt_fraction`; returns the fraction of the
    /// critical step.
    pub fn set_dt(&self, w: &mut World) -> Result<f64> {
        match (self.run.dt, self.run.dt_fraction) {
            (Some(dt), None) => w.set_dt(dt, self.run.force_dt).map_err(|e| field("run", e)),
            (None, Some(f)) => {
                w.set_dt_fraction(f).map_err(|e| field("run", e))?;
                Ok(f)
            }
            _ => Err(Error::input("run", "give exactly one of `dt` (0 < dt <= critical step, s) or `dt_fraction` (0 < f <= 1)")),
        }
    }
}

/// Particle sizes of CSV rows: each sphere radius, superellipsoid semi-axis and capsule radius
/// and length `h + r` in
/// [`PARTICLE_SIZE_MIN`, `PARTICLE_SIZE_MAX`], the largest bounding radius at most
/// [`PARTICLE_SIZE_RATIO_MAX`] times the smallest. Errors name the row (1-based data row)
/// and column.
pub fn check_particle_sizes(specs: &[ParticleSpec]) -> Result<()> {
    let mut smallest = (f64::INFINITY, 0usize);
    let mut largest = (0.0f64, 0usize);
    for (row, s) in specs.iter().enumerate() {
        #[allow(unreachable_patterns)]
        let (axes, names): (Vec<f64>, &[&str]) = match &s.shape {
            Shape::Sphere(sp) => (vec![sp.radius], &["radius"]),
            Shape::Superellipsoid(se) => (vec![se.rx, se.ry, se.rz], &["rx", "ry", "rz"]),
            Shape::Capsule(c) => (vec![c.radius, c.half_length + c.radius], &["radius", "half_length + radius"]),
            // a kind the CSV layouts do not name (unreachable until one is registered): its length scale and bounding radius
            other => (vec![other.length_scale(), other.bounding_radius()], &["size", "bounding radius"]),
        };
        for (&r, name) in axes.iter().zip(names) {
            if !(r >= PARTICLE_SIZE_MIN && r <= PARTICLE_SIZE_MAX) {
                return Err(Error::input(format!("particles.csv row {}, column `{name}`", row + 1), format!("{r:e} m: valid range is 1e-9 <= {name} <= 1e4 m")));
            }
        }
        let bound = axes.iter().cloned().fold(0.0, f64::max);
        if bound < smallest.0 { smallest = (bound, row); }
        if bound > largest.0 { largest = (bound, row); }
    }
    if largest.0 > PARTICLE_SIZE_RATIO_MAX * smallest.0 {
        return Err(Error::input(
            format!("particles.csv row {}", smallest.1 + 1),
            format!(
                "size {:e} m is {:.3e} times smaller than row {} ({:e} m): valid range is largest/smallest size <= 1e3 (the time step follows the smallest grain)",
                smallest.0,
                largest.0 / smallest.0,
                largest.1 + 1,
                largest.0
            ),
        ));
    }
    Ok(())
}

/// Reads `x,y,z,radius` (spheres), `x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz` (superellipsoids)
/// or `x,y,z,half_length,radius,qw,qx,qy,qz` (capsules, axis along body z) rows; mass and
/// inertia from `density` (the shape module's closed forms). A column that the chosen layout
/// does not read (a `radius` next to the superellipsoid columns, part of them, velocities) is
/// refused, naming it: it would be silently ignored. The layouts are this format's
/// registration of the shape kinds: a kind without one cannot be read from CSV.
pub fn read_particles_csv(path: &Path, density: f64) -> Result<Vec<ParticleSpec>> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| Error::parse(format!("particles.csv {}", path.display()), e))?;
    let headers = rdr.headers().map_err(|e| Error::parse("particles.csv header", e))?.clone();
    let col = |name: &str| headers.iter().position(|h| h == name);
    let need = |name: &str| col(name).ok_or_else(|| Error::input("particles.csv", format!("missing column `{name}`")));
    let (ix, iy, iz) = (need("x")?, need("y")?, need("z")?);
    let se_cols = ["rx", "ry", "rz", "eps1", "eps2", "qw", "qx", "qy", "qz"];
    let se: Option<Vec<usize>> = se_cols.iter().map(|c| col(c)).collect();
    let ir = col("radius");
    let cap_cols = ["half_length", "radius", "qw", "qx", "qy", "qz"];
    let cap: Option<Vec<usize>> = if se.is_none() && col("half_length").is_some() { cap_cols.iter().map(|c| col(c)).collect() } else { None };
    if se.is_none() && col("half_length").is_some() && cap.is_none() {
        return Err(Error::input("particles.csv", "column `half_length` (capsules) needs all of half_length,radius,qw,qx,qy,qz"));
    }
    if se.is_none() && ir.is_none() {
        return Err(Error::input("particles.csv", "need column `radius` (spheres) or rx,ry,rz,eps1,eps2,qw,qx,qy,qz (superellipsoids)"));
    }
    let used: &[&str] = if se.is_some() {
        &["x", "y", "z", "rx", "ry", "rz", "eps1", "eps2", "qw", "qx", "qy", "qz"]
    } else if cap.is_some() {
        &["x", "y", "z", "half_length", "radius", "qw", "qx", "qy", "qz"]
    } else {
        &["x", "y", "z", "radius"]
    };
    if let Some(h) = headers.iter().find(|h| !used.contains(h)) {
        let layout = if se.is_some() {
            "superellipsoid columns x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz"
        } else if cap.is_some() {
            "capsule columns x,y,z,half_length,radius,qw,qx,qy,qz"
        } else {
            "sphere columns x,y,z,radius (superellipsoids need all of rx,ry,rz,eps1,eps2,qw,qx,qy,qz)"
        };
        return Err(Error::input("particles.csv", format!("column `{h}` is not read with the {layout}; remove it")));
    }
    let mut out = Vec::new();
    for (row, rec) in rdr.records().enumerate() {
        let at = || format!("particles.csv row {}", row + 1);
        let rec = rec.map_err(|e| Error::parse(at(), e))?;
        let num = |i: usize, name: &str| -> Result<f64> {
            let f = rec.get(i).unwrap_or("");
            f.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| Error::input(format!("{}, column `{name}`", at()), format!("`{f}` is not a finite number")))
        };
        let pos = Vec3::new(num(ix, "x")?, num(iy, "y")?, num(iz, "z")?);
        let unit_quat = |v: &[f64]| -> Result<Quat> {
            let q = Quat::new(v[0], v[1], v[2], v[3]);
            let n = q.norm();
            if !(n > 0.0 && n.is_finite()) {
                return Err(Error::input(at(), format!("quaternion (qw,qx,qy,qz) has norm {n}: valid range is 0 < norm < inf (it is normalised)")));
            }
            Ok(Quat::new(q.w / n, q.x / n, q.y / n, q.z / n))
        };
        let spec = if let Some(se) = &se {
            let v: Vec<f64> = se.iter().zip(se_cols).map(|(&i, n)| num(i, n)).collect::<Result<_, _>>()?;
            let s = Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).map_err(|e| Error::kernel_at(at(), e))?;
            let q = unit_quat(&v[5..9])?;
            ParticleSpec::superellipsoid(s, pos, q, density).map_err(|e| Error::kernel_at(at(), e))?
        } else if let Some(cap) = &cap {
            let v: Vec<f64> = cap.iter().zip(cap_cols).map(|(&i, n)| num(i, n)).collect::<Result<_, _>>()?;
            let s = Capsule::new(v[0], v[1]).map_err(|e| Error::kernel_at(at(), e))?;
            let q = unit_quat(&v[2..6])?;
            ParticleSpec::at_rest(Shape::Capsule(s), pos, q, density).map_err(|e| Error::kernel_at(at(), e))?
        } else {
            let r = num(ir.unwrap(), "radius")?;
            ParticleSpec::sphere(r, pos, density).map_err(|e| Error::kernel_at(at(), e))?
        };
        out.push(spec);
    }
    Ok(out)
}

/// Largest jittered grid (particles); a larger `n` is refused before anything is allocated.
pub const MAX_GRID_PARTICLES: usize = 10_000_000;

/// A jittered grid of non-overlapping spheres starting at `lo`: radii uniform in
/// [0.8, 1] r0, pitch 2.2 r0, centres jittered inside their cells; seeded, deterministic.
pub fn jittered_grid(g: GridSpec, lo: Vec3, density: f64) -> Result<Vec<ParticleSpec>> {
    if !(g.r0 > 0.0 && g.r0.is_finite()) {
        return Err(Error::range("particles.grid.r0", g.r0, "0 < r0 < inf"));
    }
    let count = g.n.iter().try_fold(1usize, |acc, &n| acc.checked_mul(n)).filter(|&c| c >= 1 && c <= MAX_GRID_PARTICLES);
    let Some(count) = count else {
        return Err(Error::value("particles.grid.n", format!("{:?}", g.n), format!("each entry >= 1, product <= {MAX_GRID_PARTICLES}")));
    };
    let mut rng = SplitMix::new(g.seed);
    let pitch = 2.2 * g.r0;
    let mut out = Vec::with_capacity(count);
    for i in 0..g.n[0] {
        for j in 0..g.n[1] {
            for k in 0..g.n[2] {
                let r = g.r0 * (0.8 + 0.2 * rng.next());
                let slack = 0.5 * pitch - r;
                let c = lo
                    + Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * pitch
                    + Vec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * (2.0 * slack * 0.99);
                out.push(ParticleSpec::sphere(r, c, density).map_err(|e| Error::kernel_at("particles.grid", e))?);
            }
        }
    }
    Ok(out)
}

/// Writes the particle state as CSV (`x,y,z,radius,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz`, 17
/// significant digits) atomically.
pub fn write_state_csv(w: &World, path: &Path) -> Result<()> {
    use crate::fmt17;
    let mut s = String::from("x,y,z,radius,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz\n");
    for i in 0..w.len() {
        let (p, v, o, q) = (w.positions()[i], w.velocities()[i], w.angular_velocities()[i], w.orientations()[i]);
        let vals = [p.x, p.y, p.z, w.bounding_radii()[i], v.x, v.y, v.z, o.x, o.y, o.z, q.w, q.x, q.y, q.z];
        s.push_str(&vals.iter().map(|&x| fmt17(x)).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    crate::io_util::write_atomic(path, s.as_bytes()).map_err(Error::Write)
}

/// What `curvdem run` reports.
#[derive(Debug, Clone)]
pub struct RunReport {
    /// Steps completed in total.
    pub steps: u64,
    /// Steps run by this invocation.
    pub steps_here: u64,
    /// Time step and its fraction of the critical step.
    pub dt: f64,
    /// `dt / dt_crit`.
    pub dt_fraction: f64,
    /// Wall clock per particle-step, ns.
    pub ns_per_particle_step: f64,
    /// Wall clock per contact-step, ns.
    pub ns_per_contact_step: f64,
}

/// How [`run_with`] treats earlier results and whether it prints progress.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunFlags {
    /// Continue from the scene's checkpoint (refused when the inputs differ from the run's).
    pub resume: bool,
    /// Start afresh even when the outputs exist (they are replaced).
    pub force: bool,
    /// No progress line.
    pub quiet: bool,
}

/// Seconds between progress lines of `curvdem run`.
pub const PROGRESS_EVERY_S: f64 = 2.0;

/// Largest number of steps between two looks at the clock (progress) in [`run_with`]; the
/// chunking does not change the result (`World::step(n)` is `n` single steps).
const PROGRESS_CHUNK: u64 = 200;

/// The manifest of a scene: every key of the scene file as parsed (`section.key`), plus the
/// FNV-1a hash of the particle CSV's content.
pub fn manifest(path: &Path, scene: &RunScene) -> Result<crate::checkpoint::Manifest> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io("reading", path, e))?;
    let v: toml::Value = toml::from_str(&text).map_err(|e| Error::parse_file(path, e))?;
    let mut inputs = std::collections::BTreeMap::new();
    crate::checkpoint::flatten_toml(&v, "", &mut inputs);
    if let Some(csv) = &scene.particles.csv {
        let p = path.parent().unwrap_or(Path::new(".")).join(csv);
        let b = std::fs::read(&p).map_err(|e| Error::io("reading particles.csv", &p, e))?;
        inputs.insert("particles.csv (content fnv1a64)".into(), format!("{:016x}", crate::checkpoint::fnv1a64(&b)));
    }
    Ok(crate::checkpoint::Manifest::new("run", inputs))
}

/// [`run_with`] as a library call: earlier outputs are replaced (the CLI refuses them unless
/// `--force`), no progress line.
pub fn run(path: &Path, resume: bool) -> Result<(World, RunReport)> { run_with(path, RunFlags { resume, force: true, quiet: true }) }

/// Runs a scene: builds (or resumes from the checkpoint when `flags.resume` and it exists),
/// steps, checkpoints, writes the output.
///
/// * Without `resume`, an existing `run.output` or `run.checkpoint` is refused unless
///   `force` (then both are removed before the first step).
/// * With `resume`, the checkpoint's manifest must match the scene (every key except
///   `run.steps`, which may grow: the run continues to the new count); a mismatch is refused,
///   naming each differing field. A missing checkpoint starts from step 0, saying so.
/// * The outputs are probed for writability before the first step.
/// * Progress on stderr every [`PROGRESS_EVERY_S`] s: step, fraction, rate, ETA.
pub fn run_with(path: &Path, flags: RunFlags) -> Result<(World, RunReport)> {
    use crate::checkpoint::{self, Checkpoint};
    let scene = RunScene::load(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let ckpt = scene.run.checkpoint.as_ref().map(|c| base.join(c));
    let output = scene.run.output.as_ref().map(|o| base.join(o));
    let every = scene.run.checkpoint_every.unwrap_or(0);
    if ckpt.is_some() && every == 0 {
        return Err(Error::input("run.checkpoint_every", "required with run.checkpoint (1 <= checkpoint_every)"));
    }
    if every > 0 && ckpt.is_none() {
        return Err(Error::input("run.checkpoint_every", "needs run.checkpoint (the file to write)"));
    }
    let now = manifest(path, &scene)?;
    if !flags.resume && !flags.force {
        for (what, p) in [("run.output", &output), ("run.checkpoint", &ckpt)] {
            if let Some(p) = p.as_ref().filter(|p| p.exists()) {
                return Err(Error::value(what, p.display(), "exists (an earlier run's result); continue that run with --resume or replace it with --force"));
            }
        }
    }
    for (what, p) in [("run.output", &output), ("run.checkpoint", &ckpt)] {
        if let Some(p) = p {
            checkpoint::probe_writable(p, what)?;
        }
    }
    let resumed = match (&ckpt, flags.resume) {
        (Some(c), true) if c.exists() => {
            let ck = checkpoint::load_checkpoint(c)?;
            let m = ck.manifest.as_ref().ok_or_else(|| Error::resume(c, "no manifest (not written by `curvdem run`); start afresh with --force"))?;
            m.check_resume(&now, c, &["run.steps"])?;
            if ck.world.steps() > scene.run.steps {
                return Err(Error::value("run.steps", scene.run.steps, format!("the checkpoint {} is at step {}; valid range is run.steps >= {}", c.display(), ck.world.steps(), ck.world.steps())));
            }
            Some(ck.world)
        }
        (Some(c), true) => {
            eprintln!("run: no checkpoint {} yet: starting from step 0", c.display());
            None
        }
        (None, true) => return Err(Error::input("--resume", "the scene has no run.checkpoint to resume from")),
        _ => None,
    };
    let mut w = match resumed {
        Some(w) => w,
        None => {
            for p in [&output, &ckpt].into_iter().flatten() {
                let _ = std::fs::remove_file(p);
            }
            let mut w = scene.build(base)?;
            scene.set_dt(&mut w)?;
            w
        }
    };
    let dt_fraction = w.dt() / w.critical_timestep();
    let start = w.steps();
    let t0 = std::time::Instant::now();
    let mut last_print = t0;
    let mut stats = curvdem_kernels::dem::StepStats::default();
    let abort_at = checkpoint::abort_at();
    while w.steps() < scene.run.steps {
        let mut n = (scene.run.steps - w.steps()).min(PROGRESS_CHUNK);
        if every > 0 {
            n = n.min(every - w.steps() % every);
        }
        if let Some(a) = abort_at.filter(|&a| a > w.steps()) {
            n = n.min(a - w.steps());
        }
        let st = w.step(n).map_err(|e| Error::Step(e).context("run stopped"))?;
        stats.particle_steps += st.particle_steps;
        stats.contact_steps += st.contact_steps;
        checkpoint::abort_point(w.steps());
        if let (Some(c), true) = (&ckpt, every > 0 && w.steps() % every == 0) {
            let ck = Checkpoint { manifest: Some(now.clone()), ..Checkpoint::bare(w) };
            checkpoint::save_checkpoint(&ck, c)?;
            w = ck.world;
        }
        if !flags.quiet && last_print.elapsed().as_secs_f64() >= PROGRESS_EVERY_S {
            last_print = std::time::Instant::now();
            eprintln!("{}", progress_line(w.steps(), start, scene.run.steps, t0.elapsed().as_secs_f64()));
        }
    }
    let ns = t0.elapsed().as_nanos() as f64;
    if let Some(o) = &output {
        write_state_csv(&w, o)?;
    }
    let rep = RunReport {
        steps: w.steps(),
        steps_here: w.steps() - start,
        dt: w.dt(),
        dt_fraction,
        ns_per_particle_step: if stats.particle_steps > 0 { ns / stats.particle_steps as f64 } else { 0.0 },
        ns_per_contact_step: if stats.contact_steps > 0 { ns / stats.contact_steps as f64 } else { 0.0 },
    };
    Ok((w, rep))
}

/// The progress line of `curvdem run`: `run: step S/N (F %), R steps/s, ETA T`, the rate and
/// ETA from the steps of this invocation (`start` is where it began).
pub fn progress_line(steps: u64, start: u64, total: u64, elapsed: f64) -> String {
    let done = (steps - start) as f64;
    let rate = if elapsed > 0.0 { done / elapsed } else { 0.0 };
    let eta = if rate > 0.0 { (total - steps) as f64 / rate } else { f64::INFINITY };
    let rate_s = if rate >= 1e3 { format!("{:.1}k", rate / 1e3) } else { format!("{rate:.0}") };
    let frac = if total > 0 { 100.0 * steps as f64 / total as f64 } else { 100.0 };
    format!("run: step {steps}/{total} ({frac:.1} %), {rate_s} steps/s, ETA {}", crate::progress::ProgressBar::hms(eta))
}
