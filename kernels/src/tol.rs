//! Named tolerances. Every comparison threshold in the crate lives here with its reason;
//! modules may add their own constants here (one place to review the accuracy budget).

/// Relative accuracy target of `Method::Accurate` special functions (elliptic integrals,
/// ellipse ratio): a few ulps of f64 (2.2e-16) times the condition number of the formulas.
pub const ACCURATE_SPECIAL_REL: f64 = 1e-14;

/// DEM watchdog: default largest overlap as a fraction of the smaller particle size. The
/// paper's specimens at 100 kPa have mean δ/r ≈ 1e-3 (HM) to 1e-2 (LS2), but the strongest
/// force chains carry ~10 ⟨fn⟩: a 2000-sphere G1-LS2 specimen reached δ/r = 0.05 in shear
/// (`scripts/reproduce.sh`, reference/REPRODUCTION.md), which an earlier 5 % limit stopped.
/// 10 % leaves that margin and is still well below where the contact laws lose meaning.
pub const DEM_MAX_OVERLAP_FRACTION: f64 = 0.1;

/// DEM watchdog: default factor by which the mechanical energy may exceed the energy budget
/// (initial energy + work of walls and gravity) before the run is called a blow-up. Leapfrog's
/// energy error at a stable step is a few percent at most; an instability grows geometrically.
pub const DEM_ENERGY_BLOWUP_FACTOR: f64 = 10.0;

/// HM critical-step estimate: the reference overlap (fraction of the smaller size) at which the
/// HM tangent stiffness is evaluated before contacts exist. 1 % exceeds the overlaps of the
/// paper's packings (≈ 0.1 % at 100 kPa).
pub const DEM_HM_REFERENCE_OVERLAP: f64 = 0.01;

/// Relative accuracy target of the accurate ellipse-ratio solver (issue spec: 1e-13; the
/// Newton iteration stops at round-off, measured 3e-16).
pub const ACCURATE_RATIO_REL: f64 = 1e-13;

/// Relative accuracy target of the accurate Hertz–Mindlin stiffness against the quadrature
/// reference: the reference's own quadrature is good to ~1e-25, the kernel's error is that of
/// α, K, E (≤ 1e-14) propagated through a handful of products and square roots.
pub const ACCURATE_STIFFNESS_REL: f64 = 1e-11;

/// The elliptical Hertz–Mindlin formula must reproduce the sphere formula (eq. 3–4) to this
/// relative accuracy when both bodies are spheres (the two share no code path for α, K, E).
pub const SPHERE_LIMIT_REL: f64 = 1e-12;

/// Published absolute error bound of A&S 17.3.34 for K (paper Appendix 2).
pub const PAPER_K_ABS: f64 = 3e-5;

/// Published absolute error bound of A&S 17.3.36 for E (paper Appendix 2).
pub const PAPER_E_ABS: f64 = 4e-5;

/// Published absolute error bound of the Antoine et al. (2006) fit for α (paper Appendix 3).
pub const PAPER_ALPHA_ABS: f64 = 5.86e-6;

/// The crate's `math::exp2` (table and polynomial, `math/exp2_log2.rs`): largest error in ulp
/// of the result on the normal range against the 60-digit reference
/// (`kernels/tests/math_exp2_log2.rs`). Two roundings (the table entry and the final sum)
/// and a truncation of 5.4e-19: measured 1.45 ulp (1 570 rows).
pub const EXP2_ULP: f64 = 2.0;

/// The crate's `math::log2`: largest absolute error relative to `max(1, |log2 x|)`
/// (the error that enters a power `2^(k log2 a)` as `k ln 2` times itself, relative), against
/// the 60-digit reference. Rounding of the table entry, of `e + log2 c_j` and of the last sum:
/// measured 2.5e-16 (1 521 rows).
pub const LOG2_ABS: f64 = 2.0 * f64::EPSILON;

