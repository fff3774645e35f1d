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
//!
//! [run]
//! steps = 10000
//! dt_fraction = 0.5          # or dt = 1e-5 (refused above the critical step unless force_dt)
//! output = "final.csv"       # final particle state, written atomically
//! checkpoint = "run.ckpt.json"
//! checkpoint_every = 1000
//! ```
//!
//! Every field is checked; an error names it (`section.field`) and its valid range.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use curvdem_kernels::dem::{ContactModel, ParticleSpec, Params, ServoParams, WallControl, WallLaw, World};
use curvdem_kernels::law::TangentialHistory;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Quat, Vec3};

use crate::lab::rng::SplitMix;

/// The scene file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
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
    /// Run control.
    pub run: RunSpec,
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
        "box" => "lo/hi",
        other => other,
    }
}

/// A kernel error in the scene's terms: `section.key = value: valid range is …` with the
/// kernel's parameter name replaced by the scene key (`model.poisson`, not `nu`).
fn field(section: &str, e: curvdem_kernels::Error) -> String {
    match e {
        curvdem_kernels::Error::InvalidParameter { name, value, range } => {
            let key = scene_key(name);
            let range = if key != name { range.replace(name, key) } else { range.to_string() };
            format!("{section}.{key} = {value}: valid range is {range}")
        }
        other => format!("{section}: {other}"),
    }
}

/// Parses a wall control word.
pub fn parse_control(s: &str) -> Result<WallControl, String> {
    let bad = || format!("walls.control: `{s}` is not `fixed`, `velocity:V` or `stress:S` with a finite number");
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
        "stress" => Ok(WallControl::Stress(v)),
        _ => Err(bad()),
    }
}

impl Scene {
    /// Reads and parses a scene file.
    pub fn load(path: &Path) -> Result<Scene, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
        toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The loop parameters.
    pub fn params(&self) -> Result<Params, String> {
        let m = &self.model;
        let model = match m.kind.as_str() {
            "ls" => {
                let kn = m.kn.ok_or("model.kn: required for kind = \"ls\" (0 < kn < inf, N/m)")?;
                let ks = m.ks.unwrap_or(kn);
                ContactModel::LinearSpring(LinearSpring::new(kn, ks).map_err(|e| field("model", e))?)
            }
            "hm" => {
                let g = m.shear_modulus.ok_or("model.shear_modulus: required for kind = \"hm\" (0 < G < inf, Pa)")?;
                let nu = m.poisson.ok_or("model.poisson: required for kind = \"hm\" (0 <= nu <= 0.5)")?;
                ContactModel::HertzMindlin(ElasticMaterial::new(g, nu).map_err(|e| field("model", e))?)
            }
            k => return Err(format!("model.kind: `{k}` is not `hm` or `ls`")),
        };
        let history = match m.history.as_deref() {
            None | Some("force") => TangentialHistory::Force,
            Some("displacement") => TangentialHistory::Displacement,
            Some(h) => return Err(format!("model.history: `{h}` is not `force` or `displacement`")),
        };
        let d = Params::default();
        let wall = match self.walls.law.as_deref() {
            None | Some("linear") => {
                if self.walls.shear_modulus.is_some() || self.walls.poisson.is_some() || self.walls.friction.is_some() {
                    return Err("walls: shear_modulus, poisson and friction need law = \"hm\"".into());
                }
                let WallLaw::LinearSpring { kn: kn0 } = d.wall else { unreachable!("the default wall is linear") };
                WallLaw::LinearSpring { kn: self.walls.kn.unwrap_or(kn0) }
            }
            Some("hm") => {
                if self.walls.kn.is_some() {
                    return Err("walls.kn: only for law = \"linear\" (HM walls take shear_modulus, poisson)".into());
                }
                let pm = match model {
                    ContactModel::HertzMindlin(m) => m,
                    ContactModel::LinearSpring(_) => return Err("walls.law: \"hm\" needs model.kind = \"hm\"".into()),
                };
                WallLaw::HertzMindlin {
                    wall: ElasticMaterial { shear_modulus: self.walls.shear_modulus.unwrap_or(pm.shear_modulus), poisson: self.walls.poisson.unwrap_or(pm.poisson) },
                    friction: self.walls.friction.unwrap_or(0.0),
                }
            }
            Some(l) => return Err(format!("walls.law: `{l}` is not `linear` or `hm`")),
        };
        let p = Params {
            model,
            friction: m.friction,
            history,
            local_damping: self.damping.local,
            normal_damping: self.damping.normal,
            wall,
            servo: ServoParams {
                alpha: self.walls.servo_alpha.unwrap_or(d.servo.alpha),
                max_velocity: self.walls.servo_max_velocity.unwrap_or(d.servo.max_velocity),
            },
            ..d
        };
        p.validate().map_err(|e| {
            let sec = match &e {
                curvdem_kernels::Error::InvalidParameter { name, .. } if name.contains("damping") => "damping",
                curvdem_kernels::Error::InvalidParameter { name, .. } if name.starts_with("servo") || name.starts_with("wall") => "walls",
                _ => "model",
            };
            field(sec, e)
        })?;
        Ok(p)
    }

