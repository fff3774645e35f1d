//! Case 2: normal impacts (Chung & Ooi 2011, tests 1 and 2): elastic sphere–sphere and
//! sphere–wall impacts in YADE, LIGGGHTS and curvdem (its Hertz–Mindlin walls for the
//! sphere–wall impacts) against Hertz theory — maximum force, maximum
//! overlap, contact duration and restitution.
//!
//! Hertz theory with `m*`, `R*`, `E*` and the approach speed `v0`:
//! `δmax = (15 m* v0² / (16 E* √R*))^{2/5}`, `Fmax = (4/3) E* √R* δmax^{3/2}`,
//! `tc = 2.9432751843247046… δmax / v0` (the factor is `(4/5) B(2/5, 1/2)`), `e = 1`.
//! `reference/vectors/hertz_impact.csv` has the same quantities by quadrature and root-finding
//! (30 digits); `tests/crosscheck_impact_theory.rs` checks the two routes agree.
//!
//! Each code runs at `dt` and `dt/2`; a quantity passes when its error at `dt/2` is within
//! twice the change from halving (the time-discretisation error, first or second order) plus
//! a rounding floor.

use crate::compare::{Check, Difference};
use crate::run::run_logged;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

/// Hertz's contact-duration factor `tc v0/δmax = (4/5) B(2/5, 1/2)` (30-digit value from
/// `reference/generate/hertz_impact.py`, two routes agreeing to 1e-17).
pub const HERTZ_DURATION_FACTOR: f64 = 2.943_275_184_324_704_657;

/// Rounding floor of the impact measures: ~1e3 steps of double-precision integration.
pub const IMPACT_FLOOR_REL: f64 = 1e-11;

/// The factor on the halving change that the error at `dt/2` may reach (covers first-order
/// measures such as the zero-crossing duration, where the error equals the change).
pub const HALVING_FACTOR: f64 = 2.0;

/// Sphere–sphere (two identical spheres approaching at ±v0/2) or sphere–wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Two identical spheres.
    SphereSphere,
    /// A sphere against a plane wall of stiffer material.
    SphereWall,
}

/// An elastic normal impact.
#[derive(Clone, Debug, PartialEq)]
pub struct ImpactCase {
    /// Name (matches `reference/vectors/hertz_impact.csv`).
    pub name: &'static str,
    /// Geometry.
    pub kind: Kind,
    /// Young's modulus of the spheres, Pa.
    pub young: f64,
    /// Poisson ratio of the spheres.
    pub poisson: f64,
    /// Density, kg/m³.
    pub density: f64,
    /// Radius, m.
    pub radius: f64,
    /// Relative approach speed, m/s (its normal part `v0 cos(incidence)` enters Hertz theory).
    pub v0: f64,
    /// Young's modulus of the wall (sphere–wall only), Pa.
    pub wall_young: f64,
    /// LIGGGHTS `coefficientRestitution` (1 = elastic); YADE gets the same damping force through
    /// `betan` = [`damping_ratio`] of it.
    pub restitution: f64,
    /// Incidence angle from the wall normal, rad (0 = normal impact).
    pub incidence: f64,
    /// Friction coefficient (oblique impacts).
    pub mu: f64,
}

/// Chung & Ooi (2011) tests 1 (glass, limestone; r = 10 mm, ±10 m/s) and 2 (aluminium and
/// magnesium alloy; r = 0.1 m, 0.2 m/s; the "rigid" wall 1000 times stiffer, same ν).
pub fn chung_ooi_cases() -> Vec<ImpactCase> {
    let ss = |name, young, poisson, density| ImpactCase { name, kind: Kind::SphereSphere, young, poisson, density, radius: 0.010, v0: 20.0, wall_young: 0.0, restitution: 1.0, incidence: 0.0, mu: 0.0 };
    let sw = |name, young: f64, poisson, density| ImpactCase { name, kind: Kind::SphereWall, young, poisson, density, radius: 0.10, v0: 0.2, wall_young: 1000.0 * young, restitution: 1.0, incidence: 0.0, mu: 0.0 };
    vec![ss("T1_glass", 4.8e10, 0.20, 2800.0), ss("T1_limestone", 2.0e10, 0.25, 2500.0), sw("T2_al_alloy", 7.0e10, 0.33, 2699.0), sw("T2_mg_alloy", 4.5e10, 0.35, 1800.0)]
}

/// Chung & Ooi (2011) test 3: aluminium oxide and cast iron spheres, r = 2.5 mm, 3.9 m/s
/// normal impact on a wall (1000 times stiffer), at several restitution coefficients.
pub fn chung_ooi_test3(restitutions: &[f64]) -> Vec<ImpactCase> {
    let mut v = Vec::new();
    for &(name, young, poisson, density) in &[("T3_al_oxide", 3.8e11, 0.23, 4000.0), ("T3_cast_iron", 1.0e11, 0.25, 7000.0)] {
        for &e in restitutions {
            let name: &'static str = Box::leak(format!("{name}_e{e}").into_boxed_str());
            v.push(ImpactCase { name, kind: Kind::SphereWall, young, poisson, density, radius: 2.5e-3, v0: 3.9, wall_young: 1000.0 * young, restitution: e, incidence: 0.0, mu: 0.0 });
        }
    }
    v
}

