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
//! * no panic crosses the boundary: each entry point runs under `catch_unwind` and reports
//!   `CURVDEM_PANIC` instead (none is known to occur; the guard is defence in depth).
//!
//! Results are bit-identical to the Rust API called with the same arguments (tested by
//! `tests/c_abi.rs`, which compiles `tests/c/check.c` with the system C compiler).

#![allow(clippy::missing_safety_doc)]

use std::panic::{catch_unwind, AssertUnwindSafe};

use curvdem_kernels::phys::{self, ElasticMaterial, LinearSpring};
use curvdem_kernels::Error;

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

/// Writes through a `*mut T`, reporting NULL as `CURVDEM_NULL_POINTER` naming `field`.
unsafe fn write<T>(p: *mut T, field: &str, v: T) -> Result<(), CurvdemStatus> {
    if p.is_null() { Err(CurvdemStatus::null(field)) } else { p.write(v); Ok(()) }
}

/// An elastic material: shear modulus (Pa) and Poisson ratio.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CurvdemMaterial {
    /// Shear modulus G, Pa, in (0, inf).
    pub shear_modulus: f64,
    /// Poisson ratio ν, in [0, 0.5].
    pub poisson: f64,
}

impl CurvdemMaterial {
    fn validated(self) -> Result<ElasticMaterial, CurvdemStatus> {
        ElasticMaterial::new(self.shear_modulus, self.poisson).map_err(CurvdemStatus::from)
    }
}

/// Sphere–sphere Hertz–Mindlin stiffness (see `curvdem_kernels::phys::hertz_mindlin_sphere`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct CurvdemHmSphere {
    /// Normal force, N.
    pub fn_: f64,
    /// Normal secant stiffness Fn/δ, N/m.
    pub kn_secant: f64,
    /// Normal tangent stiffness dFn/dδ, N/m.
    pub kn: f64,
    /// Tangential no-slip stiffness, N/m.
    pub ks: f64,
}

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
        let mi = read(mat_i, "mat_i")?.validated()?;
        let mj = read(mat_j, "mat_j")?.validated()?;
        let r = phys::hertz_mindlin_sphere(r_i, r_j, delta, &mi, &mj)?;
        write(out, "out", CurvdemHmSphere { fn_: r.fn_, kn_secant: r.kn_secant, kn: r.kn, ks: r.ks })
    })
}

/// Linear-spring normal force `kn·delta` after validating `kn` and `ks`.
#[no_mangle]
pub unsafe extern "C" fn curvdem_linear_spring_normal_force(kn: f64, ks: f64, delta: f64, out_fn: *mut f64) -> CurvdemStatus {
    guarded(|| {
        let ls = LinearSpring::new(kn, ks)?;
        write(out_fn, "out_fn", ls.normal_force(delta))
    })
}
