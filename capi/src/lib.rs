//! # curvdem-capi
//!
//! A C ABI for the curvdem kernels, for solvers written in C or C++ (LIGGGHTS-style pair
//! styles, YADE functors, in-house codes). Header: `capi/include/curvdem.h`.
//!
//! Conventions:
//! * every function returns a [`CurvdemStatus`]: `code == CURVDEM_OK` or an error code, with
//!   the offending field's name and valid range copied into fixed-size NUL-terminated buffers;
//! * all structs are plain old data (`#[repr(C)]`, doubles and 32-bit integers);
//! * outputs are written through caller-owned pointers, only on success;
//! * every input is checked — non-finite values, negative overlaps, non-unit normals
//!   (`| |n| − 1 | > 1e-9`, `curvdem_kernels::tol::UNIT_NORMAL_NORM`), semi-axes outside the
//!   curvature kernel's range — and so is every output: a result that is not finite (inputs
//!   that overflow f64 together) is `CURVDEM_INVALID_PARAMETER` naming the output, never a
//!   NaN or inf written to the caller. Where a checked kernel exists
//!   (`LinearSpring::normal_force_checked`, `tangential_update_checked`, the stiffness
//!   functions) the C entry calls it, so Rust callers get the same errors;
//! * no panic crosses the boundary: each entry point runs under `catch_unwind` and reports
//!   `CURVDEM_PANIC` instead (none is known to occur; the guard is defence in depth).
//!
//! Results are bit-identical to the Rust API called with the same arguments (tested by
//! `tests/c_abi.rs`, which compiles `tests/c/check.c` with the system C compiler).

#![allow(clippy::missing_safety_doc)]

use std::panic::{catch_unwind, AssertUnwindSafe};

use curvdem_kernels::geom::{self, ContactStatus, Pose, WarmStart};
use curvdem_kernels::law::tangential::{tangential_update_checked, ContactHistory, TangentialHistory};
use curvdem_kernels::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic, ContactCurvatures, HmElliptic};
use curvdem_kernels::phys::{self, ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::{CurvatureRegularisation, Shape, Sphere, Superellipsoid};
use curvdem_kernels::{tol, Error, Method, Quat, Vec3};

/// Success.
pub const CURVDEM_OK: i32 = 0;
/// An input is outside its valid range; `field`, `value` and `range` say which.
pub const CURVDEM_INVALID_PARAMETER: i32 = 1;
/// An iterative method did not converge; `field` names what was solved.
pub const CURVDEM_NOT_CONVERGED: i32 = 2;
/// The requested combination is not supported.
pub const CURVDEM_UNSUPPORTED: i32 = 3;
/// A required pointer argument was NULL; `field` names it.
pub const CURVDEM_NULL_POINTER: i32 = 4;
/// An internal panic was caught at the boundary.
pub const CURVDEM_PANIC: i32 = 5;

/// The outcome of a call. Plain data; `field` and `range` are NUL-terminated.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CurvdemStatus {
    /// `CURVDEM_OK` or one of the error codes.
    pub code: i32,
    /// The offending value (NaN when not applicable).
    pub value: f64,
    /// The offending field's name.
    pub field: [u8; 32],
    /// The valid range, in words.
    pub range: [u8; 64],
}

fn copy_str<const N: usize>(s: &str) -> [u8; N] {
    let mut buf = [0u8; N];
    let n = s.len().min(N - 1);
    buf[..n].copy_from_slice(&s.as_bytes()[..n]);
    buf
}

impl CurvdemStatus {
    fn ok() -> Self { CurvdemStatus { code: CURVDEM_OK, value: f64::NAN, field: [0; 32], range: [0; 64] } }
    fn with(code: i32, field: &str, value: f64, range: &str) -> Self {
        CurvdemStatus { code, value, field: copy_str(field), range: copy_str(range) }
    }
    fn null(field: &str) -> Self { Self::with(CURVDEM_NULL_POINTER, field, f64::NAN, "non-NULL pointer") }
}

impl From<Error> for CurvdemStatus {
    fn from(e: Error) -> Self {
        match e {
            Error::InvalidParameter { name, value, range } => Self::with(CURVDEM_INVALID_PARAMETER, name, value, range),
            Error::NotConverged { what, residual, .. } => Self::with(CURVDEM_NOT_CONVERGED, what, residual, "converged solution"),
            Error::Unsupported(what) => Self::with(CURVDEM_UNSUPPORTED, what, f64::NAN, "a supported combination"),
            Error::Degenerate { what, value, needs } => Self::with(CURVDEM_INVALID_PARAMETER, what, value, needs),
        }
    }
}