/// Chung & Ooi (2011) test 4: elastic oblique impacts of an aluminium oxide sphere (r = 2.5 mm,
/// 3.9 m/s, μ = 0.092) on a wall (1000 times stiffer) at incidence angles `angles_deg` from the
/// normal.
pub fn chung_ooi_test4(angles_deg: &[f64]) -> Vec<ImpactCase> {
    angles_deg
        .iter()
        .map(|&a| {
            let name: &'static str = Box::leak(format!("T4_al_oxide_{a}deg").into_boxed_str());
            ImpactCase { name, kind: Kind::SphereWall, young: 3.8e11, poisson: 0.23, density: 4000.0, radius: 2.5e-3, v0: 3.9, wall_young: 3.8e14, restitution: 1.0, incidence: a.to_radians(), mu: 0.092 }
        })
        .collect()
}

/// Gross-sliding limit of an oblique impact of a solid sphere: with the normal restitution
/// `e`, the tangential impulse is `μ (1 + e) m vn`, so `vt_out = vt − μ (1 + e) vn` and the rebound
/// spin is `ω r = (5/2) μ (1 + e) vn`. It holds when the contact slides throughout,
/// `vt/vn ≥ (7/2) μ (1 + e)`.
pub fn gross_sliding(vn: f64, vt: f64, mu: f64, e: f64) -> (f64, f64) {
    (vt - mu * (1.0 + e) * vn, 2.5 * mu * (1.0 + e) * vn)
}

/// The force-weighted mean overlap of an elastic Hertz impact over its maximum,
/// `c = ∫ Fn δ dt / (δmax ∫ Fn dt)` (dimensionless `∫ x^{5/2} dτ / (x_max ∫ x^{3/2} dτ)` of
/// `x'' = −x^{3/2}`, `x(0) = 0`, `x'(0) = 1`), by RK4 with step `h` and rectangle sums
/// (0.81757644 at h = 1e-5). A lever arm `r − k δ` lowers the gross-sliding spin by the factor
/// `1 − k c δmax/r`.
pub fn force_weighted_overlap(h: f64) -> f64 {
    let acc = |x: f64| -x.max(0.0).powf(1.5);
    let (mut x, mut v, mut i1, mut i2, mut xm) = (0.0f64, 1.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..100_000_000usize {
        let (k1x, k1v) = (v, acc(x));
        let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x));
        let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x));
        let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x));
        i1 += h * x.max(0.0).powf(1.5);
        i2 += h * x.max(0.0).powf(2.5);
        xm = xm.max(x);
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if x <= 0.0 && v < 0.0 {
            break;
        }
    }
    i2 / (i1 * xm)
}

/// The lever arm of a wall contact's tangential force, `r − k δ`: YADE's
/// `Ig2_Wall_Sphere_ScGeom(hertzian=True)` puts the contact point on the wall plane (`k = 1`),
/// LIGGGHTS on the mid-plane of the overlap (`k = 1/2`); measured by the oblique impacts.
/// curvdem applies a Hertz–Mindlin wall's force at the contact point on the plane
/// (`Contact::point_j` of `geom::contact_sphere_plane`, `k = 1`; the `WallLaw` documentation).
pub fn wall_arm_k(code: &str) -> f64 {
    match code {
        "liggghts" => 0.5,
        "curvdem" => 1.0,
        _ => 1.0,
    }
}

/// Model error of the first-order lever-arm correction: terms of order `(δmax/r)²`.
pub fn arm_model_tol(c: &ImpactCase) -> f64 {
    let q = c.theory(false).delta_max / c.radius;
    4.0 * q * q
}

/// LIGGGHTS' Hertz damping, `γn = 2 √(5/6) β √(m* Sn)` with `Sn = 2 E* √(R* δ)` (the tangent
/// stiffness) and `β = −ln e/√(ln² e + π²)`, written as YADE's `cn = 2 betan √(m* kn)`:
/// `betan = √(5/6) β`. Zero for `e = 1`.
pub fn damping_ratio(e: f64) -> f64 {
    if e >= 1.0 {
        return 0.0;
    }
    let l = e.ln();
    (5.0f64 / 6.0).sqrt() * (-l) / (l * l + PI * PI).sqrt()
}

/// Step of the reference integration of the dimensionless damped Hertz impact.
pub const RESTITUTION_REF_STEP: f64 = 2e-5;

/// The restitution coefficient of the damped Hertz impact
/// `x'' = −x^{3/2} − 2 √(3/2) b x^{1/4} x'`, `x(0) = 0`, `x'(0) = 1` (dimensionless: overlap over
/// `(m* v0²/K)^{2/5}`, `K = (4/3) E* √R*`, so `e` does not depend on the impact speed), by
/// classical RK4 with step `h`, until the overlap returns to zero; `clamp` stops the contact
/// when the total force would become attractive (the particle leaves with the velocity it has
/// then). An independent route: no DEM code, a different integrator and a step ~1e3 times
/// smaller than the codes'.
pub fn restitution_reference(b: f64, clamp: bool, h: f64) -> f64 {
    let c = 2.0 * 1.5f64.sqrt() * b;
    let acc = |x: f64, v: f64| {
        let xp = x.max(0.0);
        -xp * xp.sqrt() - c * xp.sqrt().sqrt() * v
    };
    let (mut x, mut v) = (0.0f64, 1.0f64);
    for _ in 0..100_000_000usize {
        let (k1x, k1v) = (v, acc(x, v));
        let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
        let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
        let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x, v + h * k3v));
        let xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if clamp && vn < 0.0 && acc(xn, vn) > 0.0 {
            return -vn;
        }
        if xn <= 0.0 && vn < 0.0 {
            // interpolate the velocity at the zero crossing
            let f = x / (x - xn);
            return -(v + f * (vn - v));
        }
        x = xn;
        v = vn;
    }
    f64::NAN
}