/// The powers `exp2(k log2 a)` of the superellipsoid support map: relative error per unit of
/// `1 + |k log2 a|` (the rounding of the exponent `y = k log2 a`, `|y| 2^-53`, is amplified to
/// `ln 2 |y| 2^-53` relative by the exponential, on top of the errors of `log2` and `exp2`),
/// against the 60-digit reference at `a ∈ [1e-12, 1]` and the shape exponents: measured
/// 1.5e-16 (1 900 rows).
pub const POW2_REL_PER_LOG: f64 = 2.0 * f64::EPSILON;

/// The crate's `math::sin_cos_small` (`math/sin_cos.rs`) at `x = θ/2` of `math::sin_cos_half`:
/// largest error in ulp of `sin(θ/2)` and of `cos(θ/2)` against the 60-digit reference
/// (`kernels/tests/math_sin_cos.rs`), the polynomial's range and the backend beyond. One
/// rounding of the last sum dominates: measured 0.503 ulp (3 911 angles).
pub const SIN_COS_HALF_ULP: f64 = 1.0;

/// `math::sin_cos_half`'s double angle, `sin θ = 2 s c` (error in ulp of `sin θ`) and
/// `cos θ = 1 − 2 s²` (absolute error in units of 2^-53, the ulp of 1/2..1): the half
/// angle's errors and two more roundings; measured 1.36 ulp and 2.31 (the latter at θ ≈ −2,
/// on the backend's range, where `1 − 2 s²` sums three half-ulp errors of size 1/2).
pub const SIN_COS_DOUBLE_ULP: f64 = 3.0;

/// `math::sin_cos_half` on its polynomial range `|θ| ≤ 1/8` (the DEM's rotation sub-steps):
/// all four outputs, in the units of [`SIN_COS_HALF_ULP`] and [`SIN_COS_DOUBLE_ULP`];
/// measured 0.503, 1.26 and 0.507 (3 809 angles).
pub const SIN_COS_POLY_ULP: f64 = 1.5;

/// The crate's `math::atan2_first_quadrant` (`math/atan.rs`, the contact's principal angle
/// ω): largest error in ulp of the result against the 60-digit reference
/// (`kernels/tests/math_atan2.rs`); the division `u` (≈ 1.5 ulp of `u`, which is at most the
/// size of the result), the table's two-double sum and the `π/2 −` reflection, about 2 ulp
/// by that count: measured 1.70 ulp (5 561 pairs, worst at a segment end `t = 1/16`).
pub const ATAN2_ULP: f64 = 2.5;

/// Contact detection (geom): the common-normal Newton iteration stops when its predicted
/// correction of the contact normal is below this angle (rad). The penetration depth is
/// stationary in the normal, so its error is about `K |Δn|²/2` with `K` the summed radii of
/// curvature: far below round-off of δ for any `K` below 1e8 body radii.
pub const CONTACT_NORMAL_ANGLE: f64 = 1e-9;

/// Contact detection: Armijo line-search slack for round-off, in units of the pair's length
/// scale. Support points are computed to a few ulps of the body size (2.2e-16 each, a few
/// operations deep), so a decrease smaller than this is noise, not an increase.
pub const CONTACT_ROUNDOFF_REL: f64 = 64.0 * f64::EPSILON;

/// Contact detection: smallest radius of curvature used by the Newton model, relative to the
/// pair's length scale. Sharp tips (ε → 2) have radii of curvature → 0 and make the model
/// Hessian `R_i + R_j − δ I` indefinite; the eigenvalues are floored at this value (a
/// Levenberg–Marquardt shift), which only slows convergence, never changes the solution.
pub const CONTACT_MIN_RADIUS_REL: f64 = 1e-6;

/// Contact detection: largest radius of curvature used by the Newton model, relative to the
/// pair's length scale. Flat faces (ε → 0) have zero curvature at their centres; capping the
/// radius at 1e12 body sizes keeps the 2×2 solve finite without moving its solution.
pub const CONTACT_MAX_RADIUS_REL: f64 = 1e12;

/// Contact input validation: a pose quaternion must have `| |q| − 1 | ≤` this. Quaternions
/// integrated in f64 and renormalised each step stay within ~1e-15; 1e-9 rejects only
/// unnormalised input.
pub const POSE_QUAT_NORM: f64 = 1e-9;

