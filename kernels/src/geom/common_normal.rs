//! The common-normal solver for two convex bodies given by their support maps.
//!
//! # Formulation
//!
//! For convex bodies `a` and `b` with support functions `h_a(n) = max_{x∈a} n·x`, the overlap
//! along a unit direction `n` (pointing from `a` to `b`) is
//!
//! `g(n) = h_a(n) + h_b(−n) = n·(p_a(n) − p_b(−n))`,
//!
//! where `p_a(n)` is the point of `a` with outward normal `n` (its support point) and
//! `p_b(−n)` the point of `b` with outward normal `−n`. By the separating-axis theorem the
//! bodies are disjoint iff `g(n) < 0` for some `n`, and the penetration depth (the minimum
//! translation distance) is `δ = min_n g(n)`. The stationarity condition of `g` on the unit
//! sphere is the *common-normal* condition: `p_a − p_b` is parallel to `n`, and `n` is the
//! outward normal of `a` at `p_a` and the inward normal of `b` at `p_b`.
//!
//! The Riemannian gradient of `g` on the sphere is the tangential part of `p_a − p_b`; its
//! Hessian is `R_a + R_b − δ I`, with `R` the radius-of-curvature tensors (`dp/dn`). Newton's
//! method on the two tangent coordinates of `n`, with the Hessian eigenvalues floored
//! ([`tol::CONTACT_MIN_RADIUS_REL`]), a step cap and an Armijo backtracking line search, is
//! monotone in `g`; any trial direction with `g < 0` is a certificate of separation. A step
//! that overshoots the 1-D minimum along its direction (strong-Wolfe test, `OVERSHOOT`) is
//! refined by an exact line search: near the symmetry planes of a body with ε < 2/3 the
//! Hessian of `g` is unbounded and plain Newton bounces across the plane (see `line_minimum`).
//! When the current step is at most 1e-6 rad, moves neither support point by more than 1e-5
//! body sizes (`PREDICT_MAX_MOVE`), and — unless it is the first step of the run — follows a
//! full Newton step with quadratic convergence (the next step, estimated as
//! `len³/prev_len²`, is below 1 % of the stopping angle), the run ends on that step without
//! evaluating the supports at its end: the points move by the radius-of-curvature tensors
//! and δ follows from the quadratic model (`predicted_end`). A warm-started contact then costs two support-pair evaluations instead
//! of three: 5 970 callgrind instructions instead of 7 790 (ε = 0.5, `examples/contact_cost.rs`),
//! with the reference accuracy unchanged (`kernels/tests/geom_reference.rs`). The cofactor
//! determinant of the radius tensor (`shape/superellipsoid_support.rs`) and the pair routines' checks of centres
//! and orientations brought it to 6 090 (ε = 1.4: 6 630; before 6 500). The step lengths are
//! compared squared and the floor test of the model Hessian is a determinant test (no square
//! root unless a step is capped or the floor applies), normalisations take one division, and
//! one evaluation takes both support maps together ([`SupportMap::support_radii_pair`]; for two
//! ε1 = ε2 superellipsoids their powers in paired lanes of the crate's own `exp2`/`log2`):
//! with the support map's changes and the shape validation on the bits 4 330 instructions at
//! ε = 0.5 (ε = 1.4: 4 650; measured before them in the same build setup 6 320 / 6 870), the
//! reference accuracy unchanged.
//!
//! A Newton run that stalls or exceeds its budget is followed by a fallback: `g` is sampled
//! on a Fibonacci sphere of [`FALLBACK_DIRECTIONS`] directions, and a strongly damped Newton
//! run starts from the best one. If that fails too, the solve is reported as failed.

use crate::shape::support_map::{SupportMap, SupportPoint, Sym2};
use crate::linalg::Vec3;
use crate::math;
use crate::tol;

/// Newton iterations before the fallback is tried (the default of
/// [`SolverSettings::max_iterations`]).
pub const MAX_ITERATIONS: u32 = 40;

