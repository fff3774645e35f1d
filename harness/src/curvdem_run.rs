//! The curvdem side of the cross-check: the same cases run in the curvdem DEM loop
//! (`curvdem_kernels::dem::World`).
//!
//! Kinematic driving (case 1): the loop has no prescribed-motion bodies, so the two spheres get
//! a mass and moments of inertia of 1e30 (kg, kg m²): contact forces of at most ~30 N change
//! their velocities by < 1e-36 m/s per step, far below every compared digit, and the leapfrog
//! moves them along the prescribed stages. Local and normal damping are off.

use crate::case::{ContactModel, PathCase, SweepCase};
use crate::trace::{PairSample, Trace};
use curvdem_kernels::dem::{Params, ParticleSpec, WallControl, World};
use curvdem_kernels::law::{ContactLaw as DemModel, WallLaw};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::linalg::Vec3;
use std::time::Instant;

/// Mass and inertia of a kinematically driven sphere.
const DRIVEN_MASS: f64 = 1e30;

fn params(model: &ContactModel, mu: f64, history: TangentialHistory) -> Params {
    Params {
        model: match model {
            ContactModel::Hm(m) => DemModel::hertz_mindlin(*m),
            ContactModel::Ls(ls) => DemModel::LinearSpring(*ls),
        },
        friction: mu,
        local_damping: 0.0,
        normal_damping: 0.0,
        history,
        record_contacts: true,
        ..Params::default()
    }
}

fn driven_sphere(r: f64, x: f64, y: f64) -> Result<ParticleSpec, String> {
    let mut p = ParticleSpec::sphere(r, Vec3::new(x, y, 0.0), 1.0).map_err(|e| e.to_string())?;
    p.mass = DRIVEN_MASS;
    p.inertia = Vec3::splat(DRIVEN_MASS);
    Ok(p)
}

fn world(model: &ContactModel, mu: f64, history: TangentialHistory, half: f64) -> Result<World, String> {
    World::new(params(model, mu, history), Vec3::splat(-half), Vec3::splat(half)).map_err(|e| e.to_string())
}

fn sample(w: &World) -> PairSample {
    match w.contacts().first() {
        Some(c) => PairSample { delta: c.delta, fn_: (c.normal * c.fn_).x, ft: c.fs.y, kn: None, ks: Some(c.ks) },
        None => PairSample { delta: 0.0, fn_: 0.0, ft: 0.0, kn: None, ks: None },
    }
}

/// The sweep: one world per overlap, one step with the spin of [`SweepCase::omega`].
pub fn run_sweep(c: &SweepCase, history: TangentialHistory) -> Result<Trace, String> {
    let t0 = Instant::now();
    let mut samples = Vec::new();
    for (i, &d) in c.deltas.iter().enumerate() {
        let mut w = world(&c.model, c.mu, history, 0.01)?;
        w.add_particle(driven_sphere(c.r1, 0.0, 0.0)?).map_err(|e| e.to_string())?;
        let b = w.add_particle(driven_sphere(c.r2, c.r1 + c.r2 - d, 0.0)?).map_err(|e| e.to_string())?;
        w.set_velocity(b, Vec3::ZERO, Vec3::new(0.0, 0.0, c.omega(i))).map_err(|e| e.to_string())?;
        w.set_dt(c.dt, true).map_err(|e| e.to_string())?;
        w.step(1).map_err(|e| e.to_string())?;
        samples.push(sample(&w));
    }
    Ok(Trace { samples, wall_seconds: t0.elapsed().as_secs_f64() })
}

/// The tangential path with the given history mode; one sample per step.
pub fn run_path(c: &PathCase, history: TangentialHistory) -> Result<Trace, String> {
    let t0 = Instant::now();
    let mut w = world(&c.model, c.mu, history, 0.01)?;
    let a = w.add_particle(driven_sphere(c.r1, 0.0, 0.0)?).map_err(|e| e.to_string())?;
    let b = w.add_particle(driven_sphere(c.r2, c.r1 + c.r2 - c.delta0, 0.0)?).map_err(|e| e.to_string())?;
    w.set_dt(c.dt, true).map_err(|e| e.to_string())?;
    let mut samples = Vec::new();
    for st in &c.stages {
        w.set_velocity(a, Vec3::new(st.v1, 0.0, 0.0), Vec3::ZERO).map_err(|e| e.to_string())?;
        w.set_velocity(b, Vec3::ZERO, Vec3::new(0.0, 0.0, st.omega2)).map_err(|e| e.to_string())?;
        for _ in 0..st.steps {
            w.step(1).map_err(|e| e.to_string())?;
            samples.push(sample(&w));
        }
    }
    Ok(Trace { samples, wall_seconds: t0.elapsed().as_secs_f64() })
}

