//! The per-contact values of a specimen state — normal force `fn`, normal-secant stiffness
//! `Kn = Fn/δ` and tangential stiffness `ks` — from whatever the laboratory wrote:
//!
//! 1. a contact snapshot `*_{start,end}_contacts.csv[.gz]` (columns `fn`, `kn`, `ks`: the
//!    step's own records);
//! 2. a world or checkpoint `G1-HM.world.json[.gz]` (the contact records of its last step; the
//!    laboratory's consolidated specimen, i.e. the state before shear);
//! 3. a particle snapshot `*_{start,end}_particles.csv[.gz]`: the contacts are **rebuilt** from
//!    the positions ([`rebuild_contacts`]) with the kernels' contact detection (sphere–sphere
//!    closed form; the generic common-normal solver with the contact curvatures for other
//!    shapes) and the kernels' law (`ContactLaw::prepare`, `PairLaw::spheres`/`curved`), i.e.
//!    exactly what the step computes from those positions. `fn` is then the elastic normal
//!    force `Kn δ` — what the records hold too (`ContactRecord::fn_`); the tangential forces
//!    (history) cannot be rebuilt and are not needed by Fig. 6 and 8. The snapshot's positions
//!    are those after the last step's integration, while its records were computed before it:
//!    a difference of one step's motion (≈ 1e-13 m per step at the shear's strain rate).
//!
//! Only particle–particle contacts enter (the paper's figures); wall contacts are left out.

use std::path::Path;

use curvdem_kernels::geom::{self, Pose, WarmStart};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

use crate::error::{Error, Result};
use crate::snapshot::{ContactState, ParticleState};

use super::tol;

/// Where a specimen state's contact values come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Source {
    /// A contact snapshot CSV (the step's records).
    ContactCsv,
    /// The contact records of a world's last step.
    WorldRecords,
    /// Rebuilt from a particle snapshot's positions.
    Rebuilt,
}

impl Source {
    /// `contacts-csv`, `world-records`, `rebuilt`.
    pub fn name(&self) -> &'static str {
        match self {
            Source::ContactCsv => "contacts-csv",
            Source::WorldRecords => "world-records",
            Source::Rebuilt => "rebuilt",
        }
    }
}

/// Per-contact values of one specimen state (particle–particle contacts).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ContactValues {
    /// Normal force (elastic, compression positive), N.
    pub fn_: Vec<f64>,
    /// Normal-secant stiffness `Kn = Fn/δ`, N/m.
    pub kn: Vec<f64>,
    /// Tangential stiffness `ks`, N/m.
    pub ks: Vec<f64>,
}

impl ContactValues {
    /// From contact records.
    pub fn from_states(c: &[ContactState]) -> Self {
        ContactValues { fn_: c.iter().map(|c| c.fn_).collect(), kn: c.iter().map(|c| c.kn).collect(), ks: c.iter().map(|c| c.ks).collect() }
    }
    /// Number of contacts.
    pub fn len(&self) -> usize { self.fn_.len() }
    /// No contacts.
    pub fn is_empty(&self) -> bool { self.fn_.is_empty() }
}

/// The header index of each of `names`, or an error naming the file and the missing column.
fn columns(path: &Path, header: &csv::StringRecord, names: &[&str]) -> Result<Vec<usize>> {
    names.iter().map(|n| header.iter().position(|c| c == *n).ok_or_else(|| Error::input(path.display().to_string(), format!("no `{n}` column (need {})", names.join(","))))).collect()
}

/// A finite number from row `row` (1-based data row), column `name`.
fn number(path: &Path, rec: &csv::StringRecord, i: usize, row: usize, name: &str) -> Result<f64> {
    let f = rec.get(i).unwrap_or("");
    f.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| Error::input(format!("{} row {row}, column `{name}`", path.display()), format!("`{f}` is not a finite number")))
}