/// Runs `f` so that neither an error nor a panic escapes as anything but a status.
fn guarded(f: impl FnOnce() -> Result<(), CurvdemStatus>) -> CurvdemStatus {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => CurvdemStatus::ok(),
        Ok(Err(s)) => s,
        Err(_) => CurvdemStatus::with(CURVDEM_PANIC, "internal", f64::NAN, "no panic"),
    }
}

/// Reads a `*const T`, reporting NULL as `CURVDEM_NULL_POINTER` naming `field`.
unsafe fn read<T: Copy>(p: *const T, field: &str) -> Result<T, CurvdemStatus> {
    if p.is_null() { Err(CurvdemStatus::null(field)) } else { Ok(*p) }
}

/// `CURVDEM_INVALID_PARAMETER` naming `field` unless every component of `v` is finite.
fn finite(field: &str, v: &[f64], range: &str) -> Result<(), CurvdemStatus> {
    match v.iter().find(|x| !x.is_finite()) {
        Some(&x) => Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, field, x, range)),
        None => Ok(()),
    }
}

/// Output guard: a result component that is not finite is reported naming the output.
fn finite_out(field: &str, v: &[f64]) -> Result<(), CurvdemStatus> { finite(field, v, "finite output (the inputs overflow f64)") }

/// A unit normal: finite and `| |n| − 1 | <= tol::UNIT_NORMAL_NORM`.
fn unit_normal(field: &str, n: [f64; 3]) -> Result<Vec3, CurvdemStatus> {
    finite(field, &n, "finite unit vector")?;
    let v = Vec3::from_array(n);
    let nn = v.norm();
    if (nn - 1.0).abs() <= tol::UNIT_NORMAL_NORM {
        Ok(v)
    } else {
        Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, field, nn, "unit vector: | |n| - 1 | <= 1e-9"))
    }
}

/// Semi-axes in the curvature kernel's range (`tol::CURVATURE_SIZE_MIN..=MAX`).
fn curvature_sizes(field: &str, s: &Shape) -> Result<(), CurvdemStatus> {
    // Spheres take the closed form 1/r, exact for every radius the shape accepts.
    if s.as_sphere().is_some() {
        return Ok(());
    }
    // the body-frame box: a superellipsoid's semi-axes
    for r in s.broad_phase_bounds().1.to_array() {
        if !(r >= tol::CURVATURE_SIZE_MIN && r <= tol::CURVATURE_SIZE_MAX) {
            return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, field, r, "1e-50 <= semi-axis <= 1e50 m (curvature)"));
        }
    }
    Ok(())
}

/// Writes through a `*mut T`, reporting NULL as `CURVDEM_NULL_POINTER` naming `field`.
unsafe fn write<T>(p: *mut T, field: &str, v: T) -> Result<(), CurvdemStatus> {
    if p.is_null() { Err(CurvdemStatus::null(field)) } else { p.write(v); Ok(()) }
}

/// An elastic material (`curvdem_material`): the kernel's `#[repr(C)]` type itself.
pub type CurvdemMaterial = ElasticMaterial;

fn validated(m: CurvdemMaterial) -> Result<ElasticMaterial, CurvdemStatus> {
    ElasticMaterial::new(m.shear_modulus, m.poisson).map_err(CurvdemStatus::from)
}

/// Sphere–sphere Hertz–Mindlin stiffness (`curvdem_hm_sphere_result`): the kernel's
/// `#[repr(C)]` result type.
pub type CurvdemHmSphere = phys::HmSphere;

/// Hertz–Mindlin stiffness of two spheres of radii `r_i`, `r_j` at overlap `delta`.
#[no_mangle]
pub unsafe extern "C" fn curvdem_hm_sphere(
    r_i: f64,
    r_j: f64,
    delta: f64,
    mat_i: *const CurvdemMaterial,
    mat_j: *const CurvdemMaterial,
    out: *mut CurvdemHmSphere,
) -> CurvdemStatus {
    guarded(|| {
        let mi = validated(read(mat_i, "mat_i")?)?;
        let mj = validated(read(mat_j, "mat_j")?)?;
        write(out, "out", phys::hertz_mindlin_sphere(r_i, r_j, delta, &mi, &mj)?)
    })
}

