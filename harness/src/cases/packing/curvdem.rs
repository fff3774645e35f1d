//! Case 3 in the curvdem DEM loop: the packing in a box of six walls (the kernel's wall laws
//! and stress servo), isotropic then axial compression.

use crate::error::Result;
use super::spec::{Packing, Phase, Row, RunSpec, CONFINING, DENSITY, DT_FRACTION, FRICTION, LOCAL_DAMPING, SERVO_ALPHA, SERVO_MAX_VELOCITY};
use curvdem_kernels::dem::{Params, ParticleSpec, WallControl, World};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::linalg::Vec3;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use super::spec::ls_wall_kn;
use crate::perturb::Perturbation;

/// The curvdem wall law of case 3, as in YADE and LIGGGHTS: LS1 linear frictionless walls
/// `kn_wall = 2 kn`; HM frictionless Hertz walls of the particle material (R* = r).
pub fn wall_law(model: &ContactLaw) -> WallLaw {
    match *model {
        ContactLaw::LinearSpring(ls) => WallLaw::LinearSpring { kn: ls_wall_kn(&ls) },
        ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => {
            let m = &ElasticMaterial { shear_modulus, poisson };
            WallLaw::HertzMindlin { wall: *m, friction: 0.0 }
        }
    }
}

/// The packing world of case 3 (walls on the packing's box, friction, local damping, servo),
/// curvdem's inputs read through `pert`.
fn world(p: &Packing, model: &ContactLaw, pert: Perturbation) -> Result<World> {
    let params = pert.params(Params {
        model: *model,
        friction: FRICTION,
        local_damping: LOCAL_DAMPING,
        normal_damping: 0.0,
        history: TangentialHistory::Force,
        wall: wall_law(model),
        servo: curvdem_kernels::dem::ServoParams { alpha: SERVO_ALPHA, max_velocity: SERVO_MAX_VELOCITY, integral: 0.0 },
        record_contacts: true,
        ..Params::default()
    });
    let mut w = World::new(params, Vec3::from_array(p.lo), Vec3::from_array(p.hi))?;
    for (c, &r) in p.centres.iter().zip(&p.radii) {
        w.add_particle(ParticleSpec::sphere(r, Vec3::from_array(*c), DENSITY)?)?;
    }
    Ok(w)
}

/// The time step of case 3 for all codes: [`DT_FRACTION`] of curvdem's
/// critical step of the packing with this model (unperturbed: every code takes this step).
pub fn time_step(p: &Packing, model: &ContactLaw) -> Result<f64> {
    let w = world(p, model, Perturbation::None)?;
    Ok(DT_FRACTION * w.critical_timestep())
}

fn row(w: &World, phase: Phase, step: u64) -> Row {
    let (lo, hi) = w.box_extent();
    let walls = [lo.x, hi.x, lo.y, hi.y, lo.z, hi.z];
    let forces = core::array::from_fn(|k| w.walls()[k].force);
    let c = w.contacts();
    Row { phase, step, walls, forces, contacts: c.len() as u64, sum_fn: c.iter().map(|k| k.fn_).sum() }
}

/// Steps between updates of the axial wall speed `0.5 ε̇ H` (true strain rate): the height
/// changes by ε̇ Δt ≈ 1e-6 of itself per update.
const AXIAL_UPDATE_STEPS: u64 = 10;

/// Case 3 in the curvdem loop: isotropic kernel servo on all six walls, then the top and
/// bottom walls at the true strain rate and the lateral walls on the servo.
pub fn run(p: &Packing, spec: &RunSpec) -> Result<Vec<Row>> {
    run_with(p, spec, Perturbation::None)
}

/// [`run`] with curvdem's inputs read through `pert` (the perturbation study): the law, the
/// wall law and the lateral walls' servo target ([`Perturbation::lateral_servo_target`],
/// [`Perturbation::lateral_servo_target_axial`]).
pub fn run_with(p: &Packing, spec: &RunSpec, pert: Perturbation) -> Result<Vec<Row>> {
    let mut w = world(p, &spec.model, pert)?;
    w.set_dt(spec.dt, false)?;
    w.set_isotropic_stress(CONFINING)?;
    for k in 0..4 {
        w.set_wall_control(k, WallControl::Stress(pert.lateral_servo_target(CONFINING)))?;
    }
    let mut rows = Vec::new();
    let mut s = 0;
    while s < spec.iso_steps {
        let n = spec.record_every.min(spec.iso_steps - s);
        w.step(n)?;
        s += n;
        rows.push(row(&w, Phase::Iso, s));
    }
    let mut s = 0;
    rows.push(row(&w, Phase::Axial, 0));
    for k in 0..4 {
        w.set_wall_control(k, WallControl::Stress(pert.lateral_servo_target_axial(CONFINING)))?;
    }
    while s < spec.axial_steps {
        let (lo, hi) = w.box_extent();
        let v = 0.5 * spec.strain_rate * (hi.z - lo.z);
        w.set_wall_control(4, WallControl::Velocity(v))?;
        w.set_wall_control(5, WallControl::Velocity(v))?;
        let n = AXIAL_UPDATE_STEPS.min(spec.axial_steps - s);
        w.step(n)?;
        s += n;
        if s % spec.record_every < n || s == spec.axial_steps {
            rows.push(row(&w, Phase::Axial, s));
        }
    }
    Ok(rows)
}
