//! Measures of a packing: stress tensor, strains, coordination, fabric (paper eq. 6–12).
//!
//! All functions are pure: they read a [`World`] (or its contact records) and return
//! numbers. Sums run in the contact list's `(i, j)` order, so results are bit-reproducible.

use crate::dem::{wall_area, ContactRecord, World};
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

/// Mean normal contact force `<fn>`, N (0 without contacts).
pub fn mean_normal_force(contacts: &[ContactRecord]) -> f64 {
    if contacts.is_empty() { 0.0 } else { contacts.iter().map(|c| c.fn_).sum::<f64>() / contacts.len() as f64 }
}

/// Fraction of contacts that slide (`|Fs| = μ Fn`).
pub fn sliding_fraction(contacts: &[ContactRecord]) -> f64 {
    if contacts.is_empty() { 0.0 } else { contacts.iter().filter(|c| c.sliding).count() as f64 / contacts.len() as f64 }
}

/// Fraction of weak contacts, `fn < <fn>` (Radjai et al. 1998).
pub fn weak_fraction(contacts: &[ContactRecord]) -> f64 {
    let m = mean_normal_force(contacts);
    if contacts.is_empty() { 0.0 } else { contacts.iter().filter(|c| c.fn_ < m).count() as f64 / contacts.len() as f64 }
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
