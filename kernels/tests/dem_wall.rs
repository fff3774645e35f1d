//! Particle–wall contacts: the wall law's parameter checks, Hertz–Mindlin walls against
//! closed forms (normal impact, restitution, gross-sliding oblique impact), wall friction.

use curvdem_kernels::dem::Params;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::Error;

fn field(e: Error) -> &'static str {
    match e {
        Error::InvalidParameter { name, .. } => name,
        e => panic!("expected InvalidParameter, got {e:?}"),
    }
}

#[test]
fn wall_law_errors_name_the_field() {
    let hm = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    let bad = |wall: WallLaw, model: ContactLaw| field(Params { model, wall, ..Params::default() }.validate().unwrap_err());
    assert_eq!(bad(WallLaw::LinearSpring { kn: 0.0 }, hm), "wall.kn");
    assert_eq!(bad(WallLaw::LinearSpring { kn: f64::NAN }, hm), "wall.kn");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: -0.1 }, hm), "wall.friction");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: f64::INFINITY }, hm), "wall.friction");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: -1.0, poisson: 0.3 }, friction: 0.0 }, hm), "wall.G");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: 1e9, poisson: 0.6 }, friction: 0.0 }, hm), "wall.nu");
    // a Hertz–Mindlin wall needs the particles' material
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.0 }, ContactLaw::LinearSpring(LinearSpring { kn: 1e5, ks: 1e5 })), "wall");
    // the default is the paper's linear wall
    assert_eq!(Params::default().wall, WallLaw::LinearSpring { kn: 1e6 });
    assert!(Params { wall: WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.2 }, ..Params::default() }.validate().is_ok());
}

use curvdem_kernels::dem::{ParticleSpec, World};
use curvdem_kernels::Vec3;

// ---------------------------------------------------------------- impacts vs closed forms

/// Hertz's contact-duration factor `tc v0/δmax = (4/5) B(2/5, 1/2)`, i.e.
/// `2 ∫₀¹ (1 − x^{5/2})^{-1/2} dx` (30-digit mpmath value, `reference/generate/hertz_impact.py`).
const HERTZ_DURATION_FACTOR: f64 = 2.943_275_184_324_704_657;
/// The force-weighted mean overlap of the elastic Hertz impact over its maximum,
/// `∫ Fn δ dt / (δmax ∫ Fn dt) = B(7/5, 1/2)/2` (30-digit mpmath value).
const FORCE_WEIGHTED_OVERLAP: f64 = 0.817_576_440_090_195_738;
/// The error at `dt/2` may reach this factor times the change from halving `dt` (first- or
/// second-order measures: the error then equals or is a third of the change).
const HALVING_FACTOR: f64 = 2.0;
/// Rounding floor of the impact measures: ~1e2–1e3 steps of double-precision integration.
const IMPACT_FLOOR_REL: f64 = 1e-11;
/// The rebound velocity of a damped impact carries an O(dt/tc) error from the separation
/// inside a step, whose sign varies with dt (halving alone can miss it): bound `0.1 dt/tc`.
const SEPARATION_SAMPLING_K: f64 = 0.1;
/// RK4 step of the dimensionless damped-Hertz reference, and its error bound (the force is
/// not smooth at x = 0, so the error goes as ~h^{1.5}: ≤ 3e-8 at this step).
const RK4_STEP: f64 = 2e-5;
const RK4_ABS: f64 = 1e-7;
/// Round-off of `|Fs| = μ Fn` after the Coulomb rescaling (a few ulps).
const COULOMB_ROUNDOFF_REL: f64 = 1e-14;
/// Sliding stops within this many steps of the closed-form time (the transition is decided
/// once per step; measured below 1 step).
const STICK_TIME_STEPS: f64 = 2.0;
/// The arm `r − δ` varies with the normal oscillation of δ around δ0 (δ0 ≈ 1e-6 r, its
/// variation far smaller) and rounding accumulates over ~1.3e4 steps: measured 1.5e-13; an
/// arm at the overlap's mid-plane (`r − δ/2`) would break it by ~1e-7.
const ARM_INVARIANT_REL: f64 = 1e-11;
/// A superellipsoid with equal axes and ε = 1 against the sphere path on a Hertz–Mindlin
/// wall: the elliptical kernel's sphere limit (1e-12) and the closed-form mass (a few ulps)
/// propagate through ~300 steps (measured 3.6e-14); positions and velocities within 1e-11.
const SPHERE_PATH_REL: f64 = 1e-11;