    /// Builds the world (particles and walls; the time step is set by [`Scene::set_dt`]).
    pub fn build(&self, base: &Path) -> Result<World, String> {
        let p = self.params()?;
        let lo = Vec3::new(self.box_.lo[0], self.box_.lo[1], self.box_.lo[2]);
        let hi = Vec3::new(self.box_.hi[0], self.box_.hi[1], self.box_.hi[2]);
        let mut w = World::new(p, lo, hi).map_err(|e| field("box", e))?;
        let rho = self.particles.density;
        if !(rho > 0.0 && rho.is_finite()) {
            return Err(format!("particles.density = {rho}: valid range is 0 < density < inf"));
        }
        let specs = match (&self.particles.csv, &self.particles.grid) {
            (Some(csv), None) => read_particles_csv(&base.join(csv), rho)?,
            (None, Some(g)) => jittered_grid(*g, lo, rho)?,
            _ => return Err("particles: give exactly one of `csv` or `grid`".into()),
        };
        for (row, s) in specs.into_iter().enumerate() {
            let inside = (0..3).all(|a| s.position[a] > lo[a] && s.position[a] < hi[a]);
            if !inside {
                return Err(format!("particles row {}: centre outside the box", row + 1));
            }
            w.add_particle(s).map_err(|e| format!("particles row {}: {e}", row + 1))?;
        }
        if let Some(c) = &self.walls.control {
            if c.len() != 6 {
                return Err(format!("walls.control: {} entries given, 6 required (x-min, x-max, y-min, y-max, z-min, z-max)", c.len()));
            }
            for (k, s) in c.iter().enumerate() {
                w.set_wall_control(k, parse_control(s)?).map_err(|e| field("walls", e))?;
            }
        }
        Ok(w)
    }

    /// Sets the time step from `run.dt` or `run.dt_fraction`; returns the fraction of the
    /// critical step.
    pub fn set_dt(&self, w: &mut World) -> Result<f64, String> {
        match (self.run.dt, self.run.dt_fraction) {
            (Some(dt), None) => w.set_dt(dt, self.run.force_dt).map_err(|e| field("run", e)),
            (None, Some(f)) => {
                w.set_dt_fraction(f).map_err(|e| field("run", e))?;
                Ok(f)
            }
            _ => Err("run: give exactly one of `dt` (0 < dt <= critical step, s) or `dt_fraction` (0 < f <= 1)".into()),
        }
    }
}

/// Reads `x,y,z,radius` (spheres) or `x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz` (superellipsoids)
/// rows; mass and inertia from `density` (superellipsoids: the shape module's closed forms).
pub fn read_particles_csv(path: &Path, density: f64) -> Result<Vec<ParticleSpec>, String> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).comment(Some(b'#')).from_path(path).map_err(|e| format!("particles.csv {}: {e}", path.display()))?;
    let headers = rdr.headers().map_err(|e| format!("particles.csv header: {e}"))?.clone();
    let col = |name: &str| headers.iter().position(|h| h == name);
    let need = |name: &str| col(name).ok_or_else(|| format!("particles.csv: missing column `{name}`"));
    let (ix, iy, iz) = (need("x")?, need("y")?, need("z")?);
    let se_cols = ["rx", "ry", "rz", "eps1", "eps2", "qw", "qx", "qy", "qz"];
    let se: Option<Vec<usize>> = se_cols.iter().map(|c| col(c)).collect();
    let ir = col("radius");
    if se.is_none() && ir.is_none() {
        return Err("particles.csv: need column `radius` (spheres) or rx,ry,rz,eps1,eps2,qw,qx,qy,qz (superellipsoids)".into());
    }
    let mut out = Vec::new();
    for (row, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| format!("particles.csv row {}: {e}", row + 1))?;
        let num = |i: usize, name: &str| -> Result<f64, String> {
            let f = rec.get(i).unwrap_or("");
            f.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("particles.csv row {}, column `{name}`: `{f}` is not a finite number", row + 1))
        };
        let pos = Vec3::new(num(ix, "x")?, num(iy, "y")?, num(iz, "z")?);
        let spec = if let Some(se) = &se {
            let v: Vec<f64> = se.iter().zip(se_cols).map(|(&i, n)| num(i, n)).collect::<Result<_, _>>()?;
            let s = Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).map_err(|e| format!("particles.csv row {}: {e}", row + 1))?;
            let q = Quat::new(v[5], v[6], v[7], v[8]);
            let n = q.norm();
            if !(n > 0.0 && n.is_finite()) {
                return Err(format!("particles.csv row {}: quaternion (qw,qx,qy,qz) has norm {n}: valid range is 0 < norm < inf (it is normalised)", row + 1));
            }
            let q = Quat::new(q.w / n, q.x / n, q.y / n, q.z / n);
            ParticleSpec::superellipsoid(s, pos, q, density).map_err(|e| format!("particles.csv row {}: {e}", row + 1))?
        } else {
            let r = num(ir.unwrap(), "radius")?;
            ParticleSpec::sphere(r, pos, density).map_err(|e| format!("particles.csv row {}: {e}", row + 1))?
        };
        out.push(spec);
    }
    Ok(out)
}

