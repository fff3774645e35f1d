//! The sphere: geometry, mass properties, curvature and support map, all in closed form.

use crate::error::{check_positive, Error};
use crate::linalg::{Quat, Vec3};
use crate::shape::superellipsoid_curvature::CurvatureRegularisation;
use crate::shape::support_map::{SupportMap, SupportPoint, Sym2};
use crate::shape::convex::SweptSegment;
use crate::shape::{ConvexShape, CurvatureFrame, CurvatureLimits};

/// A sphere of radius `radius` (m), centred at the body origin.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Sphere {
    /// Radius, m.
    pub radius: f64,
}

impl Sphere {
    /// Validated constructor: `radius` in (0, inf).
    pub fn new(radius: f64) -> Result<Self, Error> {
        Ok(Sphere { radius: check_positive("radius", radius)? })
    }
    /// Volume `4/3 π r³`.
    pub fn volume(&self) -> f64 { 4.0 / 3.0 * crate::math::PI * self.radius * self.radius * self.radius }
    /// The surface point maximising `d·x`: `r d/|d|` (zero or non-finite `d`: `(0, 0, r)`).
    pub fn support_point(&self, d: Vec3) -> Vec3 {
        match d.try_normalize() { Some(n) => n * self.radius, None => Vec3::new(0.0, 0.0, self.radius) }
    }
    /// Principal moments of inertia per unit density, `(8/15) π r⁵` each.
    pub fn inertia_per_density(&self) -> Vec3 { Vec3::splat(8.0 / 15.0 * crate::math::PI * crate::math::powi(self.radius, 5)) }
    /// Curvature bounds of the HM stiffness (same factors as the superellipsoid; `1/r` is inside).
    pub fn curvature_limits(&self) -> CurvatureLimits {
        self.curvature_limits_with(CurvatureRegularisation::DEFAULT)
    }
    /// The curvature bounds with the factors of `r` (`floor / r`, `ceiling / r`).
    pub fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { r.limits(self.radius, self.radius) }
    /// Curvature of a sphere at the surface point `p`: ρI = ρII = 1/r, `dir1` a deterministic
    /// unit tangent (umbilic). Exact.
    pub fn curvature(&self, p: Vec3) -> CurvatureFrame {
        let n = p.try_normalize().unwrap_or(Vec3::Z);
        CurvatureFrame { rho1: 1.0 / self.radius, rho2: 1.0 / self.radius, dir1: n.any_orthonormal() }
    }
}

/// A sphere of radius `r` centred at `c`: support `c + r n`, radii `r I`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereSupport {
    /// Centre.
    pub c: Vec3,
    /// Radius.
    pub r: f64,
}

impl SupportMap for SphereSupport {
    #[inline]
    fn support(&self, n: Vec3) -> Option<Vec3> { Some(self.c + n * self.r) }
    #[inline]
    fn support_radii(&self, n: Vec3, _t1: Vec3, _t2: Vec3) -> Option<SupportPoint> {
        let k = 1.0 / self.r;
        Some(SupportPoint { point: self.c + n * self.r, radii: Sym2::iso(self.r), curvature: Sym2::iso(k), curvature_det: k * k })
    }
    #[inline]
    fn bounding_radius(&self) -> f64 { self.r }
    #[inline]
    fn centre(&self) -> Vec3 { self.c }
    #[inline]
    fn frame(&self) -> (Quat, Vec3) { (Quat::IDENTITY, Vec3::splat(self.r)) }
}

impl ConvexShape for Sphere {
    type Posed<'a> = SphereSupport;
    fn validate(&self) -> Result<(), Error> { Sphere::new(self.radius).map(|_| ()) }
    fn volume(&self) -> f64 { Sphere::volume(self) }
    fn inertia_per_density(&self) -> Vec3 { Sphere::inertia_per_density(self) }
    fn equivalent_diameter(&self) -> f64 { 2.0 * self.radius }
    /// `m = ρ 4/3 π r³`, `I = 2/5 m r²` (the same products as [`crate::dem::ParticleSpec::sphere`]).
    fn mass_properties(&self, density: f64) -> Result<(f64, Vec3), Error> {
        check_positive("density", density)?;
        let m = density * self.volume();
        check_positive("mass", m)?;
        let i = 0.4 * m * self.radius * self.radius;
        check_positive("inertia", i)?;
        Ok((m, Vec3::splat(i)))
    }
    fn contains(&self, p: Vec3) -> bool { p.norm2() <= self.radius * self.radius }
    /// Orientation-free: `|x − c|² ≤ r²` without a rotation.
    fn contains_world(&self, position: Vec3, _q: Quat, x: Vec3) -> bool { self.contains(x - position) }
    fn bounding_radius(&self) -> f64 { self.radius }
    fn aabb_half_extents(&self, _q: Quat) -> Vec3 { Vec3::splat(self.radius) }
    #[inline]
    fn broad_phase_bounds(&self) -> (f64, Vec3) { (self.radius, Vec3::splat(self.radius)) }
    #[inline]
    fn length_scale(&self) -> f64 { self.radius }
    fn support_point(&self, d: Vec3) -> Vec3 { Sphere::support_point(self, d) }
    #[inline]
    fn posed(&self, centre: Vec3, _q: Quat, _scale: f64) -> SphereSupport { SphereSupport { c: centre, r: self.radius } }
    fn curvature(&self, p: Vec3) -> CurvatureFrame { Sphere::curvature(self, p) }
    fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { Sphere::curvature_limits_with(self, r) }
    fn swept_segment(&self) -> Option<SweptSegment> { Some(SweptSegment { half_length: 0.0, radius: self.radius }) }
}