/// Linear-spring normal force `kn·delta` (`LinearSpring::normal_force_checked`) after
/// validating `kn` and `ks`; `delta` in `[0, inf)` (a gap has no force), the force finite.
#[no_mangle]
pub unsafe extern "C" fn curvdem_linear_spring_normal_force(kn: f64, ks: f64, delta: f64, out_fn: *mut f64) -> CurvdemStatus {
    guarded(|| {
        let ls = LinearSpring::new(kn, ks)?;
        write(out_fn, "out_fn", ls.normal_force_checked(delta)?)
    })
}

/// `Method::Accurate` (round-off accuracy).
pub const CURVDEM_METHOD_ACCURATE: i32 = 0;
/// `Method::Paper` (the paper's approximations).
pub const CURVDEM_METHOD_PAPER: i32 = 1;

fn method(m: i32) -> Result<Method, CurvdemStatus> {
    match m {
        CURVDEM_METHOD_ACCURATE => Ok(Method::Accurate),
        CURVDEM_METHOD_PAPER => Ok(Method::Paper),
        _ => Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, "method", m as f64, "CURVDEM_METHOD_ACCURATE (0) or CURVDEM_METHOD_PAPER (1)")),
    }
}

/// Principal curvatures of both bodies at a contact and the angle between their ρI
/// directions (`curvdem_curvature_pair`): the kernel's `#[repr(C)]` input type of the
/// elliptical Hertz–Mindlin stiffness.
pub type CurvdemContactCurvatures = ContactCurvatures;

/// Elliptical Hertz–Mindlin result (`curvdem_hm_elliptic_result`): the kernel's `#[repr(C)]`
/// result type.
pub type CurvdemHmElliptic = HmElliptic;

/// Elliptical Hertz–Mindlin stiffness from the contact curvatures at overlap `delta`.
#[no_mangle]
pub unsafe extern "C" fn curvdem_hm_elliptic(
    curvatures: *const CurvdemContactCurvatures,
    delta: f64,
    mat_i: *const CurvdemMaterial,
    mat_j: *const CurvdemMaterial,
    method_code: i32,
    out: *mut CurvdemHmElliptic,
) -> CurvdemStatus {
    guarded(|| {
        let c = read(curvatures, "curvatures")?;
        let mi = validated(read(mat_i, "mat_i")?)?;
        let mj = validated(read(mat_j, "mat_j")?)?;
        write(out, "out", hertz_mindlin_elliptic(&c, delta, &mi, &mj, method(method_code)?)?)
    })
}

/// A superellipsoid: semi-axes (m) and exponents in (0, 2).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemSuperellipsoid {
    /// Semi-axis along body x, m.
    pub rx: f64,
    /// Semi-axis along body y, m.
    pub ry: f64,
    /// Semi-axis along body z, m.
    pub rz: f64,
    /// Exponent ε1 (x–y cross-section).
    pub eps1: f64,
    /// Exponent ε2 (meridian).
    pub eps2: f64,
}

impl CurvdemSuperellipsoid {
    fn validated(self) -> Result<Superellipsoid, CurvdemStatus> {
        Superellipsoid::new(self.rx, self.ry, self.rz, self.eps1, self.eps2).map_err(CurvdemStatus::from)
    }
}

/// A surface point with its outward normal and principal curvatures, body frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemSurfaceCurvature {
    /// The point R(θ, φ), m.
    pub point: [f64; 3],
    /// Outward unit normal.
    pub normal: [f64; 3],
    /// Larger principal curvature, 1/m.
    pub rho1: f64,
    /// Smaller principal curvature, 1/m.
    pub rho2: f64,
    /// Unit direction of ρI (any unit tangent at umbilic points).
    pub dir1: [f64; 3],
}

/// Point, normal and principal curvatures of a superellipsoid at parametric angles
/// (θ, φ), body frame; the same as `curvdem eval curvature`.
#[no_mangle]
pub unsafe extern "C" fn curvdem_superellipsoid_curvature(
    shape: *const CurvdemSuperellipsoid,
    theta: f64,
    phi: f64,
    out: *mut CurvdemSurfaceCurvature,
) -> CurvdemStatus {
    guarded(|| {
        let s = read(shape, "shape")?.validated()?;
        curvature_sizes("shape", &Shape::Superellipsoid(s))?;
        for (name, v) in [("theta", theta), ("phi", phi)] {
            if !v.is_finite() {
                return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, name, v, "finite angle (rad)"));
            }
        }
        let p = s.point(theta, phi);
        let n = s.outward_normal(p);
        let c = s.curvature(p);
        let r = CurvdemSurfaceCurvature { point: p.to_array(), normal: n.to_array(), rho1: c.rho1, rho2: c.rho2, dir1: c.dir1.to_array() };
        finite_out("out.point", &r.point)?;
        finite_out("out.normal", &r.normal)?;
        finite_out("out.rho", &[r.rho1, r.rho2])?;
        finite_out("out.dir1", &r.dir1)?;
        write(out, "out", r)
    })
}