/// Chung & Ooi (2011) test 3/4 aluminium oxide sphere: E = 380 GPa, ν = 0.23, ρ = 4000 kg/m³,
/// r = 2.5 mm, 3.9 m/s, on a wall 1000 times stiffer with the same ν.
struct Impact {
    young: f64,
    poisson: f64,
    density: f64,
    radius: f64,
    v0: f64,
    wall_young: f64,
}

const AL_OXIDE: Impact = Impact { young: 3.8e11, poisson: 0.23, density: 4000.0, radius: 2.5e-3, v0: 3.9, wall_young: 3.8e14 };

fn mat(young: f64, nu: f64) -> ElasticMaterial { ElasticMaterial::new(young / (2.0 * (1.0 + nu)), nu).unwrap() }

impl Impact {
    fn mass(&self) -> f64 { 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3) * self.density }
    /// Hertz theory from Young's moduli (`1/E* = Σ (1−ν²)/E`, `R* = r`, `m* = m`) and the
    /// normal speed `vn`: (δmax, Fmax, tc).
    fn theory(&self, vn: f64) -> (f64, f64, f64) {
        let nu2 = 1.0 - self.poisson * self.poisson;
        let e_eff = 1.0 / (nu2 / self.young + nu2 / self.wall_young);
        let d = (15.0 * self.mass() * vn * vn / (16.0 * e_eff * self.radius.sqrt())).powf(0.4);
        (d, 4.0 / 3.0 * e_eff * self.radius.sqrt() * d.powf(1.5), HERTZ_DURATION_FACTOR * d / vn)
    }
    /// A sphere just above the floor (wall 4, z = 0), four steps of flight away, moving at
    /// `vn` down and `vt` along +y.
    fn world(&self, beta: f64, mu: f64, vn: f64, vt: f64, dt: f64) -> World {
        let p = Params {
            model: ContactLaw::hertz_mindlin(mat(self.young, self.poisson)),
            wall: WallLaw::HertzMindlin { wall: mat(self.wall_young, self.poisson), friction: mu },
            friction: 0.0,
            local_damping: 0.0,
            normal_damping: beta,
            ..Params::default()
        };
        let l = 4.0 * self.radius;
        let mut w = World::new(p, Vec3::new(-l, -l, 0.0), Vec3::new(l, l, l)).unwrap();
        let mut s = ParticleSpec::sphere(self.radius, Vec3::new(0.0, 0.0, self.radius + 4.0 * vn * dt), self.density).unwrap();
        s.velocity = Vec3::new(0.0, vt, -vn);
        w.add_particle(s).unwrap();
        w.set_dt(dt, false).unwrap();
        w
    }
}

/// Measured impact: (δmax, Fmax, tc from interpolated zero crossings, e, vt_out, ωx_out, all
/// contact steps sliding).
struct Measured {
    delta_max: f64,
    f_max: f64,
    t_c: f64,
    e: f64,
    vt_out: f64,
    wx_out: f64,
    sliding_throughout: bool,
    wall_history_reset: bool,
}

