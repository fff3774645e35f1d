//! Small fixed-size linear algebra: 3-vectors, 3×3 matrices and unit quaternions.
//!
//! Plain `Copy` structs with public fields so that C callers and serde see plain data.
//! Quaternions follow the Hamilton convention, `q = w + x i + y j + z k`; `q.rotate(v)`
//! maps body-frame vectors to the world frame.

use core::ops::{Add, AddAssign, Div, Index, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::math;

/// A 3-vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Vec3 {
    /// x component.
    pub x: f64,
    /// y component.
    pub y: f64,
    /// z component.
    pub z: f64,
}

impl Vec3 {
    /// The zero vector.
    pub const ZERO: Vec3 = Vec3 { x: 0.0, y: 0.0, z: 0.0 };
    /// Unit x.
    pub const X: Vec3 = Vec3 { x: 1.0, y: 0.0, z: 0.0 };
    /// Unit y.
    pub const Y: Vec3 = Vec3 { x: 0.0, y: 1.0, z: 0.0 };
    /// Unit z.
    pub const Z: Vec3 = Vec3 { x: 0.0, y: 0.0, z: 1.0 };

    /// Builds a vector.
    #[inline(always)]
    pub const fn new(x: f64, y: f64, z: f64) -> Self { Vec3 { x, y, z } }
    /// All components equal to `v`.
    #[inline(always)]
    pub const fn splat(v: f64) -> Self { Vec3 { x: v, y: v, z: v } }
    /// Dot product.
    #[inline(always)]
    pub fn dot(self, o: Vec3) -> f64 { self.x * o.x + self.y * o.y + self.z * o.z }
    /// Cross product.
    #[inline(always)]
    pub fn cross(self, o: Vec3) -> Vec3 {
        Vec3::new(self.y * o.z - self.z * o.y, self.z * o.x - self.x * o.z, self.x * o.y - self.y * o.x)
    }
    /// Squared Euclidean norm.
    #[inline(always)]
    pub fn norm2(self) -> f64 { self.dot(self) }
    /// Euclidean norm.
    #[inline(always)]
    pub fn norm(self) -> f64 { math::sqrt(self.norm2()) }
    /// The unit vector along `self`, or `None` for a zero or non-finite vector.
    #[inline]
    pub fn try_normalize(self) -> Option<Vec3> {
        let n = self.norm();
        if n > 0.0 && n.is_finite() { Some(self / n) } else { None }
    }
    /// Component-wise product.
    #[inline(always)]
    pub fn mul_elem(self, o: Vec3) -> Vec3 { Vec3::new(self.x * o.x, self.y * o.y, self.z * o.z) }
    /// Component-wise absolute value.
    #[inline(always)]
    pub fn abs(self) -> Vec3 { Vec3::new(math::abs(self.x), math::abs(self.y), math::abs(self.z)) }
    /// Component-wise minimum.
    #[inline(always)]
    pub fn min(self, o: Vec3) -> Vec3 { Vec3::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z)) }
    /// Component-wise maximum.
    #[inline(always)]
    pub fn max(self, o: Vec3) -> Vec3 { Vec3::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z)) }
    /// Largest component.
    #[inline(always)]
    pub fn max_elem(self) -> f64 { self.x.max(self.y).max(self.z) }
    /// True when all components are finite.
    #[inline(always)]
    pub fn is_finite(self) -> bool { self.x.is_finite() && self.y.is_finite() && self.z.is_finite() }
    /// Components as an array.
    #[inline(always)]
    pub const fn to_array(self) -> [f64; 3] { [self.x, self.y, self.z] }
    /// From an array.
    #[inline(always)]
    pub const fn from_array(a: [f64; 3]) -> Self { Vec3 { x: a[0], y: a[1], z: a[2] } }
    /// Outer product `self ⊗ o`.
    #[inline]
    pub fn outer(self, o: Vec3) -> Mat3 {
        Mat3 { m: [
            [self.x * o.x, self.x * o.y, self.x * o.z],
            [self.y * o.x, self.y * o.y, self.y * o.z],
            [self.z * o.x, self.z * o.y, self.z * o.z],
        ] }
    }
    /// A unit vector orthogonal to `self` (which must be non-zero); deterministic.
    pub fn any_orthonormal(self) -> Vec3 {
        let a = self.abs();
        let helper = if a.x <= a.y && a.x <= a.z { Vec3::X } else if a.y <= a.z { Vec3::Y } else { Vec3::Z };
        let t = self.cross(helper);
        t / t.norm()
    }
}

