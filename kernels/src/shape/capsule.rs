//! The capsule (spherocylinder): the points within `radius` of the body-z segment from
//! `(0, 0, −half_length)` to `(0, 0, half_length)`. Support map, principal curvatures and
//! mass properties in closed form.
//!
//! Verified against `reference/vectors/capsule.csv` (support points by maximising `d·x` over
//! the parametrised caps, curvatures from the fundamental forms of the parametrisations,
//! volume and inertia by quadrature; mpmath, `reference/generate/capsule_reference.py`):
//! support points within 1.5e-16 (h + r), curvatures exact, flank ρI directions within
//! 2.2e-16 (1 − |cos|), volume and inertia within 3.9e-16 relative
//! (`kernels/tests/shape_capsule.rs`, tolerances `tol::CAPSULE_*`).
//!
//! A [`Shape`](crate::shape::Shape) kind, registered by its one line in `shape/mod.rs`. Its
//! contacts are closed forms, chosen by the dispatcher through
//! [`ConvexShape::swept_segment`]: [`crate::geom::contact_capsule_capsule()`] (capsules and
//! spheres) and [`crate::geom::contact_capsule_plane()`]. Through the generic routines
//! ([`crate::geom::contact_convex()`], [`crate::geom::contact_convex_plane()`]), which a
//! capsule–superellipsoid pair takes, plane contacts and contacts whose normal meets a cap
//! are exact (tested against closed forms); a contact on the flank is reported as
//! [`Error::NotConverged`], never as a wrong contact (see [`CapsuleSupport`]).

use crate::error::{check_positive, Error};
use crate::linalg::{Quat, Vec3};
use crate::shape::superellipsoid_curvature::CurvatureRegularisation;
use crate::shape::support_map::{SupportMap, SupportPoint, Sym2};
use crate::shape::convex::SweptSegment;
use crate::shape::{ConvexShape, CurvatureFrame, CurvatureLimits};

/// A capsule: axis segment of half-length `half_length` along body z, radius `radius` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Capsule {
    /// Half-length h of the axis segment, m.
    pub half_length: f64,
    /// Radius r, m.
    pub radius: f64,
}

/// The end of the axis segment on the side of `nz`: `±h`, and the midpoint 0 for `nz = 0`
/// (then every point of the segment supports the direction).
#[inline]
fn axis_end(h: f64, nz: f64) -> f64 {
    if nz > 0.0 { h } else if nz < 0.0 { -h } else { 0.0 }
}

impl Capsule {
    /// Validated constructor: `half_length` and `radius` in (0, inf).
    pub fn new(half_length: f64, radius: f64) -> Result<Self, Error> {
        Ok(Capsule { half_length: check_positive("half_length", half_length)?, radius: check_positive("radius", radius)? })
    }
    /// Volume `π r² (2h + 4r/3)`.
    pub fn volume(&self) -> f64 {
        let (h, r) = (self.half_length, self.radius);
        crate::math::PI * r * r * (2.0 * h + 4.0 / 3.0 * r)
    }
    /// Principal moments of inertia per unit density: with the cylinder's `m_c = 2π r² h` and
    /// the two caps' `m_s = 4/3 π r³`, `I_zz = m_c r²/2 + m_s 2r²/5` and
    /// `I_xx = I_yy = m_c (r²/4 + h²/3) + m_s (2r²/5 + h² + 3hr/4)` (each cap's centroid lies
    /// `3r/8` beyond its end of the segment).
    pub fn inertia_per_density(&self) -> Vec3 {
        let (h, r) = (self.half_length, self.radius);
        let mc = 2.0 * crate::math::PI * r * r * h;
        let ms = 4.0 / 3.0 * crate::math::PI * r * r * r;
        let izz = mc * r * r / 2.0 + ms * 0.4 * r * r;
        let ixx = mc * (r * r / 4.0 + h * h / 3.0) + ms * (0.4 * r * r + h * h + 0.75 * h * r);
        Vec3::new(ixx, ixx, izz)
    }
    /// The surface point maximising `d·x`: `axis_end(n_z) e_z + r n`, `n = d/|d|` (zero or
    /// non-finite `d`: the pole `(0, 0, h + r)`; `d ⊥ e_z`: the flank point at `z = 0`).
    pub fn support_point(&self, d: Vec3) -> Vec3 {
        match d.try_normalize() {
            Some(n) => Vec3::new(0.0, 0.0, axis_end(self.half_length, n.z)) + n * self.radius,
            None => Vec3::new(0.0, 0.0, self.half_length + self.radius),
        }
    }
    /// Principal curvatures at the surface point `p`. On the flank (`|p_z| ≤ h`): ρI = 1/r
    /// around the axis, `dir1 = e_z × p/|…|`, and ρII = 0 along it; on a cap: ρI = ρII = 1/r
    /// (umbilic, `dir1` a deterministic unit tangent). Exact; `p` off the surface gives the
    /// curvatures at the nearest surface point.
    pub fn curvature(&self, p: Vec3) -> CurvatureFrame {
        let k = 1.0 / self.radius;
        if crate::math::abs(p.z) <= self.half_length {
            let dir1 = Vec3::new(-p.y, p.x, 0.0).try_normalize().unwrap_or(Vec3::X);
            CurvatureFrame { rho1: k, rho2: 0.0, dir1 }
        } else {
            let n = (p - Vec3::new(0.0, 0.0, axis_end(self.half_length, p.z))).try_normalize().unwrap_or(Vec3::Z);
            CurvatureFrame { rho1: k, rho2: k, dir1: n.any_orthonormal() }
        }
    }
    /// Curvature bounds of the HM stiffness, with the superellipsoid's factors: at least
    /// `CURVATURE_FLOOR_FACTOR / (h + r)` (the flank's ρII = 0 needs it), at most
    /// `CURVATURE_CEILING_FACTOR / r` (`1/r` is inside).
    pub fn curvature_limits(&self) -> CurvatureLimits {
        self.curvature_limits_with(CurvatureRegularisation::DEFAULT)
    }
    /// The curvature bounds with the factors of `r` (`floor / (h + r)`, `ceiling / r`).
    pub fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { r.limits(self.half_length + self.radius, self.radius) }
}