/// An impact of case 2 in the curvdem loop: Hertz–Mindlin with `G = E/(2(1 + ν))`, local
/// damping off, viscous normal damping `normal_damping = impact::damping_ratio(e)` (the
/// documented `c_n = 2 β √(m* kn)` with the tangent `kn`, as YADE's `betan`; the total force
/// is not clipped). Sphere–sphere (test 1): two spheres at ±v0/2, frictionless. Sphere–wall
/// (tests 2–4): the box wall x-max at x = 0 as a [`WallLaw::HertzMindlin`] wall of Young's
/// modulus `wall_young` (R* = r, the wall a half-space) with friction `mu`, the sphere
/// arriving along +x with the tangential speed along +y; the tangential force acts at the
/// contact point on the wall plane (lever arm `r − δ`, `impact::wall_arm_k("curvdem") = 1`).
/// Returns the wall time and the per-step samples (positions and velocities after the step,
/// the normal force of the step on sphere 0).
pub(crate) fn run_impact(c: &crate::impact::ImpactCase, dt: f64) -> Result<(f64, Vec<crate::impact::ImpactSample>), String> {
    if c.kind == crate::impact::Kind::SphereWall {
        return run_wall_impact(c, dt);
    }
    let t0 = Instant::now();
    let g = c.young / (2.0 * (1.0 + c.poisson));
    let mat = curvdem_kernels::phys::ElasticMaterial::new(g, c.poisson).map_err(|e| e.to_string())?;
    let mut w = world(&ContactModel::Hm(mat), 0.0, TangentialHistory::Force, 4.0 * c.radius)?;
    let gap = 4.0 * c.v0 * dt;
    let a = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(-c.radius - gap / 2.0, 0.0, 0.0), c.density).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    let b = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(c.radius + gap / 2.0, 0.0, 0.0), c.density).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    w.set_velocity(a, Vec3::new(c.v0 / 2.0, 0.0, 0.0), Vec3::ZERO).map_err(|e| e.to_string())?;
    w.set_velocity(b, Vec3::new(-c.v0 / 2.0, 0.0, 0.0), Vec3::ZERO).map_err(|e| e.to_string())?;
    w.set_dt(dt, false).map_err(|e| e.to_string())?;
    let n = (1.5 * c.theory(false).t_c / dt) as usize + 12;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        w.step(1).map_err(|e| e.to_string())?;
        // force on sphere 0 = minus the force on sphere 1 (j) of the only contact
        let f0 = w.contacts().first().map_or(0.0, |k| -k.force().x);
        let (p, v, om) = (w.positions(), w.velocities(), w.angular_velocities());
        out.push(crate::impact::ImpactSample { x0: p[a].x, x1: p[b].x, v0: v[a].x, v1: v[b].x, f0, vy0: v[a].y, wz0: om[a].z });
    }
    Ok((t0.elapsed().as_secs_f64(), out))
}

/// The sphere–wall impacts (see [`run_impact`]).
fn run_wall_impact(c: &crate::impact::ImpactCase, dt: f64) -> Result<(f64, Vec<crate::impact::ImpactSample>), String> {
    let t0 = Instant::now();
    let e = |e: curvdem_kernels::Error| e.to_string();
    let mat = |young: f64| curvdem_kernels::phys::ElasticMaterial::new(young / (2.0 * (1.0 + c.poisson)), c.poisson).map_err(e);
    let p = Params {
        model: DemModel::hertz_mindlin(mat(c.young)?),
        wall: WallLaw::HertzMindlin { wall: mat(c.wall_young)?, friction: c.mu },
        friction: 0.0,
        local_damping: 0.0,
        normal_damping: crate::impact::damping_ratio(c.restitution),
        record_contacts: false,
        ..Params::default()
    };
    let l = 4.0 * c.radius;
    let mut w = World::new(p, Vec3::new(-l, -l, -l), Vec3::new(0.0, l, l)).map_err(e)?;
    let (vn, vt) = (c.v0 * c.incidence.cos(), c.v0 * c.incidence.sin());
    let gap = 4.0 * vn * dt;
    let a = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(-c.radius - gap, 0.0, 0.0), c.density).map_err(e)?).map_err(e)?;
    w.set_velocity(a, Vec3::new(vn, vt, 0.0), Vec3::ZERO).map_err(e)?;
    w.set_dt(dt, false).map_err(e)?;
    let n = (1.5 * c.theory(false).t_c.max(c.theory(true).t_c) / dt) as usize + 12;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        w.step(1).map_err(|e| e.to_string())?;
        // wall 1 (x-max): its normal is −x, the force on the sphere −force along x
        let f0 = -w.walls()[1].force;
        let (p, v, om) = (w.positions(), w.velocities(), w.angular_velocities());
        out.push(crate::impact::ImpactSample { x0: p[a].x, x1: 0.0, v0: v[a].x, v1: 0.0, f0, vy0: v[a].y, wz0: om[a].z });
    }
    Ok((t0.elapsed().as_secs_f64(), out))
}

