//! Measures of a packing: stress tensor, strains, coordination, fabric (paper eq. 6–12).
//!
//! All functions are pure: they read plain data — [`ContactSample`]s, (force, lever) pairs,
//! vectors, tensors — that a [`World`] ([`contact_samples`]) and the laboratory's snapshots
//! both provide, and return numbers; a few conveniences read a [`World`] directly. Sums run in
//! the order given (a world's contact list is in `(i, j)` order), so results are
//! bit-reproducible.

use crate::dem::{wall_area, ContactRecord, World};
use alloc::vec::Vec;
use crate::linalg::{Mat3, Vec3};
use crate::math;

/// Average stress from the contacts, paper eq. 6 (Christoffersen et al. 1981):
/// `σ_ij = (1/V) Σ_c f_i^c l_j^c`, with `f` the contact force on `j` and `l = x_j − x_i`
/// the branch vector (both as recorded by the last step); compression positive. `V` is the box volume. Wall contacts are not
/// included (as in the paper's definition over particle–particle contacts).
pub fn stress_from_contacts(world: &World) -> Mat3 {
    stress_from_pairs(world.contacts().iter().map(|c| (c.force(), c.branch)), world.box_volume())
}

/// Eq. 6 over any set of (force, lever) pairs: `σ_ij = (1/V) Σ f_i l_j`, summed in the order
/// given. [`stress_from_contacts`] applies it to the contact list; callers holding their own
/// records (snapshots, wall contacts with the lever from contact point to centre) use it
/// directly.
pub fn stress_from_pairs<I: IntoIterator<Item = (Vec3, Vec3)>>(pairs: I, volume: f64) -> Mat3 {
    let mut s = Mat3::ZERO;
    for (f, l) in pairs {
        s = s.add(&f.outer(l));
    }
    s.scale(1.0 / volume)
}

/// Principal stresses from the walls: `σ_aa = (F_lower + F_upper) / (2 A_a)` for each axis
/// `a`, Pa, compression positive (wall forces and areas of the last step).
pub fn stress_from_walls(world: &World) -> Vec3 {
    let w = world.walls();
    let s = |a: usize| (w[2 * a].force + w[2 * a + 1].force) / (2.0 * wall_area(w, 2 * a));
    Vec3::new(s(0), s(1), s(2))
}

/// Mean stress `p = σ_ii / 3` (eq. 7a).
pub fn mean_stress(s: &Mat3) -> f64 { s.trace() / 3.0 }

/// The deviatoric part `s' = s − (tr s / 3) I`.
pub fn deviator(s: &Mat3) -> Mat3 { s.add(&Mat3::IDENTITY.scale(-s.trace() / 3.0)) }

/// `(p, q)` of a stress tensor (eq. 7).
pub fn p_q(s: &Mat3) -> (f64, f64) { (mean_stress(s), deviatoric_stress(s)) }

/// The symmetric part `(m + mᵀ) / 2`.
pub fn symmetric_part(m: &Mat3) -> Mat3 { m.add(&m.transpose()).scale(0.5) }

/// Eigenvalues of a symmetric 3×3 matrix, descending (cyclic Jacobi rotations to round-off).
pub fn eigenvalues(m: &Mat3) -> [f64; 3] {
    let mut a = m.m;
    for _sweep in 0..50 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        let scale = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2] + off;
        if off <= f64::EPSILON * f64::EPSILON * scale || off == 0.0 { break; }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 { continue; }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = math::signum(theta) / (math::abs(theta) + math::sqrt(theta * theta + 1.0));
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / math::sqrt(t * t + 1.0);
            let s = t * c;
            // A ← Jᵀ A J with the rotation in the (p, q) plane.
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
        }
    }
    let mut e = [a[0][0], a[1][1], a[2][2]];
    e.sort_unstable_by(|x, y| y.total_cmp(x));
    e
}

/// Intermediate principal stress ratio `b = (σ2 − σ3)/(σ1 − σ3)` of a symmetric stress; 0 when
/// `σ1 = σ3`.
pub fn b_value(m: &Mat3) -> f64 {
    let e = eigenvalues(m);
    if e[0] - e[2] > 0.0 { (e[1] - e[2]) / (e[0] - e[2]) } else { 0.0 }
}

/// The inertial number `I = ε̇ d sqrt(ρ/p)` (infinite when `p ≤ 0`).
pub fn inertial_number(strain_rate: f64, d: f64, density: f64, p: f64) -> f64 {
    if p > 0.0 { strain_rate * d * math::sqrt(density / p) } else { f64::INFINITY }
}

