//! The particle–particle contact law: the one model value of the workspace.
//!
//! A [`ContactLaw`] says how a contact's stiffness follows from its geometry — the paper's two
//! models, linear spring (LS, Table 2) and no-slip Hertz–Mindlin (HM, eq. 3–4 for spheres,
//! eq. 13–25 for curved bodies) — and carries every choice of that law, including the method
//! of the elliptical kernel ([`Method`]). [`ContactLaw::prepare`] evaluates the per-model
//! constants once (per step) into a [`PairLaw`], which the loop asks for a contact's
//! [`ContactStiffness`], its elastic energy and the stiffest contact the time step must
//! resolve; [`contact_force`] turns a stiffness into forces (normal `Fn = Kn δ`, eq. 1a, with
//! viscous damping; tangential with history and Coulomb slip, eq. 1b).
//!
//! Adding a stiffness model: a variant here and its arms in [`ContactLaw::validate`],
//! [`ContactLaw::prepare`] and the [`PairLaw`] methods; the loop reaches them only through
//! [`crate::law::Interaction`].

use crate::error::Error;
use crate::law::tangential::{tangential_update, ContactHistory, TangentialHistory};
use crate::law::damping::viscous_normal_coefficient;
use crate::linalg::Vec3;
use crate::math;
use crate::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic_unchecked, hm_elliptic_factors_unchecked, hm_from_factors, ContactCurvatures, HmEllipticFactors};
use crate::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use crate::phys::{ElasticMaterial, LinearSpring};
use crate::Method;

/// The stiffness model of particle–particle contacts, with its choices.
///
/// Serialised as `{"LinearSpring": {"kn": .., "ks": ..}}` or
/// `{"HertzMindlin": {"shear_modulus": .., "poisson": .., "method": ..}}`; `method` may be
/// absent (the default, [`Method::Accurate`]), so records written before it existed read back.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ContactLaw {
    /// Linear spring (LS): constant `kn`, `ks` (paper Table 2).
    LinearSpring(LinearSpring),
    /// No-slip Hertz–Mindlin (HM) of one particle material: spheres by eq. 3–4, curved bodies
    /// by the elliptical kernel (eq. 13–25) with `method`.
    HertzMindlin {
        /// Shear modulus G, Pa, in (0, inf).
        shear_modulus: f64,
        /// Poisson ratio ν, in [0, 0.5].
        poisson: f64,
        /// Elliptic integrals and ellipse ratio of the elliptical kernel: the paper's printed
        /// approximations or round-off accuracy (the default).
        #[cfg_attr(feature = "serde", serde(default))]
        method: Method,
    },
}

impl ContactLaw {
    /// The paper's LS1 model (Table 2): `kn = ks = 3e5` N/m.
    pub const LS1: ContactLaw = ContactLaw::LinearSpring(LinearSpring::LS1);
    /// The paper's LS2 model (Table 2): `kn = ks = 3e4` N/m.
    pub const LS2: ContactLaw = ContactLaw::LinearSpring(LinearSpring::LS2);
    /// The paper's HM model: quartz (Table 2), accurate kernels.
    pub const HM_QUARTZ: ContactLaw = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);

    /// Hertz–Mindlin of material `m` with the accurate kernels.
    pub const fn hertz_mindlin(m: ElasticMaterial) -> ContactLaw {
        ContactLaw::HertzMindlin { shear_modulus: m.shear_modulus, poisson: m.poisson, method: Method::Accurate }
    }

    /// The same law with the elliptical kernel's `method` (no effect on LS).
    pub const fn with_method(self, method: Method) -> ContactLaw {
        match self {
            ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => ContactLaw::HertzMindlin { shear_modulus, poisson, method },
            ls => ls,
        }
    }

    /// The particle material of a Hertz–Mindlin law (`None` for LS).
    pub const fn material(&self) -> Option<ElasticMaterial> {
        match *self {
            ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => Some(ElasticMaterial { shear_modulus, poisson }),
            ContactLaw::LinearSpring(_) => None,
        }
    }

    /// The elliptical kernel's method ([`Method::Accurate`] for LS, which has none).
    pub const fn method(&self) -> Method {
        match *self {
            ContactLaw::HertzMindlin { method, .. } => method,
            ContactLaw::LinearSpring(_) => Method::Accurate,
        }
    }

    /// `HM` or `LS`.
    pub const fn family(&self) -> &'static str {
        match self {
            ContactLaw::HertzMindlin { .. } => "HM",
            ContactLaw::LinearSpring(_) => "LS",
        }
    }

    /// Checks the law's constants; errors name `kn`, `ks` (in (0, inf) and [0, inf)), `G`
    /// (in (0, inf)) or `nu` (in [0, 0.5]).
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            ContactLaw::LinearSpring(ls) => LinearSpring::new(ls.kn, ls.ks).map(|_| ()),
            ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => ElasticMaterial::new(shear_modulus, poisson).map(|_| ()),
        }
    }

    /// The law with its constants evaluated, for the loop.
    pub fn prepare(&self) -> PairLaw {
        match *self {
            ContactLaw::LinearSpring(ls) => PairLaw::LinearSpring { kn: ls.kn, ks: ls.ks },
            ContactLaw::HertzMindlin { shear_modulus, poisson, method } => {
                let material = ElasticMaterial { shear_modulus, poisson };
                // the HM-sphere kernel is linear in a = sqrt(R* δ): evaluate it at a = 1
                let h = hertz_mindlin_sphere_unchecked(1.0, 1.0, &material, &material);
                PairLaw::HertzMindlin { cn: h.kn, cs: h.ks, material, method }
            }
        }
    }
}