/// Margin of the two regions of `Superellipsoid::contains_point` that decide a point without
/// the powers: points beyond `1 + m` on an axis are outside and points within `1 − m` of the
/// inner sphere or octahedron inside by at least `m` in `f`, while the floating-point `f`
/// errs by a few 1e-16 (libm's `pow` within an ulp, the nested power's exponent ≤ 5 in the
/// paper's range): 1e-6 leaves a factor > 1e8, and the points between (a shell of relative
/// thickness 2e-6 about each region's edge) go to `f` itself, so the answer is unchanged.
pub const CONTAINS_MARGIN: f64 = 1e-6;

/// Contact curvatures: a surface point is treated as umbilic (ρI direction undefined, ω
/// reported as 0) when `ρI − ρII ≤` this times ρI. At that level the ω term of eq. 14
/// changes F_ρ by less than 1e-10.
pub const CONTACT_UMBILIC_REL: f64 = 1e-10;

/// Curvatures of a superellipsoid pair from the contact solver
/// ([`crate::geom::contact_and_curvatures`]) against the separate evaluation at the contact
/// points ([`crate::geom::contact_curvatures`]), after the shapes' bounds: each body's ρI and
/// ρII differ by at most this times its ρI. The solver's tensors are those of its last
/// evaluation, at the contact normal (rounding) or — when the run ended on a predicted step,
/// 88 374 of 89 206 contacts on the consolidated G3 specimen — at a normal ≤ 1e-6 rad from it,
/// where ρ moves by `|dρ/dn|` · 1e-6 (largest near the edges of ε = 0.5 bodies). Measured
/// (`kernels/tests/geom_contact_curvatures.rs`, 3 515 warm contacts over η ∈ [1, 1.5],
/// ε ∈ [0.5, 1.4]): 1.1e-4, 9 % of curvatures above 1e-6. The Hertz theory takes the curvature
/// as constant over the contact patch, whose angular size `~√(δ/R)` is ≥ 1e-3 rad for
/// δ/R ≥ 1e-6: a 1e-6 rad offset is below what the model resolves.
pub const SOLVER_CURVATURE_REL: f64 = 1e-3;

/// The elliptical Hertz–Mindlin normal stiffness from the solver's curvatures against the
/// separate evaluation (see [`SOLVER_CURVATURE_REL`]): relative difference at most this.
/// Measured on the same 3 515 contacts: 1.7e-5 (the stiffness goes as `(A + B)^(−1/2)` and
/// through the ellipse ratio, which damp the curvature differences).
pub const SOLVER_CURVATURE_KN_REL: f64 = 1e-4;

/// The angle ω between the bodies' ρI directions from the solver's curvatures against the
/// separate evaluation, where neither body is within 1e3 × [`CONTACT_UMBILIC_REL`] of umbilic
/// (elsewhere the direction is defined only to `~Δρ/(ρI − ρII)`), rad. Measured: 4.3e-5.
pub const SOLVER_CURVATURE_OMEGA: f64 = 4e-4;

/// Checked contact laws ([`crate::law::tangential::tangential_update_checked`], the C ABI):
/// a contact normal must have `| |n| − 1 | ≤` this. A normal computed in f64 as `d/|d|` is
/// within a few ulps (≤ 1e-15) of unit length; a normal off by `e` leaves a component
/// `≤ 2e |h|` of the rotated history along the normal, so 1e-9 bounds that at 2e-9 of the
/// force while rejecting any unnormalised (or zero, or single-precision) input. The same
/// level as [`POSE_QUAT_NORM`].
pub const UNIT_NORMAL_NORM: f64 = 1e-9;

