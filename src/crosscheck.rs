//! `curvdem crosscheck [--quick] --out DIR`: runs the cross-code regression suite against YADE
//! and LIGGGHTS (crate `curvdem-harness`) and writes its report under DIR.

use crate::lab::gsd::Gsd;
use crate::lab::protocol::{self, ProtocolConfig, Rig, WallStress};
use crate::lab::specimen::{self, Group, SpecimenConfig};
use crate::lab::world_rig::DemRig;
use curvdem_harness::packing::{GenSpec, Packing};
use curvdem_kernels::dem::{ContactModel, Params};
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::shape::Shape;
use std::path::Path;

/// Runs the suite; `Ok(())` when every quantity passes, otherwise an error listing every
/// failing quantity (and every missing program or failed run).
pub fn run(out: &Path, quick: bool, only: &[String]) -> Result<(), String> {
    let o = curvdem_harness::report::run_selected_with(out, quick, only, Some(&packing_state))?;
    eprintln!("crosscheck: {} checks, report in {}", o.n_checks, out.join("report.md").display());
    if o.failures.is_empty() {
        Ok(())
    } else {
        Err(format!("{} failing:\n  {}", o.failures.len(), o.failures.join("\n  ")))
    }
}

/// Confining stress of the generated state, Pa: a tenth of case 3's σ0, so that every code's
/// servo starts from a jammed but lightly stressed state.
pub const PACKING_START_STRESS: f64 = 10e3;

/// The initial state of case 3 (cross-check `--case packing`): the lab's specimen generator
/// (random sequential addition of spheres from the 0.60–0.85 mm grading, seeded), then, with
/// frictionless LS1 contacts and local damping 0.3, the lab's gas compression to the void
/// ratio 0.6 and its servo consolidation to [`PACKING_START_STRESS`] (all wall stresses within
/// 5 %, contact and wall stress agreeing within 5 %).
pub fn packing_state(spec: &GenSpec) -> Result<Packing, String> {
    let gsd = Gsd::ottawa_20_30();
    let d50 = gsd.diameter_at(0.5);
    let sp = specimen::generate(&SpecimenConfig { seed: spec.seed, ..SpecimenConfig::paper(Group::G1, spec.particles) })?;
    let params = Params { model: ContactModel::LinearSpring(LinearSpring::LS1), friction: 0.0, local_damping: 0.3, ..Params::default() };
    let mut rig = DemRig::new(&sp, params, curvdem_kernels::dem::PAPER_DENSITY, 0.2)?;
    let cfg = ProtocolConfig { confining: PACKING_START_STRESS, iso_tolerance: 0.05, iso_stress_agreement: 0.05, ..ProtocolConfig::default() };
    protocol::compress_gas(&mut rig, &cfg, 0.0, d50, &mut |_| {})?;
    let ls = LinearSpring::LS1;
    protocol::consolidate(&mut rig, protocol::ContactModel::Ls { kn: ls.kn, ks: ls.ks }, "generate", &cfg, d50, &mut |_| {})?;
    let s = rig.snapshot_wall_stress();
    if s.iter().any(|x| !(x.is_finite())) {
        return Err("packing generation: non-finite wall stress".into());
    }
    let w = &rig.world;
    let (lo, hi) = rig.walls();
    let mut radii = Vec::with_capacity(w.len());
    for sh in w.shapes() {
        match sh {
            Shape::Sphere(s) => radii.push(s.radius),
            _ => return Err("packing generation: not a sphere".into()),
        }
    }
    Ok(Packing { lo: lo.to_array(), hi: hi.to_array(), centres: w.positions().iter().map(|p| p.to_array()).collect(), radii })
}