/// A posed capsule: support `c + axis_end(n·a) a + r n` (`a` the world axis) and the
/// radius-of-curvature tensor `r I` of the caps. Where the normal is perpendicular to the axis
/// the support map jumps along the flank (the body is not strictly convex; the tensor is
/// unbounded along `a` there): the common-normal Newton run cannot converge onto that kink,
/// and a flank contact ends as [`Error::NotConverged`] after the fallback (every flank case
/// tried, `shape_capsule::flank_contacts_are_reported_not_wrong`). Capsule–capsule,
/// capsule–sphere and capsule–plane contacts therefore take the closed forms; a
/// capsule–superellipsoid flank contact still ends as [`Error::NotConverged`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CapsuleSupport {
    /// Centre, in the solver's frame.
    pub c: Vec3,
    /// Orientation, body → world.
    pub q: Quat,
    /// The body z axis in the world frame.
    pub axis: Vec3,
    /// Half-length of the axis segment.
    pub h: f64,
    /// Radius.
    pub r: f64,
}

impl SupportMap for CapsuleSupport {
    #[inline]
    fn support(&self, n: Vec3) -> Option<Vec3> {
        let p = self.c + self.axis * axis_end(self.h, n.dot(self.axis)) + n * self.r;
        if p.is_finite() { Some(p) } else { None }
    }
    #[inline]
    fn support_radii(&self, n: Vec3, _t1: Vec3, _t2: Vec3) -> Option<SupportPoint> {
        let k = 1.0 / self.r;
        Some(SupportPoint { point: self.support(n)?, radii: Sym2::iso(self.r), curvature: Sym2::iso(k), curvature_det: k * k })
    }
    #[inline]
    fn bounding_radius(&self) -> f64 { self.h + self.r }
    #[inline]
    fn centre(&self) -> Vec3 { self.c }
    #[inline]
    fn frame(&self) -> (Quat, Vec3) { (self.q, Vec3::new(self.r, self.r, self.h + self.r)) }
}

impl ConvexShape for Capsule {
    type Posed<'a> = CapsuleSupport;
    fn validate(&self) -> Result<(), Error> { Capsule::new(self.half_length, self.radius).map(|_| ()) }
    fn volume(&self) -> f64 { Capsule::volume(self) }
    fn inertia_per_density(&self) -> Vec3 { Capsule::inertia_per_density(self) }
    fn equivalent_diameter(&self) -> f64 { crate::math::cbrt(6.0 * Capsule::volume(self) / crate::math::PI) }
    /// Distance to the axis segment at most `r`.
    fn contains(&self, p: Vec3) -> bool {
        let z = p.z.max(-self.half_length).min(self.half_length);
        (p - Vec3::new(0.0, 0.0, z)).norm2() <= self.radius * self.radius
    }
    fn bounding_radius(&self) -> f64 { self.half_length + self.radius }
    fn aabb_half_extents(&self, q: Quat) -> Vec3 {
        let a = q.rotate(Vec3::Z) * self.half_length;
        Vec3::new(crate::math::abs(a.x), crate::math::abs(a.y), crate::math::abs(a.z)) + Vec3::splat(self.radius)
    }
    fn broad_phase_bounds(&self) -> (f64, Vec3) { (self.half_length + self.radius, Vec3::new(self.radius, self.radius, self.half_length + self.radius)) }
    fn length_scale(&self) -> f64 { self.radius }
    fn support_point(&self, d: Vec3) -> Vec3 { Capsule::support_point(self, d) }
    fn posed(&self, centre: Vec3, q: Quat, _scale: f64) -> CapsuleSupport {
        CapsuleSupport { c: centre, q, axis: q.rotate(Vec3::Z), h: self.half_length, r: self.radius }
    }
    fn curvature(&self, p: Vec3) -> CurvatureFrame { Capsule::curvature(self, p) }
    fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { Capsule::curvature_limits_with(self, r) }
    fn swept_segment(&self) -> Option<SweptSegment> { Some(SweptSegment { half_length: self.half_length, radius: self.radius }) }
}