/// The run's choices of the common-normal solver: its stopping angle, the iteration budget of
/// the primary Newton run, and whether a solve starts from the pair's last normal. `Default`
/// is the solver as validated (`kernels/tests/geom_reference.rs`,
/// `reference/charts/contact_convergence.csv`): [`tol::CONTACT_NORMAL_ANGLE`], [`MAX_ITERATIONS`],
/// warm start on. The costs and errors of other choices in a sheared packing are in
/// `reference/charts/solver_*` (`curvdem study solver`; 300-grain G3 shear against a 1e-12 rad
/// reference): overlaps of one step within 6.7e-14 (relative, largest) warm and 8.7e-12 cold at
/// 1e-9 rad, 2.7e-7 warm and 1.1e-3 cold at 1e-4 rad; cold starts cost 4.9× the warm step
/// (4.07 against 1.00 iterations per contact); with warm starts a stopping angle of 1e-4 rad
/// lets the normals lag (0.16 iterations per contact) and the overlaps drift by 0.16 within
/// 300 steps. Without warm start no extrapolated start is taken either.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct SolverSettings {
    /// Stopping angle, rad: a run ends when its predicted normal correction is at most this,
    /// in [`SolverSettings::TOLERANCE_MIN`, `SolverSettings::TOLERANCE_MAX`] (default 1e-9).
    /// The overlap's error is second order in it (`δ` is stationary in `n`).
    pub tolerance: f64,
    /// Newton iterations of the primary run before the fallback (global sampling and a damped
    /// run of [`FALLBACK_ITERATIONS`]) is tried, in [1, [`SolverSettings::MAX_ITERATIONS_MAX`]]
    /// (default [`MAX_ITERATIONS`]).
    pub max_iterations: u32,
    /// Start each solve from the extrapolation of the pair's last two normals (default); when
    /// false, every solve is a cold start (centre line, then the 14 candidate directions).
    pub warm_start: bool,
    /// Kinematic contact reuse, rad: the DEM loop keeps a superellipsoid pair's last solved
    /// contact — its support points fixed in the bodies, its normal turning with body `i`, its
    /// curvatures as solved — while the first-order bound of the normal's change since that solve
    /// is at most this angle, and solves again after (see
    /// [`crate::dem::reuse_rates`]). 0 (the default): every contact is solved every
    /// step. In [0, [`SolverSettings::REUSE_ANGLE_MAX`]]. Contact routines outside the loop do
    /// not read it.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "is_zero"))]
    pub reuse_angle: f64,
}

/// Serialisation filter: a field at its default 0 is left out of records (so that they read
/// and write as before it existed).
#[cfg(feature = "serde")]
fn is_zero(x: &f64) -> bool { *x == 0.0 }

impl Default for SolverSettings {
    fn default() -> Self { SolverSettings::DEFAULT }
}

impl SolverSettings {
    /// The validated solver: 1e-9 rad, 40 iterations, warm start.
    pub const DEFAULT: SolverSettings = SolverSettings { tolerance: tol::CONTACT_NORMAL_ANGLE, max_iterations: MAX_ITERATIONS, warm_start: true, reuse_angle: 0.0 };
    /// Smallest stopping angle, rad: the tangential gradient of `g` is known to round-off,
    /// ~1e-16 of the pair's size, so the Newton step cannot be resolved much below 1e-14 rad
    /// (a run would end in the fallback, or fail).
    pub const TOLERANCE_MIN: f64 = 1e-14;
    /// Largest stopping angle, rad (0.01 rad: an overlap error of ~5e-5 of the radius of
    /// curvature).
    pub const TOLERANCE_MAX: f64 = 1e-2;
    /// Largest iteration budget of the primary run.
    pub const MAX_ITERATIONS_MAX: u32 = 10_000;
    /// Largest reuse angle, rad: the reused overlap's error is second order in the angle,
    /// `≲ 2 θ² (R_i + 2 R_j)` for radii of curvature `R` (see
    /// [`crate::dem::reuse_rates`]), which at 1e-4 rad is ~1e-7 of a flat face's
    /// radius — the order of the smallest overlaps of a consolidated packing.
    pub const REUSE_ANGLE_MAX: f64 = 1e-4;

    /// True for [`SolverSettings::DEFAULT`] (records leave the default out).
    pub fn is_default(&self) -> bool { *self == SolverSettings::DEFAULT }

    /// Checks the numbers; the error names `solver.tolerance`, `solver.max_iterations` or
    /// `solver.reuse_angle` and the valid range.
    pub fn validate(&self) -> Result<(), crate::Error> {
        if !(self.tolerance >= Self::TOLERANCE_MIN && self.tolerance <= Self::TOLERANCE_MAX) {
            return Err(crate::Error::invalid("solver.tolerance", self.tolerance, "1e-14 <= solver.tolerance <= 1e-2 (rad)"));
        }
        if !(self.max_iterations >= 1 && self.max_iterations <= Self::MAX_ITERATIONS_MAX) {
            return Err(crate::Error::invalid("solver.max_iterations", self.max_iterations as f64, "1 <= solver.max_iterations <= 10000"));
        }
        if !(self.reuse_angle >= 0.0 && self.reuse_angle <= Self::REUSE_ANGLE_MAX) {
            return Err(crate::Error::invalid("solver.reuse_angle", self.reuse_angle, "0 <= solver.reuse_angle <= 1e-4 (rad; 0: no reuse)"));
        }
        Ok(())
    }
}
/// Directions sampled by the fallback.
pub const FALLBACK_DIRECTIONS: u32 = 256;
/// Newton iterations of the fallback run.
pub const FALLBACK_ITERATIONS: u32 = 200;
/// Largest Newton step (rad) of the primary run; larger steps are scaled down.
const MAX_STEP: f64 = 0.5;
/// Largest Newton step (rad) of the fallback run.
const FALLBACK_MAX_STEP: f64 = 0.1;
/// Armijo sufficient-decrease constant.
const ARMIJO: f64 = 1e-4;
/// Line-search halvings before a run is declared stalled.
const MAX_HALVINGS: u32 = 40;
/// A Newton step whose end slope `φ'(1)` exceeds this fraction of `|φ'(0)|` (strong Wolfe
/// curvature test) overshot the 1-D minimum and is refined by an exact line search.
const OVERSHOOT: f64 = 0.5;
/// The exact line search stops when `|φ'| ≤ LINE_SLOPE_REL |φ'(0)|`.
const LINE_SLOPE_REL: f64 = 1e-3;
/// Evaluations of the exact line search.
const LINE_EVALUATIONS: u32 = 30;