/// The stiffness of one contact at its overlap, N/m.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ContactStiffness {
    /// Normal secant stiffness `Kn = Fn/δ` (LS: `kn`; HM: `2kn/3`).
    pub kn_secant: f64,
    /// Normal tangent stiffness `kn = dFn/dδ` (damping, time step, servo).
    pub kn: f64,
    /// Tangential stiffness `ks`.
    pub ks: f64,
}

impl ContactStiffness {
    /// The largest tangent stiffness, `max(kn, ks)`, which the time step must resolve.
    #[inline]
    pub fn max_tangent(&self) -> f64 { self.kn.max(self.ks) }
}

/// A [`ContactLaw`] with its constants evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PairLaw {
    /// Constant stiffnesses.
    LinearSpring {
        /// Normal stiffness, N/m.
        kn: f64,
        /// Tangential stiffness, N/m.
        ks: f64,
    },
    /// Spheres: `kn = cn a`, `ks = cs a` with `a = sqrt(R* δ)` (eq. 3–4); curved bodies: the
    /// elliptical kernel of `material` with `method`.
    HertzMindlin {
        /// `kn / a`, Pa.
        cn: f64,
        /// `ks / a`, Pa.
        cs: f64,
        /// The particle material.
        material: ElasticMaterial,
        /// The elliptical kernel's method.
        method: Method,
    },
}

impl PairLaw {
    /// True when the stiffness of a curved contact needs its principal curvatures (HM).
    #[inline]
    pub fn needs_curvatures(&self) -> bool { matches!(self, PairLaw::HertzMindlin { .. }) }

    /// Stiffness of two spheres of effective radius `r_eff = Ri Rj/(Ri + Rj)` at overlap
    /// `delta` (m): eq. 3–4 for HM (`Kn = 2/3 cn a`, `kn = cn a`, `ks = cs a`), the constants
    /// for LS. Valid for `r_eff > 0`, `delta ≥ 0`; exact as `hertz_mindlin_sphere` to 1 ulp.
    #[inline(always)]
    pub fn spheres(&self, r_eff: f64, delta: f64) -> ContactStiffness {
        match *self {
            PairLaw::LinearSpring { kn, ks } => ContactStiffness { kn_secant: kn, kn, ks },
            PairLaw::HertzMindlin { cn, cs, .. } => {
                let a = math::sqrt(r_eff * delta);
                ContactStiffness { kn_secant: 2.0 / 3.0 * cn * a, kn: cn * a, ks: cs * a }
            }
        }
    }

    /// Stiffness of a curved contact with principal curvatures `curv` at overlap `delta`:
    /// the elliptical HM kernel (eq. 13–25, both bodies of the law's material), or the LS
    /// constants (`curv` unused). Valid inputs as for `hertz_mindlin_elliptic`.
    #[inline]
    pub fn curved(&self, curv: &ContactCurvatures, delta: f64) -> ContactStiffness {
        match *self {
            PairLaw::LinearSpring { kn, ks } => ContactStiffness { kn_secant: kn, kn, ks },
            PairLaw::HertzMindlin { material, method, .. } => {
                let hm = hertz_mindlin_elliptic_unchecked(curv, delta, &material, &material, method);
                ContactStiffness { kn_secant: hm.kn_secant, kn: hm.kn, ks: hm.ks }
            }
        }
    }

    /// The elliptical kernel's overlap-independent factors at `curv` (HM), for a contact whose
    /// curvatures stay as they are over several steps; `None` for LS, whose stiffness has none.
    #[inline]
    pub fn elliptic_factors(&self, curv: &ContactCurvatures) -> Option<HmEllipticFactors> {
        match *self {
            PairLaw::LinearSpring { .. } => None,
            PairLaw::HertzMindlin { material, method, .. } => Some(hm_elliptic_factors_unchecked(curv, &material, &material, method)),
        }
    }

