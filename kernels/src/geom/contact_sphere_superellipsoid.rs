//! Sphere–superellipsoid contact (either order): the common-normal iteration with the
//! sphere's exact support map `c + r n`.

use crate::error::Error;
use crate::geom::common_normal::iterative_contact;
use crate::geom::support::{SphereSupport, SuperellipsoidSupport};
use crate::geom::{Contact, Pose, WarmStart};
use crate::linalg::Vec3;
use crate::shape::Superellipsoid;

/// Contact of a sphere (centre `c`, radius `r`, orientation `pose_sphere.orientation` used only
/// to store the warm start, body `i`) with superellipsoid `b` at `pose_b` (body `j`).
/// Same contract as [`crate::geom::contact_superellipsoid_superellipsoid()`].
pub fn contact_sphere_superellipsoid(c: Vec3, r: f64, b: &Superellipsoid, pose_b: &Pose, pose_sphere: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let scale = r.min(b.rx).min(b.ry).min(b.rz);
    let sa = SphereSupport { c: Vec3::ZERO, r };
    let sb = SuperellipsoidSupport::new(b, pose_b.position - c, pose_b.orientation, scale);
    iterative_contact(&sa, &sb, c, pose_sphere.orientation, scale, warm)
}

/// Contact of superellipsoid `a` at `pose_a` (body `i`) with a sphere (centre `c`, radius
/// `r`, body `j`).
pub fn contact_superellipsoid_sphere(a: &Superellipsoid, pose_a: &Pose, c: Vec3, r: f64, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let scale = r.min(a.rx).min(a.ry).min(a.rz);
    let o = pose_a.position;
    let sa = SuperellipsoidSupport::new(a, Vec3::ZERO, pose_a.orientation, scale);
    let sb = SphereSupport { c: c - o, r };
    iterative_contact(&sa, &sb, o, pose_a.orientation, scale, warm)
}
