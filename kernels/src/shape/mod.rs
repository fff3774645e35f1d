//! Shapes by capability: every shape implements [`ConvexShape`] (support map, principal
//! curvatures, mass properties, bounds); [`Shape`] holds one of them and the contact code
//! dispatches on it through `each_shape!`, monomorphised per shape.
//!
//! A new smooth convex shape is one file (`shape/<name>.rs`: the type, its [`ConvexShape`]
//! and [`SupportMap`](support_map::SupportMap) implementations) and one line in the
//! registration below.

pub mod convex;
pub mod curvature;
pub mod superellipsoid_curvature;
pub mod superellipsoid_mass;
pub mod superellipsoid_posed;
pub mod superellipsoid_support;
pub mod superellipsoid_surface;
pub mod support_map;

pub use convex::{ConvexShape, SweptSegment};
pub use curvature::{ContactCurvatures, CurvatureFrame};
pub use superellipsoid_curvature::{curvature_from_gradient_hessian, CurvatureLimits, CurvatureRegularisation};
pub use superellipsoid_surface::ParamDerivatives;

use crate::error::Error;
use crate::linalg::{Quat, Vec3};

/// Declares each registered shape's module, re-exports its type, and builds [`Shape`] and
/// [`each_shape!`] from the list (`$d` is the `$` token, passed in so that the generated
/// macro can have metavariables of its own).
macro_rules! register_shapes {
    ($d:tt $($(#[$doc:meta])* $variant:ident($module:ident::$ty:ident),)*) => {
        $(pub mod $module; pub use $module::$ty;)*

        /// A particle shape: one of the registered kinds. Spheres take the cheaper sphere
        /// paths everywhere.
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        pub enum Shape {
            $($(#[$doc])* $variant($ty),)*
        }

        /// `each_shape!(shape, s => expr)` evaluates `expr` with `s` bound to the concrete shape
        /// held by `shape` (a `&Shape`): static dispatch over the registered kinds.
        macro_rules! each_shape {
            ($d shape:expr, $d s:ident => $d body:expr) => {
                match $d shape { $($crate::shape::Shape::$variant($d s) => $d body,)* }
            };
        }
        pub(crate) use each_shape;
    };
}

// The registration: one line per shape kind.
register_shapes! { $
    /// A sphere.
    Sphere(sphere::Sphere),
    /// A superellipsoid (ellipsoids are the case ε1 = ε2 = 1).
    Superellipsoid(superellipsoid::Superellipsoid),
    /// A capsule (spherocylinder).
    Capsule(capsule::Capsule),
}

impl Shape {
    /// The sphere, for the closed-form sphere paths; `None` for every other kind (a
    /// superellipsoid with equal axes and ε = 1 included).
    #[inline]
    pub fn as_sphere(&self) -> Option<&Sphere> { if let Shape::Sphere(s) = self { Some(s) } else { None } }
    /// Checks the shape's parameters (see [`ConvexShape::validate`]).
    pub fn validate(&self) -> Result<(), Error> { each_shape!(self, s => s.validate()) }
    /// Volume, m³.
    pub fn volume(&self) -> f64 { each_shape!(self, s => ConvexShape::volume(s)) }
    /// Principal moments of inertia about the body axes per unit density, m⁵.
    pub fn inertia_per_density(&self) -> Vec3 { each_shape!(self, s => ConvexShape::inertia_per_density(s)) }
    /// Volume-equivalent diameter, m.
    pub fn equivalent_diameter(&self) -> f64 { each_shape!(self, s => ConvexShape::equivalent_diameter(s)) }
    /// Mass and principal inertia at `density` (see [`ConvexShape::mass_properties`]).
    pub fn mass_properties(&self, density: f64) -> Result<(f64, Vec3), Error> { each_shape!(self, s => s.mass_properties(density)) }
    /// True when the world point `x` lies in the body at `position`, `q` (see [`ConvexShape::contains_world`]).
    pub fn contains_world(&self, position: Vec3, q: Quat, x: Vec3) -> bool { each_shape!(self, s => s.contains_world(position, q, x)) }
    /// Radius of the smallest centred bounding sphere, m.
    pub fn bounding_radius(&self) -> f64 { each_shape!(self, s => ConvexShape::bounding_radius(s)) }
    /// Half-extents of the world AABB of the body rotated by `q`, m.
    pub fn aabb_half_extents(&self, q: Quat) -> Vec3 { each_shape!(self, s => ConvexShape::aabb_half_extents(s, q)) }
    /// The broad phase's bounding-radius bound and body-frame half-box (see [`ConvexShape::broad_phase_bounds`]).
    #[inline]
    pub fn broad_phase_bounds(&self) -> (f64, Vec3) { each_shape!(self, s => s.broad_phase_bounds()) }
    /// The smallest radius or semi-axis, m (see [`ConvexShape::length_scale`]).
    #[inline]
    pub fn length_scale(&self) -> f64 { each_shape!(self, s => s.length_scale()) }
    /// Support point in the body frame (the surface point maximising `d·x`).
    pub fn support_point(&self, d: Vec3) -> Vec3 { each_shape!(self, s => ConvexShape::support_point(s, d)) }
    /// Principal curvatures at the body-frame surface point `p` (`dir1` in the body frame).
    pub fn curvature(&self, p: Vec3) -> CurvatureFrame { each_shape!(self, s => ConvexShape::curvature(s, p)) }
    /// The body as a sphere-swept segment, when it is one (see [`ConvexShape::swept_segment`]).
    #[inline]
    pub fn swept_segment(&self) -> Option<SweptSegment> { each_shape!(self, s => s.swept_segment()) }
    /// Curvature bounds of the HM stiffness.
    pub fn curvature_limits(&self) -> CurvatureLimits { each_shape!(self, s => ConvexShape::curvature_limits(s)) }
    /// Curvature bounds of the HM stiffness with the factors of `r`.
    pub fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { each_shape!(self, s => ConvexShape::curvature_limits_with(s, r)) }
    /// [`Self::curvature`] clamped by [`Self::curvature_limits`]: what the HM stiffness uses.
    pub fn curvature_regularized(&self, p: Vec3) -> CurvatureFrame { self.curvature_limits().apply(self.curvature(p)) }
}