/// Hertz theory of an elastic impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzImpact {
    /// Maximum overlap, m.
    pub delta_max: f64,
    /// Maximum force, N.
    pub f_max: f64,
    /// Contact duration, s.
    pub t_c: f64,
}

impl ImpactCase {
    /// Mass of one sphere, kg.
    pub fn mass(&self) -> f64 {
        4.0 / 3.0 * PI * self.radius.powi(3) * self.density
    }
    /// Effective radius with the wall taken as a plane (`R* = r`) or as YADE's default wall
    /// geometry (`wall_half_radius`: `R* = r/2`).
    pub fn r_eff(&self, wall_half_radius: bool) -> f64 {
        match self.kind {
            Kind::SphereSphere => self.radius / 2.0,
            Kind::SphereWall if wall_half_radius => self.radius / 2.0,
            Kind::SphereWall => self.radius,
        }
    }
    /// Hertz theory; `wall_half_radius` selects YADE's default wall R* = r/2.
    pub fn theory(&self, wall_half_radius: bool) -> HertzImpact {
        let nu2 = 1.0 - self.poisson * self.poisson;
        let (m_eff, e_eff) = match self.kind {
            Kind::SphereSphere => (self.mass() / 2.0, self.young / (2.0 * nu2)),
            Kind::SphereWall => (self.mass(), 1.0 / (nu2 / self.young + nu2 / self.wall_young)),
        };
        let r_eff = self.r_eff(wall_half_radius);
        let vn = self.v0 * self.incidence.cos();
        let delta_max = (15.0 * m_eff * vn * vn / (16.0 * e_eff * r_eff.sqrt())).powf(0.4);
        let f_max = 4.0 / 3.0 * e_eff * r_eff.sqrt() * delta_max.powf(1.5);
        HertzImpact { delta_max, f_max, t_c: HERTZ_DURATION_FACTOR * delta_max / vn }
    }
    /// Initial gap, m: four steps of free flight at the normal approach speed.
    fn gap(&self, dt: f64) -> f64 {
        4.0 * self.v0 * self.incidence.cos() * dt
    }
    /// Steps to run: free flight to contact, the contact, and margin.
    fn steps(&self, dt: f64) -> usize {
        (1.5 * self.theory(false).t_c.max(self.theory(true).t_c) / dt) as usize + 12
    }
}

/// One step of an impact run: positions (x) of the moving bodies, velocities and the force on
/// sphere 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ImpactSample {
    pub(crate) x0: f64,
    pub(crate) x1: f64,
    pub(crate) v0: f64,
    pub(crate) v1: f64,
    pub(crate) f0: f64,
    pub(crate) vy0: f64,
    pub(crate) wz0: f64,
}

/// Measured impact quantities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Maximum overlap, m.
    pub delta_max: f64,
    /// Maximum normal force, N.
    pub f_max: f64,
    /// Contact duration from the interpolated zero crossings of the overlap, s.
    pub t_c: f64,
    /// Coefficient of restitution (separation over approach speed).
    pub e: f64,
    /// Final tangential velocity of sphere 0 (y), m/s.
    pub vt_out: f64,
    /// Final spin of sphere 0 about z, rad/s.
    pub w_out: f64,
}

pub(crate) fn measure(c: &ImpactCase, dt: f64, s: &[ImpactSample]) -> Result<Measured, String> {
    let overlap = |p: &ImpactSample| match c.kind {
        Kind::SphereSphere => 2.0 * c.radius - (p.x1 - p.x0),
        Kind::SphereWall => c.radius + p.x0,
    };
    let d: Vec<f64> = s.iter().map(overlap).collect();
    let delta_max = d.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let f_max = s.iter().map(|p| -p.f0).fold(f64::NEG_INFINITY, f64::max);
    let first = d.iter().position(|&x| x > 0.0).ok_or("no contact")?;
    let last = d.iter().rposition(|&x| x > 0.0).ok_or("no contact")?;
    if first == 0 || last + 1 >= d.len() {
        return Err("contact not bracketed by the run".into());
    }
    let cross = |a: usize, b: usize| a as f64 + d[a] / (d[a] - d[b]);
    let t_c = (cross(last, last + 1) - cross(first - 1, first)) * dt;
    let end = s.last().unwrap();
    let e = match c.kind {
        Kind::SphereSphere => (end.v1 - end.v0) / c.v0,
        Kind::SphereWall => -end.v0 / (c.v0 * c.incidence.cos()),
    };
    Ok(Measured { delta_max, f_max, t_c, e, vt_out: end.vy0, w_out: end.wz0 })
}

