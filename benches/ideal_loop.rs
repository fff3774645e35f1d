//! The idealised floor of the DEM step: HM spheres over a fixed contact list, struct of
//! arrays, no neighbour search, walls, watchdog, records or rollback; the tangential force
//! history (eq. 1b, Coulomb) and Cundall damping included. Shared by `benches/dem.rs` and the
//! perf probe.

use curvdem_kernels::dem::World;
use curvdem_kernels::law::{local_damping_vec, tangential_update, ContactHistory, TangentialHistory};
use curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;

/// State of the idealised loop.
pub struct IdealLoop {
    pub pairs: Vec<[u32; 2]>,
    x: Vec<Vec3>,
    v: Vec<Vec3>,
    om: Vec<Vec3>,
    r: Vec<f64>,
    inv_m: Vec<f64>,
    inv_i: Vec<f64>,
    hist: Vec<ContactHistory>,
    f: Vec<Vec3>,
    t: Vec<Vec3>,
    h: f64,
    cn: f64,
    cs: f64,
}

impl IdealLoop {
    /// The contact list of `w`'s last step, frozen, and its particles.
    pub fn from_world(w: &World) -> Self {
        let unit = hertz_mindlin_sphere_unchecked(1.0, 1.0, &ElasticMaterial::QUARTZ, &ElasticMaterial::QUARTZ);
        let np = w.len();
        IdealLoop {
            pairs: w.contacts().iter().map(|c| [c.i, c.j]).collect(),
            x: w.positions().to_vec(),
            v: w.velocities().to_vec(),
            om: w.angular_velocities().to_vec(),
            r: w.bounding_radii().to_vec(),
            inv_m: w.masses().iter().map(|m| 1.0 / m).collect(),
            inv_i: w.inertias().iter().map(|i| 1.0 / i.x).collect(),
            hist: vec![ContactHistory::default(); w.contacts().len()],
            f: vec![Vec3::ZERO; np],
            t: vec![Vec3::ZERO; np],
            h: w.dt(),
            cn: unit.kn,
            cs: unit.ks,
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize { self.x.len() }

    /// One step.
    pub fn step(&mut self) {
        let (x, v, om, r, h) = (&mut self.x, &mut self.v, &mut self.om, &self.r, self.h);
        self.f.iter_mut().for_each(|a| *a = Vec3::ZERO);
        self.t.iter_mut().for_each(|a| *a = Vec3::ZERO);
        for (k, p) in self.pairs.iter().enumerate() {
            let (i, j) = (p[0] as usize, p[1] as usize);
            let d = x[j] - x[i];
            let dist = d.norm();
            let delta = r[i] + r[j] - dist;
            if delta <= 0.0 {
                self.hist[k] = ContactHistory::default();
                continue;
            }
            let n = d / dist;
            let a = (r[i] * r[j] / (r[i] + r[j]) * delta).sqrt();
            let fnn = 2.0 / 3.0 * self.cn * a * delta;
            let ai = n * (r[i] - 0.5 * delta);
            let aj = n * (-(r[j] - 0.5 * delta));
            let vr = (v[j] + om[j].cross(aj)) - (v[i] + om[i].cross(ai));
            let vt = vr - n * n.dot(vr);
            let fs = tangential_update(TangentialHistory::Force, &mut self.hist[k], n, vt * h, self.cs * a, fnn, 0.5);
            let fc = n * fnn + fs;
            self.f[j] += fc;
            self.f[i] -= fc;
            self.t[j] += aj.cross(fc);
            self.t[i] -= ai.cross(fc);
        }
        for i in 0..x.len() {
            let fd = local_damping_vec(self.f[i], v[i], 0.3);
            v[i] += fd * (h * self.inv_m[i]);
            x[i] += v[i] * h;
            let td = local_damping_vec(self.t[i], om[i], 0.3);
            om[i] += td * (h * self.inv_i[i]);
        }
    }
}