fn run_impact(c: &Impact, beta: f64, mu: f64, vn: f64, vt: f64, dt: f64) -> Measured {
    let mut w = c.world(beta, mu, vn, vt, dt);
    let n = (1.5 * c.theory(vn).2 / dt) as usize + 12;
    let (mut d, mut f_max, mut sliding) = (Vec::with_capacity(n), 0.0f64, true);
    for _ in 0..n {
        w.step(1).unwrap();
        d.push(c.radius - w.positions()[0].z);
        f_max = f_max.max(w.walls()[4].force);
        if mu > 0.0 && w.walls()[4].contacts > 0 {
            sliding &= w.wall_states().histories()[4].sliding;
        }
    }
    let first = d.iter().position(|&x| x > 0.0).unwrap();
    let last = d.iter().rposition(|&x| x > 0.0).unwrap();
    assert!(first > 0 && last + 1 < d.len(), "contact not bracketed");
    let cross = |a: usize, b: usize| a as f64 + d[a] / (d[a] - d[b]);
    let t_c = (cross(last, last + 1) - cross(first - 1, first)) * dt;
    let v = w.velocities()[0];
    let wall_history_reset = w.wall_states().histories().iter().all(|h| *h == Default::default());
    Measured { wall_history_reset, delta_max: d.iter().cloned().fold(0.0, f64::max), f_max, t_c, e: v.z / vn, vt_out: v.y, wx_out: w.angular_velocities()[0].x, sliding_throughout: sliding }
}

/// `err(dt/2)` and its allowance from the halving change, both relative to `t`.
fn halving(t: f64, a: f64, b: f64) -> (f64, f64) { (((b - t) / t).abs(), HALVING_FACTOR * ((a - b) / t).abs() + IMPACT_FLOOR_REL) }

#[test]
fn undamped_sphere_wall_impact_matches_hertz_theory() {
    let c = AL_OXIDE;
    let (d_th, f_th, tc_th) = c.theory(c.v0);
    for per_contact in [100.0, 200.0] {
        let dt = tc_th / per_contact;
        let (m1, m2) = (run_impact(&c, 0.0, 0.0, c.v0, 0.0, dt), run_impact(&c, 0.0, 0.0, c.v0, 0.0, dt / 2.0));
        for (q, t, a, b) in [("Fmax", f_th, m1.f_max, m2.f_max), ("δmax", d_th, m1.delta_max, m2.delta_max), ("tc", tc_th, m1.t_c, m2.t_c), ("e", 1.0, m1.e, m2.e)] {
            let (err, tol) = halving(t, a, b);
            eprintln!("tc/{per_contact}: {q} err at dt/2 {err:.2e} (dt: {:.2e}), allowed {tol:.2e}", ((a - t) / t).abs());
            assert!(err <= tol, "{q}: err {err:e} > {tol:e}");
        }
    }
}

/// Restitution of `x'' = −x^{3/2} − 2√(3/2) β x^{1/4} x'`, `x(0) = 0`, `x'(0) = 1` (the damped
/// Hertz impact made dimensionless with `δ* = (m v0²/K)^{2/5}`, `K = 4/3 E* √R*`, so that `e`
/// depends on β alone), by classical RK4 with step `h`, until the overlap returns to zero
/// (the total force is not clipped, as in the loop). An independent route: a different
/// integrator with a step ~1e3 times smaller than the loop's.
fn restitution_reference(beta: f64, h: f64) -> f64 {
    let c = 2.0 * 1.5f64.sqrt() * beta;
    let acc = |x: f64, v: f64| {
        let xp = x.max(0.0);
        -xp * xp.sqrt() - c * xp.sqrt().sqrt() * v
    };
    let (mut x, mut v) = (0.0f64, 1.0f64);
    loop {
        let (k1x, k1v) = (v, acc(x, v));
        let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
        let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
        let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x, v + h * k3v));
        let xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if xn <= 0.0 && vn < 0.0 {
            let f = x / (x - xn);
            return -(v + f * (vn - v));
        }
        x = xn;
        v = vn;
    }
}