fn yade_script(c: &ImpactCase, dt: f64, hertzian: bool, out: &str) -> String {
    let mut s = String::new();
    let g = c.gap(dt);
    let _ = writeln!(s, "# Generated by curvdem-harness; do not edit.\nR, DT, N = {:e}, {dt:e}, {}", c.radius, c.steps(dt));
    let _ = writeln!(s, "import math\nm = O.materials.append(FrictMat(young={:e}, poisson={:e}, density={:e}, frictionAngle=math.atan({:e})))", c.young, c.poisson, c.density, c.mu);
    match c.kind {
        Kind::SphereSphere => {
            let _ = writeln!(s, "a = O.bodies.append(sphere(({:e}, 0, 0), R, material=m))", -c.radius - g / 2.0);
            let _ = writeln!(s, "b = O.bodies.append(sphere(({:e}, 0, 0), R, material=m))", c.radius + g / 2.0);
            let _ = writeln!(s, "O.bodies[a].state.vel = Vector3({:e}, 0, 0)\nO.bodies[b].state.vel = Vector3({:e}, 0, 0)", c.v0 / 2.0, -c.v0 / 2.0);
            let _ = writeln!(s, "ig2 = [Ig2_Sphere_Sphere_ScGeom()]");
        }
        Kind::SphereWall => {
            let _ = writeln!(s, "mw = O.materials.append(FrictMat(young={:e}, poisson={:e}, density={:e}, frictionAngle=math.atan({:e})))", c.wall_young, c.poisson, c.density, c.mu);
            let _ = writeln!(s, "a = O.bodies.append(sphere(({:e}, 0, 0), R, material=m))", -c.radius - g);
            let _ = writeln!(s, "b = O.bodies.append(wall(position=0, axis=0, material=mw))");
            let _ = writeln!(s, "O.bodies[a].state.vel = Vector3({:e}, {:e}, 0)", c.v0 * c.incidence.cos(), c.v0 * c.incidence.sin());
            let _ = writeln!(s, "ig2 = [Ig2_Wall_Sphere_ScGeom(hertzian={})]", if hertzian { "True" } else { "False" });
        }
    }
    let _ = writeln!(s, "O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]), InteractionLoop(ig2, [Ip2_FrictMat_FrictMat_MindlinPhys({})], [Law2_ScGeom_MindlinPhys_Mindlin()]), NewtonIntegrator(damping=0, gravity=(0, 0, 0))]", if c.restitution < 1.0 { format!("betan={:e}", damping_ratio(c.restitution)) } else { String::new() });
    let _ = writeln!(s, "O.dt = DT");
    let _ = writeln!(s, "with open({out:?}, 'w') as f:\n    f.write('step,x0,x1,v0,v1,f0,vy0,wz0\\n')\n    for k in range(N):");
    let _ = writeln!(s, "        O.step()\n        A, B = O.bodies[a].state, O.bodies[b].state");
    let _ = writeln!(s, "        f.write('%d,%r,%r,%r,%r,%r,%r,%r\\n' % (k + 1, A.pos[0], B.pos[0], A.vel[0], B.vel[0], O.forces.f(a)[0], A.vel[1], A.angVel[2]))");
    s
}

fn liggghts_deck(c: &ImpactCase, dt: f64, out: &str) -> String {
    let mut s = String::new();
    let g = c.gap(dt);
    let box_half = 3.0 * c.radius;
    let _ = writeln!(s, "# Generated by curvdem-harness; do not edit.\nunits si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\nhard_particles yes");
    let _ = writeln!(s, "region box block {:e} {:e} {:e} {:e} {:e} {:e} units box\ncreate_box 2 box", -box_half, box_half, -box_half, box_half, -box_half, box_half);
    let _ = writeln!(s, "neighbor {:e} bin\nneigh_modify delay 0", 0.1 * c.radius);
    let wall_e = if c.kind == Kind::SphereWall { c.wall_young } else { c.young };
    let _ = writeln!(s, "fix m1 all property/global youngsModulus peratomtype {:e} {wall_e:e}", c.young);
    let _ = writeln!(s, "fix m2 all property/global poissonsRatio peratomtype {:e} {:e}", c.poisson, c.poisson);
    let e = c.restitution;
    let _ = writeln!(s, "fix m3 all property/global coefficientRestitution peratomtypepair 2 {e:e} {e:e} {e:e} {e:e}");
    let m = c.mu;
    let _ = writeln!(s, "fix m4 all property/global coefficientFriction peratomtypepair 2 {m:e} {m:e} {m:e} {m:e}");
    let _ = writeln!(s, "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep {dt:e}");
    match c.kind {
        Kind::SphereSphere => {
            let _ = writeln!(s, "create_atoms 1 single {:e} 0 0 units box\ncreate_atoms 1 single {:e} 0 0 units box", -c.radius - g / 2.0, c.radius + g / 2.0);
            let _ = writeln!(s, "set atom * diameter {:e} density {:e}", 2.0 * c.radius, c.density);
            let _ = writeln!(s, "group g1 id 1\ngroup g2 id 2\nvelocity g1 set {:e} 0 0 units box\nvelocity g2 set {:e} 0 0 units box", c.v0 / 2.0, -c.v0 / 2.0);
        }
        Kind::SphereWall => {
            let _ = writeln!(s, "fix w all wall/gran model hertz tangential history primitive type 2 xplane 0");
            let _ = writeln!(s, "create_atoms 1 single {:e} 0 0 units box", -c.radius - g);
            let _ = writeln!(s, "set atom * diameter {:e} density {:e}", 2.0 * c.radius, c.density);
            let _ = writeln!(s, "velocity all set {:e} {:e} 0 units box", c.v0 * c.incidence.cos(), c.v0 * c.incidence.sin());
        }
    }
    let _ = writeln!(s, "fix i all nve/sphere");
    let _ = writeln!(s, "dump d all custom 1 {out} id x vx fx vy omegaz\ndump_modify d format \"%d %.17g %.17g %.17g %.17g %.17g\"\nrun {}", c.steps(dt));
    s
}

fn parse_yade(text: &str) -> Result<Vec<ImpactSample>, String> {
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(str::parse).collect::<Result<_, _>>().map_err(|e| format!("yade impact row `{l}`: {e}"))?;
            if v.len() != 8 {
                return Err(format!("yade impact row `{l}`: expected 8 columns"));
            }
            Ok(ImpactSample { x0: v[1], x1: v[2], v0: v[3], v1: v[4], f0: v[5], vy0: v[6], wz0: v[7] })
        })
        .collect()
}