/// Double contraction `a_ij b_ij`.
pub fn ddot(a: &Mat3, b: &Mat3) -> f64 {
    let mut t = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            t += a.m[i][j] * b.m[i][j];
        }
    }
    t
}

/// Deviatoric stress `q = sqrt(3/2 σ'_ij σ'_ij)` (eq. 7b).
pub fn deviatoric_stress(s: &Mat3) -> f64 {
    let d = deviator(s);
    math::sqrt(1.5 * ddot(&d, &d))
}

/// Logarithmic strain of eq. 8: `ε = −ln(L0 / L) = ln(L / L0)` for a length (eq. 8a, `H`) or
/// a volume (eq. 8b, `V`); negative in compression, positive volumetric strain is dilatancy.
pub fn log_strain(initial: f64, current: f64) -> f64 { -math::ln(initial / current) }

/// Box dimensions from the wall positions (x, y, z extents), m.
pub fn box_dimensions(world: &World) -> Vec3 {
    let (lo, hi) = world.box_extent();
    hi - lo
}

/// Mean coordination number `Z = 2 Nc / Np` over all particles (particle–particle contacts).
pub fn coordination_number(world: &World) -> f64 {
    if world.is_empty() { 0.0 } else { 2.0 * world.contacts().len() as f64 / world.len() as f64 }
}

/// One contact as the measures read it: plain data that a world's contact records
/// ([`contact_samples`]) and a laboratory snapshot both provide.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSample {
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Branch vector `x_j − x_i`, m.
    pub branch: Vec3,
    /// Total contact force on `j`, N.
    pub force: Vec3,
    /// Normal force magnitude (compressive positive), N.
    pub fn_: f64,
    /// Normal-secant stiffness `Kn = Fn/δ`, N/m.
    pub kn: f64,
    /// Tangential stiffness, N/m.
    pub ks: f64,
    /// True when the tangential force is at the Coulomb limit.
    pub sliding: bool,
}

impl From<&ContactRecord> for ContactSample {
    /// The record's own branch vector (at detection) and force.
    fn from(c: &ContactRecord) -> Self {
        ContactSample { normal: c.normal, branch: c.branch, force: c.force(), fn_: c.fn_, kn: c.kn_secant, ks: c.ks, sliding: c.sliding }
    }
}

/// The particle–particle contacts of the last step as [`ContactSample`]s, in list order.
pub fn contact_samples(world: &World) -> Vec<ContactSample> { world.contacts().iter().map(ContactSample::from).collect() }

/// Mean normal contact force `<fn>`, N (0 without contacts).
pub fn mean_normal_force(contacts: &[ContactSample]) -> f64 {
    if contacts.is_empty() { 0.0 } else { contacts.iter().map(|c| c.fn_).sum::<f64>() / contacts.len() as f64 }
}

/// Fraction of contacts that slide (`|Fs| = μ Fn`).
pub fn sliding_fraction(contacts: &[ContactSample]) -> f64 {
    if contacts.is_empty() { 0.0 } else { contacts.iter().filter(|c| c.sliding).count() as f64 / contacts.len() as f64 }
}

/// Fraction of weak contacts, `fn < <fn>` (Radjai et al. 1998).
pub fn weak_fraction(contacts: &[ContactSample]) -> f64 {
    let m = mean_normal_force(contacts);
    if contacts.is_empty() { 0.0 } else { contacts.iter().filter(|c| c.fn_ < m).count() as f64 / contacts.len() as f64 }
}

/// Mean of `f` over the contacts (0 without contacts).
fn mean_of(contacts: &[ContactSample], f: impl Fn(&ContactSample) -> f64) -> f64 {
    if contacts.is_empty() { 0.0 } else { contacts.iter().map(f).sum::<f64>() / contacts.len() as f64 }
}

