//! The linear-spring (LS) contact model: constant normal and tangential stiffness.
//!
//! `Fn = kn δ`, `kn = Kn` (secant = tangent), `ks` constant. The paper's Table 2 gives
//! LS1 `kn = ks = 3e5 N/m`, LS2 `3e4 N/m`, and wall contacts `Kn = 1e6 N/m`.

use crate::error::{check_positive, Error};

/// Constant normal and tangential contact stiffness, N/m.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct LinearSpring {
    /// Normal stiffness kn = Kn, N/m.
    pub kn: f64,
    /// Tangential stiffness ks, N/m.
    pub ks: f64,
}

impl LinearSpring {
    /// The paper's LS1: kn = ks = 3e5 N/m (kn/r0 = 1 GPa).
    pub const LS1: LinearSpring = LinearSpring { kn: 3e5, ks: 3e5 };
    /// The paper's LS2: kn = ks = 3e4 N/m (kn/r0 = 100 MPa).
    pub const LS2: LinearSpring = LinearSpring { kn: 3e4, ks: 3e4 };
    /// The paper's frictionless wall contact: Kn = 1e6 N/m.
    pub const WALL: LinearSpring = LinearSpring { kn: 1e6, ks: 0.0 };

    /// Validated constructor: `kn` in (0, inf), `ks` in [0, inf).
    pub fn new(kn: f64, ks: f64) -> Result<Self, Error> {
        check_positive("kn", kn)?;
        if !(ks >= 0.0 && ks.is_finite()) { return Err(Error::invalid("ks", ks, "0 <= ks < inf")); }
        Ok(LinearSpring { kn, ks })
    }

    /// Normal force at overlap `delta` (m): `kn δ`.
    #[inline(always)]
    pub fn normal_force(&self, delta: f64) -> f64 { self.kn * delta }

    /// [`LinearSpring::normal_force`] with its inputs and output checked, for callers outside
    /// the DEM loop (the C ABI, the CLI): the same value bit for bit where valid.
    ///
    /// Errors: `delta` outside `[0, inf)` (a negative overlap is a gap, which carries no
    /// force: the law is compressive only; NaN is refused); `Fn` not finite (`kn·δ` overflows).
    pub fn normal_force_checked(&self, delta: f64) -> Result<f64, Error> {
        check_positive("kn", self.kn)?;
        if !(delta >= 0.0 && delta.is_finite()) {
            return Err(Error::invalid("delta", delta, "0 <= delta < inf (a gap, delta < 0, has no force)"));
        }
        crate::phys::check_output("Fn", self.normal_force(delta), "finite: kn*delta overflows, reduce kn or delta")
    }
}