fn parse_liggghts(text: &str, n_atoms: usize) -> Result<Vec<ImpactSample>, String> {
    let mut out: Vec<(u64, ImpactSample)> = Vec::new();
    let mut lines = text.lines();
    while let Some(l) = lines.next() {
        if !l.starts_with("ITEM: TIMESTEP") {
            continue;
        }
        let step: u64 = lines.next().ok_or("dump truncated")?.trim().parse().map_err(|e| format!("dump step: {e}"))?;
        for _ in 0..6 {
            lines.next();
        }
        let head = lines.next().ok_or("dump truncated")?;
        if !head.starts_with("ITEM: ATOMS id x vx fx vy omegaz") {
            return Err(format!("dump: unexpected columns `{head}`"));
        }
        let mut rows = [[0.0; 5]; 2];
        for _ in 0..n_atoms {
            let r = lines.next().ok_or("dump truncated")?;
            let v: Vec<f64> = r.split_whitespace().map(str::parse).collect::<Result<_, _>>().map_err(|e| format!("dump row `{r}`: {e}"))?;
            let id = v[0] as usize;
            if v.len() != 6 || !(1..=2).contains(&id) {
                return Err(format!("dump row `{r}`: bad row"));
            }
            rows[id - 1] = [v[1], v[2], v[3], v[4], v[5]];
        }
        if step > 0 && out.last().map_or(true, |(k, _)| *k != step) {
            out.push((step, ImpactSample { x0: rows[0][0], x1: rows[1][0], v0: rows[0][1], v1: rows[1][1], f0: rows[0][2], vy0: rows[0][3], wz0: rows[0][4] }));
        }
    }
    Ok(out.into_iter().map(|(_, s)| s).collect())
}

fn run_code(dir: &Path, c: &ImpactCase, code: &str, dt: f64, tag: &str) -> Result<(Measured, f64), String> {
    run_code_curve(dir, c, code, dt, tag).map(|(m, s, _)| (m, s))
}

/// As [`run_code`], also returning the normal force on sphere 0 against time, (s, N).
fn run_code_curve(dir: &Path, c: &ImpactCase, code: &str, dt: f64, tag: &str) -> Result<(Measured, f64, Vec<(f64, f64)>), String> {
    let stem = format!("{}_{code}_{tag}", c.name);
    let (secs, samples) = if code == "curvdem" {
        crate::curvdem_run::run_impact(c, dt)?
    } else if code == "liggghts" {
        let out = format!("{stem}.dump");
        let file = format!("{stem}.in");
        std::fs::write(dir.join(&file), liggghts_deck(c, dt, &out)).map_err(|e| e.to_string())?;
        let secs = run_logged("liggghts", &["-in", &file, "-log", "none"], dir, &format!("{stem}.log"))?;
        let text = std::fs::read_to_string(dir.join(&out)).map_err(|e| format!("{out}: {e}"))?;
        (secs, parse_liggghts(&text, if c.kind == Kind::SphereSphere { 2 } else { 1 })?)
    } else {
        let out = format!("{stem}.csv");
        let py = format!("{stem}.py");
        std::fs::write(dir.join(&py), yade_script(c, dt, code == "yade", &out)).map_err(|e| e.to_string())?;
        let secs = run_logged("yade", &["-n", "-x", &py], dir, &format!("{stem}.log"))?;
        let text = std::fs::read_to_string(dir.join(&out)).map_err(|e| format!("{out}: {e}"))?;
        (secs, parse_yade(&text)?)
    };
    let curve = samples.iter().enumerate().map(|(k, p)| ((k + 1) as f64 * dt, -p.f0)).collect();
    Ok((measure(c, dt, &samples).map_err(|e| format!("{stem}: {e}"))?, secs, curve))
}

/// Results of case 2.
#[derive(Default)]
pub struct Case2 {
    /// Checked quantities.
    pub checks: Vec<Check>,
    /// Informational differences (YADE's default wall R* = r/2).
    pub differences: Vec<Difference>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall time per run, s.
    pub wall: Vec<(String, f64)>,
}

const DT_REASON: &str = "error at dt/2 within 2× the change from halving dt, plus 1e-11 rounding (impact::HALVING_FACTOR)";

