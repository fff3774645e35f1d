//! The protocol state machines against a mock rig: an elastic box whose wall stress on each
//! axis is `E ln(L_ref / L)` (zero in tension), with three fabricated contacts that carry the
//! same stress, so that contact and wall stresses agree by construction. The mock evaluates the
//! kernel's wall controls with the kernel's own functions (`dem::wall::servo_velocity`,
//! `strain_rate_velocity`) every step, as `World::step` does.

use curvdem_lab::protocol::{self, Loading, ProtocolConfig, Rig, ShearState};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::LinearSpring;
use curvdem_lab::snapshot::{ContactState, ParticleState, Snapshot};
use curvdem_kernels::dem::{wall, ServoParams, WallControl};
use curvdem_kernels::shape::{Shape, Sphere};
use curvdem_kernels::{Quat, Vec3};

/// Mock modulus, Pa: like a sand at 100 kPa (strain ~1e-3 at σ0).
const E: f64 = 1e8;
const DT: f64 = 1e-4;
const D50: f64 = 0.72e-3;

#[derive(Clone)]
struct MockRig {
    lo: Vec3,
    hi: Vec3,
    l_ref: f64,
    controls: [WallControl; 6],
    servo: ServoParams,
    integral: [f64; 6],
    model: Option<ContactLaw>,
    friction: f64,
    steps: u64,
}

impl MockRig {
    /// The mock's wall stiffness `E A / L` (what the world's contacts sum to).
    fn wall_stiffness(&self) -> [f64; 6] {
        let e = self.hi - self.lo;
        let a = [e.y * e.z, e.x * e.z, e.x * e.y];
        [0, 0, 1, 1, 2, 2].map(|k| E * a[k] / e[k])
    }
    fn new(l: f64, l_ref: f64) -> Self {
        MockRig { lo: Vec3::ZERO, hi: Vec3::splat(l), l_ref, controls: [WallControl::Fixed; 6], servo: ServoParams::default(), integral: [0.0; 6], model: None, friction: -1.0, steps: 0 }
    }
    fn stress(&self) -> [f64; 3] {
        let e = self.hi - self.lo;
        [0, 1, 2].map(|k| (E * (self.l_ref / e[k]).ln()).max(0.0))
    }
}

impl Rig for MockRig {
    fn dt(&self) -> f64 { DT }
    fn step(&mut self, n: u64) -> curvdem_lab::Result<()> {
        for _ in 0..n {
            let e = self.hi - self.lo;
            let area = [e.y * e.z, e.x * e.z, e.x * e.y];
            let f = self.wall_forces();
            let k = self.wall_stiffness();
            let mut v = [0.0; 6];
            for w in 0..6 {
                // inward speed, as the kernel's step computes it
                v[w] = match self.controls[w] {
                    WallControl::Fixed => 0.0,
                    WallControl::Velocity(v) => v,
                    WallControl::StrainRate(rate) => wall::strain_rate_velocity(rate, e[w / 2]),
                    WallControl::Stress(target) => wall::servo_velocity(&self.servo, target, f[w] / area[w / 2], area[w / 2], k[w], DT, &mut self.integral[w]),
                };
            }
            self.lo.x += v[0] * DT;
            self.hi.x -= v[1] * DT;
            self.lo.y += v[2] * DT;
            self.hi.y -= v[3] * DT;
            self.lo.z += v[4] * DT;
            self.hi.z -= v[5] * DT;
        }
        self.steps += n;
        Ok(())
    }
    fn set_wall_controls(&mut self, c: [WallControl; 6]) { self.controls = c; }
    fn set_servo(&mut self, servo: ServoParams) { self.servo = servo; }
    fn walls(&self) -> (Vec3, Vec3) { (self.lo, self.hi) }
    fn wall_forces(&self) -> [f64; 6] {
        let e = self.hi - self.lo;
        let a = [e.y * e.z, e.x * e.z, e.x * e.y];
        let s = self.stress();
        [s[0] * a[0], s[0] * a[0], s[1] * a[1], s[1] * a[1], s[2] * a[2], s[2] * a[2]]
    }
    fn kinetic_energy(&self) -> f64 { 0.0 }
    fn zero_velocities(&mut self) {}
    fn set_contact_model(&mut self, m: ContactLaw) { self.model = Some(m); }
    fn set_friction(&mut self, mu: f64) { self.friction = mu; }
    fn snapshot(&self) -> Snapshot {
        let e = self.hi - self.lo;
        let c = (self.lo + self.hi) * 0.5;
        let vol = e.x * e.y * e.z;
        let s = self.stress();
        let sph = Shape::Sphere(Sphere { radius: 0.25 * e.x });
        let mut particles = Vec::new();
        let mut contacts = Vec::new();
        for k in 0..3 {
            let mut d = [0.0; 3];
            d[k] = 0.25 * e[k];
            let d = Vec3::new(d[0], d[1], d[2]);
            particles.push(ParticleState { shape: sph, position: c - d, orientation: Quat::IDENTITY, velocity: Vec3::ZERO, volume: vol / 12.0 });
            particles.push(ParticleState { shape: sph, position: c + d, orientation: Quat::IDENTITY, velocity: Vec3::ZERO, volume: vol / 12.0 });
            let l = 0.5 * e[k];
            let n = d / d.norm();
            contacts.push(ContactState { i: 2 * k, j: 2 * k + 1, point: c, normal: n, delta: 0.0, fn_: s[k] * vol / l, ft: Vec3::ZERO, kn: 1.0, ks: 1.0, sliding: false });
        }
        Snapshot { time: self.steps as f64 * DT, particles, contacts, wall_contacts: vec![], lo: self.lo, hi: self.hi, wall_forces: self.wall_forces() }
    }
}

