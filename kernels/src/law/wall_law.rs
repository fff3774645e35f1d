//! The particle–wall contact law of the six box walls.
//!
//! * [`WallLaw::LinearSpring`]: `Fn = kn δ`, frictionless (the paper's walls).
//! * [`WallLaw::HertzMindlin`]: the wall is an elastic half-space (a plane, curvature 0) of
//!   material `wall`; with the particle material of [`ContactLaw::HertzMindlin`],
//!   `E* = 2/(μ1 − μ2)` (eq. 25, `1/E* = (1−ν_p²)/E_p + (1−ν_w²)/E_w`) and, for a sphere of
//!   radius `R`, `R* = R`: `Fn = 4/3 E* √R* δ^{3/2}`, tangent `kn = 2 E* √(R* δ)` (the servo's
//!   `k_w` sum), Mindlin's `ks = 8 √(R* δ)/(2μ1 − μ2)`, elastic energy
//!   `8/15 E* √R* δ^{5/2} = ⅖ Fn δ`, viscous damping as for particle pairs (reduced mass = the
//!   particle's mass). A curved body uses its principal curvatures at the deepest point (with
//!   the shape's curvature bounds) in the elliptical HM kernel with the particle law's method,
//!   the wall's curvatures being 0. The tangential force follows the same
//!   [`crate::law::tangential_update`] as particle pairs (history per particle and wall, kept
//!   only when `friction > 0`), with Coulomb friction `friction` and the force applied at the
//!   contact point on the plane (arm `R − δ` for a sphere).
//!
//! A Hertz–Mindlin wall needs a particle material, so it is refused (error naming `wall`)
//! with a [`ContactLaw::LinearSpring`] particle law.
//!
//! Measured (`kernels/tests/dem_wall.rs`): a sphere–wall impact against Hertz theory with
//! `R* = r` converges at second order (Fmax 4.4e-6, δmax 2.9e-6, tc 3.2e-6 relative at
//! tc/400); restitution with normal damping against the RK4 damped-Hertz reference within
//! 4e-4 (β ≤ 0.5, tc/400); a gross-sliding oblique impact against the rigid-body impulse
//! solution within 1e-10; `|Fs| = μ Fn` to 1e-14 while sliding; an ellipsoid's tip on the wall
//! against the elliptical Hertz–Mindlin quadrature reference: Fn 1.1e-12, kn and ks 3.7e-13.

use crate::error::{check_closed, check_positive, Error};
use crate::law::contact_law::{ContactLaw, ContactStiffness};
use crate::math;
use crate::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic_unchecked, ContactCurvatures};
use crate::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use crate::phys::{ElasticMaterial, LinearSpring};
use crate::Method;

/// The particle–wall contact law (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WallLaw {
    /// The paper's linear frictionless wall (default, kn = `LinearSpring::WALL.kn` = 1e6 N/m).
    LinearSpring {
        /// Normal stiffness, N/m, in (0, inf).
        kn: f64,
    },
    /// Hertz normal + Mindlin no-slip tangential with Coulomb friction, the wall an elastic
    /// half-space (plane, curvature 0): E* from both materials, R* = the sphere's radius.
    HertzMindlin {
        /// The wall's material.
        wall: ElasticMaterial,
        /// Particle–wall friction coefficient, in [0, inf) (0: frictionless).
        friction: f64,
    },
}

impl Default for WallLaw {
    fn default() -> Self { WallLaw::LinearSpring { kn: LinearSpring::WALL.kn } }
}

impl WallLaw {
    /// Checks the law against the particle law; errors name `wall.kn`, `wall.friction`,
    /// `wall.G`, `wall.nu` or `wall` (a Hertz–Mindlin wall with linear-spring particles).
    pub fn validate(&self, particles: &ContactLaw) -> Result<(), Error> {
        match *self {
            WallLaw::LinearSpring { kn } => check_positive("wall.kn", kn).map(|_| ()),
            WallLaw::HertzMindlin { wall, friction } => {
                if !(friction >= 0.0 && friction.is_finite()) {
                    return Err(Error::invalid("wall.friction", friction, "0 <= wall.friction < inf"));
                }
                check_positive("wall.G", wall.shear_modulus)?;
                check_closed("wall.nu", wall.poisson, 0.0, 0.5, "0 <= wall.nu <= 0.5")?;
                if particles.material().is_none() {
                    return Err(Error::invalid("wall", f64::NAN, "a HertzMindlin wall needs the HertzMindlin particle law (particle material)"));
                }
                Ok(())
            }
        }
    }

