//! Case 1 in the curvdem DEM loop (`curvdem_kernels::dem::World`).
//!
//! Kinematic driving: the loop has no prescribed-motion bodies, so the two spheres get a mass
//! and moments of inertia of 1e30 (kg, kg m²): contact forces of at most ~30 N change their
//! velocities by < 1e-36 m/s per step, far below every compared digit, and the leapfrog moves
//! them along the prescribed stages. Local and normal damping are off.

use crate::error::Result;
use super::spec::{PathCase, SweepCase};
use crate::trace::{PairSample, Trace};
use curvdem_kernels::dem::{Params, ParticleSpec, World};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::linalg::Vec3;
use std::time::Instant;
use curvdem_kernels::law::ContactLaw;
use crate::perturb::Perturbation;

/// Mass and inertia of a kinematically driven sphere.
const DRIVEN_MASS: f64 = 1e30;

fn params(model: &ContactLaw, mu: f64, history: TangentialHistory, pert: Perturbation) -> Params {
    pert.params(Params {
        model: *model,
        friction: mu,
        local_damping: 0.0,
        normal_damping: 0.0,
        history,
        record_contacts: true,
        ..Params::default()
    })
}

fn driven_sphere(r: f64, x: f64, y: f64) -> Result<ParticleSpec> {
    let mut p = ParticleSpec::sphere(r, Vec3::new(x, y, 0.0), 1.0)?;
    p.mass = DRIVEN_MASS;
    p.inertia = Vec3::splat(DRIVEN_MASS);
    Ok(p)
}

fn world(model: &ContactLaw, mu: f64, history: TangentialHistory, pert: Perturbation, half: f64) -> Result<World> {
    Ok(World::new(params(model, mu, history, pert), Vec3::splat(-half), Vec3::splat(half))?)
}

fn sample(w: &World) -> PairSample {
    match w.contacts().first() {
        Some(c) => PairSample { delta: c.delta, fn_: (c.normal * c.fn_).x, ft: c.fs.y, kn: None, ks: Some(c.ks) },
        None => PairSample { delta: 0.0, fn_: 0.0, ft: 0.0, kn: None, ks: None },
    }
}

/// The sweep: one world per overlap, one step with the spin of [`SweepCase::omega`].
pub fn run_sweep(c: &SweepCase, history: TangentialHistory) -> Result<Trace> {
    run_sweep_with(c, history, Perturbation::None)
}

/// [`run_sweep`] with curvdem's inputs read through `pert` (the perturbation study).
pub fn run_sweep_with(c: &SweepCase, history: TangentialHistory, pert: Perturbation) -> Result<Trace> {
    let t0 = Instant::now();
    let mut samples = Vec::new();
    for (i, &d) in c.deltas.iter().enumerate() {
        let mut w = world(&c.model, c.mu, history, pert, 0.01)?;
        w.add_particle(driven_sphere(c.r1, 0.0, 0.0)?)?;
        let b = w.add_particle(driven_sphere(c.r2, c.r1 + c.r2 - d, 0.0)?)?;
        w.set_velocity(b, Vec3::ZERO, Vec3::new(0.0, 0.0, c.omega(i)))?;
        w.set_dt(c.dt, true)?;
        w.step(1)?;
        samples.push(sample(&w));
    }
    Ok(Trace { samples, wall_seconds: t0.elapsed().as_secs_f64() })
}

/// The tangential path with the given history mode; one sample per step.
pub fn run_path(c: &PathCase, history: TangentialHistory) -> Result<Trace> {
    run_path_with(c, history, Perturbation::None)
}

/// [`run_path`] with curvdem's inputs read through `pert` (the perturbation study).
pub fn run_path_with(c: &PathCase, history: TangentialHistory, pert: Perturbation) -> Result<Trace> {
    let t0 = Instant::now();
    let mut w = world(&c.model, c.mu, history, pert, 0.01)?;
    let a = w.add_particle(driven_sphere(c.r1, 0.0, 0.0)?)?;
    let b = w.add_particle(driven_sphere(c.r2, c.r1 + c.r2 - c.delta0, 0.0)?)?;
    w.set_dt(c.dt, true)?;
    let mut samples = Vec::new();
    for st in &c.stages {
        w.set_velocity(a, Vec3::new(st.v1, 0.0, 0.0), Vec3::ZERO)?;
        w.set_velocity(b, Vec3::ZERO, Vec3::new(0.0, 0.0, st.omega2))?;
        for _ in 0..st.steps {
            w.step(1)?;
            samples.push(sample(&w));
        }
    }
    Ok(Trace { samples, wall_seconds: t0.elapsed().as_secs_f64() })
}