/// A sphere body (`shape.rx` is the radius; the other shape fields are ignored).
pub const CURVDEM_SHAPE_SPHERE: i32 = 0;
/// A superellipsoid body.
pub const CURVDEM_SHAPE_SUPERELLIPSOID: i32 = 1;

/// A posed body.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemBody {
    /// `CURVDEM_SHAPE_SPHERE` or `CURVDEM_SHAPE_SUPERELLIPSOID`.
    pub kind: i32,
    /// Shape parameters.
    pub shape: CurvdemSuperellipsoid,
    /// Centre, world frame, m.
    pub position: [f64; 3],
    /// Orientation quaternion (w, x, y, z), body → world, unit.
    pub orientation: [f64; 4],
}

impl CurvdemBody {
    fn shape_pose(self) -> Result<(Shape, Pose), CurvdemStatus> {
        let shape = match self.kind {
            CURVDEM_SHAPE_SPHERE => Shape::Sphere(Sphere::new(self.shape.rx)?),
            CURVDEM_SHAPE_SUPERELLIPSOID => Shape::Superellipsoid(self.shape.validated()?),
            k => return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, "kind", k as f64, "CURVDEM_SHAPE_SPHERE (0) or CURVDEM_SHAPE_SUPERELLIPSOID (1)")),
        };
        let [w, x, y, z] = self.orientation;
        Ok((shape, Pose { position: Vec3::from_array(self.position), orientation: Quat::new(w, x, y, z) }))
    }
}

/// Per-contact warm-start state; zero-initialise for a cold start and keep it between steps.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemWarmStart {
    /// Last normal, body i's frame.
    pub normal_body_i: [f64; 3],
    /// Non-zero when `normal_body_i` holds a previous solution.
    pub valid: i32,
    /// The solution before `normal_body_i` (body i's frame), or zeros; the next solve starts
    /// from the extrapolation of the two.
    pub previous_body_i: [f64; 3],
    /// Output only: the gap along `normal_body_i` when the last solve found the bodies apart,
    /// else 0 (see `curvdem_kernels::geom::WarmStart::gap`).
    pub gap: f64,
}

/// The contact of two bodies.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemContact {
    /// 1 when the bodies overlap, else 0 (then the other fields are zero).
    pub touching: i32,
    /// 0 converged (or closed form), 1 converged through the fallback.
    pub status: i32,
    /// Iterations used.
    pub iterations: u32,
    /// Penetration depth, m.
    pub delta: f64,
    /// Unit normal from i to j.
    pub normal: [f64; 3],
    /// Contact point, world frame.
    pub point: [f64; 3],
    /// Deepest point of i inside j.
    pub point_i: [f64; 3],
    /// Deepest point of j inside i.
    pub point_j: [f64; 3],
}