#[test]
fn damped_sphere_wall_impact_restitution_matches_the_damped_hertz_reference() {
    let c = AL_OXIDE;
    let tc = c.theory(c.v0).2;
    for beta in [0.05, 0.2, 0.5] {
        let (r1, r2) = (restitution_reference(beta, RK4_STEP), restitution_reference(beta, RK4_STEP / 2.0));
        assert!((r1 - r2).abs() < RK4_ABS);
        let dt = tc / 200.0;
        let (m1, m2) = (run_impact(&c, beta, 0.0, c.v0, 0.0, dt), run_impact(&c, beta, 0.0, c.v0, 0.0, dt / 2.0));
        let err = (m2.e - r2).abs();
        let tol = HALVING_FACTOR * (m1.e - m2.e).abs() + RK4_ABS + SEPARATION_SAMPLING_K * 0.5 * dt / tc + IMPACT_FLOOR_REL;
        eprintln!("β = {beta}: e ref {r2:.8}, e(dt) {:.8}, e(dt/2) {:.8}, err {err:.2e}, allowed {tol:.2e}", m1.e, m2.e);
        assert!(err <= tol, "β = {beta}: err {err:e} > {tol:e}");
    }
}

/// Chung & Ooi test 4 at 70° incidence (μ = 0.092): tan θ ≥ (7/2) μ (1 + e), so the contact
/// slides throughout, and the rigid-body impulse solution is exact: the tangential impulse is
/// `μ (1 + e) m vn`, so `vt_out = vt − μ (1 + e) vn`, and with the lever arm `r − δ` (contact
/// point on the plane) the spin is `ω r = (5/2) μ (1 + e) vn (1 − c δmax/r)`, `c` the
/// force-weighted mean overlap (exact: the tangential force does not change the normal motion).
#[test]
fn oblique_frictional_impact_in_gross_sliding_matches_the_impulse_solution() {
    let c = AL_OXIDE;
    let (mu, theta) = (0.092, 70f64.to_radians());
    let (vn, vt) = (c.v0 * theta.cos(), c.v0 * theta.sin());
    let dt = c.theory(vn).2 / 200.0;
    let (m1, m2) = (run_impact(&c, 0.0, mu, vn, vt, dt), run_impact(&c, 0.0, mu, vn, vt, dt / 2.0));
    assert!(m1.sliding_throughout && m2.sliding_throughout);
    assert!(m1.wall_history_reset && m2.wall_history_reset, "the wall history is cleared when the contact opens");
    let vt_th = |m: &Measured| vt - mu * (1.0 + m.e) * vn;
    let wr_th = |m: &Measured| 2.5 * mu * (1.0 + m.e) * vn * (1.0 - FORCE_WEIGHTED_OVERLAP * m.delta_max / c.radius);
    // et: the tangential restitution
    let (e1, e2) = (m1.vt_out - vt_th(&m1), m2.vt_out - vt_th(&m2));
    let (err, tol) = (e2.abs() / vt_th(&m2), HALVING_FACTOR * (e1 - e2).abs() / vt_th(&m2) + IMPACT_FLOOR_REL);
    eprintln!("et: {:.10} vs {:.10}, err {err:.2e}, allowed {tol:.2e}", m2.vt_out / vt, vt_th(&m2) / vt);
    assert!(err <= tol, "et err {err:e} > {tol:e}");
    // rebound spin (sliding +y on the floor: ωx < 0)
    let (w1, w2) = (-m1.wx_out * c.radius - wr_th(&m1), -m2.wx_out * c.radius - wr_th(&m2));
    let (err, tol) = (w2.abs() / wr_th(&m2), HALVING_FACTOR * (w1 - w2).abs() / wr_th(&m2) + IMPACT_FLOOR_REL);
    eprintln!("ω r: {:.10} vs {:.10}, err {err:.2e}, allowed {tol:.2e}", -m2.wx_out * c.radius, wr_th(&m2));
    assert!(err <= tol, "ω r err {err:e} > {tol:e}");
}

// ---------------------------------------------------------------- wall friction