/// The micro-measures of a packing, as the laboratory records them.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Micro {
    /// Mean coordination number `Z = 2 Nc / Np` (all particles, rattlers included).
    pub z: f64,
    /// Mean normal contact force ⟨fn⟩, N.
    pub mean_fn: f64,
    /// Proportion of sliding contacts ζs.
    pub zeta_s: f64,
    /// Proportion of weak contacts ζw (fn < ⟨fn⟩).
    pub zeta_w: f64,
    /// Contact normal anisotropy Ac.
    pub a_c: f64,
    /// Branch vector anisotropy Abv (unit branch vectors).
    pub a_bv: f64,
    /// Contact force anisotropy Af (force vectors, see [`anisotropy`]).
    pub a_f: f64,
    /// Mean normal-secant stiffness ⟨Kn⟩, N/m.
    pub mean_kn: f64,
    /// Mean tangential stiffness ⟨ks⟩, N/m.
    pub mean_ks: f64,
    /// Number of particle–particle contacts.
    pub contacts: usize,
}

/// The micro-measures of `particles` particles with these contacts (all zero without
/// contacts): Z, ⟨fn⟩, ζs, ζw, the anisotropies of the contact normals (as given), of the
/// unit branch vectors and of the force vectors (eq. 11–12), ⟨Kn⟩ and ⟨ks⟩.
pub fn micro(contacts: &[ContactSample], particles: usize) -> Micro {
    if contacts.is_empty() { return Micro::default(); }
    let n = contacts.len() as f64;
    let fabric_anisotropy = |v: &mut dyn Iterator<Item = Vec3>| fabric_of(v).map(|f| anisotropy(&f)).unwrap_or(0.0);
    Micro {
        z: 2.0 * n / particles.max(1) as f64,
        mean_fn: mean_normal_force(contacts),
        zeta_s: sliding_fraction(contacts),
        zeta_w: weak_fraction(contacts),
        a_c: fabric_anisotropy(&mut contacts.iter().map(|c| c.normal)),
        a_bv: fabric_anisotropy(&mut contacts.iter().filter_map(|c| c.branch.try_normalize())),
        a_f: fabric_anisotropy(&mut contacts.iter().map(|c| c.force)),
        mean_kn: mean_of(contacts, |c| c.kn),
        mean_ks: mean_of(contacts, |c| c.ks),
        contacts: contacts.len(),
    }
}

/// Which vector of each contact a fabric tensor is built from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FabricOf {
    /// The unit contact normal.
    Normal,
    /// The branch vector `x_j − x_i` (at detection).
    Branch,
    /// The contact force on `j`.
    Force,
}

/// Rank-2 fabric tensor of eq. 11, `Φ_ij = (1/Nc) Σ_k n_i n_j`, of the chosen vector of each
/// contact. With `unit = true` each vector is normalised first (directional fabric, `Φ_kk = 1`);
/// with `unit = false` the raw vectors are used (`Φ_kk` = mean squared length).
pub fn fabric_tensor(world: &World, of: FabricOf, unit: bool) -> Mat3 {
    let vectors = world.contacts().iter().filter_map(|c| {
        let v = match of {
            FabricOf::Normal => c.normal,
            FabricOf::Branch => c.branch,
            FabricOf::Force => c.force(),
        };
        if unit { v.try_normalize() } else { Some(v) }
    });
    fabric_of(vectors).unwrap_or(Mat3::ZERO)
}

/// Eq. 11 over any set of vectors, `Φ_ij = (1/N) Σ v_i v_j`, summed in the order given;
/// `None` for an empty set.
pub fn fabric_of<I: IntoIterator<Item = Vec3>>(vectors: I) -> Option<Mat3> {
    let mut phi = Mat3::ZERO;
    let mut count = 0usize;
    for v in vectors {
        phi = phi.add(&v.outer(v));
        count += 1;
    }
    if count == 0 { None } else { Some(phi.scale(1.0 / count as f64)) }
}

/// Anisotropy of eq. 12, `A = sqrt(3/2 Φ'_ij Φ'_ij) / Φ_kk` (see reference/ERRATA.md: the
/// printed form puts `Φ_kk` under the root, which is not dimensionless for raw force or
/// branch vectors; both agree when `Φ_kk = 1`). 0 for an isotropic fabric, 1 when all vectors
/// are parallel. 0 for a zero tensor.
pub fn anisotropy(phi: &Mat3) -> f64 {
    let tr = phi.trace();
    if !(tr > 0.0) {
        return 0.0;
    }
    let d = deviator(phi);
    math::sqrt(1.5 * ddot(&d, &d)) / tr
}

/// Mean of a vector quantity over the particles, helper for tests and reports.
pub fn mean_vec(v: &[Vec3]) -> Vec3 {
    if v.is_empty() { return Vec3::ZERO; }
    let mut s = Vec3::ZERO;
    for x in v {
        s += *x;
    }
    s / v.len() as f64
}