/// Contact detection between two posed bodies (see `curvdem_kernels::geom::contact`).
/// `warm` may be NULL (cold start); otherwise it is read and updated. A solve that fails
/// returns `CURVDEM_NOT_CONVERGED`.
#[no_mangle]
pub unsafe extern "C" fn curvdem_contact(
    body_i: *const CurvdemBody,
    body_j: *const CurvdemBody,
    warm: *mut CurvdemWarmStart,
    out: *mut CurvdemContact,
) -> CurvdemStatus {
    guarded(|| {
        let (si, pi) = read(body_i, "body_i")?.shape_pose()?;
        let (sj, pj) = read(body_j, "body_j")?.shape_pose()?;
        let mut ws = if warm.is_null() {
            WarmStart::default()
        } else {
            let w = *warm;
            // A stored warm start is the kernel's own unit normal; anything else would seed
            // the solver with NaN or a scaled direction.
            let n = if w.valid != 0 { unit_normal("warm.normal_body_i", w.normal_body_i)? } else { Vec3::from_array(w.normal_body_i) };
            let p = Vec3::from_array(w.previous_body_i);
            let previous_body_i = if w.valid != 0 && p != Vec3::ZERO { unit_normal("warm.previous_body_i", w.previous_body_i)? } else { Vec3::ZERO };
            WarmStart { normal_body_i: n, valid: w.valid != 0, previous_body_i, gap: 0.0 }
        };
        if out.is_null() {
            return Err(CurvdemStatus::null("out"));
        }
        let result = match geom::contact(&si, &pi, &sj, &pj, &mut ws)? {
            None => CurvdemContact::default(),
            Some(c) => CurvdemContact {
                touching: 1,
                status: match c.status { ContactStatus::Converged => 0, ContactStatus::Fallback => 1, ContactStatus::Failed => 2 },
                iterations: c.iterations,
                delta: c.delta,
                normal: c.normal.to_array(),
                point: c.point.to_array(),
                point_i: c.point_i.to_array(),
                point_j: c.point_j.to_array(),
            },
        };
        finite_out("out.delta", &[result.delta])?;
        finite_out("out.normal", &result.normal)?;
        finite_out("out.point", &result.point)?;
        finite_out("out.point_i", &result.point_i)?;
        finite_out("out.point_j", &result.point_j)?;
        if !warm.is_null() {
            *warm = CurvdemWarmStart { normal_body_i: ws.normal_body_i.to_array(), valid: ws.valid as i32, previous_body_i: ws.previous_body_i.to_array(), gap: ws.gap };
        }
        write(out, "out", result)
    })
}

/// Principal curvatures of both bodies at a contact found by `curvdem_contact`, with ω.
#[no_mangle]
pub unsafe extern "C" fn curvdem_contact_curvatures(
    body_i: *const CurvdemBody,
    body_j: *const CurvdemBody,
    contact: *const CurvdemContact,
    out: *mut CurvdemContactCurvatures,
) -> CurvdemStatus {
    guarded(|| {
        let (si, pi) = read(body_i, "body_i")?.shape_pose()?;
        let (sj, pj) = read(body_j, "body_j")?.shape_pose()?;
        let c = read(contact, "contact")?;
        if c.touching == 0 {
            return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, "contact.touching", 0.0, "1 (a contact from curvdem_contact)"));
        }
        // The poses as `curvdem_contact` checks them (geom::contact_curvatures takes them as given).
        geom::dispatch::validate_pose(&pi, "pose_i.position", "pose_i.orientation")?;
        geom::dispatch::validate_pose(&pj, "pose_j.position", "pose_j.orientation")?;
        curvature_sizes("body_i.shape", &si)?;
        curvature_sizes("body_j.shape", &sj)?;
        if !(c.delta >= 0.0 && c.delta.is_finite()) {
            return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, "contact.delta", c.delta, "0 <= delta < inf"));
        }
        let normal = unit_normal("contact.normal", c.normal)?;
        finite("contact.point", &c.point, "finite coordinates (m)")?;
        finite("contact.point_i", &c.point_i, "finite coordinates (m)")?;
        finite("contact.point_j", &c.point_j, "finite coordinates (m)")?;
        let gc = geom::Contact {
            delta: c.delta,
            normal,
            point: Vec3::from_array(c.point),
            point_i: Vec3::from_array(c.point_i),
            point_j: Vec3::from_array(c.point_j),
            iterations: c.iterations,
            status: ContactStatus::Converged,
        };
        let r = geom::contact_curvatures(&si, &pi, &sj, &pj, &gc)?;
        finite_out("out.rho", &[r.rho1_i, r.rho2_i, r.rho1_j, r.rho2_j])?;
        finite_out("out.omega", &[r.omega])?;
        write(out, "out", r)
    })
}

/// The curvature regularisation (`curvdem_curvature_regularisation`): the kernel's `#[repr(C)]`
/// type, floor and ceiling factors.
pub type CurvdemCurvatureRegularisation = CurvatureRegularisation;

/// curvdem's default floor factor (`CURVATURE_FLOOR_FACTOR`, 0.01: no surface flatter than a
/// sphere of 100 × the largest semi-axis).
pub const CURVDEM_CURVATURE_FLOOR_FACTOR: f64 = curvdem_kernels::shape::superellipsoid_curvature::CURVATURE_FLOOR_FACTOR;
/// curvdem's default ceiling factor (`CURVATURE_CEILING_FACTOR`, 100: no radius of curvature
/// below 1 % of the smallest semi-axis).
pub const CURVDEM_CURVATURE_CEILING_FACTOR: f64 = curvdem_kernels::shape::superellipsoid_curvature::CURVATURE_CEILING_FACTOR;