/// The curvdem wall law of case 3, as in YADE and LIGGGHTS: LS1 linear frictionless walls
/// `kn_wall = 2 kn`; HM frictionless Hertz walls of the particle material (R* = r).
pub fn packing_wall_law(model: &crate::packing::Model) -> WallLaw {
    match model {
        crate::packing::Model::Ls(ls) => WallLaw::LinearSpring { kn: crate::packing::Model::ls_wall_kn(ls) },
        crate::packing::Model::Hm(m) => WallLaw::HertzMindlin { wall: *m, friction: 0.0 },
    }
}

/// The packing world of case 3 (walls on the packing's box, friction, local damping, servo).
fn packing_world(p: &crate::packing::Packing, model: &crate::packing::Model) -> Result<World, String> {
    use crate::packing::{Model, DENSITY, FRICTION, LOCAL_DAMPING, SERVO_ALPHA};
    let params = Params {
        model: match model {
            Model::Hm(m) => DemModel::hertz_mindlin(*m),
            Model::Ls(ls) => DemModel::LinearSpring(*ls),
        },
        friction: FRICTION,
        local_damping: LOCAL_DAMPING,
        normal_damping: 0.0,
        history: TangentialHistory::Force,
        wall: packing_wall_law(model),
        servo: curvdem_kernels::dem::ServoParams { alpha: SERVO_ALPHA, max_velocity: crate::packing::SERVO_MAX_VELOCITY, integral: 0.0 },
        record_contacts: true,
        ..Params::default()
    };
    let mut w = World::new(params, Vec3::from_array(p.lo), Vec3::from_array(p.hi)).map_err(|e| e.to_string())?;
    for (c, &r) in p.centres.iter().zip(&p.radii) {
        w.add_particle(ParticleSpec::sphere(r, Vec3::from_array(*c), DENSITY).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    }
    Ok(w)
}

/// The time step of case 3 for all codes: [`crate::packing::DT_FRACTION`] of curvdem's
/// critical step of the packing with this model.
pub fn packing_dt(p: &crate::packing::Packing, model: &crate::packing::Model) -> Result<f64, String> {
    let w = packing_world(p, model)?;
    Ok(crate::packing::DT_FRACTION * w.critical_timestep())
}

fn packing_row(w: &World, phase: crate::packing::Phase, step: u64) -> crate::packing::Row {
    let (lo, hi) = w.box_extent();
    let walls = [lo.x, hi.x, lo.y, hi.y, lo.z, hi.z];
    let forces = core::array::from_fn(|k| w.walls()[k].force);
    let c = w.contacts();
    crate::packing::Row { phase, step, walls, forces, contacts: c.len() as u64, sum_fn: c.iter().map(|k| k.fn_).sum() }
}

/// Steps between updates of the axial wall speed `0.5 ε̇ H` (true strain rate): the height
/// changes by ε̇ Δt ≈ 1e-6 of itself per update.
const AXIAL_UPDATE_STEPS: u64 = 10;

/// Case 3 in the curvdem loop: isotropic kernel servo on all six walls, then the top and
/// bottom walls at the true strain rate and the lateral walls on the servo.
pub fn run_packing(p: &crate::packing::Packing, spec: &crate::packing::RunSpec) -> Result<Vec<crate::packing::Row>, String> {
    use crate::packing::{Phase, CONFINING};
    let mut w = packing_world(p, &spec.model)?;
    w.set_dt(spec.dt, false).map_err(|e| e.to_string())?;
    w.set_isotropic_stress(CONFINING).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    let mut s = 0;
    while s < spec.iso_steps {
        let n = spec.record_every.min(spec.iso_steps - s);
        w.step(n).map_err(|e| e.to_string())?;
        s += n;
        rows.push(packing_row(&w, Phase::Iso, s));
    }
    let mut s = 0;
    rows.push(packing_row(&w, Phase::Axial, 0));
    while s < spec.axial_steps {
        let (lo, hi) = w.box_extent();
        let v = 0.5 * spec.strain_rate * (hi.z - lo.z);
        w.set_wall_control(4, WallControl::Velocity(v)).map_err(|e| e.to_string())?;
        w.set_wall_control(5, WallControl::Velocity(v)).map_err(|e| e.to_string())?;
        let n = AXIAL_UPDATE_STEPS.min(spec.axial_steps - s);
        w.step(n).map_err(|e| e.to_string())?;
        s += n;
        if s % spec.record_every < n || s == spec.axial_steps {
            rows.push(packing_row(&w, Phase::Axial, s));
        }
    }
    Ok(rows)
}
