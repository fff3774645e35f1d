//! Incremental tangential force with Coulomb slip (paper eq. 1b) and its history.
//!
//! Each contact keeps one vector of history, `h`, and a sliding flag. Per step, with the
//! current unit normal `n`, the tangential relative displacement increment `Δu` (of `j`
//! relative to `i` at the contact point, `Δu = v_t Δt`), the tangential stiffness `ks`, the
//! normal force `Fn ≥ 0` and the friction coefficient `μ`:
//!
//! 1. **Rotation into the current tangent plane.** The stored vector is projected onto the
//!    plane normal to `n` and rescaled to its former length: `h ← |h| (h − n(n·h))/|h − n(n·h)|`
//!    (a rotation by the change of normal, to first order; a vector parallel to `n` is dropped).
//! 2. **Update.** [`TangentialHistory::Force`] (paper eq. 1b, YADE's choice): `h` is the
//!    tangential force, `Fs = h − ks Δu`. [`TangentialHistory::Displacement`] (LIGGGHTS'
//!    choice): `h` is the accumulated tangential displacement, `h ← h + Δu`, `Fs = −ks h`.
//! 3. **Coulomb slip.** If `|Fs| > μ Fn`, `Fs ← μ Fn Fs/|Fs|` and the contact is sliding; in
//!    displacement mode the stored displacement is truncated to `h = −Fs/ks` so that it stays
//!    consistent with the capped force.
//!
//! **When the normal force drops** (unloading, with HM's `ks ∝ a ∝ δ^½`): in `Force` mode the
//! stored force is kept and only the Coulomb cap reduces it, so `|Fs|` can remain larger than
//! `ks |u|` would give (the incremental law of eq. 1b); in `Displacement` mode the force is
//! recomputed as `ks(δ) · |u|`, so it falls with the stiffness. Thornton et al. (2013,
//! Powder Technol. 233) discuss both. When the contact opens (`δ ≤ 0`) both modes reset `h`.

use crate::error::Error;
use crate::linalg::Vec3;
use crate::math;
use crate::tol;

/// What the tangential history of a contact stores. Serialised as `"Force"`, `"Displacement"`;
/// read also as `"force"`, `"displacement"` (scene files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TangentialHistory {
    /// The tangential force (incremental, paper eq. 1b; YADE). The default.
    #[default]
    #[cfg_attr(feature = "serde", serde(alias = "force"))]
    Force,
    /// The accumulated tangential displacement (total, `Fs = −ks u`; LIGGGHTS).
    #[cfg_attr(feature = "serde", serde(alias = "displacement"))]
    Displacement,
}

/// The history of one contact.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct ContactHistory {
    /// Stored tangential force (N) or displacement (m), per [`TangentialHistory`].
    pub h: Vec3,
    /// True while the contact slides (`|Fs| = μ Fn`).
    pub sliding: bool,
}

/// One step of the tangential law (see the module documentation). Returns the tangential
/// force on `j`, and updates `hist` in place.
///
/// Valid for `ks ≥ 0`, `fn_ ≥ 0`, `mu ≥ 0`; with `ks = 0` in displacement mode the force is
/// zero. Exact by construction (no approximation beyond the first-order rotation of step 1).
#[inline]
pub fn tangential_update(mode: TangentialHistory, hist: &mut ContactHistory, n: Vec3, du: Vec3, ks: f64, fn_: f64, mu: f64) -> Vec3 {
    // 1. rotate the stored vector into the current tangent plane
    let h_old = hist.h;
    let h2 = h_old.norm2();
    let mut h = h_old;
    if h2 > 0.0 {
        let p = h_old - n * n.dot(h_old);
        let p2 = p.norm2();
        h = if p2 > 0.0 { p * math::sqrt(h2 / p2) } else { Vec3::ZERO };
    }
    // 2. update
    let mut fs = match mode {
        TangentialHistory::Force => h - du * ks,
        TangentialHistory::Displacement => {
            h += du;
            h * (-ks)
        }
    };
    // 3. Coulomb
    let cap = mu * fn_;
    let f2 = fs.norm2();
    let sliding = f2 > cap * cap;
    if sliding {
        fs = if f2 > 0.0 { fs * (cap / math::sqrt(f2)) } else { Vec3::ZERO };
        if let TangentialHistory::Displacement = mode {
            h = if ks > 0.0 { fs * (-1.0 / ks) } else { h };
        }
    }
    hist.h = match mode {
        TangentialHistory::Force => fs,
        TangentialHistory::Displacement => h,
    };
    hist.sliding = sliding;
    fs
}