/// The result of a solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// A separating direction was found: no contact.
    Separated {
        /// A separating direction (from `a` towards `b`): `g(normal) < 0`.
        normal: Vec3,
        /// The gap along it, `−g(normal) > 0`.
        gap: f64,
        /// Support-pair evaluations used.
        iterations: u32,
    },
    /// The common normal was found with `δ = g(n) ≥ 0`.
    Overlap {
        /// Unit normal from `a` to `b`.
        normal: Vec3,
        /// Support point of `a` (deepest point of `a` inside `b`).
        point_a: Vec3,
        /// Support point of `b` (deepest point of `b` inside `a`).
        point_b: Vec3,
        /// Penetration depth.
        delta: f64,
        /// Newton iterations used (including the fallback's).
        iterations: u32,
        /// True when the fallback produced the result.
        fallback: bool,
    },
    /// Neither the Newton run nor the fallback converged.
    Failed {
        /// Iterations used.
        iterations: u32,
        /// Last predicted normal correction, rad.
        residual: f64,
    },
}

/// The curvature tensors (Weingarten maps, unfloored, 1/m) of both bodies at the support
/// points of the solve's last evaluation, in its tangent basis `(t1, t2)` (world frame, ⊥ the
/// evaluated normal), with their determinants from the shapes' cofactors
/// ([`crate::shape::support_map::SupportPoint::curvature`]). The last evaluation is at the
/// returned normal, or — when the run ended on a predicted step (`predicted_end`) — at a
/// normal at most `PREDICT_MAX_STEP` = 1e-6 rad from it, whose support points are at most
/// `PREDICT_MAX_MOVE` = 1e-5 length scales from the returned ones.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SolverCurvatures {
    /// The evaluated normal (from `a` to `b`).
    pub n: Vec3,
    /// First tangent of the basis.
    pub t1: Vec3,
    /// Second tangent of the basis.
    pub t2: Vec3,
    /// Curvature tensor of body `a` (outward normal `n`), 1/m.
    pub a: Sym2,
    /// Its determinant, 1/m².
    pub det_a: f64,
    /// Curvature tensor of body `b` (outward normal `−n`), 1/m.
    pub b: Sym2,
    /// Its determinant, 1/m².
    pub det_b: f64,
}

/// What an evaluation keeps of the support points' curvature tensors: nothing (`()`, the
/// plain contact: zero-sized, so the solve costs what it did without them) or both bodies'
/// ([`Tensors`], for [`iterative_contact_curvatures`]).
trait Keep: Copy {
    /// What a solve returns beside its [`Outcome`].
    type Out: Copy + Default;
    fn of(a: &SupportPoint, b: &SupportPoint) -> Self;
    fn out(self, n: Vec3, t1: Vec3, t2: Vec3) -> Self::Out;
}

impl Keep for () {
    type Out = ();
    #[inline(always)]
    fn of(_: &SupportPoint, _: &SupportPoint) -> Self {}
    #[inline(always)]
    fn out(self, _: Vec3, _: Vec3, _: Vec3) {}
}

#[derive(Clone, Copy)]
struct Tensors {
    ma: Sym2,
    mb: Sym2,
    da: f64,
    db: f64,
}

impl Keep for Tensors {
    type Out = SolverCurvatures;
    #[inline(always)]
    fn of(a: &SupportPoint, b: &SupportPoint) -> Self { Tensors { ma: a.curvature, mb: b.curvature, da: a.curvature_det, db: b.curvature_det } }
    #[inline(always)]
    fn out(self, n: Vec3, t1: Vec3, t2: Vec3) -> SolverCurvatures {
        SolverCurvatures { n, t1, t2, a: self.ma, det_a: self.da, b: self.mb, det_b: self.db }
    }
}

#[derive(Clone, Copy)]
struct Eval<K: Keep> {
    n: Vec3,
    t1: Vec3,
    t2: Vec3,
    pa: Vec3,
    pb: Vec3,
    ra: Sym2,
    rb: Sym2,
    keep: K,
    delta: f64,
    g1: f64,
    g2: f64,
}

impl<K: Keep> Eval<K> {
    #[inline(always)]
    fn out(&self) -> K::Out { self.keep.out(self.n, self.t1, self.t2) }
}

