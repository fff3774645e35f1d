//! A particle to add to a world: shape, pose, velocities and mass properties.

use crate::error::{check_positive, Error};
use crate::linalg::{Quat, Vec3};
use crate::shape::{Shape, Sphere};

/// A particle to add to a [`World`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleSpec {
    /// Shape (body frame).
    pub shape: Shape,
    /// Centre, m.
    pub position: Vec3,
    /// Orientation, body → world (ignored for spheres).
    pub orientation: Quat,
    /// Velocity, m/s.
    pub velocity: Vec3,
    /// Angular velocity, world frame, rad/s.
    pub angular_velocity: Vec3,
    /// Mass, kg.
    pub mass: f64,
    /// Principal moments of inertia (body axes), kg m².
    pub inertia: Vec3,
}

impl ParticleSpec {
    /// A superellipsoid at rest at `position` with orientation `orientation` and density
    /// `density` (kg/m³); mass and principal inertia from the shape module's closed forms.
    pub fn superellipsoid(s: crate::shape::Superellipsoid, position: Vec3, orientation: Quat, density: f64) -> Result<Self, Error> {
        let s = crate::shape::Superellipsoid::new(s.rx, s.ry, s.rz, s.eps1, s.eps2)?;
        Ok(ParticleSpec {
            shape: Shape::Superellipsoid(s),
            position,
            orientation,
            velocity: Vec3::ZERO,
            angular_velocity: Vec3::ZERO,
            mass: s.mass(density)?,
            inertia: s.inertia(density)?,
        })
    }

    /// A particle of any shape at rest at `position` with orientation `orientation` and
    /// density `density` (kg/m³); mass and inertia from [`Shape::mass_properties`]. Errors
    /// name the shape's field, `density`, `mass` or `inertia`.
    pub fn at_rest(shape: Shape, position: Vec3, orientation: Quat, density: f64) -> Result<Self, Error> {
        shape.validate()?;
        let (mass, inertia) = shape.mass_properties(density)?;
        Ok(ParticleSpec { shape, position, orientation, velocity: Vec3::ZERO, angular_velocity: Vec3::ZERO, mass, inertia })
    }

    /// A sphere of radius `r` at rest at `position` with density `density` (kg/m³):
    /// `m = ρ 4/3 π r³`, `I = 2/5 m r²`; an error names `mass` or `inertia` when the product
    /// overflows or underflows (e.g. r = 1e110 m).
    pub fn sphere(r: f64, position: Vec3, density: f64) -> Result<Self, Error> {
        let s = Sphere::new(r)?;
        check_positive("density", density)?;
        let m = density * s.volume();
        check_positive("mass", m)?;
        check_positive("inertia", 0.4 * m * r * r)?;
        Ok(ParticleSpec {
            shape: Shape::Sphere(s),
            position,
            orientation: Quat::IDENTITY,
            velocity: Vec3::ZERO,
            angular_velocity: Vec3::ZERO,
            mass: m,
            inertia: Vec3::splat(0.4 * m * r * r),
        })
    }
}