/// The servo must hold σ0 to this fraction in the mock (the paper's servo holds "constant").
const SERVO_TOL: f64 = 0.01;

fn quick_cfg() -> ProtocolConfig {
    ProtocolConfig { final_strain: 0.05, strain_rate: 0.02, iso_check_interval: 50, ..ProtocolConfig::default() }
}

#[test]
fn consolidation_reaches_confining_stress_and_sets_model() {
    let mut rig = MockRig::new(5e-3, 5e-3);
    let cfg = quick_cfg();
    let m = ContactLaw::LinearSpring(LinearSpring { kn: 3e5, ks: 3e5 });
    let r = protocol::consolidate(&mut rig, m, "iso-LS", &cfg, D50, &mut |_| {}).unwrap();
    assert_eq!(rig.model, Some(m));
    for s in rig.stress() {
        assert!((s / cfg.confining - 1.0).abs() < cfg.iso_tolerance, "{s}");
    }
    assert!((r.last.p / cfg.confining - 1.0).abs() < cfg.iso_tolerance);
}

#[test]
fn gas_compression_stops_at_target_void_ratio() {
    // Solid volume of the mock is 1/2 of the box: e = 1 at start; target 0.6 needs compression.
    // l_ref below every box size reached: the mock gas carries no stress.
    let mut rig = MockRig::new(5e-3, 1e-3);
    let cfg = ProtocolConfig { gas_wall_step: 1e-2, ..quick_cfg() };
    let vs = rig.snapshot().solid_volume();
    protocol::compress_gas(&mut rig, &cfg, 0.3, D50, &mut |_| {}).unwrap();
    assert_eq!(rig.friction, 0.3, "friction restored after the gas phase");
    let e = rig.snapshot().box_volume() / vs - 1.0;
    // The last chunk overshoots by at most one step of the six walls: relative volume change
    // 6 · gas_wall_step · d50 / L.
    let one_step = 6.0 * cfg.gas_wall_step * D50 / 4e-3;
    assert!(e <= cfg.initial_void_ratio && e > cfg.initial_void_ratio - 2.0 * one_step, "{e}");
}