/// A sphere resting on a frictional Hertz–Mindlin floor under gravity, launched along +y
/// without spin: it slides with `|Fs| = μ Fn` exactly, the friction force acts at the
/// contact point on the plane (arm `a = r − δ`), so the angular momentum about the contact
/// point, `m a vy − I ωx`, is conserved, and sliding stops after
/// `ts = (v0 − vr)/(μ g)` with the rolling speed `vr = v0 / (1 + I/(m a²))`. (After that the
/// undamped Mindlin spring, loaded to `μ Fn` when sliding stopped, oscillates and touches the
/// Coulomb limit again at its extremes; those steps obey `|Fs| = μ Fn` too.)
#[test]
fn sphere_sliding_on_a_wall_obeys_coulomb_exactly_and_starts_rolling() {
    let c = AL_OXIDE;
    let (mu, v0, g) = (0.3, 0.05, 9.81);
    let m = c.mass();
    let nu2 = 1.0 - c.poisson * c.poisson;
    let e_eff = 1.0 / (nu2 / c.young + nu2 / c.wall_young);
    let delta0 = (m * g / (4.0 / 3.0 * e_eff * c.radius.sqrt())).powf(2.0 / 3.0);
    let p = Params {
        model: ContactLaw::hertz_mindlin(mat(c.young, c.poisson)),
        wall: WallLaw::HertzMindlin { wall: mat(c.wall_young, c.poisson), friction: mu },
        local_damping: 0.0,
        gravity: Vec3::new(0.0, 0.0, -g),
        ..Params::default()
    };
    let l = 4.0 * c.radius;
    let mut w = World::new(p, Vec3::new(-l, -1.0, 0.0), Vec3::new(l, 1.0, l)).unwrap();
    let mut s = ParticleSpec::sphere(c.radius, Vec3::new(0.0, 0.0, c.radius - delta0), c.density).unwrap();
    s.velocity = Vec3::new(0.0, v0, 0.0);
    let inertia = s.inertia.x;
    w.add_particle(s).unwrap();
    w.set_dt_fraction(0.5).unwrap();
    let dt = w.dt();
    let a = c.radius - delta0;
    let vr = v0 / (1.0 + inertia / (m * a * a));
    let ts = (v0 - vr) / (mu * g);
    let l0 = m * a * v0;
    let (mut slid, mut first_stick, mut l_drift) = (0u64, None, 0.0f64);
    let n = (2.0 * ts / dt) as u64;
    for k in 0..n {
        w.step(1).unwrap();
        let h = w.wall_states().histories()[4];
        let fn_ = w.walls()[4].force;
        assert_eq!(w.walls()[4].contacts, 1, "the sphere stays on the floor");
        if h.sliding {
            slid += 1;
            let rel = (h.h.norm() - mu * fn_).abs() / (mu * fn_);
            assert!(rel <= COULOMB_ROUNDOFF_REL, "step {k}: |Fs|/(μ Fn) − 1 = {rel:e}");
        } else if first_stick.is_none() {
            first_stick = Some(k);
        }
        let lc = m * a * w.velocities()[0].y - inertia * w.angular_velocities()[0].x;
        l_drift = l_drift.max(((lc - l0) / l0).abs());
    }
    let t_stick = first_stick.expect("the sphere starts rolling") as f64 * dt;
    eprintln!("sliding steps {slid}, stick at {t_stick:e} s vs ts = {ts:e} s ({:.2e} rel, dt = {dt:e}); L drift {l_drift:.2e}", (t_stick - ts) / ts);
    // Fn = m g up to the tiny normal oscillation (δ0 from Young's moduli vs the code's G, ν)
    assert!((t_stick - ts).abs() <= STICK_TIME_STEPS * dt, "stick time {t_stick:e} vs {ts:e}");
    assert!(l_drift <= ARM_INVARIANT_REL, "angular momentum about the contact point drifts by {l_drift:e}");
}

