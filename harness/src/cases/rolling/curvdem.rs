//! Case 5 in the curvdem DEM loop: one sphere on the Hertz–Mindlin floor (box wall 4, z = 0)
//! with [`RollingResistance::Epsd2`].

use crate::error::Result;
use super::spec::{RollingRun, Sample, DENSITY, DT, MU_R, POISSON, RADIUS, YOUNG};
use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, RollingResistance, WallLaw};
use curvdem_kernels::linalg::Vec3;
use curvdem_kernels::phys::ElasticMaterial;
use std::time::Instant;
use crate::perturb::Perturbation;

/// Runs `run` in curvdem: Hertz–Mindlin of `G = E/(2(1 + ν))` for the sphere and the floor,
/// the floor's friction `run.friction`, μr = [`MU_R`], local and viscous damping off, the
/// sphere at its static overlap. Returns the wall time and a sample every `run.every` steps.
/// curvdem's inputs are read through `pert` (the perturbation study).
pub(crate) fn run(run: &RollingRun, pert: Perturbation) -> Result<(f64, Vec<Sample>)> {
    let t0 = Instant::now();
    let mat = ElasticMaterial::new(YOUNG / (2.0 * (1.0 + POISSON)), POISSON)?;
    let [gx, gy, gz] = run.gravity();
    let p = pert.params(Params {
        model: ContactLaw::hertz_mindlin(mat),
        wall: WallLaw::HertzMindlin { wall: mat, friction: run.friction },
        rolling: RollingResistance::Epsd2 { coefficient: MU_R },
        local_damping: 0.0,
        normal_damping: 0.0,
        gravity: Vec3::new(gx, gy, gz),
        record_contacts: false,
        ..Params::default()
    });
    let l = 0.5;
    let mut w = World::new(p, Vec3::new(-l, -l, 0.0), Vec3::new(l, l, l))?;
    let mut s = ParticleSpec::sphere(RADIUS, Vec3::new(0.0, 0.0, RADIUS - run.overlap()), DENSITY)?;
    s.velocity = Vec3::new(0.0, run.v0, 0.0);
    s.angular_velocity = Vec3::new(run.omega0, 0.0, 0.0);
    w.add_particle(s)?;
    w.set_dt(DT, false)?;
    let mut out = Vec::with_capacity(run.steps / run.every + 1);
    for k in 1..=run.steps {
        w.step(1)?;
        if k % run.every == 0 {
            let (p, v, om) = (w.positions()[0], w.velocities()[0], w.angular_velocities()[0]);
            out.push(Sample { t: k as f64 * DT, y: p.y, vy: v.y, wx: om.x });
        }
    }
    Ok((t0.elapsed().as_secs_f64(), out))
}
