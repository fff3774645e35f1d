//! The shape capability interface: what the contact code, the stiffness and the DEM need of
//! a smooth convex body, all in its body frame (centre at the origin).
//!
//! The contact dispatcher ([`crate::geom::dispatch`]) and the generic contact routines
//! ([`crate::geom::contact_convex()`]) are written against this trait and monomorphised per
//! shape pair (static dispatch, no allocation). A new smooth convex shape implements it in its
//! own file and is registered by one line in [`crate::shape`]; every contact pair, the plane
//! contact and the contact curvatures then come from the generic routines.

use crate::error::{check_positive, Error};
use crate::linalg::{Quat, Vec3};
use crate::shape::support_map::SupportMap;
use crate::shape::{CurvatureFrame, CurvatureLimits, CurvatureRegularisation};

/// A body that is the set of points within `radius` of the body-z segment from
/// `(0, 0, −half_length)` to `(0, 0, half_length)`: a capsule, or a sphere (`half_length = 0`).
/// Its contacts have closed forms (segment closest points, then two spheres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweptSegment {
    /// Half-length of the axis segment (0 for a sphere), m.
    pub half_length: f64,
    /// Radius, m.
    pub radius: f64,
}

/// A smooth convex body shape.
pub trait ConvexShape {
    /// The body posed in the solver's frame, seen through its support map.
    type Posed<'a>: SupportMap
    where
        Self: 'a;

    /// Checks the parameters (the fields are public, so a value may bypass its constructor);
    /// the error names the field and its valid range.
    fn validate(&self) -> Result<(), Error>;

    /// Volume, m³.
    fn volume(&self) -> f64;
    /// Principal moments of inertia about the body axes per unit density, m⁵.
    fn inertia_per_density(&self) -> Vec3;
    /// Volume-equivalent diameter, m.
    fn equivalent_diameter(&self) -> f64;
    /// Mass (kg) and principal moments of inertia about the body axes (kg m²) at `density`
    /// (kg/m³): [`Self::volume`] and [`Self::inertia_per_density`] times the density. Errors
    /// name `density` (in (0, inf)), `mass` or `inertia` (an overflowing or underflowing product).
    fn mass_properties(&self, density: f64) -> Result<(f64, Vec3), Error> {
        check_positive("density", density)?;
        let (m, i) = (self.volume() * density, self.inertia_per_density() * density);
        check_positive("mass", m)?;
        for k in 0..3 {
            check_positive("inertia", i[k])?;
        }
        Ok((m, i))
    }

    /// True when the body-frame point `p` lies in the closed body.
    fn contains(&self, p: Vec3) -> bool;
    /// True when the world point `x` lies in the closed body centred at `position` with
    /// orientation `q` (body → world).
    fn contains_world(&self, position: Vec3, q: Quat, x: Vec3) -> bool { self.contains(q.inverse_rotate(x - position)) }

    /// Radius of the smallest centred bounding sphere, m.
    fn bounding_radius(&self) -> f64;
    /// Half-extents of the world AABB of the body rotated by `q`, m.
    fn aabb_half_extents(&self, q: Quat) -> Vec3;
    /// The broad phase's bounds: a cheap upper bound of [`Self::bounding_radius`] and the
    /// half-extents of a body-frame box enclosing the body, m.
    fn broad_phase_bounds(&self) -> (f64, Vec3);
    /// The length scale of the contact solver's tolerances: the smallest radius or semi-axis, m.
    fn length_scale(&self) -> f64;

    /// The surface point maximising `d·x` (the support point).
    fn support_point(&self, d: Vec3) -> Vec3;
    /// The body centred at `centre` with orientation `q` (body → solver frame); `scale` is the
    /// pair's length scale (the smaller [`Self::length_scale`]).
    fn posed(&self, centre: Vec3, q: Quat, scale: f64) -> Self::Posed<'_>;

    /// Principal curvatures at the surface point `p` (`dir1` in the body frame).
    fn curvature(&self, p: Vec3) -> CurvatureFrame;
    /// Bounds applied to the curvatures before they enter the HM stiffness, with the factors
    /// of `r` (see [`CurvatureRegularisation`]).
    fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits;
    /// [`Self::curvature_limits_with`] the default factors.
    fn curvature_limits(&self) -> CurvatureLimits { self.curvature_limits_with(CurvatureRegularisation::DEFAULT) }
    /// The body as a sphere-swept segment, when it is one: the dispatcher then takes the
    /// closed-form contacts ([`crate::geom::contact_capsule_capsule()`],
    /// [`crate::geom::contact_capsule_plane()`]). `None` (the default): the generic routines.
    fn swept_segment(&self) -> Option<SweptSegment> { None }

    /// Principal curvatures at the world surface point `p` of the body centred at `position`
    /// with orientation `q` (body → world), `dir1` in the world frame; an error naming
    /// `contact point` when they are not finite there.
    fn world_curvature(&self, position: Vec3, q: Quat, p: Vec3) -> Result<CurvatureFrame, Error> {
        let c = self.curvature(q.inverse_rotate(p - position));
        if !(c.rho1.is_finite() && c.rho2.is_finite() && c.dir1.is_finite()) {
            return Err(Error::invalid("contact point", c.rho1, "a surface point with finite curvature"));
        }
        Ok(CurvatureFrame { rho1: c.rho1, rho2: c.rho2, dir1: q.rotate(c.dir1) })
    }
}
