//! The critical time step and the setting of the step.

use crate::error::{check_closed, check_positive, Error};
use crate::linalg::Vec3;
use crate::math;

use super::world::World;

/// The mass of the critical-step estimate, `min(m, I_min/r²)`, kg (`r` the bounding radius):
/// the translational or the rotational degree of freedom, whichever is lighter.
#[inline]
pub(super) fn timestep_mass(m: f64, inertia: Vec3, r: f64) -> f64 {
    let imin = inertia.x.min(inertia.y).min(inertia.z);
    m.min(imin / (r * r))
}
impl World {
    /// The critical time step estimate `min_i sqrt(min(m_i, I_min,i / r_i²) / k_max)`, with
    /// `k_max` the largest tangent stiffness: LS `max(kn, ks, Kn_wall)`; HM the largest `kn`,
    /// `ks` of the current contacts and of a contact between the largest and smallest particle
    /// at an overlap of `DEM_HM_REFERENCE_OVERLAP` times the smaller size, and `Kn_wall`.
    /// A Hertz–Mindlin wall adds its `kn`, `ks` against each particle (`R*` = its bounding
    /// radius) at an overlap of `DEM_HM_REFERENCE_OVERLAP` times its size, and the largest
    /// stiffness of the current wall contacts. `inf` for an empty world.
    pub fn critical_timestep(&self) -> f64 {
        let law = self.params.interaction();
        let kmax = law.walls().max_stiffness(self.wall_kmax, self.radius.iter().copied().zip(self.size.iter().copied()));
        let kmax = law.pairs().max_stiffness(kmax, &self.size, self.contacts.iter().map(|c| (c.kn_secant, c.ks)));
        let mut dt = f64::INFINITY;
        for i in 0..self.pos.len() {
            dt = dt.min(math::sqrt(timestep_mass(self.mass[i], self.inertia[i], self.radius[i]) / kmax));
        }
        dt
    }

    /// Sets the time step. A step above [`World::critical_timestep`] is refused (error naming
    /// `dt`) unless `force`, which also turns off the per-contact time-step check
    /// ([`Trip::TimeStep`]) until the next `set_dt`/`set_dt_fraction`. Returns `dt / dt_crit`.
    pub fn set_dt(&mut self, dt: f64, force: bool) -> Result<f64, Error> {
        check_positive("dt", dt)?;
        let crit = self.critical_timestep();
        if dt > crit && !force {
            return Err(Error::invalid("dt", dt, "0 < dt <= critical time step (pass force to override)"));
        }
        self.dt = dt;
        self.dt_forced = force && dt > crit;
        Ok(dt / crit)
    }

    /// Sets the time step to `fraction` of the critical step; returns it.
    pub fn set_dt_fraction(&mut self, fraction: f64) -> Result<f64, Error> {
        check_closed("dt_fraction", fraction, f64::MIN_POSITIVE, 1.0, "0 < dt_fraction <= 1")?;
        let dt = fraction * self.critical_timestep();
        if !dt.is_finite() {
            return Err(Error::invalid("dt_fraction", fraction, "needs particles (critical step is infinite)"));
        }
        self.dt = dt;
        self.dt_forced = false;
        Ok(dt)
    }

}