/// Runs case 2 into `dir`; `quick` uses ~100 steps per contact, the full run ~400.
pub fn run(dir: &Path, quick: bool) -> Case2 {
    let mut res = Case2::default();
    let per_contact = if quick { 100.0 } else { 400.0 };
    let _ = writeln!(res.markdown, "## Case 2: elastic normal impacts (Chung & Ooi 2011, tests 1–2)\n");
    let _ = writeln!(res.markdown, "dt = tc/{per_contact} and dt/2. Relative errors against Hertz theory at dt / at dt/2. `yade` uses `Ig2_Wall_Sphere_ScGeom(hertzian=True)` (R* = r); `yade-default` the default wall geometry, compared with theory at R* = r/2.\n");
    let _ = writeln!(res.markdown, "| case | code | quantity | theory | err (dt) | err (dt/2) | tol | pass |\n|---|---|---|---|---|---|---|---|");
    let mut overlay: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for c in chung_ooi_cases() {
        let mut codes = vec!["yade", "liggghts"];
        if c.kind == Kind::SphereWall {
            codes.push("yade-default");
        }
        // sphere–wall impacts use curvdem's Hertz–Mindlin walls (R* = r)
        codes.push("curvdem");
        for code in codes {
            let half_r = code == "yade-default";
            let th = c.theory(half_r);
            let dt = th.t_c / per_contact;
            let runs = (run_code(dir, &c, code, dt, "dt"), run_code_curve(dir, &c, code, dt / 2.0, "dt2"));
            let (m1, m2) = match runs {
                (Ok(a), Ok(b)) => {
                    if c.name == "T1_glass" {
                        overlay.push((code.to_string(), b.2.clone()));
                    }
                    res.wall.push((format!("{} {code} dt", c.name), a.1));
                    res.wall.push((format!("{} {code} dt/2", c.name), b.1));
                    (a.0, b.0)
                }
                (Err(e), _) | (_, Err(e)) => {
                    res.errors.push(format!("{} / {code}: {e}", c.name));
                    continue;
                }
            };
            for (q, t, a, b) in [("Fmax", th.f_max, m1.f_max, m2.f_max), ("δmax", th.delta_max, m1.delta_max, m2.delta_max), ("tc", th.t_c, m1.t_c, m2.t_c), ("e", 1.0, m1.e, m2.e)] {
                let (e1, e2) = (((a - t) / t).abs(), ((b - t) / t).abs());
                let tol = HALVING_FACTOR * ((a - b) / t).abs() + IMPACT_FLOOR_REL;
                let chk = Check { case: c.name.into(), code: code.into(), quantity: format!("{q} rel err at dt/2"), value: e2, tol, reason: DT_REASON };
                let _ = writeln!(res.markdown, "| {} | {code} | {q} | {t:.6e} | {e1:.2e} | {e2:.2e} | {tol:.1e} | {} |", c.name, if chk.pass() { "yes" } else { "**NO**" });
                res.checks.push(chk);
                if code == "yade-default" {
                    let tr = match q { "Fmax" => c.theory(false).f_max, "δmax" => c.theory(false).delta_max, "tc" => c.theory(false).t_c, _ => 1.0 };
                    res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: format!("{q}, Hertz theory with R* = r"), max_rel: ((b - tr) / tr).abs() });
                }
            }
        }
    }
    if let Some(c) = chung_ooi_cases().first() {
        // Hertz theory curve by the reference integration of x'' = −x^{3/2} in physical units
        let th = c.theory(false);
        let (l, t_scale) = (th.delta_max / (1.25f64).powf(0.4), th.delta_max / (1.25f64).powf(0.4) / c.v0);
        let k = th.f_max / th.delta_max.powf(1.5);
        let (mut x, mut v, h) = (0.0f64, 1.0f64, 1e-3);
        let mut pts = Vec::new();
        let t_in = overlay.first().and_then(|(_, p)| p.iter().position(|q| q.1 > 0.0)).map_or(0.0, |i| overlay[0].1[i.saturating_sub(1)].0);
        let mut tau = 0.0;
        while !(x < 0.0 && v < 0.0) {
            pts.push((t_in + tau * t_scale, k * (x.max(0.0) * l).powf(1.5)));
            let acc = |x: f64| -x.max(0.0).powf(1.5);
            let (k1x, k1v) = (v, acc(x));
            let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x));
            let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x));
            let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            tau += h;
        }
        overlay.push(("Hertz theory (contact start aligned)".into(), pts));
    }
    let series: Vec<(&str, Vec<(f64, f64)>)> = overlay.iter().map(|(l, p)| (l.as_str(), p.clone())).collect();
    let _ = std::fs::write(dir.join("impact_T1_glass.svg"), crate::svg::line_chart("Chung & Ooi test 1 (glass): normal force, dt/2", "t (s)", "Fn (N)", &series));
    let _ = writeln!(res.markdown, "\n![impact](impact_T1_glass.svg)\n");
    restitution(dir, quick, per_contact, &mut res);
    oblique(dir, quick, per_contact, &mut res);
    res
}

const SLIDE_REASON: &str = "gross-sliding limit (closed form, measured e; spin with the code's lever arm r − kδ to first order, (δ/r)² model term): error at dt/2 within 2× the halving change, plus 1e-11";

