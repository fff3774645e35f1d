//! Case 2 in the curvdem DEM loop: the sphere–sphere impacts between two free spheres, the
//! sphere–wall impacts on a Hertz–Mindlin box wall.

use crate::error::Result;
use super::spec::{damping_ratio, ImpactCase, ImpactSample, Kind};
use curvdem_kernels::dem::{Params, ParticleSpec, World};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::linalg::Vec3;
use std::time::Instant;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use crate::perturb::Perturbation;
/// An impact of case 2 in the curvdem loop: Hertz–Mindlin with `G = E/(2(1 + ν))`, local
/// damping off, viscous normal damping `normal_damping = impact::damping_ratio(e)` (the
/// documented `c_n = 2 β √(m* kn)` with the tangent `kn`, as YADE's `betan`; the total force
/// is not clipped). Sphere–sphere (test 1): two spheres at ±v0/2, frictionless. Sphere–wall
/// (tests 2–4): the box wall x-max at x = 0 as a [`WallLaw::HertzMindlin`] wall of Young's
/// modulus `wall_young` (R* = r, the wall a half-space) with friction `mu`, the sphere
/// arriving along +x with the tangential speed along +y; the tangential force acts at the
/// contact point on the wall plane (lever arm `r − δ`, `impact::wall_arm_k("curvdem") = 1`).
/// Returns the wall time and the per-step samples (positions and velocities after the step,
/// the normal force of the step on sphere 0). curvdem's inputs are read through `pert` (the
/// perturbation study).
pub(crate) fn run_impact(c: &ImpactCase, dt: f64, pert: Perturbation) -> Result<(f64, Vec<ImpactSample>)> {
    if c.kind == Kind::SphereWall {
        return run_wall_impact(c, dt, pert);
    }
    let t0 = Instant::now();
    let g = c.young / (2.0 * (1.0 + c.poisson));
    let mat = curvdem_kernels::phys::ElasticMaterial::new(g, c.poisson)?;
    let p = pert.params(Params {
        model: ContactLaw::hertz_mindlin(mat),
        friction: 0.0,
        local_damping: 0.0,
        normal_damping: 0.0,
        history: TangentialHistory::Force,
        record_contacts: true,
        ..Params::default()
    });
    let half = 4.0 * c.radius;
    let mut w = World::new(p, Vec3::splat(-half), Vec3::splat(half))?;
    let gap = 4.0 * c.v0 * dt;
    let a = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(-c.radius - gap / 2.0, 0.0, 0.0), c.density)?)?;
    let b = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(c.radius + gap / 2.0, 0.0, 0.0), c.density)?)?;
    w.set_velocity(a, Vec3::new(c.v0 / 2.0, 0.0, 0.0), Vec3::ZERO)?;
    w.set_velocity(b, Vec3::new(-c.v0 / 2.0, 0.0, 0.0), Vec3::ZERO)?;
    w.set_dt(dt, false)?;
    let n = (1.5 * c.theory(false).t_c / dt) as usize + 12;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        w.step(1)?;
        // force on sphere 0 = minus the force on sphere 1 (j) of the only contact
        let f0 = w.contacts().first().map_or(0.0, |k| -k.force().x);
        let (p, v, om) = (w.positions(), w.velocities(), w.angular_velocities());
        out.push(ImpactSample { x0: p[a].x, x1: p[b].x, v0: v[a].x, v1: v[b].x, f0, vy0: v[a].y, wz0: om[a].z });
    }
    Ok((t0.elapsed().as_secs_f64(), out))
}