/// A superellipsoid with equal axes and ε = 1 on a frictional Hertz–Mindlin wall follows the
/// sphere path (its curvatures at the contact point through the elliptical kernel, torque
/// through the angular momentum), in the oblique gross-sliding impact.
#[test]
fn unit_superellipsoid_on_hm_wall_follows_the_sphere_path() {
    use curvdem_kernels::shape::Superellipsoid;
    use curvdem_kernels::Quat;
    let c = AL_OXIDE;
    let (mu, theta) = (0.092, 70f64.to_radians());
    let (vn, vt) = (c.v0 * theta.cos(), c.v0 * theta.sin());
    let dt = c.theory(vn).2 / 200.0;
    let mut ws = c.world(0.0, mu, vn, vt, dt);
    let mut we = c.world(0.0, mu, vn, vt, dt);
    let mut we2 = World::new(*we.params(), we.box_extent().0, we.box_extent().1).unwrap();
    let se = Superellipsoid::new(c.radius, c.radius, c.radius, 1.0, 1.0).unwrap();
    let mut spec = ParticleSpec::superellipsoid(se, we.positions()[0], Quat::IDENTITY, c.density).unwrap();
    spec.velocity = we.velocities()[0];
    we2.add_particle(spec).unwrap();
    we2.set_dt(dt, false).unwrap();
    we = we2;
    let n = (1.5 * c.theory(vn).2 / dt) as usize + 12;
    let (mut touched, mut worst) = (0, 0.0f64);
    for _ in 0..n {
        ws.step(1).unwrap();
        we.step(1).unwrap();
        touched += we.walls()[4].contacts;
        let (ps, pe) = (ws.positions()[0], we.positions()[0]);
        worst = worst.max((ps - pe).norm() / c.radius).max((ws.velocities()[0] - we.velocities()[0]).norm() / c.v0).max((ws.angular_velocities()[0] - we.angular_velocities()[0]).norm() * c.radius / c.v0);
        assert!((ps - pe).norm() <= SPHERE_PATH_REL * c.radius, "position {ps:?} vs {pe:?}");
        let (vs, ve) = (ws.velocities()[0], we.velocities()[0]);
        assert!((vs - ve).norm() <= SPHERE_PATH_REL * c.v0, "velocity {vs:?} vs {ve:?}");
        let (os, oe) = (ws.angular_velocities()[0], we.angular_velocities()[0]);
        assert!((os - oe).norm() * c.radius <= SPHERE_PATH_REL * c.v0, "spin {os:?} vs {oe:?}");
    }
    eprintln!("unit superellipsoid vs sphere on the HM wall: worst relative deviation {worst:.2e} over {touched} contact steps");
    assert!(touched > 100, "{touched} contact steps");
    assert!(we.angular_velocities()[0].x < 0.0, "the friction spun the body");
}

/// Two runs of a frictional wall impact are bit-identical (state, wall histories, walls).
#[test]
fn frictional_wall_runs_are_deterministic() {
    let c = AL_OXIDE;
    let (vn, vt) = (1.0, 2.0);
    let dt = c.theory(vn).2 / 100.0;
    let mut a = c.world(0.1, 0.3, vn, vt, dt);
    let mut b = c.world(0.1, 0.3, vn, vt, dt);
    for _ in 0..90 {
        a.step(1).unwrap();
        b.step(1).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.wall_states().histories(), b.wall_states().histories());
    }
    assert_eq!(a.wall_states().histories().len(), 6, "one history per particle and wall");
}

/// Frame invariance: the same impact against each of the six box walls (normal speed `vn`,
/// tangential `vt` along the next axis, damping β, wall friction μ) gives the same rebound
/// (normal and tangential speed, spin about `n × t`, peak force) as against the floor, to
/// rounding: ~1e2 steps of a few ulps each.
const WALL_SYMMETRY_REL: f64 = 1e-12;