/// Chung & Ooi test 4: oblique impacts. Above the gross-sliding angle (tan θ ≥ 7μ) the codes
/// are checked against [`gross_sliding`]; below it the result depends on the tangential model
/// and the codes are compared with each other.
fn oblique(dir: &Path, quick: bool, per_contact: f64, res: &mut Case2) {
    let angles: &[f64] = if quick { &[10.0, 45.0, 70.0] } else { &[2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 45.0, 60.0, 70.0, 80.0] };
    let _ = writeln!(res.markdown, "### Oblique impacts (Chung & Ooi test 4)\n");
    let _ = writeln!(res.markdown, "Gross sliding for tan θ ≥ 7μ (θ ≥ {:.1}°): et = 1 − μ(1 + e)/tan θ, ω r = (5/2) μ (1 + e) vn (1 − k c δmax/r) with the code's lever arm r − kδ (YADE k = 1, LIGGGHTS k = 1/2, curvdem k = 1) and c = 0.8176 (`impact::force_weighted_overlap`).\n", (7.0f64 * 0.092).atan().to_degrees());
    let _ = writeln!(res.markdown, "| case | code | et (dt/2) | et theory | ω r (dt/2), m/s | ω r theory | err et | err ω | tol et | tol ω | pass |\n|---|---|---|---|---|---|---|---|---|---|---|");
    let cw = force_weighted_overlap(1e-5);
    let mut svg_pts: Vec<(String, Vec<(f64, f64)>)> = vec![("yade".into(), vec![]), ("liggghts".into(), vec![]), ("curvdem".into(), vec![]), ("gross sliding".into(), vec![])];
    for c in chung_ooi_test4(angles) {
        let vn = c.v0 * c.incidence.cos();
        let vt = c.v0 * c.incidence.sin();
        let dt = c.theory(false).t_c / per_contact;
        let sliding = vt / vn >= 3.5 * c.mu * 2.0;
        let mut ets = Vec::new();
        for (ci, code) in ["yade", "liggghts", "curvdem"].into_iter().enumerate() {
            let (m1, m2) = match (run_code(dir, &c, code, dt, "dt"), run_code(dir, &c, code, dt / 2.0, "dt2")) {
                (Ok(a), Ok(b)) => {
                    res.wall.push((format!("{} {code} dt", c.name), a.1));
                    res.wall.push((format!("{} {code} dt/2", c.name), b.1));
                    (a.0, b.0)
                }
                (Err(e), _) | (_, Err(e)) => {
                    res.errors.push(format!("{} / {code}: {e}", c.name));
                    continue;
                }
            };
            let et = m2.vt_out / vt;
            let wr = m2.w_out.abs() * c.radius;
            ets.push(et);
            svg_pts[ci].1.push((c.incidence.to_degrees(), et));
            if sliding {
                let arm = 1.0 - wall_arm_k(code) * cw * c.theory(false).delta_max / c.radius;
                let (vt_th, wr_th) = gross_sliding(vn, vt, c.mu, m2.e);
                let (vt_th1, wr_th1) = gross_sliding(vn, vt, c.mu, m1.e);
                res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: "ω r, gross sliding with lever arm r".into(), max_rel: (wr - wr_th).abs() / wr_th });
                let (wr_th, wr_th1) = (wr_th * arm, wr_th1 * arm);
                let et_th = vt_th / vt;
                let e_et = (et - et_th).abs() / et_th;
                let e_w = (wr - wr_th).abs() / wr_th;
                let tol_et = HALVING_FACTOR * ((m1.vt_out - vt_th1) - (m2.vt_out - vt_th)).abs() / vt_th + IMPACT_FLOOR_REL;
                let tol_w = HALVING_FACTOR * ((m1.w_out.abs() * c.radius - wr_th1) - (wr - wr_th)).abs() / wr_th + arm_model_tol(&c) + IMPACT_FLOOR_REL;
                let a = Check { case: c.name.into(), code: code.into(), quantity: "et vs gross sliding at dt/2".into(), value: e_et, tol: tol_et, reason: SLIDE_REASON };
                let b = Check { case: c.name.into(), code: code.into(), quantity: "ω r vs gross sliding at dt/2".into(), value: e_w, tol: tol_w, reason: SLIDE_REASON };
                let ok = a.pass() && b.pass();
                let _ = writeln!(res.markdown, "| {} | {code} | {et:.8} | {et_th:.8} | {wr:.8} | {wr_th:.8} | {e_et:.2e} | {e_w:.2e} | {tol_et:.1e} | {tol_w:.1e} | {} |", c.name, if ok { "yes" } else { "**NO**" });
                res.checks.push(a);
                res.checks.push(b);
                if ci == 0 {
                    svg_pts[3].1.push((c.incidence.to_degrees(), et_th));
                }
            } else {
                let _ = writeln!(res.markdown, "| {} | {code} | {et:.8} | (sticking) | {wr:.8} | - | - | - | - | - | - |", c.name);
            }
        }
        if ets.len() >= 2 {
            res.differences.push(Difference { case: c.name.into(), code: "yade vs liggghts".into(), definition: "tangential restitution et".into(), max_rel: (ets[0] - ets[1]).abs() / ets[1].abs() });
        }
        if ets.len() == 3 {
            res.differences.push(Difference { case: c.name.into(), code: "curvdem vs yade".into(), definition: "tangential restitution et".into(), max_rel: (ets[2] - ets[0]).abs() / ets[0].abs() });
        }
    }
    let _ = writeln!(res.markdown, "\n![oblique](oblique_et.svg)\n");
    let series: Vec<(&str, Vec<(f64, f64)>)> = svg_pts.iter().map(|(l, p)| (&l[..], p.clone())).collect();
    let _ = std::fs::write(dir.join("oblique_et.svg"), crate::svg::line_chart("Chung & Ooi test 4: tangential restitution", "incidence angle (deg)", "et = vt_out/vt_in", &series));
}


/// With damping the contact ends inside a step (when the overlap, or with YADE's clamp the
/// force, crosses zero) and the rebound velocity carries an O(dt/tc) error whose sign varies
/// with dt, so halving alone can underestimate it: `0.1 · dt/tc` bounds it (measured ≤ 0.054 ·
/// dt/tc over e = 0.1 … 0.9 at dt = tc/400 and tc/800).
pub const SEPARATION_SAMPLING_K: f64 = 0.1;

const E_REASON: &str = "error at dt/2 within 2× the change from halving dt, plus the reference's step error, plus 0.1·(dt/2)/tc for the separation inside a step (impact::SEPARATION_SAMPLING_K)";

