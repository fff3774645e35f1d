//! Sphere–superellipsoid contact (either order): the common-normal iteration with the
//! sphere's exact support map `c + r n`.

use crate::error::Error;
use crate::geom::common_normal::iterative_contact;
use crate::geom::support::{SphereSupport, SuperellipsoidSupport};
use crate::geom::{centre_offset, finite_orientation, Contact, Pose, WarmStart};
use crate::linalg::Vec3;
use crate::shape::Superellipsoid;

/// Contact of a sphere (centre `c`, radius `r`, orientation `pose_sphere.orientation` used only
/// to store the warm start, body `i`) with superellipsoid `b` at `pose_b` (body `j`).
/// Same contract as [`crate::geom::contact_superellipsoid_superellipsoid()`]; errors name
/// `c` and `pose_b.position` / `pose_b.orientation` / `pose_sphere.orientation`.
pub fn contact_sphere_superellipsoid(c: Vec3, r: f64, b: &Superellipsoid, pose_b: &Pose, pose_sphere: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let d = centre_offset(c, pose_b.position, "c", "pose_b.position")?;
    finite_orientation(pose_b.orientation, "pose_b.orientation")?;
    finite_orientation(pose_sphere.orientation, "pose_sphere.orientation")?;
    let scale = r.min(b.rx).min(b.ry).min(b.rz);
    let sa = SphereSupport { c: Vec3::ZERO, r };
    let sb = SuperellipsoidSupport::new(b, d, pose_b.orientation, scale);
    iterative_contact(&sa, &sb, c, pose_sphere.orientation, scale, warm)
}

/// Contact of superellipsoid `a` at `pose_a` (body `i`) with a sphere (centre `c`, radius
/// `r`, body `j`). Errors name `pose_a.position`, `pose_a.orientation` and `c`.
pub fn contact_superellipsoid_sphere(a: &Superellipsoid, pose_a: &Pose, c: Vec3, r: f64, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let o = pose_a.position;
    let d = centre_offset(o, c, "pose_a.position", "c")?;
    finite_orientation(pose_a.orientation, "pose_a.orientation")?;
    let scale = r.min(a.rx).min(a.ry).min(a.rz);
    let sa = SuperellipsoidSupport::new(a, Vec3::ZERO, pose_a.orientation, scale);
    let sb = SphereSupport { c: d, r };
    iterative_contact(&sa, &sb, o, pose_a.orientation, scale, warm)
}
