//! Broad phase: cheap tests that reject pairs which cannot touch, before a narrow-phase
//! routine runs. Both tests are conservative (they never reject a touching pair).

use crate::geom::Pose;
use crate::linalg::Vec3;
use crate::math;

/// An axis-aligned bounding box in the world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Aabb {
    /// Lower corner.
    pub min: Vec3,
    /// Upper corner.
    pub max: Vec3,
}

impl Aabb {
    /// The box of a sphere of radius `r` centred at `c`.
    #[inline]
    pub fn of_sphere(c: Vec3, r: f64) -> Aabb { Aabb { min: c - Vec3::splat(r), max: c + Vec3::splat(r) } }

    /// The world box enclosing a body that lies inside the body-frame box `[−h, h]` (h =
    /// semi-axes), placed at `pose`: half-extent along world axis k is `Σ_m |R_km| h_m`.
    /// For a superellipsoid this is exact on the axes where the rotation is trivial and never
    /// smaller than the tight box.
    #[inline]
    pub fn of_oriented_box(half: Vec3, pose: &Pose) -> Aabb { Aabb::of_rotated_box(half, pose.position, &pose.orientation.to_mat3()) }

    /// [`Self::of_oriented_box`] with the orientation given as its rotation matrix `r` (body →
    /// world) and the centre `c`: the same box, bit for bit, for `r = q.to_mat3()`.
    #[inline]
    pub fn of_rotated_box(half: Vec3, c: Vec3, r: &crate::linalg::Mat3) -> Aabb {
        let e = Vec3::new(
            math::abs(r.m[0][0]) * half.x + math::abs(r.m[0][1]) * half.y + math::abs(r.m[0][2]) * half.z,
            math::abs(r.m[1][0]) * half.x + math::abs(r.m[1][1]) * half.y + math::abs(r.m[1][2]) * half.z,
            math::abs(r.m[2][0]) * half.x + math::abs(r.m[2][1]) * half.y + math::abs(r.m[2][2]) * half.z,
        );
        Aabb { min: c - e, max: c + e }
    }

    /// True when the boxes overlap (touching counts as overlap).
    #[inline]
    pub fn overlaps(&self, o: &Aabb) -> bool {
        self.min.x <= o.max.x && o.min.x <= self.max.x
            && self.min.y <= o.max.y && o.min.y <= self.max.y
            && self.min.z <= o.max.z && o.min.z <= self.max.z
    }
}

/// True when the bounding spheres (radii `r_i`, `r_j` about `c_i`, `c_j`) overlap.
#[inline]
pub fn bounding_spheres_overlap(c_i: Vec3, r_i: f64, c_j: Vec3, r_j: f64) -> bool {
    let s = r_i + r_j;
    (c_j - c_i).norm2() <= s * s
}