/// Superellipsoid curvature at a surface point (the `curvature` CLI kernel and the C ABI
/// entries that return curvatures): semi-axes must lie in `[CURVATURE_SIZE_MIN,
/// CURVATURE_SIZE_MAX]` m. The implicit route raises coordinates over semi-axes to powers up
/// to `2/ε`, which overflow or underflow for extreme sizes. Measured by scale equivariance
/// (`ρ(s·shape)·s = ρ(shape)`; ε1 ∈ {0.05 … 1.9}, ε2 ∈ {0.05 … 1.9}, 8 angles, 280 points
/// per size): within 4e-13 for every size 1e-60 … 1e60, wrong by up to 1e229 at 1e-80
/// (`ρI = 1.8e308`, `ρII = 0`) and by 100 % at 1e80. The stated range keeps ten decades of
/// margin on either side.
pub const CURVATURE_SIZE_MIN: f64 = 1e-50;

/// Upper end of the semi-axis range of [`CURVATURE_SIZE_MIN`], m.
pub const CURVATURE_SIZE_MAX: f64 = 1e50;

/// The Hertz–Mindlin chain of a contact (detection → curvatures at the contact points → ω →
/// stiffness) against the 40-digit reference (`kernels/tests/geom_reference.rs`,
/// `hm_chain_matches_the_high_precision_reference`, 55 contacts): principal curvatures,
/// relative. Measured 5.9e-8: the kernel's contact points are within 1.4e-8 sizes of the
/// reference points (Newton stops at 1e-9 rad), and the curvature there varies on the scale
/// of the radius; bound 5× that. The seed's error (curvature at the other body's point) is
/// 19× off in kn.
pub const CHAIN_CURVATURE_REL: f64 = 3e-7;
/// The chain's ω, rad: measured 5.3e-9 (the same point offset turning the principal
/// directions); bound 6× that.
pub const CHAIN_OMEGA_ABS: f64 = 3e-8;
/// The chain's kn and ks, relative: measured 6.4e-9 (the stiffness goes with about the square
/// root of the curvature sums, and most of a body's curvature error cancels in them); bound
/// 5× that. Ignoring ω moves them by up to 0.26.
pub const CHAIN_STIFFNESS_REL: f64 = 3e-8;

/// A curved HM contact in the DEM loop with `Method::Paper` against `Method::Accurate`:
/// relative difference of `Kn`. The paper's fits change `K`, `E` by up to `PAPER_K_ABS`,
/// `PAPER_E_ABS` and α by `PAPER_ALPHA_ABS`; measured on the superellipsoid pair of
/// `kernels/tests/dem_contact_law.rs`: 1.23e-6. Bound 8× that.
pub const PAPER_METHOD_KN_REL: f64 = 1e-5;

/// Capsule support points against the 30-digit reference, in units of `h + r`: the closed
/// form is a normalisation and one multiply-add (a few ulps); measured 1.5e-16.
pub const CAPSULE_SUPPORT_REL: f64 = 1e-15;
/// Capsule principal curvatures against the reference, `|Δρ| r`: `1/r` and 0 are exact up to
/// the rounding of `1/r`; measured 0 (the reference's numerical differentiation agrees to
/// 30 digits), so the bound is a few ulps.
pub const CAPSULE_CURVATURE_REL: f64 = 1e-15;
/// Capsule ρI directions on the flank, `1 − |d·d_ref|`: one normalisation; measured 2.2e-16.
pub const CAPSULE_DIRECTION_ABS: f64 = 1e-15;
/// Capsule volume and inertia against quadrature, relative: a handful of products; measured
/// 3.9e-16.
pub const CAPSULE_MASS_REL: f64 = 1e-15;