/// [`tangential_update`] with every input and output checked, for callers outside the DEM
/// loop (the C ABI, embedding solvers that want errors rather than NaN). Where the inputs are
/// valid the force and the new history are those of [`tangential_update`] bit for bit; on an
/// error `hist` is left as it was.
///
/// Errors (field named): `ks`, `fn`, `mu` outside `[0, inf)`; `normal` not finite or
/// `| |n| − 1 | > ` [`tol::UNIT_NORMAL_NORM`] (zero and unnormalised normals are refused);
/// `du` not finite; `hist.h` not finite (a history already corrupted is not propagated);
/// `Fs` or the new `hist.h` not finite (`ks·du` overflows).
pub fn tangential_update_checked(mode: TangentialHistory, hist: &mut ContactHistory, n: Vec3, du: Vec3, ks: f64, fn_: f64, mu: f64) -> Result<Vec3, Error> {
    for (name, v) in [("ks", ks), ("fn", fn_), ("mu", mu)] {
        if !(v >= 0.0 && v.is_finite()) {
            return Err(Error::invalid(name, v, "0 <= value < inf"));
        }
    }
    first_non_finite("normal", n)?;
    let nn = n.norm();
    if !(math::abs(nn - 1.0) <= tol::UNIT_NORMAL_NORM) {
        return Err(Error::invalid("normal", nn, "unit vector: | |normal| - 1 | <= 1e-9"));
    }
    first_non_finite("du", du)?;
    first_non_finite("hist.h", hist.h)?;
    let mut next = *hist;
    let fs = tangential_update(mode, &mut next, n, du, ks, fn_, mu);
    first_non_finite("Fs", fs).map_err(|_| Error::invalid("Fs", fs.norm(), "finite: ks*du overflows, reduce ks or du"))?;
    first_non_finite("hist.h", next.h).map_err(|_| Error::invalid("hist.h", next.h.norm(), "finite: the accumulated displacement overflows"))?;
    *hist = next;
    Ok(fs)
}

