//! The byte decoding shared by the contact-geometry fuzz target and `decode_case`, which
//! prints a crash input as the Rust of a regression test.
//!
//! Bytes → two shapes (sphere or superellipsoid, semi-axes in [0.05, 5], exponents in
//! [0.3, 1.9]), two poses (body i at the origin, body j within a few sizes, any rotation), a
//! plane for body i and a warm-start direction. Missing bytes read as zero.
//!
//! The decoder targets (`scene_toml`, `lab_scene_toml`, `particles_csv`, `checkpoint_json`)
//! share [`assert_named`], the check that a rejection carries its message.

use curvdem_kernels::geom::{Plane, Pose};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// One decoded fuzz case.
#[derive(Clone, Copy, Debug)]
pub struct Case {
    /// Body i.
    pub si: Shape,
    /// Body j.
    pub sj: Shape,
    /// Pose of i (at the origin).
    pub pi: Pose,
    /// Pose of j.
    pub pj: Pose,
    /// A plane for the plane-contact check.
    pub plane: Plane,
    /// A warm-start direction (body i's frame).
    pub warm_dir: Vec3,
    /// The smaller body size (smallest semi-axis or radius).
    pub scale: f64,
}

struct Bytes<'a>(&'a [u8], usize);
impl Bytes<'_> {
    fn unit(&mut self) -> f64 {
        let mut v = 0u32;
        for _ in 0..3 {
            v = (v << 8) | *self.0.get(self.1).unwrap_or(&0) as u32;
            self.1 += 1;
        }
        v as f64 / 16_777_215.0
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 { lo + (hi - lo) * self.unit() }
    fn direction(&mut self, default: Vec3) -> Vec3 {
        Vec3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0)).try_normalize().unwrap_or(default)
    }
}

fn shape(b: &mut Bytes) -> Shape {
    let kind = b.unit();
    let r = b.range(0.05, 5.0);
    if kind < 0.2 {
        Shape::Sphere(Sphere::new(r).expect("radius in [0.05, 5]"))
    } else {
        let (ry, rz) = (r * b.range(0.3, 3.0), r * b.range(0.3, 3.0));
        let (e1, e2) = (b.range(0.3, 1.9), b.range(0.3, 1.9));
        let (e1, e2) = if kind < 0.4 { (1.0, 1.0) } else if kind < 0.7 { (e1, e1) } else { (e1, e2) };
        Shape::Superellipsoid(Superellipsoid::new(r, ry.max(0.05), rz.max(0.05), e1, e2).expect("semi-axes and exponents in range"))
    }
}

fn pose(b: &mut Bytes, spread: f64) -> Pose {
    let p = Vec3::new(b.range(-spread, spread), b.range(-spread, spread), b.range(-spread, spread));
    let q = Quat::new(b.range(-1.0, 1.0), b.range(-1.0, 1.0), b.range(-1.0, 1.0), b.range(-1.0, 1.0)).try_normalize().unwrap_or(Quat::IDENTITY);
    Pose { position: p, orientation: q }
}

/// The smallest semi-axis (or the radius).
pub fn size(s: &Shape) -> f64 {
    s.length_scale()
}

/// Decodes a fuzz input.
pub fn decode(data: &[u8]) -> Case {
    let mut b = Bytes(data, 0);
    let (si, sj) = (shape(&mut b), shape(&mut b));
    let spread = 1.5 * (size(&si) + size(&sj)) + 0.5;
    let (pi, pj) = (pose(&mut b, 0.0), pose(&mut b, spread));
    let normal = b.direction(Vec3::Z);
    let plane = Plane { normal, offset: b.range(-spread, spread) };
    let warm_dir = b.direction(Vec3::X);
    Case { si, sj, pi, pj, plane, warm_dir, scale: size(&si).min(size(&sj)) }
}

/// `g(n) = h_i(n) + h_j(−n)` for `n` from `i` to `j` (world frame).
pub fn overlap_along(si: &Shape, pi: &Pose, sj: &Shape, pj: &Pose, n: Vec3) -> f64 {
    let world = |s: &Shape, p: &Pose, d: Vec3| p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(d)));
    n.dot(world(si, pi, n) - world(sj, pj, -n))
}

/// A rejection must be an error value that says what is wrong. The decoders return
/// `Result<_, String>` whose message names the field or section and its valid range (or the
/// parser's line and column); here the message must at least be present: 8 or more
/// non-blank characters. Panics (the fuzz failure) otherwise, naming the stage that refused.
pub fn assert_named(message: &str, stage: &str) {
    assert!(message.trim().chars().count() >= 8, "{stage}: rejected without a message: {message:?}");
}

#[cfg(test)]
mod tests {
    use super::assert_named;

    /// The wrong variant the decoder targets catch: a rejection without a message.
    #[test]
    #[should_panic(expected = "rejected without a message")]
    fn a_blank_rejection_fails() { assert_named("  \n", "params") }

    #[test]
    fn a_named_rejection_passes() { assert_named("model.kn = -1: valid range is 0 < kn < inf", "params") }
}
