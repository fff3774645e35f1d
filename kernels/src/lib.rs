//! # curvdem-kernels
//!
//! The `no_std` core of curvdem (with `alloc`): every formula of the Hertz–Mindlin (HM) and
//! linear-spring (LS) contact models for spheres and superellipsoids, the contact detection
//! that feeds them, and a minimal sequential DEM loop.
//!
//! Layers, each depending only on those above it:
//!
//! | module      | what it holds                                                           |
//! |-------------|-------------------------------------------------------------------------|
//! | [`math`]    | the one place where `std` or `libm` is chosen                           |
//! | [`tol`]     | every named tolerance of the crate, with its reason                     |
//! | [`linalg`]  | `Vec3`, `Mat3`, `Quat`: the small fixed-size algebra the kernels need   |
//! | [`special`] | complete elliptic integrals, contact-ellipse semi-axis ratio            |
//! | [`shape`]   | the shape capability trait; sphere, superellipsoid: surface, curvature, mass, support map |
//! | [`geom`]    | contact detection: generic over the capabilities, closed forms, a dispatcher |
//! | [`phys`]    | contact stiffness: HM (sphere, elliptical) and LS                       |
//! | [`law`]     | contact forces: normal force, tangential history, Coulomb slip          |
//! | [`dem`]     | particle state, neighbour search, integration, walls and servo, step    |
//! | [`measure`] | stress tensor, strains, coordination, fabric                            |
//!
//! Kernels do no I/O and keep no global state. Invalid input returns [`Error`] naming the
//! offending field and its valid range.
//!
//! ## Embedding
//!
//! Without the default `std` feature the crate is `#![no_std]` (with `alloc`); every result is
//! the same bit for bit, except that `std` uses the platform's libm for the elementary
//! functions and `no_std` the pure-Rust `libm` crate. A solver's pair loop needs four calls:
//! [`geom::contact`] (with a per-pair [`geom::WarmStart`]), [`geom::contact_curvatures`] (HM
//! between non-spherical bodies only), a stiffness from [`phys`]
//! ([`phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked`], [`phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked`]
//! or [`phys::LinearSpring`]), and [`law::tangential::tangential_update`] with a per-pair
//! [`law::tangential::ContactHistory`]. The same calls are exported to C by the `curvdem-capi`
//! crate (`capi/include/curvdem.h`), with a LIGGGHTS-style C++ model in
//! `capi/examples/liggghts_style/`.
//!
//! ## Stability
//!
//! The crate follows semantic versioning from 1.0; until then a minor version may change the
//! API, and such changes are called out in the changelog. Plain-data types (`Vec3`, `Quat`,
//! `CurvatureFrame`, `ContactHistory`, the stiffness results) are `#[repr(C)]` and keep their
//! field order; the checked functions (which validate and return [`Error`]) are the
//! stable surface, the `_unchecked` variants are the hot paths behind them.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

extern crate alloc;

pub mod error;
pub mod linalg;
pub mod math;
pub mod tol;

pub mod dem;
pub mod geom;
pub mod law;
pub mod measure;
pub mod phys;
pub mod shape;
pub mod special;

pub use error::Error;
pub use linalg::{Mat3, Quat, Vec3};

/// Which evaluation scheme a kernel with several implementations uses.
///
/// `Paper` reproduces the approximations printed in Zhao, Evans & Zhou (2018), Appendices 2–3
/// (Abramowitz & Stegun polynomials, the Antoine et al. 2006 fit); `Accurate` is close to
/// double-precision round-off. Each kernel documents the measured error of both. Serialised as
/// `"Accurate"`, `"Paper"`; read also as `"accurate"`, `"paper"` (scene files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Method {
    /// Near round-off accuracy (the default).
    #[default]
    #[cfg_attr(feature = "serde", serde(alias = "accurate"))]
    Accurate,
    /// The paper's published approximations, with their published error bounds.
    #[cfg_attr(feature = "serde", serde(alias = "paper"))]
    Paper,
}

impl Method {
    /// True for [`Method::Accurate`] (the default).
    pub fn is_accurate(&self) -> bool { *self == Method::Accurate }
}