#[test]
fn gas_compression_stops_at_the_stress_cap_when_the_packing_jams_early() {
    // The mock "jams" at L = 4.9 mm, above the target size 4.64 mm (e = 0.6).
    let mut rig = MockRig::new(5e-3, 4.9e-3);
    let cfg = ProtocolConfig { gas_wall_step: 1e-4, ..quick_cfg() };
    let vs = rig.snapshot().solid_volume();
    protocol::compress_gas(&mut rig, &cfg, 0.3, D50, &mut |_| {}).unwrap();
    let e = rig.snapshot().box_volume() / vs - 1.0;
    assert!(e > cfg.initial_void_ratio, "{e}");
    let s = rig.stress();
    assert!(s.iter().any(|&x| x > cfg.gas_stress_cap), "{s:?}");
    // Stopped within one chunk (100 steps) of the cap: stress below twice the cap.
    assert!(s.iter().all(|&x| x < 2.0 * cfg.gas_stress_cap), "{s:?}");
}

fn run_shear(loading: Loading) -> (MockRig, Vec<curvdem_lab::record::Record>) {
    let mut rig = MockRig::new(5e-3, 5e-3);
    let cfg = quick_cfg();
    protocol::consolidate(&mut rig, ContactLaw::LinearSpring(LinearSpring { kn: 1.0, ks: 1.0 }), "iso", &cfg, D50, &mut |_| {}).unwrap();
    let mut st = ShearState::start(&rig, loading);
    let mut recs = Vec::new();
    protocol::shear(&mut rig, &mut st, &cfg, D50, 2650e6, u64::MAX, &mut |r| { recs.push(r.clone()); Ok(()) }, &mut |_| {}).unwrap();
    assert!(st.done);
    (rig, recs)
}

#[test]
fn compression_holds_lateral_stress_and_records_on_schedule() {
    let (_rig, recs) = run_shear(Loading::Compression);
    let cfg = quick_cfg();
    let last = recs.last().unwrap();
    assert!(last.ez >= cfg.final_strain);
    // Fine spacing below fine_until, coarse after.
    assert!(recs.len() > (cfg.fine_until / cfg.record_strain_fine) as usize);
    for r in &recs[1..] {
        assert!((r.sx / cfg.confining - 1.0).abs() < SERVO_TOL, "sx = {} at ez = {}", r.sx, r.ez);
        assert!((r.sy / cfg.confining - 1.0).abs() < SERVO_TOL, "sy = {} at ez = {}", r.sy, r.ez);
    }
    assert!(last.sz > 2.0 * cfg.confining, "axial stress must rise: {}", last.sz);
    // Monotone axial strain.
    assert!(recs.windows(2).all(|w| w[1].ez > w[0].ez));
}

#[test]
fn extension_strain_is_negative_and_axial_stress_drops() {
    let (_rig, recs) = run_shear(Loading::Extension);
    let last = recs.last().unwrap();
    assert!(last.ez <= -quick_cfg().final_strain);
    assert!(last.sz < quick_cfg().confining);
}

/// b is controlled through the wall stresses; one control lag of the servo is allowed.
const B_TOL: f64 = 0.02;

#[test]
fn constant_b_path_keeps_b_and_minor_stress() {
    let (_rig, recs) = run_shear(Loading::ConstantB);
    let cfg = quick_cfg();
    for r in recs.iter().filter(|r| r.ez > 0.01) {
        assert!((r.b - cfg.b).abs() < B_TOL, "b = {} at ez = {}", r.b, r.ez);
        assert!((r.sy / cfg.confining - 1.0).abs() < SERVO_TOL);
    }
}

#[test]
fn bad_config_names_the_field() {
    let cfg = ProtocolConfig { servo_alpha: 1.5, ..ProtocolConfig::default() };
    let e = cfg.validate().unwrap_err().to_string();
    assert!(e.contains("servo_alpha") && e.contains("0 < servo_alpha <= 1"), "{e}");
    let cfg = ProtocolConfig { final_strain: -1.0, ..ProtocolConfig::default() };
    assert!(cfg.validate().unwrap_err().to_string().contains("final_strain"));
    assert!(ProtocolConfig::default().validate().is_ok());
}