/// Each body's principal curvatures in `pair` clamped to its shape's bounds — `floor / L_max`
/// to `ceiling / L_min`, with the shape's largest and smallest semi-axis (a sphere's radius for
/// both) — ω kept: what curvdem's own loop (`dem::step`, `ContactCurvatures::regularised_with`)
/// feeds the Hertz–Mindlin stiffness. `reg` NULL: curvdem's defaults
/// (`CURVDEM_CURVATURE_FLOOR_FACTOR`, `CURVDEM_CURVATURE_CEILING_FACTOR`). Refused, `pair`
/// unchanged: `reg` outside `0 < floor <= 1 <= ceiling < inf` (fields `curvature.floor`,
/// `curvature.ceiling`); a curvature that is NaN or negative (`pair.rho*`; +inf is allowed and
/// becomes the ceiling); an invalid body.
#[no_mangle]
pub unsafe extern "C" fn curvdem_regularise_curvatures(
    body_i: *const CurvdemBody,
    body_j: *const CurvdemBody,
    reg: *const CurvdemCurvatureRegularisation,
    pair: *mut CurvdemContactCurvatures,
) -> CurvdemStatus {
    guarded(|| {
        let (si, _) = read(body_i, "body_i")?.shape_pose()?;
        let (sj, _) = read(body_j, "body_j")?.shape_pose()?;
        let r = if reg.is_null() { CurvatureRegularisation::DEFAULT } else { *reg };
        r.validate()?;
        let c = read(pair as *const CurvdemContactCurvatures, "pair")?;
        for (name, v) in [("pair.rho1_i", c.rho1_i), ("pair.rho2_i", c.rho2_i), ("pair.rho1_j", c.rho1_j), ("pair.rho2_j", c.rho2_j)] {
            if !(v >= 0.0) {
                return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, name, v, "0 <= curvature <= inf (1/m)"));
            }
        }
        write(pair, "pair", c.regularised_with(&si, &sj, r))
    })
}

/// Tangential history stores the force (paper eq. 1b; YADE).
pub const CURVDEM_HISTORY_FORCE: i32 = 0;
/// Tangential history stores the displacement (LIGGGHTS).
pub const CURVDEM_HISTORY_DISPLACEMENT: i32 = 1;

/// The tangential history of one contact; zero-initialise when the contact forms.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemTangentialHistory {
    /// Stored tangential force (N) or displacement (m).
    pub h: [f64; 3],
    /// Non-zero while sliding.
    pub sliding: i32,
}

/// One step of the incremental tangential law with Coulomb slip
/// (`curvdem_kernels::law::tangential::tangential_update_checked`): updates `hist`, writes the
/// tangential force on body j to `out_fs`. Refused, with `hist` unchanged: `ks`, `fn`, `mu`
/// outside `[0, inf)`; `normal` not a finite unit vector (`| |n| − 1 | <= 1e-9`); `du` or
/// `hist.h` not finite; a force or history that overflows.
#[no_mangle]
pub unsafe extern "C" fn curvdem_tangential_update(
    mode: i32,
    hist: *mut CurvdemTangentialHistory,
    normal: *const [f64; 3],
    du: *const [f64; 3],
    ks: f64,
    fn_: f64,
    mu: f64,
    out_fs: *mut [f64; 3],
) -> CurvdemStatus {
    guarded(|| {
        let mode = match mode {
            CURVDEM_HISTORY_FORCE => TangentialHistory::Force,
            CURVDEM_HISTORY_DISPLACEMENT => TangentialHistory::Displacement,
            m => return Err(CurvdemStatus::with(CURVDEM_INVALID_PARAMETER, "mode", m as f64, "CURVDEM_HISTORY_FORCE (0) or CURVDEM_HISTORY_DISPLACEMENT (1)")),
        };
        let n = Vec3::from_array(read(normal, "normal")?);
        let d = Vec3::from_array(read(du, "du")?);
        if hist.is_null() {
            return Err(CurvdemStatus::null("hist"));
        }
        if out_fs.is_null() {
            return Err(CurvdemStatus::null("out_fs"));
        }
        let h0 = *hist;
        let mut state = ContactHistory { h: Vec3::from_array(h0.h), sliding: h0.sliding != 0 };
        let fs = tangential_update_checked(mode, &mut state, n, d, ks, fn_, mu)?;
        *hist = CurvdemTangentialHistory { h: state.h.to_array(), sliding: state.sliding as i32 };
        write(out_fs, "out_fs", fs.to_array())
    })
}