/// `v/|v|` with one division, or `None` for a zero or non-finite `v`.
#[inline(always)]
fn unit(v: Vec3) -> Option<Vec3> {
    let n2 = v.norm2();
    if n2 > 0.0 && n2 <= f64::MAX { Some(v * (1.0 / math::sqrt(n2))) } else { None }
}

/// A unit vector ⊥ the unit `n` ([`Vec3::any_orthonormal`] with one division).
#[inline(always)]
fn tangent(n: Vec3) -> Vec3 {
    let a = n.abs();
    let helper = if a.x <= a.y && a.x <= a.z { Vec3::X } else if a.y <= a.z { Vec3::Y } else { Vec3::Z };
    let t = n.cross(helper);
    t * (1.0 / math::sqrt(t.norm2()))
}

#[inline(always)]
fn evaluate<K: Keep, A: SupportMap, B: SupportMap>(a: &A, b: &B, n: Vec3) -> Option<Eval<K>> {
    let t1 = tangent(n);
    let t2 = n.cross(t1);
    let (sa, sb) = a.support_radii_pair(b, n, t1, t2)?;
    let w = sa.point - sb.point;
    let e = Eval { n, t1, t2, pa: sa.point, pb: sb.point, ra: sa.radii, rb: sb.radii, keep: K::of(&sa, &sb), delta: n.dot(w), g1: t1.dot(w), g2: t2.dot(w) };
    if e.delta.is_finite() && e.g1.is_finite() && e.g2.is_finite() { Some(e) } else { None }
}

enum Run<O> {
    /// The outcome and, for an overlap, what the run kept of its last evaluation.
    Done(Outcome, O),
    Stalled { iterations: u32, residual: f64 },
}

/// One damped Newton run from `n0`. Inlined (into the primary run and the fallback): its
/// returned run and kept tensors were copied by `memcpy` once per contact.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn newton<K: Keep, A: SupportMap, B: SupportMap>(a: &A, b: &B, n0: Vec3, scale: f64, max_iter: u32, max_step: f64, floor: f64, angle: f64, fallback: bool) -> Run<K::Out> {
    let round = tol::CONTACT_ROUNDOFF_REL * scale;
    let mut cur: Eval<K> = match unit(n0).and_then(|n| evaluate(a, b, n)) {
        Some(e) => e,
        None => return Run::Stalled { iterations: 0, residual: f64::INFINITY },
    };
    // The last predicted step length, squared (its square root is the reported residual).
    let mut residual2 = f64::INFINITY;
    // Squared length of the last accepted step if it was a full Newton step, else ∞.
    let mut prev_len2 = f64::INFINITY;
    // Step lengths are compared squared: no square root unless a step is capped.
    let angle2 = angle * angle;
    let predict_rate2 = (PREDICT_MARGIN * angle) * (PREDICT_MARGIN * angle);
    for it in 0..max_iter {
        if cur.delta < 0.0 {
            return Run::Done(Outcome::Separated { normal: cur.n, gap: -cur.delta, iterations: it + 1 }, K::Out::default());
        }
        // Model Hessian K = R_a + R_b − δ I, eigenvalues floored: no shift when K − floor·I is
        // positive semi-definite (diagonal and determinant test, no eigenvalues); otherwise
        // the shift that lifts the smaller eigenvalue to the floor.
        let k = cur.ra.plus(cur.rb).plus(Sym2::iso(-cur.delta));
        let (fa, fc) = (k.a - floor, k.c - floor);
        let shift = if fa >= 0.0 && fc >= 0.0 && fa * fc >= k.b * k.b {
            0.0
        } else {
            let (lmax, lmin) = k.eigenvalues();
            if !(lmax.is_finite() && lmin.is_finite()) {
                return Run::Stalled { iterations: it, residual: math::sqrt(residual2) };
            }
            if lmin < floor { floor - lmin } else { 0.0 }
        };
        let (ka, kb, kc) = (k.a + shift, k.b, k.c + shift);
        let inv_det = 1.0 / (ka * kc - kb * kb);
        let mut s1 = -(kc * cur.g1 - kb * cur.g2) * inv_det;
        let mut s2 = -(ka * cur.g2 - kb * cur.g1) * inv_det;
        let len2 = s1 * s1 + s2 * s2;
        if !(len2 <= f64::MAX) {
            return Run::Stalled { iterations: it, residual: math::sqrt(residual2) };
        }
        residual2 = len2;
        if len2 <= angle2 {
            return Run::Done(Outcome::Overlap {
                normal: cur.n, point_a: cur.pa, point_b: cur.pb, delta: cur.delta, iterations: it, fallback,
            }, cur.out());
        }
        // Quadratic convergence observed: the step after this one would be about
        // `len³/prev_len²`. When that is below the stopping angle (with a margin) and this step
        // is small, take it without evaluating the supports at its end (see `predicted_end`).
        if shift == 0.0 && len2 <= PREDICT_MAX_STEP * PREDICT_MAX_STEP && len2 * len2 * len2 <= predict_rate2 * prev_len2 * prev_len2 {
            if let Some(o) = predicted_end(&cur, s1, s2, PREDICT_MAX_MOVE * scale, it + 1, fallback) {
                return Run::Done(o, cur.out());
            }
        }
        let capped = len2 > max_step * max_step;
        if capped {
            let c = max_step / math::sqrt(len2);
            s1 *= c;
            s2 *= c;
        }
        let mut accepted = false;
        for halvings in 0..MAX_HALVINGS {
            let trial = unit(cur.n + cur.t1 * s1 + cur.t2 * s2).and_then(|n| evaluate(a, b, n));
            if let Some(e) = trial {
                if e.delta < 0.0 {
                    return Run::Done(Outcome::Separated { normal: e.n, gap: -e.delta, iterations: it + 1 }, K::Out::default());
                }
                let slope = cur.g1 * s1 + cur.g2 * s2;
                if e.delta <= cur.delta + ARMIJO * slope + round {
                    let v = cur.t1 * s1 + cur.t2 * s2;
                    let refined = overshoots(&e, v, slope);
                    cur = if refined {
                        match line_minimum(a, b, cur.n, v, slope, e) {
                            Ok(m) => m,
                            Err((normal, gap)) => return Run::Done(Outcome::Separated { normal, gap, iterations: it + 1 }, K::Out::default()),
                        }
                    } else {
                        e
                    };
                    // Only a full, unrefined Newton step counts for the convergence-rate test.
                    prev_len2 = if refined || capped || halvings > 0 { f64::INFINITY } else { len2 };
                    accepted = true;
                    break;
                }
            }
            s1 *= 0.5;
            s2 *= 0.5;
        }
        if !accepted {
            return Run::Stalled { iterations: it + 1, residual: math::sqrt(residual2) };
        }
    }
    Run::Stalled { iterations: max_iter, residual: math::sqrt(residual2) }
}