/// Two capsule axes are taken as parallel when `1 − (a_i·a_j)² ≤` this (an angle below
/// 1e-6 rad): the closest-point parameters `(e − b f)/(1 − b²)` lose all their digits there,
/// and the contact is put at the middle of the axes' overlap instead. Exactly parallel unit
/// axes give `1 − b²` of a few 1e-16 after a rotation, four orders below; the distance error
/// of the choice is second order in the angle, below `1e-12 L²/d` (axis length `L`, distance
/// `d` between the axes).
pub const CAPSULE_PARALLEL_SIN2: f64 = 1e-12;
/// Closed-form capsule contacts against the nested ternary search of
/// `kernels/tests/geom_capsule.rs` (400 random overlapping pairs), in units of the smaller
/// radius: δ, the surface points' distance from their axes and `point_j − point_i + δ n`.
/// A few dot products, one division and a square root; measured 2.0e-15. Bound 5× that.
pub const CAPSULE_CONTACT_DELTA_REL: f64 = 1e-14;
/// Symmetry i ↔ j and invariance under a rigid motion of the capsule pair (δ, normal, points,
/// in units of the smaller radius): the closest-point parameters of nearly parallel axes are
/// ill-conditioned (`1/(1 − b²)`), so the points move by more than δ; measured 6.9e-14 over
/// 300 pairs. Bound 4× that.
pub const CAPSULE_CONTACT_PROPERTY: f64 = 3e-13;
/// Capsules of half-length h → 0 against the sphere pair, in units of h: each axis point lies
/// within h of its centre, so δ and the point move by at most 2h (plus rounding, 1e-7 h at
/// h = 1e-9 m); measured 1.94 h.
pub const CAPSULE_SPHERE_LIMIT_H: f64 = 2.0 + 1e-6;

/// Capsules settled on a floor (`kernels/tests/dem_capsule.rs`, four capsules, 0.15 s, local
/// damping 0.3): kinetic energy per particle in units of `m g r`; measured 2.3e-14 (HM) and
/// 4.5e-15 (LS), the round-off floor of the forces' balance. A capsule that rocks between its
/// ends (a plane contact jumping from end to end) stays orders above it.
pub const DEM_CAPSULE_REST_KINETIC: f64 = 2e-13;
/// Capsules settled on a floor: `|z/r − 1|` (the floor overlap under the weight) and the axis'
/// vertical component of the capsules lying on it; measured 1.3e-6 (HM overlap).
pub const DEM_CAPSULE_REST_FLAT: f64 = 1e-5;
/// Capsule `contains` on an 80³ midpoint lattice over the bounding box against the closed-form
/// volume, relative: the lattice's error is that of the cells cut by the surface; measured
/// up to 3.4e-4 (three shapes). Distance to the axis line instead of the segment: 0.2 to 0.5.
pub const CAPSULE_LATTICE_VOLUME_REL: f64 = 1e-3;

/// Rolling resistance (EPSD2) in the loop, `kernels/tests/dem_rolling.rs`: the acceleration
/// of a sphere rolling at the plastic cap (on a floor, down an incline) fitted over 4e3–7e3
/// steps against the closed form. The undamped tangential and rolling springs oscillate
/// (~50 steps per period) and the normal force with them; measured 5.8e-6 (floor) and 7.1e-6
/// (incline); the pair radius R/2 at a wall would be off by 1.
pub const ROLLING_DECELERATION_REL: f64 = 5e-5;
/// Rolling resistance between two frictionless spheres: the relative spin at the cap falls
/// linearly with no tangential spring to disturb it, the normal force constant to its tiny
/// oscillation; measured 1.1e-13 over 3.6e3 steps.
pub const ROLLING_PAIR_SPIN_REL: f64 = 1e-12;
/// Rolling resistance: `|M| = μr R* Fn` after the rescaling by the cap (one division and a
/// product: measured 2.2e-16), and the total angular momentum of a pair (measured 0).
pub const ROLLING_CAP_ROUNDOFF_REL: f64 = 2e-15;
/// Rolling resistance: the mechanical energy lost against the plastic work `μr R* Fn θ`, as a
/// fraction of the initial energy. The work is summed with the half-step spin and the normal
/// force's oscillation is left out; measured 1.7e-5.
pub const ROLLING_ENERGY_REL: f64 = 1e-4;
/// Rolling resistance: the elastic rolling oscillation's period against leapfrog's period of
/// `2π √(I/kr)` (`sin(ω_h h/2) = ω h/2`, 5.8e-4 below the continuous period at 53 steps);
/// measured 3.6e-7 over 9 periods, from the interpolated zero crossings and the normal
/// oscillation's modulation of `ks`; `kr = kn R²` would be off by 0.1.
pub const ROLLING_PERIOD_REL: f64 = 2e-6;
/// Rolling resistance: energy drift of the elastic rolling oscillation, as a fraction of its
/// swing `½ I ω0²`: leapfrog's kinetic energy is that of the half-step spin, off by up to
/// `ω h` relative (0.12 at 53 steps per period); measured 7.7e-2. Leaving the rolling spring's
/// energy out would swing by 1.
pub const ROLLING_ELASTIC_ENERGY_REL: f64 = 0.2;