/// The sphere–wall impacts (see [`run_impact`]).
fn run_wall_impact(c: &ImpactCase, dt: f64, pert: Perturbation) -> Result<(f64, Vec<ImpactSample>)> {
    let t0 = Instant::now();
    let mat = |young: f64| curvdem_kernels::phys::ElasticMaterial::new(young / (2.0 * (1.0 + c.poisson)), c.poisson);
    let p = pert.params(Params {
        model: ContactLaw::hertz_mindlin(mat(c.young)?),
        wall: WallLaw::HertzMindlin { wall: mat(c.wall_young)?, friction: c.mu },
        friction: 0.0,
        local_damping: 0.0,
        normal_damping: damping_ratio(c.restitution),
        record_contacts: false,
        ..Params::default()
    });
    let l = 4.0 * c.radius;
    let mut w = World::new(p, Vec3::new(-l, -l, -l), Vec3::new(0.0, l, l))?;
    let (vn, vt) = (c.v0 * c.incidence.cos(), c.v0 * c.incidence.sin());
    let gap = 4.0 * vn * dt;
    let a = w.add_particle(ParticleSpec::sphere(c.radius, Vec3::new(-c.radius - gap, 0.0, 0.0), c.density)?)?;
    w.set_velocity(a, Vec3::new(vn, vt, 0.0), Vec3::ZERO)?;
    w.set_dt(dt, false)?;
    let n = (1.5 * c.theory(false).t_c.max(c.theory(true).t_c) / dt) as usize + 12;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        w.step(1)?;
        // wall 1 (x-max): its normal is −x, the force on the sphere −force along x
        let f0 = -w.walls()[1].force;
        let (p, v, om) = (w.positions(), w.velocities(), w.angular_velocities());
        out.push(ImpactSample { x0: p[a].x, x1: 0.0, v0: v[a].x, v1: 0.0, f0, vy0: v[a].y, wz0: om[a].z });
    }
    Ok((t0.elapsed().as_secs_f64(), out))
}


#[cfg(test)]
mod tests {
    use super::super::spec::*;
    use super::*;

    fn measured(c: &ImpactCase, dt: f64) -> Measured {
        let (_, s) = run_impact(c, dt, Perturbation::None).unwrap();
        measure(c, dt, &s).unwrap()
    }

    /// curvdem's Hertz–Mindlin wall (R* = r) on Chung & Ooi test 2 against Hertz theory, with
    /// the suite's dt-halving rule; YADE's default wall geometry (R* = r/2) is far outside it.
    #[test]
    fn curvdem_wall_impact_matches_plane_hertz_theory() {
        let c = &chung_ooi_cases()[2];
        let th = c.theory(false);
        let dt = th.t_c / 100.0;
        let (m1, m2) = (measured(c, dt), measured(c, dt / 2.0));
        for (t, a, b, half) in [(th.f_max, m1.f_max, m2.f_max, c.theory(true).f_max), (th.delta_max, m1.delta_max, m2.delta_max, c.theory(true).delta_max)] {
            let tol = HALVING_FACTOR * ((a - b) / t).abs() + IMPACT_FLOOR_REL;
            assert!(((b - t) / t).abs() <= tol, "{b} vs {t}");
            assert!(((b - half) / half).abs() > 100.0 * tol, "R* = r/2 theory not distinguished");
        }
    }

    /// The documented lever arm `r − δ` (`wall_arm_k("curvdem") = 1`) gives the gross-sliding
    /// spin; the mid-plane arm (k = 1/2) would be off by ~1e-3, far outside the tolerance.
    #[test]
    fn curvdem_oblique_impact_uses_the_documented_wall_arm() {
        let c = &chung_ooi_test4(&[70.0])[0];
        let (vn, vt) = (c.v0 * c.incidence.cos(), c.v0 * c.incidence.sin());
        let dt = c.theory(false).t_c / 100.0;
        let (m1, m2) = (measured(c, dt), measured(c, dt / 2.0));
        let cw = force_weighted_overlap(RESTITUTION_REF_STEP);
        let wr = |m: &Measured, k: f64| gross_sliding(vn, vt, c.mu, m.e).1 * (1.0 - k * cw * c.theory(false).delta_max / c.radius);
        let k = wall_arm_k("curvdem");
        let (e1, e2) = (m1.w_out.abs() * c.radius - wr(&m1, k), m2.w_out.abs() * c.radius - wr(&m2, k));
        let tol = HALVING_FACTOR * (e1 - e2).abs() / wr(&m2, k) + arm_model_tol(c) + IMPACT_FLOOR_REL;
        assert!(e2.abs() / wr(&m2, k) <= tol, "spin err {:e} > {tol:e}", e2.abs() / wr(&m2, k));
        let e_half = (m2.w_out.abs() * c.radius - wr(&m2, 0.5)).abs() / wr(&m2, 0.5);
        assert!(e_half > 10.0 * tol, "arm r − δ/2 not distinguished: {e_half:e}");
        let et = (m2.vt_out - gross_sliding(vn, vt, c.mu, m2.e).0).abs() / m2.vt_out;
        assert!(et <= HALVING_FACTOR * (m1.vt_out - m2.vt_out).abs() / m2.vt_out + IMPACT_FLOOR_REL, "et err {et:e}");
    }
}