/// Chung & Ooi test 3: restitution with damping, each code against the damped-Hertz reference
/// for its documented damping force (the same force in all three codes, see `damping_ratio`).
fn restitution(dir: &Path, quick: bool, per_contact: f64, res: &mut Case2) {
    let es: &[f64] = if quick { &[0.5, 0.9] } else { &[0.1, 0.3, 0.5, 0.7, 0.9] };
    let _ = writeln!(res.markdown, "### Restitution with damping (Chung & Ooi test 3)\n");
    let _ = writeln!(res.markdown, "Reference: RK4 of the dimensionless damped Hertz impact (`impact::restitution_reference`), step h and h/2 (difference = its error), without and with the no-attraction clamp.\n");
    let _ = writeln!(res.markdown, "| case | code | e input | e ref (unclamped) | e ref (clamped) | e (dt) | e (dt/2) | err (dt/2) | tol | pass |\n|---|---|---|---|---|---|---|---|---|---|");
    for c in chung_ooi_test3(es) {
        let b = damping_ratio(c.restitution);
        let r1 = restitution_reference(b, false, RESTITUTION_REF_STEP);
        let r2 = restitution_reference(b, false, RESTITUTION_REF_STEP / 2.0);
        let rc1 = restitution_reference(b, true, RESTITUTION_REF_STEP);
        let rc = restitution_reference(b, true, RESTITUTION_REF_STEP / 2.0);
        let dt = c.theory(false).t_c / per_contact;
        for code in ["yade", "liggghts", "curvdem"] {
            let (m1, m2) = match (run_code(dir, &c, code, dt, "dt"), run_code(dir, &c, code, dt / 2.0, "dt2")) {
                (Ok(a), Ok(b)) => {
                    res.wall.push((format!("{} {code} dt", c.name), a.1));
                    res.wall.push((format!("{} {code} dt/2", c.name), b.1));
                    (a.0, b.0)
                }
                (Err(e), _) | (_, Err(e)) => {
                    res.errors.push(format!("{} / {code}: {e}", c.name));
                    continue;
                }
            };
            // YADE's Mindlin law never lets the normal force become attractive (measured: it
            // matches the clamped reference); LIGGGHTS' `model hertz` does (no `limitForce`),
            // and so does curvdem (the total normal force is not clipped, `law::damping`).
            let (rf, ref_err, label) = if code == "yade" { (rc, (rc1 - rc).abs(), "clamped") } else { (r2, (r1 - r2).abs(), "unclamped") };
            let err = (m2.e - rf).abs();
            let tol = HALVING_FACTOR * (m1.e - m2.e).abs() + ref_err + SEPARATION_SAMPLING_K * dt / 2.0 / c.theory(false).t_c + IMPACT_FLOOR_REL;
            let chk = Check { case: c.name.into(), code: code.into(), quantity: format!("e vs damped-Hertz reference ({label}) at dt/2"), value: err, tol, reason: E_REASON };
            let _ = writeln!(res.markdown, "| {} | {code} | {} | {r2:.8} | {rc:.8} | {:.8} | {:.8} | {err:.2e} | {tol:.1e} | {} |", c.name, c.restitution, m1.e, m2.e, if chk.pass() { "yes" } else { "**NO**" });
            res.checks.push(chk);
            res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: "e = input coefficientRestitution".into(), max_rel: (m2.e - c.restitution).abs() / c.restitution });
        }
    }
    res.markdown.push('\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_theory_at_half_radius_differs_by_the_radius_scaling() {
        // δmax ∝ R*^{-1/5}, Fmax ∝ R*^{1/5}·… : halving R* raises δmax by 2^{1/5}.
        let c = &chung_ooi_cases()[2];
        let ratio = c.theory(true).delta_max / c.theory(false).delta_max;
        assert!((ratio - 2f64.powf(0.2)).abs() < crate::tol::CLOSED_FORM_REL * 10.0, "{ratio}");
    }
}

#[cfg(test)]
mod reference_tests {
    use super::*;
    use crate::tol::RK4_REFERENCE_ABS;

    /// `c = B(7/5, 1/2)/2` (the phase-plane integral of the elastic Hertz impact in Beta
    /// functions), 30-digit mpmath value.
    const C_BETA: f64 = 0.817_576_440_090_195_738;

    #[test]
    fn force_weighted_overlap_matches_beta_function() {
        let c = force_weighted_overlap(RESTITUTION_REF_STEP);
        assert!((c - C_BETA).abs() < RK4_REFERENCE_ABS, "{c}");
    }

    #[test]
    fn unclamped_liggghts_damping_restores_its_input_restitution() {
        // identity measured by the cross-check and used to read LIGGGHTS' definition: with
        // β = −ln e/√(ln²e + π²) and the √(5/6) factor, the unclamped damped Hertz impact
        // rebounds with exactly e.
        for e in [0.2, 0.5, 0.8, 0.95] {
            let r = restitution_reference(damping_ratio(e), false, RESTITUTION_REF_STEP);
            assert!((r - e).abs() < RK4_REFERENCE_ABS, "e = {e}: {r}");
        }
    }

    #[test]
    fn clamping_raises_restitution_and_vanishes_without_damping() {
        let b = damping_ratio(0.5);
        assert!(restitution_reference(b, true, RESTITUTION_REF_STEP) > restitution_reference(b, false, RESTITUTION_REF_STEP));
        let e = restitution_reference(0.0, true, RESTITUTION_REF_STEP);
        assert!((e - 1.0).abs() < RK4_REFERENCE_ABS, "{e}");
    }

    #[test]
    fn gross_sliding_limit_is_the_coulomb_impulse() {
        // vt loses μ(1+e)vn = 0.4; the spin gains ω r = (5/2)μ(1+e)vn = 1 (I = 2/5 m r²)
        let (vt, wr) = gross_sliding(2.0, 3.0, 0.1, 1.0);
        assert!((3.0 - vt - 0.4).abs() < crate::tol::CLOSED_FORM_REL && (wr - 1.0).abs() < crate::tol::CLOSED_FORM_REL);
    }
}