fn impact_on_wall(k: usize, vn: f64, vt: f64, beta: f64, mu: f64) -> (f64, f64, f64, f64) {
    let c = AL_OXIDE;
    let p = Params {
        model: ContactLaw::hertz_mindlin(mat(c.young, c.poisson)),
        wall: WallLaw::HertzMindlin { wall: mat(c.wall_young, c.poisson), friction: mu },
        local_damping: 0.0,
        normal_damping: beta,
        ..Params::default()
    };
    let l = 4.0 * c.radius;
    let mut w = World::new(p, Vec3::splat(-l), Vec3::splat(l)).unwrap();
    let e = [Vec3::X, Vec3::Y, Vec3::Z];
    let a = k / 2;
    let n = if k % 2 == 0 { e[a] } else { -e[a] };
    let t = e[(a + 1) % 3];
    let dt = c.theory(vn).2 / 100.0;
    let mut s = ParticleSpec::sphere(c.radius, -n * (l - c.radius - 4.0 * vn * dt), c.density).unwrap();
    s.velocity = -n * vn + t * vt;
    w.add_particle(s).unwrap();
    w.set_dt(dt, false).unwrap();
    let mut fmax = 0.0f64;
    for _ in 0..(1.5 * c.theory(vn).2 / dt) as usize + 12 {
        w.step(1).unwrap();
        fmax = fmax.max(w.walls()[k].force);
    }
    let (v, om) = (w.velocities()[0], w.angular_velocities()[0]);
    (v.dot(n), v.dot(t), om.dot(n.cross(t)), fmax)
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config { cases: 12, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..Default::default() })]
    #[test]
    fn impacts_on_the_six_walls_agree(k in 0usize..6, vn in 0.5..4.0f64, vt in 0.0..4.0f64, beta in 0.0..0.3f64, mu in 0.0..0.5f64) {
        let r = impact_on_wall(4, vn, vt, beta, mu);
        let q = impact_on_wall(k, vn, vt, beta, mu);
        let scale = [vn, vn + vt, (vn + vt) / AL_OXIDE.radius, r.3];
        for (i, (x, y)) in [(r.0, q.0), (r.1, q.1), (r.2, q.2), (r.3, q.3)].into_iter().enumerate() {
            proptest::prop_assert!((x - y).abs() <= WALL_SYMMETRY_REL * scale[i], "wall {}: quantity {}: {} vs {}", k, i, x, y);
        }
        proptest::prop_assert!(r.0 > 0.0 && r.3 > 0.0, "rebound and contact");
    }
}

// ---------------------------------------------------------------- non-spherical particles

/// Spot value through the loop's wall path: an ellipsoid (semi-axes 0.5, 1, 1 mm) with its
/// tip on a quartz Hertz–Mindlin floor, principal curvatures 4000 and 1000 1/m there, at
/// δ = 1 µm: `Fn`, tangent `kn` and `ks` against `reference/vectors/hm_elliptic.csv` (row
/// ρ = 4000, 1000 against a plane; Boussinesq/Cerruti quadrature, 34 digits). Allowed: the
/// kernel's 1e-11 (`ACCURATE_STIFFNESS_REL`), the shape curvature's and the overlap's
/// rounding (`δ = offset − n·p` from a centre at 1 mm: 1e-13 relative), and for `ks` the
/// tangential displacement `vt Δt` recovered from the stored force (a few ulps).
const ELLIPSOID_WALL_REL: f64 = 1e-10;