/// Checkpoints written by the loop at d2f0013 (`reference/checkpoints/`, `tests/legacy_checkpoint.rs`)
/// against the current loop on the same scene: the largest difference of positions (relative to
/// the bounding radius), velocities, angular velocities (relative to their largest magnitudes)
/// and orientations. Since then the superellipsoid support points use the project's own
/// exp2/log2 and paired powers, which move those contacts at round-off (then measured: 1.1e-12,
/// 1.6e-13 and 1.3e-12 at step 150), and the HM loop takes superellipsoid pair curvatures from
/// the contact solver's tensors, within [`SOLVER_CURVATURE_REL`] of the separate evaluation.
/// Measured: 1.06e-6, 2.1e-7 and 4.3e-7 at step 150 (the three fixtures), ≤ 3.3e-9 after 100
/// more steps; 1e-5 is 9.4× the largest. A 1 % change of the normal damping (0.05 → 0.0505)
/// gives 2.8e-2–3.4e-2.
pub const LEGACY_STATE_REL: f64 = 1e-5;

/// The curvature regularisation's factors (`kernels/tests/dem_curvature_regularisation.rs`):
/// where both bodies' curvatures are clamped, a factor 4 must halve the HM normal force at a
/// given overlap (`F ∝ sqrt(R*)`, `R* ∝ 1/factor`). Measured 0 for the pair and the wall
/// contact (4 is a power of two: the clamped curvatures, `R*` and its square root scale
/// exactly, and the overlap is the same bits); 1e-15 leaves a few ulps should a rounding enter.
/// A factor that does not reach the contact gives a ratio of 1, one that enters `Kn` directly 0.25.
pub const CURVATURE_FACTOR_FORCE_RATIO: f64 = 1e-15;

/// The contact solver's settings in the loop (`kernels/tests/dem_solver_settings.rs`): the
/// overlaps of one step of a packed 64-superellipsoid HM scene from cold starts against the
/// warm-started default solve, largest relative difference (also bounds the fallback of a
/// one-iteration budget against the default on one pair: measured 0). Both stop at the
/// 1e-9 rad angle, so δ differs by `~K |Δn|²/2` and round-off. Measured: 1.5e-13 (143
/// contacts, δ ~ 1e-2 of the semi-axes).
pub const SOLVER_COLD_DELTA_REL: f64 = 1e-12;

/// The same scene's overlaps with a stopping angle of 1e-4 rad against 1e-9 rad (both cold):
/// the largest relative difference is at least this. Measured: 7.0e-6 (the overlap's error is
/// second order in the angle: `K θ²/2` with `K` ~ the semi-axes and δ ~ 1e-2 of them).
pub const SOLVER_LOOSE_DELTA_REL_MIN: f64 = 1e-6;

/// Kinematic contact reuse (`kernels/tests/dem_contact_reuse.rs`): the largest normal error of a
/// recorded contact against a fresh solve, as a fraction of the reuse angle. The claim is the
/// angle itself (`dem::reuse_rates`, first order); measured 0.64 on the pressed, compressed
/// 64-grain scene at 1e-5 rad over 60 steps (57 % of the contacts reused). The same check on a
/// reuse at 1e-4 rad gives 6.4: it fails a reuse looser than its claim.
pub const REUSE_NORMAL_OF_ANGLE: f64 = 1.0;
/// The same test's largest overlap error as a fraction of `(R_i + R_j) θ²/2`; measured 0.11.
pub const REUSE_DELTA_OF_BOUND: f64 = 1.0;
/// The same scene without reuse: the loop's normals against fresh cold solves, rad (the noise
/// floor of the reuse check; measured 1.1e-9, the stopping angle).
pub const REUSE_SOLVE_NOISE: f64 = 1e-8;