    /// [`Self::curved`] from the factors [`Self::elliptic_factors`] gave for the contact's
    /// curvatures: the same bits, without the ellipse ratio and `K, E`.
    #[inline]
    pub fn curved_from_factors(&self, f: &HmEllipticFactors, delta: f64) -> ContactStiffness {
        match *self {
            PairLaw::LinearSpring { kn, ks } => ContactStiffness { kn_secant: kn, kn, ks },
            PairLaw::HertzMindlin { .. } => {
                let hm = hm_from_factors(f, delta);
                ContactStiffness { kn_secant: hm.kn_secant, kn: hm.kn, ks: hm.ks }
            }
        }
    }

    /// Elastic energy of the normal spring at `fn_ = Kn δ`: LS `½ Fn δ`; HM
    /// `∫ Fn dδ = ⅖ Fn δ` (`Fn ∝ δ^{3/2}`), J.
    #[inline(always)]
    pub fn normal_energy(&self, fn_: f64, delta: f64) -> f64 {
        match self {
            PairLaw::LinearSpring { .. } => 0.5 * fn_ * delta,
            PairLaw::HertzMindlin { .. } => 0.4 * fn_ * delta,
        }
    }

    /// The largest tangent stiffness of a contact whose HM contact radius is `a = sqrt(R* δ)`
    /// (m; unused by LS), N/m: for the critical time step.
    #[inline]
    pub fn max_tangent_at(&self, a: f64) -> f64 {
        match *self {
            PairLaw::LinearSpring { kn, ks } => kn.max(ks),
            PairLaw::HertzMindlin { cn, cs, .. } => cn.max(cs) * a,
        }
    }
}

/// The forces of one contact's normal and tangential springs (on body `j`, or on the particle
/// against a wall); the full result of a contact, with its moment and energy, is
/// [`crate::law::ContactForce`].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SpringForce {
    /// Elastic normal force `Fn = Kn δ` (eq. 1a), N.
    pub fn_elastic: f64,
    /// Normal force applied: elastic minus viscous `c vn`, N.
    pub fn_total: f64,
    /// Tangential force, N (zero without a history).
    pub fs: Vec3,
}

/// Viscous normal damping of a contact: ratio `beta` in [0, 1) of the critical
/// `2 sqrt(m_eff kn)`, `m_eff` evaluated only when `beta > 0`.
#[derive(Clone, Copy, Debug)]
pub struct NormalDamping<M: Fn() -> f64> {
    /// Damping ratio β.
    pub beta: f64,
    /// The contact's effective mass, kg.
    pub m_eff: M,
}

/// The tangential law of a contact: its history rule, friction coefficient and state.
pub struct Tangential<'a> {
    /// What the history stores.
    pub rule: TangentialHistory,
    /// Coulomb friction coefficient μ, in [0, inf).
    pub friction: f64,
    /// The contact's history, updated in place.
    pub history: &'a mut ContactHistory,
}

/// Forces of a contact of stiffness `k` at overlap `delta` along the unit normal `n`, with
/// normal approach rate `vn` (m/s, positive when separating) and tangential relative
/// displacement increment `du` (m): `Fn = Kn δ` (eq. 1a), minus `2β sqrt(m_eff kn) vn`; the
/// tangential force of [`tangential_update`] (eq. 1b, Coulomb cap on the elastic `Fn`) when a
/// tangential law is given.
#[inline(always)]
pub fn contact_force<M: Fn() -> f64>(k: &ContactStiffness, delta: f64, n: Vec3, vn: f64, du: Vec3, damping: NormalDamping<M>, tangential: Option<Tangential<'_>>) -> SpringForce {
    let fn_elastic = normal_force(k.kn_secant, delta);
    let mut fn_total = fn_elastic;
    if damping.beta > 0.0 {
        fn_total -= viscous_normal_coefficient(damping.beta, (damping.m_eff)(), k.kn) * vn;
    }
    let fs = match tangential {
        Some(t) => tangential_update(t.rule, t.history, n, du, k.ks, fn_elastic, t.friction),
        None => Vec3::ZERO,
    };
    SpringForce { fn_elastic, fn_total, fs }
}

/// Normal force of paper eq. 1a, `Fn = Kn δ`, with `Kn` the secant stiffness (`Kn = kn` for
/// LS, `Kn = 2kn/3` for HM). Non-negative for `δ ≥ 0`.
#[inline(always)]
pub fn normal_force(kn_secant: f64, delta: f64) -> f64 { kn_secant * delta }
