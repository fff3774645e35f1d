//! Case 3 in curvdem: the packing in a box of six walls run by the laboratory's own protocol
//! functions, `curvdem_lab::protocol::consolidate_to` (isotropic servo consolidation, the
//! laboratory's stopping criterion) and `curvdem_lab::protocol::shear` (axisymmetric
//! compression: z walls at the true strain rate `WallControl::StrainRate`, lateral walls on the
//! kernel servo), on the laboratory's `DemRig` — the code that draws the paper's curves.
//!
//! What the case fixes in the laboratory's [`ProtocolConfig`] ([`protocol_config`]): the servo
//! constants that YADE's and LIGGGHTS' servos are given too (α = [`SERVO_ALPHA`], no integral
//! term, |v| ≤ [`SERVO_MAX_VELOCITY`]), the case's strain rate, and records only at the start
//! of shear (the case writes its own rows every `record_every` steps between calls of `shear`,
//! which resumes where it stopped). The time step is the case's `dt` for the whole run (the
//! laboratory's rig would re-derive it from the state when the model is set).

use crate::error::{Error, Result};
use super::spec::{Packing, Phase, Row, RunSpec, CONFINING, DENSITY, DT_FRACTION, FRICTION, LOCAL_DAMPING, SERVO_ALPHA, SERVO_MAX_VELOCITY};
use curvdem_kernels::dem::{Params, ParticleSpec, ServoParams, WallControl, World};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::linalg::Vec3;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_lab::protocol::{self, Loading, ProtocolConfig, Rig, ShearState};
use curvdem_lab::snapshot::Snapshot;
use curvdem_lab::world_rig::DemRig;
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
        servo: ServoParams { alpha: SERVO_ALPHA, max_velocity: SERVO_MAX_VELOCITY, integral: 0.0 },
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

/// Step budget of the consolidation (the laboratory's `iso_max_steps`): ≈ 15× the ≈ 6000
/// steps the quick case's consolidations take, so that a servo that does not settle fails in
/// seconds rather than after the laboratory's 2e6.
pub const ISO_MAX_STEPS: u64 = 100_000;

/// The laboratory's protocol configuration for case 3: the laboratory's defaults (stopping
/// criterion of the consolidation: every wall stress within 1 % of its target and the contact
/// p within 3 % of the wall p at five checks 500 steps apart) with the case's servo constants
/// (α = [`SERVO_ALPHA`], integral gain 0 as YADE's `TriaxialStressController` and the
/// LIGGGHTS deck's P servo, `max_wall_step` such that `|v| ≤` [`SERVO_MAX_VELOCITY`] at `dt`),
/// the case's strain rate, and one record at the start of shear (`record_strain = 1`).
/// `final_strain` (0.5) lies beyond the case's end: the case stops at `axial_steps`, as the
/// other codes do.
pub fn protocol_config(spec: &RunSpec, d50: f64) -> ProtocolConfig {
    ProtocolConfig {
        confining: CONFINING,
        servo_alpha: SERVO_ALPHA,
        servo_integral: 0.0,
        max_wall_step: SERVO_MAX_VELOCITY * spec.dt / d50,
        control_interval: 1,
        iso_max_steps: ISO_MAX_STEPS,
        strain_rate: spec.strain_rate,
        max_shear_steps: spec.axial_steps.max(1),
        final_strain: 0.5,
        record_strain: 1.0,
        record_strain_fine: 1.0,
        fine_until: 0.0,
        ..ProtocolConfig::default()
    }
}

/// The laboratory's rig with the case's fixed time step: setting the contact model keeps `dt`
/// (the laboratory's rig re-derives it from the current state's stiffness).
#[derive(Clone, Debug)]
struct CaseRig {
    rig: DemRig,
    dt: f64,
}

impl Rig for CaseRig {
    fn dt(&self) -> f64 { self.rig.dt() }
    fn step(&mut self, n: u64) -> curvdem_lab::Result<()> { self.rig.step(n) }
    fn set_wall_controls(&mut self, c: [WallControl; 6]) { self.rig.set_wall_controls(c) }
    fn set_servo(&mut self, servo: ServoParams) { self.rig.set_servo(servo) }
    fn walls(&self) -> (Vec3, Vec3) { self.rig.walls() }
    fn wall_forces(&self) -> [f64; 6] { self.rig.wall_forces() }
    fn kinetic_energy(&self) -> f64 { self.rig.kinetic_energy() }
    fn zero_velocities(&mut self) { self.rig.zero_velocities() }
    fn set_contact_model(&mut self, m: ContactLaw) {
        if self.rig.world.params().model != m {
            let mut p = *self.rig.world.params();
            p.model = m;
            // `m` is the model the world was built with (validated then).
            let _ = self.rig.world.set_params(p);
        }
        // `dt` was accepted by `World::set_dt` when the rig was built.
        let _ = self.rig.world.set_dt(self.dt, false);
    }
    fn set_friction(&mut self, mu: f64) { self.rig.set_friction(mu) }
    fn snapshot(&self) -> Snapshot { self.rig.snapshot() }
}

fn row(w: &World, phase: Phase, step: u64) -> Row {
    let (lo, hi) = w.box_extent();
    let walls = [lo.x, hi.x, lo.y, hi.y, lo.z, hi.z];
    let forces = core::array::from_fn(|k| w.walls()[k].force);
    let c = w.contacts();
    Row { phase, step, walls, forces, contacts: c.len() as u64, sum_fn: c.iter().map(|k| k.fn_).sum() }
}

