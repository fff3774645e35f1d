//! Case 4 in the curvdem DEM loop: the lattice in a box of Hertz–Mindlin walls, timed around
//! `World::step`.

use crate::error::Result;
use super::spec::{material, walls, Cost, D, DENSITY};
use curvdem_kernels::dem::{Params, ParticleSpec, World};
use curvdem_kernels::linalg::Vec3;
use std::time::Instant;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use crate::perturb::Perturbation;

/// The time step of the case for all codes: a quarter of the Rayleigh-type critical step of the
/// curvdem loop for one sphere of the lattice.
pub(super) fn time_step() -> Result<f64> {
    let mut w = World::new(Params { model: ContactLaw::hertz_mindlin(material()), ..Params::default() }, Vec3::splat(-1.0), Vec3::splat(1.0))?;
    let _ = w.add_particle(ParticleSpec::sphere(D / 2.0, Vec3::ZERO, DENSITY).expect("valid sphere"));
    Ok(0.25 * w.critical_timestep())
}

/// Steps the lattice `steps` times after 10 warm-up steps, timing the `steps`; curvdem's inputs
/// are read through `pert` (the perturbation study; the time step is the unperturbed one).
pub(super) fn run(p: &[[f64; 3]], dt: f64, steps: usize, pert: Perturbation) -> Result<Cost> {
    let params = pert.params(Params { model: ContactLaw::hertz_mindlin(material()), friction: 0.5, local_damping: 0.0, wall: WallLaw::HertzMindlin { wall: material(), friction: 0.5 }, ..Params::default() });
    let (lo, hi) = walls(p);
    let mut w = World::new(params, Vec3::new(lo[0], lo[1], lo[2]), Vec3::new(hi[0], hi[1], hi[2]))?;
    for x in p {
        w.add_particle(ParticleSpec::sphere(D / 2.0, Vec3::new(x[0], x[1], x[2]), DENSITY)?)?;
    }
    w.set_dt(dt, false)?;
    w.step(10)?;
    let t0 = Instant::now();
    w.step(steps as u64)?;
    let seconds = t0.elapsed().as_secs_f64();
    Ok(Cost { code: "curvdem".into(), particles: p.len(), contacts: w.contacts().len(), steps, seconds })
}