/// The `fn`, `kn`, `ks` columns of a contact snapshot (`vtk::contacts_csv`).
pub fn read_contacts_csv(path: &Path) -> Result<ContactValues> {
    let text = crate::io_util::read_text(path)?;
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let h = r.headers().map_err(|e| Error::parse_file(path, e))?.clone();
    let idx = columns(path, &h, &["fn", "kn", "ks"])?;
    let mut v = ContactValues::default();
    for (row, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| Error::parse_file(path, e))?;
        v.fn_.push(number(path, &rec, idx[0], row + 1, "fn")?);
        v.kn.push(number(path, &rec, idx[1], row + 1, "kn")?);
        v.ks.push(number(path, &rec, idx[2], row + 1, "ks")?);
    }
    Ok(v)
}

/// The particles of a particle snapshot (`vtk::particles_csv`: `x,y,z,qw,qx,qy,qz,rx,ry,rz,
/// eps1,eps2,volume`). A row with `rx = ry = rz` and `eps1 = eps2 = 1` is a sphere, any other
/// a superellipsoid (the laboratory's specimens hold only these two kinds; a capsule's row
/// cannot be told from an ellipsoid's and is not accepted by the laboratory's generator).
pub fn read_particles_csv(path: &Path) -> Result<Vec<ParticleState>> {
    let text = crate::io_util::read_text(path)?;
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let h = r.headers().map_err(|e| Error::parse_file(path, e))?.clone();
    const COLS: [&str; 13] = ["x", "y", "z", "qw", "qx", "qy", "qz", "rx", "ry", "rz", "eps1", "eps2", "volume"];
    let idx = columns(path, &h, &COLS)?;
    let mut out = Vec::new();
    for (row, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| Error::parse_file(path, e))?;
        let v: Vec<f64> = idx.iter().zip(COLS).map(|(&i, n)| number(path, &rec, i, row + 1, n)).collect::<Result<_>>()?;
        let at = || format!("{} row {}", path.display(), row + 1);
        let q = Quat::new(v[3], v[4], v[5], v[6]);
        let qn = q.norm();
        if !(qn > 0.0) {
            return Err(Error::input(at(), format!("quaternion (qw,qx,qy,qz) has norm {qn}: valid range is 0 < norm < inf")));
        }
        let shape = if v[7] == v[8] && v[8] == v[9] && v[10] == 1.0 && v[11] == 1.0 {
            Shape::Sphere(Sphere::new(v[7]).map_err(|e| Error::kernel_at(at(), e))?)
        } else {
            Shape::Superellipsoid(Superellipsoid::new(v[7], v[8], v[9], v[10], v[11]).map_err(|e| Error::kernel_at(at(), e))?)
        };
        if !(v[12] > 0.0) {
            return Err(Error::range(format!("{}, column `volume`", at()), v[12], "0 < volume < inf"));
        }
        let orientation = if (qn - 1.0).abs() <= tol::UNIT_QUATERNION { q } else { Quat::new(q.w / qn, q.x / qn, q.y / qn, q.z / qn) };
        out.push(ParticleState { shape, position: Vec3::new(v[0], v[1], v[2]), orientation, velocity: Vec3::ZERO, volume: v[12] });
    }
    Ok(out)
}

