//! Shapes: sphere and superellipsoid — surface, curvature, mass properties, support.

pub mod sphere;
pub mod superellipsoid;
pub mod superellipsoid_curvature;
pub mod superellipsoid_mass;
pub mod superellipsoid_support;
pub mod superellipsoid_surface;

pub use sphere::Sphere;
pub use superellipsoid::Superellipsoid;
pub use superellipsoid_surface::ParamDerivatives;
pub use superellipsoid_curvature::{curvature_from_gradient_hessian, CurvatureLimits};

/// A particle shape. Spheres take the cheaper sphere paths everywhere.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Shape {
    /// A sphere.
    Sphere(Sphere),
    /// A superellipsoid (ellipsoids are the case ε1 = ε2 = 1).
    Superellipsoid(Superellipsoid),
}

use crate::geom::CurvatureFrame;
use crate::linalg::{Quat, Vec3};

impl Sphere {
    /// The surface point maximising `d·x`: `r d/|d|` (zero or non-finite `d`: `(0, 0, r)`).
    pub fn support_point(&self, d: Vec3) -> Vec3 {
        match d.try_normalize() { Some(n) => n * self.radius, None => Vec3::new(0.0, 0.0, self.radius) }
    }
    /// Principal moments of inertia per unit density, `(8/15) π r⁵` each.
    pub fn inertia_per_density(&self) -> Vec3 { Vec3::splat(8.0 / 15.0 * crate::math::PI * crate::math::powi(self.radius, 5)) }
    /// Curvature bounds of the HM stiffness (same factors as the superellipsoid; `1/r` is inside).
    pub fn curvature_limits(&self) -> CurvatureLimits {
        use superellipsoid_curvature::{CURVATURE_CEILING_FACTOR, CURVATURE_FLOOR_FACTOR};
        CurvatureLimits { rho_min: CURVATURE_FLOOR_FACTOR / self.radius, rho_max: CURVATURE_CEILING_FACTOR / self.radius }
    }
}

impl Shape {
    /// Volume, m³.
    pub fn volume(&self) -> f64 { match self { Shape::Sphere(s) => s.volume(), Shape::Superellipsoid(s) => s.volume() } }
    /// Principal moments of inertia about the body axes per unit density, m⁵.
    pub fn inertia_per_density(&self) -> Vec3 { match self { Shape::Sphere(s) => s.inertia_per_density(), Shape::Superellipsoid(s) => s.inertia_per_density() } }
    /// Volume-equivalent diameter, m.
    pub fn equivalent_diameter(&self) -> f64 { match self { Shape::Sphere(s) => 2.0 * s.radius, Shape::Superellipsoid(s) => s.equivalent_diameter() } }
    /// Radius of the smallest centred bounding sphere, m.
    pub fn bounding_radius(&self) -> f64 { match self { Shape::Sphere(s) => s.radius, Shape::Superellipsoid(s) => s.bounding_radius() } }
    /// Half-extents of the world AABB of the body rotated by `q`, m.
    pub fn aabb_half_extents(&self, q: Quat) -> Vec3 { match self { Shape::Sphere(s) => Vec3::splat(s.radius), Shape::Superellipsoid(s) => s.aabb_half_extents(q) } }
    /// Support point in the body frame (the surface point maximising `d·x`).
    pub fn support_point(&self, d: Vec3) -> Vec3 { match self { Shape::Sphere(s) => s.support_point(d), Shape::Superellipsoid(s) => s.support_point(d) } }
    /// Principal curvatures at the body-frame surface point `p` (`dir1` in the body frame).
    pub fn curvature(&self, p: Vec3) -> CurvatureFrame { match self { Shape::Sphere(s) => s.curvature(p), Shape::Superellipsoid(s) => s.curvature(p) } }
    /// Curvature bounds of the HM stiffness.
    pub fn curvature_limits(&self) -> CurvatureLimits { match self { Shape::Sphere(s) => s.curvature_limits(), Shape::Superellipsoid(s) => s.curvature_limits() } }
    /// [`Self::curvature`] clamped by [`Self::curvature_limits`]: what the HM stiffness uses.
    pub fn curvature_regularized(&self, p: Vec3) -> CurvatureFrame { self.curvature_limits().apply(self.curvature(p)) }
}