/// The strong-Wolfe overshoot test `φ'(1) > OVERSHOOT · (−φ'(0))` of an accepted step
/// (`slope = φ'(0) ≤ 0`), with [`directional_slope`] at `t = 1` compared squared: no square
/// root or division.
#[inline(always)]
fn overshoots<K: Keep>(e: &Eval<K>, v: Vec3, slope: f64) -> bool {
    let num = e.g1 * e.t1.dot(v) + e.g2 * e.t2.dot(v);
    let rhs = OVERSHOOT * -slope;
    num > 0.0 && num * num > rhs * rhs * (1.0 + v.dot(v))
}

/// Largest Newton step (rad) that may end a run without an evaluation at its end: the
/// first-order update of the support points leaves `~|dR/dn| |s|²` ≤ 1e-10 body sizes for
/// radius derivatives up to 1e2 sizes, inside the surface-point budget, and the normal is
/// already converged to `~len³/prev_len²`.
const PREDICT_MAX_STEP: f64 = 1e-6;
/// Largest support-point move (relative to the pair's length scale) that `predicted_end` may
/// take to first order. The neglected term is `~|dR/dn| |s|²/2 = |R s| |s| / (2θ)`, with θ the
/// angle over which the radius-of-curvature tensor changes by itself; a move of 1e-5 sizes at
/// `|s| ≤` [`PREDICT_MAX_STEP`] keeps it below 1e-8 sizes (the surface-point budget) for θ down
/// to 5e-4 rad. The step-length tests alone do not bound the move: where `R` grows by orders
/// of magnitude within one step — the contact point of a sharp body (ε → 2) sliding along
/// its nearly straight edge against the flat face of a boxy one (ε → 0) — the Newton steps
/// shrink as fast as under quadratic convergence while the support points are still a tenth
/// of a size apart tangentially. Found by the contact-geometry fuzz target (ε = 0.30 against
/// ε = (0.30, 1.88): δ came out 9e-5 too large from one side; regression test
/// `kernels/tests/geom_contact.rs`, `shortcut_not_taken_where_curvature_jumps`).
const PREDICT_MAX_MOVE: f64 = 1e-5;
/// Safety factor on the predicted next step `len³/prev_len²` against
/// [`tol::CONTACT_NORMAL_ANGLE`]: the quadratic-convergence constant may grow between steps.
const PREDICT_MARGIN: f64 = 1e-2;