/// The particle–particle contacts of `particles` under `law`, as the DEM step evaluates them
/// from these positions (see the module documentation), in `(i, j)` order (`i < j`).
///
/// Broad phase: a uniform grid of cells no smaller than the largest bounding diameter, so
/// that every pair whose bounding spheres overlap lies in the same or adjacent cells; each
/// such pair goes to the sphere–sphere closed form (both spheres) or the kernels' dispatcher
/// with a cold start. `R*` is that of the bounding radii (the step's rule). Cost: O(n) cells
/// and pairs.
pub fn rebuild_contacts(particles: &[ParticleState], law: &ContactLaw) -> Result<Vec<ContactState>> {
    law.validate().map_err(|e| Error::kernel_at("contact law", e))?;
    let pl = law.prepare();
    let n = particles.len();
    if n == 0 {
        return Ok(Vec::new());
    }
    let radius: Vec<f64> = particles.iter().map(|p| p.shape.bounding_radius()).collect();
    let rmax = radius.iter().cloned().fold(0.0, f64::max);
    let lo = particles.iter().fold(Vec3::splat(f64::INFINITY), |a, p| Vec3::new(a.x.min(p.position.x), a.y.min(p.position.y), a.z.min(p.position.z)));
    let hi = particles.iter().fold(Vec3::splat(f64::NEG_INFINITY), |a, p| Vec3::new(a.x.max(p.position.x), a.y.max(p.position.y), a.z.max(p.position.z)));
    let cell = 2.0 * rmax;
    // at most ~n cells: enlarge them for a sparse cloud
    let ext = hi - lo;
    let per_axis = |e: f64, c: f64| ((e / c).floor() as usize + 1).max(1);
    let mut c = cell;
    while per_axis(ext.x, c) * per_axis(ext.y, c) * per_axis(ext.z, c) > 8 * n + 8 {
        c *= 2.0;
    }
    let dims = [per_axis(ext.x, c), per_axis(ext.y, c), per_axis(ext.z, c)];
    let cell_of = |p: Vec3| -> [usize; 3] {
        let f = |x: f64, l: f64, d: usize| (((x - l) / c) as usize).min(d - 1);
        [f(p.x, lo.x, dims[0]), f(p.y, lo.y, dims[1]), f(p.z, lo.z, dims[2])]
    };
    let flat = |k: [usize; 3]| (k[2] * dims[1] + k[1]) * dims[0] + k[0];
    let mut head = vec![usize::MAX; dims[0] * dims[1] * dims[2]];
    let mut next = vec![usize::MAX; n];
    for (i, p) in particles.iter().enumerate() {
        let k = flat(cell_of(p.position));
        next[i] = head[k];
        head[k] = i;
    }
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for (i, p) in particles.iter().enumerate() {
        let k = cell_of(p.position);
        for dz in -1i64..=1 {
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    let q = [k[0] as i64 + dx, k[1] as i64 + dy, k[2] as i64 + dz];
                    if (0..3).any(|a| q[a] < 0 || q[a] >= dims[a] as i64) {
                        continue;
                    }
                    let mut j = head[flat([q[0] as usize, q[1] as usize, q[2] as usize])];
                    while j != usize::MAX {
                        if j > i {
                            let rs = radius[i] + radius[j];
                            if (particles[j].position - p.position).norm2() < rs * rs {
                                pairs.push((i, j));
                            }
                        }
                        j = next[j];
                    }
                }
            }
        }
    }
    pairs.sort_unstable();
    let mut out = Vec::new();
    for (i, j) in pairs {
        let (a, b) = (&particles[i], &particles[j]);
        let (ri, rj) = (radius[i], radius[j]);
        let kernel = |e| Error::kernel_at(format!("contact of particles {i} and {j}"), e);
        let (c, stiffness) = match (a.shape.as_sphere(), b.shape.as_sphere()) {
            (Some(_), Some(_)) => {
                let Some(c) = geom::contact_sphere_sphere(a.position, ri, b.position, rj).map_err(kernel)? else { continue };
                let s = pl.spheres(ri * rj / (ri + rj), c.delta);
                (c, s)
            }
            _ => {
                let pi = Pose { position: a.position, orientation: a.orientation };
                let pj = Pose { position: b.position, orientation: b.orientation };
                // as the step: for HM the contact and its curvatures in one call (for two
                // superellipsoids from the solver's own curvature tensors)
                if pl.needs_curvatures() {
                    let Some((c, curv)) = geom::contact_and_curvatures(&a.shape, &pi, &b.shape, &pj, &mut WarmStart::default()).map_err(kernel)? else { continue };
                    (c, pl.curved(&curv.regularised(&a.shape, &b.shape), c.delta))
                } else {
                    let Some(c) = geom::contact(&a.shape, &pi, &b.shape, &pj, &mut WarmStart::default()).map_err(kernel)? else { continue };
                    (c, pl.spheres(ri * rj / (ri + rj), c.delta))
                }
            }
        };
        out.push(ContactState {
            i,
            j,
            point: c.point,
            normal: c.normal,
            delta: c.delta,
            fn_: curvdem_kernels::law::normal_force(stiffness.kn_secant, c.delta),
            ft: Vec3::ZERO,
            kn: stiffness.kn_secant,
            ks: stiffness.ks,
            sliding: false,
        });
    }
    Ok(out)
}