#[test]
fn ellipsoid_on_hm_wall_matches_the_elliptical_hertz_reference() {
    use curvdem_kernels::shape::Superellipsoid;
    use curvdem_kernels::Quat;
    let (fn_ref, kn_ref, ks_ref) = (1.302939174991841522459, 1954408.762487762372129, 1598505.780393008760643);
    let q = ElasticMaterial::QUARTZ;
    let p = Params {
        model: ContactLaw::hertz_mindlin(q),
        wall: WallLaw::HertzMindlin { wall: q, friction: 1e6 },
        local_damping: 0.0,
        ..Params::default()
    };
    // identity, and turned about the wall normal (the same contact, other body axes)
    for orientation in [Quat::IDENTITY, Quat::from_axis_angle(Vec3::Z, 0.7)] {
        let mut w = World::new(p, Vec3::splat(-0.01), Vec3::new(0.01, 0.01, 0.01)).unwrap();
        let se = Superellipsoid::new(5e-4, 1e-3, 1e-3, 1.0, 1.0).unwrap();
        // the wall sits at z = −0.01: the tip at z = −0.01 − δ
        let delta = 1e-6;
        let mut s = ParticleSpec::superellipsoid(se, Vec3::new(0.0, 0.0, -0.01 + 1e-3 - delta), orientation, 2650.0).unwrap();
        let vt = 1e-3;
        s.velocity = Vec3::new(vt, 0.0, 0.0);
        w.add_particle(s).unwrap();
        w.set_dt_fraction(0.1).unwrap();
        w.step(1).unwrap();
        let wall = w.walls()[4];
        let h = w.wall_states().histories()[4];
        let ks = h.h.norm() / (vt * w.dt());
        let rel = |x: f64, r: f64| ((x - r) / r).abs();
        eprintln!("ellipsoid on HM wall: Fn {:.2e}, kn {:.2e}, ks {:.2e} relative", rel(wall.force, fn_ref), rel(wall.stiffness, kn_ref), rel(ks, ks_ref));
        assert_eq!(wall.contacts, 1);
        assert!(!h.sliding);
        assert!(rel(wall.force, fn_ref) <= ELLIPSOID_WALL_REL, "Fn {}", wall.force);
        assert!(rel(wall.stiffness, kn_ref) <= ELLIPSOID_WALL_REL, "kn {}", wall.stiffness);
        assert!(rel(ks, ks_ref) <= ELLIPSOID_WALL_REL, "ks {ks}");
    }
}

// ---------------------------------------------------------------- walls off the box's axes

/// Round-off of a linear wall's `kn δ` through the step (`δ = r − (n·x − o)` from a centre
/// at ~3 mm: a few ulps of 3e-3 in 1e-5, ≈ 1e-13 relative).
const TILTED_WALL_REL: f64 = 1e-11;

/// A restored world whose x-min wall is tilted off its box axis (a unit normal the
/// checkpoint's validation accepts) is stepped against its own plane: the step's distance
/// test uses `±x_a − o` only for the box's axis normals. A sphere clear of the axis plane by
/// 0.02 r but pressed 0.01 r into the tilted one: one wall contact with the linear wall's
/// `kn δ`, and none in the world before the tilt.
#[cfg(feature = "serde")]
#[test]
fn a_wall_off_the_box_axes_is_stepped_by_its_own_plane() {
    let (r, l) = (1e-3, 4e-3);
    let mut w = World::new(Params::default(), Vec3::splat(-l), Vec3::splat(l)).unwrap();
    let centre = Vec3::new(-l + 1.02 * r, -0.675 * r, 0.0);
    w.add_particle(ParticleSpec::sphere(r, centre, 2650.0).unwrap()).unwrap();
    w.set_dt_fraction(0.2).unwrap();
    let mut axis = w.clone();
    axis.step(1).unwrap();
    assert_eq!(axis.walls()[0].contacts, 0, "clear of the axis plane");
    let theta: f64 = 0.05;
    let normal = Vec3::new(theta.cos(), theta.sin(), 0.0);
    let mut json: serde_json::Value = serde_json::to_value(&w).unwrap();
    json["walls"][0]["plane"]["normal"] = serde_json::to_value(normal).unwrap();
    let mut tilted: World = serde_json::from_value(json).unwrap();
    tilted.validate_restored().unwrap();
    let offset = tilted.walls()[0].plane.offset;
    let delta = r - (normal.dot(centre) - offset);
    assert!(delta > 0.009 * r && delta < 0.011 * r, "the scene: δ = {delta:e}");
    tilted.step(1).unwrap();
    let WallLaw::LinearSpring { kn } = Params::default().wall else { panic!("the default wall is linear") };
    let wall = &tilted.walls()[0];
    assert_eq!(wall.contacts, 1, "pressed into the tilted plane");
    assert!((wall.force - kn * delta).abs() <= TILTED_WALL_REL * kn * delta, "force {:e} against kn δ {:e}", wall.force, kn * delta);
}