    /// The wall's Coulomb friction coefficient (0 for the linear wall).
    pub fn friction(&self) -> f64 {
        match *self {
            WallLaw::LinearSpring { .. } => 0.0,
            WallLaw::HertzMindlin { friction, .. } => friction,
        }
    }

    /// The law with its constants evaluated against the particle law (validated by
    /// [`WallLaw::validate`]; an unvalidated Hertz–Mindlin wall against LS particles falls back
    /// to the default linear wall).
    pub fn prepare(&self, particles: &ContactLaw) -> WallPairLaw {
        match (*self, particles.material()) {
            (WallLaw::HertzMindlin { wall, friction }, Some(particle)) => {
                // linear in a = sqrt(R* δ): evaluate at a = 1
                let h = hertz_mindlin_sphere_unchecked(1.0, 1.0, &particle, &wall);
                WallPairLaw::HertzMindlin { cn: h.kn, cs: h.ks, particle, wall, method: particles.method(), friction }
            }
            (WallLaw::LinearSpring { kn }, _) => WallPairLaw::LinearSpring { kn },
            (WallLaw::HertzMindlin { .. }, None) => WallPairLaw::LinearSpring { kn: LinearSpring::WALL.kn },
        }
    }
}

/// A [`WallLaw`] with its constants evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallPairLaw {
    /// `Fn = kn δ`, frictionless, applied midway through the overlap.
    LinearSpring {
        /// Normal stiffness, N/m.
        kn: f64,
    },
    /// Hertz–Mindlin against an elastic half-space, applied at the contact point on the plane.
    HertzMindlin {
        /// Sphere: `kn / a`, Pa (`a = sqrt(R δ)`).
        cn: f64,
        /// Sphere: `ks / a`, Pa.
        cs: f64,
        /// The particle material.
        particle: ElasticMaterial,
        /// The wall material.
        wall: ElasticMaterial,
        /// The elliptical kernel's method (curved bodies).
        method: Method,
        /// Coulomb friction coefficient.
        friction: f64,
    },
}

impl WallPairLaw {
    /// Stiffness of a sphere of radius `r` at overlap `delta` (HM: `R* = r`; LS: `kn`, `ks = 0`).
    #[inline]
    pub fn sphere(&self, r: f64, delta: f64) -> ContactStiffness {
        match *self {
            WallPairLaw::LinearSpring { kn } => ContactStiffness { kn_secant: kn, kn, ks: 0.0 },
            WallPairLaw::HertzMindlin { cn, cs, .. } => {
                let a = math::sqrt(r * delta);
                ContactStiffness { kn_secant: 2.0 / 3.0 * cn * a, kn: cn * a, ks: cs * a }
            }
        }
    }

    /// Stiffness of a curved body with principal curvatures `rho1 ≥ rho2` (1/m) at its deepest
    /// point, at overlap `delta` (HM: the elliptical kernel, wall curvatures 0; LS: `kn`).
    #[inline]
    pub fn curved(&self, rho1: f64, rho2: f64, delta: f64) -> ContactStiffness {
        match *self {
            WallPairLaw::LinearSpring { kn } => ContactStiffness { kn_secant: kn, kn, ks: 0.0 },
            WallPairLaw::HertzMindlin { particle, wall, method, .. } => {
                let curv = ContactCurvatures { rho1_i: rho1, rho2_i: rho2, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
                let hm = hertz_mindlin_elliptic_unchecked(&curv, delta, &particle, &wall, method);
                ContactStiffness { kn_secant: hm.kn_secant, kn: hm.kn, ks: hm.ks }
            }
        }
    }

    /// Elastic energy of the normal spring, J: LS `½ kn δ²`; HM `⅖ Fn δ` with `fn_ = Kn δ`.
    #[inline]
    pub fn normal_energy(&self, k: &ContactStiffness, fn_: f64, delta: f64) -> f64 {
        match self {
            WallPairLaw::LinearSpring { .. } => 0.5 * k.kn_secant * delta * delta,
            WallPairLaw::HertzMindlin { .. } => 0.4 * fn_ * delta,
        }
    }

    /// The wall's friction coefficient (0: no tangential force, no history).
    #[inline]
    pub fn friction(&self) -> f64 {
        match *self {
            WallPairLaw::LinearSpring { .. } => 0.0,
            WallPairLaw::HertzMindlin { friction, .. } => friction,
        }
    }

    /// The largest tangent stiffness against a particle whose contact radius is
    /// `a = sqrt(R δ)` (m; unused by LS), N/m.
    #[inline]
    pub fn max_tangent_at(&self, a: f64) -> f64 {
        match *self {
            WallPairLaw::LinearSpring { kn } => kn,
            WallPairLaw::HertzMindlin { cn, cs, .. } => cn.max(cs) * a,
        }
    }
}
