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