impl Add for Vec3 { type Output = Vec3; #[inline(always)] fn add(self, o: Vec3) -> Vec3 { Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z) } }
impl Sub for Vec3 { type Output = Vec3; #[inline(always)] fn sub(self, o: Vec3) -> Vec3 { Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z) } }
impl Neg for Vec3 { type Output = Vec3; #[inline(always)] fn neg(self) -> Vec3 { Vec3::new(-self.x, -self.y, -self.z) } }
impl Mul<f64> for Vec3 { type Output = Vec3; #[inline(always)] fn mul(self, s: f64) -> Vec3 { Vec3::new(self.x * s, self.y * s, self.z * s) } }
impl Mul<Vec3> for f64 { type Output = Vec3; #[inline(always)] fn mul(self, v: Vec3) -> Vec3 { v * self } }
impl Div<f64> for Vec3 { type Output = Vec3; #[inline(always)] fn div(self, s: f64) -> Vec3 { Vec3::new(self.x / s, self.y / s, self.z / s) } }
impl AddAssign for Vec3 { #[inline(always)] fn add_assign(&mut self, o: Vec3) { *self = *self + o; } }
impl SubAssign for Vec3 { #[inline(always)] fn sub_assign(&mut self, o: Vec3) { *self = *self - o; } }
impl MulAssign<f64> for Vec3 { #[inline(always)] fn mul_assign(&mut self, s: f64) { *self = *self * s; } }
impl Index<usize> for Vec3 {
    type Output = f64;
    #[inline(always)]
    fn index(&self, i: usize) -> &f64 { match i { 0 => &self.x, 1 => &self.y, _ => &self.z } }
}

/// A 3×3 matrix, row-major.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Mat3 {
    /// Rows.
    pub m: [[f64; 3]; 3],
}

impl Mat3 {
    /// The zero matrix.
    pub const ZERO: Mat3 = Mat3 { m: [[0.0; 3]; 3] };
    /// The identity.
    pub const IDENTITY: Mat3 = Mat3 { m: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] };
    /// From rows.
    #[inline(always)]
    pub const fn from_rows(r0: Vec3, r1: Vec3, r2: Vec3) -> Self { Mat3 { m: [[r0.x, r0.y, r0.z], [r1.x, r1.y, r1.z], [r2.x, r2.y, r2.z]] } }
    /// From columns.
    #[inline(always)]
    pub const fn from_cols(c0: Vec3, c1: Vec3, c2: Vec3) -> Self { Mat3 { m: [[c0.x, c1.x, c2.x], [c0.y, c1.y, c2.y], [c0.z, c1.z, c2.z]] } }
    /// Diagonal matrix.
    #[inline(always)]
    pub const fn diag(d: Vec3) -> Self { Mat3 { m: [[d.x, 0.0, 0.0], [0.0, d.y, 0.0], [0.0, 0.0, d.z]] } }
    /// Row `i`.
    #[inline(always)]
    pub const fn row(&self, i: usize) -> Vec3 { Vec3::new(self.m[i][0], self.m[i][1], self.m[i][2]) }
    /// Column `j`.
    #[inline(always)]
    pub const fn col(&self, j: usize) -> Vec3 { Vec3::new(self.m[0][j], self.m[1][j], self.m[2][j]) }
    /// Transpose.
    #[inline]
    pub fn transpose(&self) -> Mat3 { Mat3::from_cols(self.row(0), self.row(1), self.row(2)) }
    /// Matrix–vector product.
    #[inline(always)]
    pub fn mul_vec(&self, v: Vec3) -> Vec3 { Vec3::new(self.row(0).dot(v), self.row(1).dot(v), self.row(2).dot(v)) }
    /// `selfᵀ v`.
    #[inline(always)]
    pub fn tr_mul_vec(&self, v: Vec3) -> Vec3 { self.row(0) * v.x + self.row(1) * v.y + self.row(2) * v.z }
    /// Matrix product.
    pub fn mul_mat(&self, o: &Mat3) -> Mat3 {
        let mut r = Mat3::ZERO;
        for i in 0..3 { for j in 0..3 { r.m[i][j] = self.m[i][0] * o.m[0][j] + self.m[i][1] * o.m[1][j] + self.m[i][2] * o.m[2][j]; } }
        r
    }
    /// Trace.
    #[inline]
    pub fn trace(&self) -> f64 { self.m[0][0] + self.m[1][1] + self.m[2][2] }
    /// Sum.
    pub fn add(&self, o: &Mat3) -> Mat3 {
        let mut r = *self;
        for i in 0..3 { for j in 0..3 { r.m[i][j] += o.m[i][j]; } }
        r
    }
    /// Scaled copy.
    pub fn scale(&self, s: f64) -> Mat3 {
        let mut r = *self;
        for row in r.m.iter_mut() { for v in row.iter_mut() { *v *= s; } }
        r
    }
    /// Determinant.
    pub fn det(&self) -> f64 { self.row(0).dot(self.row(1).cross(self.row(2))) }
}

/// A rotation as a unit quaternion `w + x i + y j + z k` (Hamilton convention).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Quat {
    /// Scalar part.
    pub w: f64,
    /// i component.
    pub x: f64,
    /// j component.
    pub y: f64,
    /// k component.
    pub z: f64,
}

impl Default for Quat { fn default() -> Self { Quat::IDENTITY } }

impl Quat {
    /// No rotation.
    pub const IDENTITY: Quat = Quat { w: 1.0, x: 0.0, y: 0.0, z: 0.0 };
    /// Builds a quaternion (not normalised).
    #[inline(always)]
    pub const fn new(w: f64, x: f64, y: f64, z: f64) -> Self { Quat { w, x, y, z } }
    /// Rotation by `angle` (rad) about the unit `axis`.
    pub fn from_axis_angle(axis: Vec3, angle: f64) -> Quat {
        let (s, c) = math::sin_cos(0.5 * angle);
        Quat::new(c, axis.x * s, axis.y * s, axis.z * s)
    }
    /// Rotation by the rotation vector `v` (axis × angle); exact for any |v|.
    pub fn from_rotation_vector(v: Vec3) -> Quat {
        let angle = v.norm();
        if angle < 1e-8 {
            // Taylor: sin(a/2)/a = 1/2 - a²/48; cos(a/2) = 1 - a²/8 (error < a⁴/384 < 1e-34).
            let s = 0.5 - angle * angle / 48.0;
            Quat::new(1.0 - angle * angle / 8.0, v.x * s, v.y * s, v.z * s)
        } else {
            Quat::from_axis_angle(v / angle, angle)
        }
    }
    /// Norm.
    #[inline]
    pub fn norm(self) -> f64 { math::sqrt(self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z) }
    /// The unit quaternion along `self`, or `None` for a zero or non-finite one.
    pub fn try_normalize(self) -> Option<Quat> {
        let n = self.norm();
        if n > 0.0 && n.is_finite() { Some(Quat::new(self.w / n, self.x / n, self.y / n, self.z / n)) } else { None }
    }
    /// Conjugate (the inverse rotation of a unit quaternion).
    #[inline(always)]
    pub fn conj(self) -> Quat { Quat::new(self.w, -self.x, -self.y, -self.z) }
    /// Hamilton product `self · o` (apply `o` first, then `self`).
    #[inline]
    pub fn mul(self, o: Quat) -> Quat {
        Quat::new(
            self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
            self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            self.w * o.y - self.x * o.z + self.y * o.w + self.z * o.x,
            self.w * o.z + self.x * o.y - self.y * o.x + self.z * o.w,
        )
    }
    /// Rotates a body-frame vector into the world frame.
    #[inline]
    pub fn rotate(self, v: Vec3) -> Vec3 {
        let u = Vec3::new(self.x, self.y, self.z);
        let t = u.cross(v) * 2.0;
        v + t * self.w + u.cross(t)
    }
    /// Rotates a world-frame vector into the body frame.
    #[inline]
    pub fn inverse_rotate(self, v: Vec3) -> Vec3 { self.conj().rotate(v) }
    /// The rotation matrix `R` with `R v = self.rotate(v)`; its columns are the body axes in
    /// the world frame.
    pub fn to_mat3(self) -> Mat3 {
        let (w, x, y, z) = (self.w, self.x, self.y, self.z);
        Mat3 { m: [
            [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
            [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
            [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
        ] }
    }
    /// True when all components are finite.
    pub fn is_finite(self) -> bool { self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_matches_matrix_and_inverse() {
        let q = Quat::new(0.3, -0.2, 0.9, 0.1).try_normalize().unwrap();
        let v = Vec3::new(0.7, -1.3, 2.1);
        let a = q.rotate(v);
        let b = q.to_mat3().mul_vec(v);
        assert!((a - b).norm() < 1e-15 * 4.0, "{a:?} vs {b:?}");
        assert!((q.inverse_rotate(a) - v).norm() < 1e-15 * 8.0);
        assert!((a.norm() - v.norm()).abs() < 1e-15 * 4.0);
    }

    /// `tr_mul_vec` is the transpose's `mul_vec`, bit for bit (the support maps take world
    /// vectors to the body frame with it instead of a stored transpose). Reassociating its sum
    /// (`row(0)·x + (row(1)·y + row(2)·z)`) fails this.
    #[test]
    fn transposed_product_is_the_transpose_times_the_vector_bit_for_bit() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..10_000 {
            let q = Quat::new(next(), next(), next(), next()).try_normalize().unwrap_or(Quat::IDENTITY);
            let m = q.to_mat3();
            let v = Vec3::new(next(), next() * 1e3, next() * 1e-3);
            let (a, b) = (m.tr_mul_vec(v), m.transpose().mul_vec(v));
            assert_eq!([a.x.to_bits(), a.y.to_bits(), a.z.to_bits()], [b.x.to_bits(), b.y.to_bits(), b.z.to_bits()], "{m:?} {v:?}");
        }
    }

    #[test]
    fn product_composes_rotations() {
        let p = Quat::from_axis_angle(Vec3::Z, 0.4);
        let q = Quat::from_axis_angle(Vec3::new(1.0, 1.0, 0.0) / 2f64.sqrt(), -1.1);
        let v = Vec3::new(0.2, 0.5, -0.9);
        let a = p.mul(q).rotate(v);
        let b = p.rotate(q.rotate(v));
        assert!((a - b).norm() < 1e-15 * 8.0);
    }

    #[test]
    fn rotation_vector_small_and_large_agree_with_axis_angle() {
        let axis = Vec3::new(0.0, 0.6, 0.8);
        for angle in [1e-12, 1e-9, 1e-7, 0.3, 3.0] {
            let a = Quat::from_rotation_vector(axis * angle);
            let b = Quat::from_axis_angle(axis, angle);
            assert!((a.w - b.w).abs() + (a.x - b.x).abs() + (a.y - b.y).abs() + (a.z - b.z).abs() < 1e-15 * 8.0);
        }
    }
}