/// The end of the Newton step `s = (s1, s2)` from `e` without new support evaluations: the
/// normal `normalize(n + s)` (a second-order retraction), the support points moved to first
/// order, `p_a + R_a s` and `p_b − R_b s` (`dp/dn` is the radius-of-curvature tensor), and
/// the overlap from the quadratic model, `δ + g·s + sᵀKs/2 = δ + g·s/2` (since `Ks = −g`),
/// exact to `O(|s|³)`. `None` when the result would not be a plain overlap, or when either
/// support point would move by more than `max_move` (see [`PREDICT_MAX_MOVE`]).
#[inline(always)]
fn predicted_end<K: Keep>(e: &Eval<K>, s1: f64, s2: f64, max_move: f64, iterations: u32, fallback: bool) -> Option<Outcome> {
    let n = unit(e.n + e.t1 * s1 + e.t2 * s2)?;
    // (a function, not a closure: the closure was left out of line, a call per body)
    #[inline(always)]
    fn mv(t1: Vec3, t2: Vec3, r: &Sym2, s1: f64, s2: f64) -> Vec3 { t1 * (r.a * s1 + r.b * s2) + t2 * (r.b * s1 + r.c * s2) }
    let (move_a, move_b) = (mv(e.t1, e.t2, &e.ra, s1, s2), mv(e.t1, e.t2, &e.rb, s1, s2));
    if !(move_a.norm2() <= max_move * max_move && move_b.norm2() <= max_move * max_move) {
        return None;
    }
    let delta = e.delta + 0.5 * (e.g1 * s1 + e.g2 * s2);
    if !(delta >= 0.0) {
        return None;
    }
    Some(Outcome::Overlap { normal: n, point_a: e.pa + move_a, point_b: e.pb - move_b, delta, iterations, fallback })
}

/// `φ'(t)` for `φ(t) = g(normalize(n + t v))` (`v ⊥ n`) at the evaluation `e` of
/// `normalize(n + t v)`: the tangential gradient `p_a − p_b` projected on the path's tangent,
/// `dn/dt = (v − (n_t·v) n_t) / |n + t v|`.
#[inline]
fn directional_slope<K: Keep>(e: &Eval<K>, v: Vec3, t: f64) -> f64 {
    (e.g1 * e.t1.dot(v) + e.g2 * e.t2.dot(v)) / math::sqrt(1.0 + t * t * v.dot(v))
}

/// Exact line search along `normalize(n + t v)`, `t ∈ [0, 1]`, for a Newton step that
/// overshot (`φ'(0) = slope0 < 0 < φ'(1)`): Illinois regula falsi on `φ'`, stopping when
/// `|φ'| ≤ LINE_SLOPE_REL |φ'(0)|` or after [`LINE_EVALUATIONS`] evaluations; returns the
/// evaluation with the smallest overlap among `end` (the Armijo-accepted step) and the
/// search points, or `Err((n, −g(n)))` with a separating direction and its gap.
///
/// Why: near the symmetry planes of a body with ε < 1 its support point moves as
/// `|n_⊥|^(ε/(2−ε))`, so `g` grows like `|s|^(1 + ε/(2−ε))` across them and its Hessian is
/// unbounded there. For that power Newton's step overshoots by the factor `(2 − 2ε)/ε`, which
/// exceeds 1 for ε < 2/3: the plain iteration bounces across the plane without converging
/// (the G3 specimens, ε ≈ 0.64). The 1-D minimum along the Newton direction removes the
/// overshoot; a smooth minimum (where `φ'(1) ≈ 0`) never triggers the search.
fn line_minimum<K: Keep, A: SupportMap, B: SupportMap>(a: &A, b: &B, n: Vec3, v: Vec3, slope0: f64, end: Eval<K>) -> Result<Eval<K>, (Vec3, f64)> {
    let (mut lo, mut flo) = (0.0, slope0);
    let (mut hi, mut fhi) = (1.0, directional_slope(&end, v, 1.0));
    let mut best = end;
    let mut side = 0i8;
    for _ in 0..LINE_EVALUATIONS {
        let t = (lo * fhi - hi * flo) / (fhi - flo);
        let t = if t > lo && t < hi { t } else { 0.5 * (lo + hi) };
        let Some(e) = (n + v * t).try_normalize().and_then(|m| evaluate(a, b, m)) else { break };
        if e.delta < 0.0 {
            return Err((e.n, -e.delta));
        }
        if e.delta < best.delta {
            best = e;
        }
        let f = directional_slope(&e, v, t);
        if math::abs(f) <= LINE_SLOPE_REL * -slope0 {
            break;
        }
        if f < 0.0 {
            lo = t;
            flo = f;
            if side == -1 { fhi *= 0.5; }
            side = -1;
        } else {
            hi = t;
            fhi = f;
            if side == 1 { flo *= 0.5; }
            side = 1;
        }
    }
    Ok(best)
}

/// The `k`-th of `count` directions of a Fibonacci sphere (nearly uniform).
pub fn fibonacci_direction(k: u32, count: u32) -> Vec3 {
    let golden = math::PI * (3.0 - math::sqrt(5.0));
    let z = 1.0 - (2.0 * k as f64 + 1.0) / count as f64;
    let rho = math::sqrt((1.0 - z * z).max(0.0));
    let (s, c) = math::sin_cos(golden * k as f64);
    Vec3::new(rho * c, rho * s, z)
}

/// Solves for the common normal of `a` and `b`, starting from the direction `n0` (from `a`
/// towards `b`). `scale` is the pair's length scale (the smaller bounding radius).
pub fn solve<A: SupportMap, B: SupportMap>(a: &A, b: &B, n0: Vec3, scale: f64) -> Outcome { solve_with(a, b, n0, scale, &SolverSettings::DEFAULT) }