/// The rig of one run and the laboratory's configuration for it.
fn setup(p: &Packing, spec: &RunSpec, pert: Perturbation) -> Result<(CaseRig, ProtocolConfig, f64)> {
    let mut w = world(p, &spec.model, pert)?;
    w.set_dt(spec.dt, false)?;
    let d50 = p.mean_diameter();
    let cfg = protocol_config(spec, d50);
    cfg.validate()?;
    Ok((CaseRig { rig: DemRig::from_world(w, DT_FRACTION), dt: spec.dt }, cfg, d50))
}

/// The isotropic phase by the laboratory's `consolidate_to` (targets: the lateral walls
/// through `pert`, [`Perturbation::lateral_servo_target`]); returns its steps.
fn consolidate(rig: &mut CaseRig, cfg: &ProtocolConfig, d50: f64, pert: Perturbation) -> Result<u64> {
    let lat = pert.lateral_servo_target(CONFINING);
    let model = rig.rig.world.params().model;
    let r = protocol::consolidate_to(rig, model, "iso", cfg, d50, [lat, lat, CONFINING], &mut |_| {})?;
    Ok(r.steps)
}

/// Steps the laboratory's consolidation of unperturbed curvdem takes on this state: the
/// length of the isotropic phase of every code (like `dt`, derived from unperturbed curvdem so
/// that the other codes' decks do not depend on a perturbation).
pub fn consolidation_steps(p: &Packing, spec: &RunSpec) -> Result<u64> {
    let (mut rig, cfg, d50) = setup(p, spec, Perturbation::None)?;
    consolidate(&mut rig, &cfg, d50, Perturbation::None)
}

/// Case 3 in curvdem, unperturbed.
pub fn run(p: &Packing, spec: &RunSpec) -> Result<Vec<Row>> {
    run_with(p, spec, Perturbation::None)
}

/// Case 3 in curvdem with its inputs read through `pert` (the perturbation study): the law, the
/// wall law and the lateral walls' servo target ([`Perturbation::lateral_servo_target`] in
/// the consolidation, [`Perturbation::lateral_servo_target_axial`] in shear, which the
/// laboratory's `shear` takes as its `confining`). Rows: one at the end of the consolidation
/// (its step count), then every `record_every` steps of shear to `axial_steps`.
pub fn run_with(p: &Packing, spec: &RunSpec, pert: Perturbation) -> Result<Vec<Row>> {
    let (mut rig, cfg, d50) = setup(p, spec, pert)?;
    let iso = consolidate(&mut rig, &cfg, d50, pert)?;
    let mut rows = vec![row(&rig.rig.world, Phase::Iso, iso), row(&rig.rig.world, Phase::Axial, 0)];
    let shear_cfg = ProtocolConfig { confining: pert.lateral_servo_target_axial(CONFINING), ..cfg };
    let mut state = ShearState::start(&rig, Loading::Compression);
    let mut s = 0;
    while s < spec.axial_steps {
        let n = spec.record_every.min(spec.axial_steps - s);
        protocol::shear(&mut rig, &mut state, &shear_cfg, d50, DENSITY, n, &mut |_| Ok(()), &mut |_| {})?;
        if state.done || state.steps != s + n {
            return Err(Error::measure(format!("packing: shear stopped at step {} of {} (εz = {:.4})", state.steps, spec.axial_steps, state.axial_strain(&rig))));
        }
        s += n;
        rows.push(row(&rig.rig.world, Phase::Axial, s));
    }
    Ok(rows)
}

/// The initial state with every centre coordinate scaled by `1 + rel·ξ`, ξ = ±1 from a fixed
/// hash of the sphere and axis (deterministic): the round-off perturbation of the reruns that
/// measure the packing's chaotic divergence ([`super::roundoff_divergence`]).
pub fn perturbed_state(p: &Packing, rel: f64) -> Packing {
    let mut q = p.clone();
    for (i, c) in q.centres.iter_mut().enumerate() {
        for (a, x) in c.iter_mut().enumerate() {
            let mut h = (3 * i + a) as u64 ^ 0x9E37_79B9_7F4A_7C15;
            h = (h ^ (h >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            h = (h ^ (h >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            h ^= h >> 31;
            let xi = if h & 1 == 0 { 1.0 } else { -1.0 };
            *x *= 1.0 + rel * xi;
        }
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturbed_state_moves_every_coordinate_by_the_relative_amount() {
        let p = Packing { lo: [0.0; 3], hi: [1e-2; 3], centres: vec![[1e-3, 2e-3, 3e-3], [4e-3, 5e-3, 6e-3]], radii: vec![3e-4, 4e-4] };
        let q = perturbed_state(&p, 1e-12);
        let mut signs = Vec::new();
        for (a, b) in p.centres.iter().zip(&q.centres) {
            for k in 0..3 {
                let r = b[k] / a[k] - 1.0;
                assert!((r.abs() - 1e-12).abs() < 1e-15, "{r}");
                signs.push(r > 0.0);
            }
        }
        assert!(signs.iter().any(|&s| s) && signs.iter().any(|&s| !s));
        assert_eq!(q, perturbed_state(&p, 1e-12));
        assert_eq!(q.radii, p.radii);
    }
}