/// `Err` naming `name` (and the first non-finite component's value) unless `v` is finite.
fn first_non_finite(name: &'static str, v: Vec3) -> Result<(), Error> {
    for c in [v.x, v.y, v.z] {
        if !c.is_finite() {
            return Err(Error::invalid(name, c, "finite components"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Round-off allowed when a force is rebuilt from components (a few ulps).
    const ROUNDOFF: f64 = 1e-12;

    // Binary-exact inputs (powers of two) so that the expected values are exact.
    const DU: f64 = 1.0 / 1048576.0; // 2^-20 m
    const KS: f64 = 131072.0; // 2^17 N/m, so ks·DU = 1/8 N

    #[test]
    fn force_mode_is_eq_1b_in_a_fixed_plane() {
        let mut h = ContactHistory::default();
        let n = Vec3::Z;
        let f1 = tangential_update(TangentialHistory::Force, &mut h, n, Vec3::new(DU, 0.0, 0.0), KS, 10.0, 0.5);
        assert_eq!(f1, Vec3::new(-0.125, 0.0, 0.0));
        let f2 = tangential_update(TangentialHistory::Force, &mut h, n, Vec3::new(0.0, 2.0 * DU, 0.0), KS, 10.0, 0.5);
        assert_eq!(f2, Vec3::new(-0.125, -0.25, 0.0));
        assert!(!h.sliding);
    }

    #[test]
    fn coulomb_cap_and_sliding_flag() {
        for mode in [TangentialHistory::Force, TangentialHistory::Displacement] {
            let mut h = ContactHistory::default();
            let f = tangential_update(mode, &mut h, Vec3::Z, Vec3::new(1.0, 0.0, 0.0), 1e5, 2.0, 0.5);
            assert!((f.norm() - 1.0).abs() < ROUNDOFF, "{mode:?}");
            assert!(h.sliding);
            assert!(f.x < 0.0);
        }
    }

    #[test]
    fn modes_differ_when_stiffness_drops() {
        // load with ks then unload with ks halved and no new displacement
        let du = Vec3::new(DU, 0.0, 0.0);
        let mut hf = ContactHistory::default();
        let mut hd = ContactHistory::default();
        tangential_update(TangentialHistory::Force, &mut hf, Vec3::Z, du, KS, 10.0, 0.5);
        tangential_update(TangentialHistory::Displacement, &mut hd, Vec3::Z, du, KS, 10.0, 0.5);
        let ff = tangential_update(TangentialHistory::Force, &mut hf, Vec3::Z, Vec3::ZERO, 0.5 * KS, 10.0, 0.5);
        let fd = tangential_update(TangentialHistory::Displacement, &mut hd, Vec3::Z, Vec3::ZERO, 0.5 * KS, 10.0, 0.5);
        assert_eq!(ff.x, -0.125); // force kept
        assert_eq!(fd.x, -0.0625); // recomputed from the displacement
    }

    /// Regression: in displacement mode a sliding contact must store the truncated
    /// displacement, so that reversing the motion releases the force at once.
    #[test]
    fn displacement_mode_truncates_on_slip() {
        let mut h = ContactHistory::default();
        tangential_update(TangentialHistory::Displacement, &mut h, Vec3::Z, Vec3::new(1.0, 0.0, 0.0), KS, 0.25, 1.0);
        assert_eq!(h.h.x, 0.25 / KS);
        let f = tangential_update(TangentialHistory::Displacement, &mut h, Vec3::Z, Vec3::new(-0.25 / KS, 0.0, 0.0), KS, 0.25, 1.0);
        assert_eq!(f.x, 0.0);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(5), ..ProptestConfig::default() })]
        /// Rotation into the new tangent plane keeps the magnitude and makes it tangent.
        #[test]
        fn rotated_history_is_tangent_and_keeps_length(hx in -1.0..1.0f64, hy in -1.0..1.0f64, tx in -0.3..0.3f64, ty in -0.3..0.3f64) {
            let mut h = ContactHistory { h: Vec3::new(hx, hy, 0.0), sliding: false };
            let n = Vec3::new(tx, ty, 1.0).try_normalize().unwrap();
            let len = h.h.norm();
            let f = tangential_update(TangentialHistory::Force, &mut h, n, Vec3::ZERO, 1.0, 1e9, 1.0);
            prop_assert!((f.norm() - len).abs() <= ROUNDOFF * (1.0 + len));
            prop_assert!(f.dot(n).abs() <= ROUNDOFF * (1.0 + len));
        }
        /// Coulomb: |Fs| ≤ μ Fn always, in both modes.
        #[test]
        fn never_exceeds_coulomb(dx in -1e-4..1e-4f64, dy in -1e-4..1e-4f64, fnn in 0.0..10.0f64, ks in 0.0..1e6f64, disp in proptest::bool::ANY) {
            let mode = if disp { TangentialHistory::Displacement } else { TangentialHistory::Force };
            let mut h = ContactHistory::default();
            for _ in 0..3 {
                let f = tangential_update(mode, &mut h, Vec3::Z, Vec3::new(dx, dy, 0.0), ks, fnn, 0.5);
                prop_assert!(f.norm() <= 0.5 * fnn * (1.0 + ROUNDOFF));
            }
        }
    }
}