/// Largest jittered grid (particles); a larger `n` is refused before anything is allocated.
pub const MAX_GRID_PARTICLES: usize = 10_000_000;

/// A jittered grid of non-overlapping spheres starting at `lo`: radii uniform in
/// [0.8, 1] r0, pitch 2.2 r0, centres jittered inside their cells; seeded, deterministic.
pub fn jittered_grid(g: GridSpec, lo: Vec3, density: f64) -> Result<Vec<ParticleSpec>, String> {
    if !(g.r0 > 0.0 && g.r0.is_finite()) {
        return Err(format!("particles.grid.r0 = {}: valid range is 0 < r0 < inf", g.r0));
    }
    let count = g.n.iter().try_fold(1usize, |acc, &n| acc.checked_mul(n)).filter(|&c| c >= 1 && c <= MAX_GRID_PARTICLES);
    let Some(count) = count else {
        return Err(format!("particles.grid.n = {:?}: each entry >= 1, product <= {MAX_GRID_PARTICLES}", g.n));
    };
    let mut rng = SplitMix(g.seed);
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
                out.push(ParticleSpec::sphere(r, c, density).map_err(|e| format!("particles.grid: {e}"))?);
            }
        }
    }
    Ok(out)
}

/// Writes the particle state as CSV (`x,y,z,radius,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz`, 17
/// significant digits) atomically.
pub fn write_state_csv(w: &World, path: &Path) -> Result<(), String> {
    use crate::cli::csv_eval::fmt17;
    let mut s = String::from("x,y,z,radius,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz\n");
    for i in 0..w.len() {
        let (p, v, o, q) = (w.positions()[i], w.velocities()[i], w.angular_velocities()[i], w.orientations()[i]);
        let vals = [p.x, p.y, p.z, w.bounding_radii()[i], v.x, v.y, v.z, o.x, o.y, o.z, q.w, q.x, q.y, q.z];
        s.push_str(&vals.iter().map(|&x| fmt17(x)).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    crate::checkpoint::write_atomic(path, s.as_bytes())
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

/// Runs a scene: builds (or resumes from the checkpoint when `resume` and it exists), steps,
/// checkpoints, writes the output.
pub fn run(path: &Path, resume: bool) -> Result<(World, RunReport), String> {
    let scene = Scene::load(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let ckpt = scene.run.checkpoint.as_ref().map(|c| base.join(c));
    let mut w = match (&ckpt, resume) {
        (Some(c), true) if c.exists() => crate::checkpoint::load(c)?,
        _ => {
            let mut w = scene.build(base)?;
            scene.set_dt(&mut w)?;
            w
        }
    };
    let dt_fraction = w.dt() / w.critical_timestep();
    let every = scene.run.checkpoint_every.unwrap_or(0);
    if ckpt.is_some() && every == 0 {
        return Err("run.checkpoint_every: required with run.checkpoint (1 <= checkpoint_every)".into());
    }
    let start = w.steps();
    let t0 = std::time::Instant::now();
    let mut stats = curvdem_kernels::dem::StepStats::default();
    while w.steps() < scene.run.steps {
        let mut n = scene.run.steps - w.steps();
        if every > 0 {
            n = n.min(every - w.steps() % every);
        }
        let st = w.step(n).map_err(|e| format!("run stopped: {e}"))?;
        stats.particle_steps += st.particle_steps;
        stats.contact_steps += st.contact_steps;
        if let (Some(c), true) = (&ckpt, every > 0 && w.steps() % every == 0) {
            crate::checkpoint::save(&w, c)?;
        }
    }
    let ns = t0.elapsed().as_nanos() as f64;
    if let Some(o) = &scene.run.output {
        write_state_csv(&w, &base.join(o))?;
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