/// [`solve`] with the stopping angle and iteration budget of `settings` (its `warm_start`
/// concerns the caller's choice of `n0`, see [`crate::geom::contact_with`]).
pub fn solve_with<A: SupportMap, B: SupportMap>(a: &A, b: &B, n0: Vec3, scale: f64, settings: &SolverSettings) -> Outcome { solve_keeping::<(), A, B>(a, b, n0, scale, settings).0 }

/// [`solve_with`], with what `K` keeps of the last support evaluation of an overlap (the
/// default otherwise). Inlined into its callers: returned by value, its outcome and tensors
/// (≈ 200 bytes) were copied by `memcpy` twice per contact.
#[inline(always)]
fn solve_keeping<K: Keep, A: SupportMap, B: SupportMap>(a: &A, b: &B, n0: Vec3, scale: f64, settings: &SolverSettings) -> (Outcome, K::Out) {
    let floor = tol::CONTACT_MIN_RADIUS_REL * scale;
    let angle = settings.tolerance;
    let used = match newton::<K, A, B>(a, b, n0, scale, settings.max_iterations, MAX_STEP, floor, angle, false) {
        Run::Done(o, k) => return (o, k),
        Run::Stalled { iterations, .. } => iterations,
    };
    // Fallback: global sampling of g, then a damped run from the best direction.
    let mut best = (f64::INFINITY, Vec3::ZERO);
    for k in 0..FALLBACK_DIRECTIONS {
        let n = fibonacci_direction(k, FALLBACK_DIRECTIONS);
        let (pa, pb) = match (a.support(n), b.support(-n)) {
            (Some(pa), Some(pb)) => (pa, pb),
            _ => continue,
        };
        let g = n.dot(pa - pb);
        if g < 0.0 {
            return (Outcome::Separated { normal: n, gap: -g, iterations: used + k + 1 }, K::Out::default());
        }
        if g < best.0 {
            best = (g, n);
        }
    }
    if !best.0.is_finite() {
        return (Outcome::Failed { iterations: used + FALLBACK_DIRECTIONS, residual: f64::INFINITY }, K::Out::default());
    }
    let base = used + FALLBACK_DIRECTIONS;
    match newton::<K, A, B>(a, b, best.1, scale, FALLBACK_ITERATIONS, FALLBACK_MAX_STEP, floor * 1e3, angle, true) {
        Run::Done(Outcome::Overlap { normal, point_a, point_b, delta, iterations, .. }, k) => {
            (Outcome::Overlap { normal, point_a, point_b, delta, iterations: base + iterations, fallback: true }, k)
        }
        Run::Done(Outcome::Separated { normal, gap, iterations }, _) => (Outcome::Separated { normal, gap, iterations: base + iterations }, K::Out::default()),
        Run::Done(Outcome::Failed { iterations, residual }, _) | Run::Stalled { iterations, residual } => {
            (Outcome::Failed { iterations: base + iterations, residual }, K::Out::default())
        }
    }
}

/// Cold-start check: the smallest overlap `g` among, for each body, its three axes and the
/// four normals of the faces of its inscribed octahedron (∝ (±1/rx, ±1/ry, ±1/rz)), each
/// oriented towards the other body (14 support pairs). Sharp superellipsoids (ε → 2) touch
/// face to face or face to vertex, where Newton from the centre line can stop at a
/// non-global stationary point.
fn best_candidate<A: SupportMap, B: SupportMap>(a: &A, b: &B, q_i: crate::linalg::Quat) -> (f64, Vec3) {
    let d = b.centre() - a.centre();
    let g = |n: Vec3| match (a.support(n), b.support(-n)) { (Some(pa), Some(pb)) => n.dot(pa - pb), _ => f64::INFINITY };
    let mut best = (f64::INFINITY, q_i.rotate(Vec3::X));
    for (q, h) in [a.frame(), b.frame()] {
        let inv = Vec3::new(1.0 / h.x, 1.0 / h.y, 1.0 / h.z);
        let cands = [
            Vec3::X, Vec3::Y, Vec3::Z,
            inv, Vec3::new(-inv.x, inv.y, inv.z), Vec3::new(inv.x, -inv.y, inv.z), Vec3::new(inv.x, inv.y, -inv.z),
        ];
        for c in cands {
            let Some(mut n) = q.rotate(c).try_normalize() else { continue };
            if n.dot(d) < 0.0 { n = -n; }
            let v = g(n);
            if v < best.0 { best = (v, n); }
        }
    }
    best
}

/// The starting normal of a warm solve (body `i`'s frame): the linear extrapolation
/// `normalize(2 n − n_previous)` of the last two solutions when both are held, else the last.
///
/// Why: in a DEM run a contact normal turns smoothly from step to step, so the last normal is
/// off by one step's turn and Newton needs a second evaluation; the extrapolation is off by
/// the change of the turn. On the 1000-grain superellipsoid bench packing (HM, 100 steps,
/// `examples/dem_profile.rs`) the first Newton step fell from 1e-5–1e-4 rad (97 % of
/// contacts) to 1e-7–1e-5 rad, and the loop's time by 13 %.
#[inline]
fn extrapolated_start(warm: &crate::geom::WarmStart) -> Vec3 {
    let (n, p) = (warm.normal_body_i, warm.previous_body_i);
    if p.norm2() > 0.0 {
        (n * 2.0 - p).try_normalize().unwrap_or(n)
    } else {
        n
    }
}

/// The iterative contact of two support maps placed in a frame whose origin is `origin`
/// (world), with the warm start kept in the frame of body `i` (orientation `q_i`); `scale` is
/// the pair's length scale (the smallest semi-axis). Shared by
/// the sphere–superellipsoid and superellipsoid–superellipsoid routines.
#[inline(always)]
pub(crate) fn iterative_contact<A: SupportMap, B: SupportMap>(
    a: &A,
    b: &B,
    origin: Vec3,
    q_i: crate::linalg::Quat,
    scale: f64,
    warm: &mut crate::geom::WarmStart,
    settings: &SolverSettings,
) -> Result<Option<crate::geom::Contact>, crate::Error> {
    Ok(iterative_contact_keeping::<(), A, B>(a, b, origin, q_i, scale, warm, settings)?.map(|(c, ())| c))
}

/// [`iterative_contact`] with the solver's curvature tensors at the contact
/// ([`SolverCurvatures`]); the same contact and warm start, bit for bit.
#[inline(always)]
pub(crate) fn iterative_contact_curvatures<A: SupportMap, B: SupportMap>(
    a: &A,
    b: &B,
    origin: Vec3,
    q_i: crate::linalg::Quat,
    scale: f64,
    warm: &mut crate::geom::WarmStart,
    settings: &SolverSettings,
) -> Result<Option<(crate::geom::Contact, SolverCurvatures)>, crate::Error> {
    iterative_contact_keeping::<Tensors, A, B>(a, b, origin, q_i, scale, warm, settings)
}

#[inline(always)]
fn iterative_contact_keeping<K: Keep, A: SupportMap, B: SupportMap>(
    a: &A,
    b: &B,
    origin: Vec3,
    q_i: crate::linalg::Quat,
    scale: f64,
    warm: &mut crate::geom::WarmStart,
    settings: &SolverSettings,
) -> Result<Option<(crate::geom::Contact, K::Out)>, crate::Error> {
    use crate::geom::{Contact, ContactStatus};
    // without warm starts every solve is a cold one (the history is still written: the
    // separation certificate reads its gap)
    let cold = !warm.valid || !settings.warm_start;
    let n0 = if cold {
        match (b.centre() - a.centre()).try_normalize() { Some(d) => d, None => q_i.rotate(Vec3::X) }
    } else {
        q_i.rotate(extrapolated_start(warm))
    };
    let (mut out, mut kept) = solve_keeping::<K, A, B>(a, b, n0, scale, settings);
    // Cold starts: a stationary point is accepted only if no candidate direction beats it;
    // otherwise Newton restarts from the best candidate and the smaller overlap wins.
    if cold {
        if let Outcome::Overlap { delta, iterations, .. } = out {
            let (g, n) = best_candidate(a, b, q_i);
            if g < delta - tol::CONTACT_ROUNDOFF_REL * scale {
                (out, kept) = match solve_keeping::<K, A, B>(a, b, n, scale, settings) {
                    (Outcome::Overlap { delta: d2, .. }, _) if d2 > delta => (out, kept),
                    (Outcome::Overlap { normal, point_a, point_b, delta, iterations: k, fallback }, k2) => {
                        (Outcome::Overlap { normal, point_a, point_b, delta, iterations: iterations + k, fallback }, k2)
                    }
                    other => other,
                };
            }
        }
    }
    match out {
        Outcome::Separated { normal, gap, .. } => {
            *warm = crate::geom::WarmStart { normal_body_i: q_i.inverse_rotate(normal), valid: true, previous_body_i: Vec3::ZERO, gap };
            Ok(None)
        }
        Outcome::Overlap { normal, point_a, point_b, delta, iterations, fallback } => {
            let previous_body_i = if warm.valid { warm.normal_body_i } else { Vec3::ZERO };
            *warm = crate::geom::WarmStart { normal_body_i: q_i.inverse_rotate(normal), valid: true, previous_body_i, gap: 0.0 };
            if !(delta > 0.0) {
                return Ok(None);
            }
            let (pi, pj) = (origin + point_a, origin + point_b);
            Ok(Some((
                Contact {
                    delta,
                    normal,
                    point: (pi + pj) * 0.5,
                    point_i: pi,
                    point_j: pj,
                    iterations,
                    status: if fallback { ContactStatus::Fallback } else { ContactStatus::Converged },
                },
                kept,
            )))
        }
        Outcome::Failed { iterations, residual } => {
            *warm = crate::geom::WarmStart::default();
            Err(crate::Error::NotConverged { what: "contact common normal", iterations, residual })
        }
    }
}
