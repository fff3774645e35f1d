//! Instruction-count driver for the superellipsoid contact (for `valgrind --tool=callgrind`,
//! which is immune to machine load): the 64 warm-started cases of `benches/contact.rs` for one
//! shape (paper family, r = 1, η = 1.5, ε from the first argument), repeated `reps` times.
//! Per-contact cost = (Ir(reps) − Ir(0)) / (64 · reps).
//!
//! Run: `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/contact_cost 0.5 200 warm`

use curvdem_kernels::geom::{contact, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};
use std::hint::black_box;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0);
            if v.norm() > 0.1 && v.norm() <= 1.0 { return v.try_normalize().unwrap(); }
        }
    }
    fn quat(&mut self) -> Quat { Quat::from_axis_angle(self.unit(), std::f64::consts::TAU * self.next()) }
}

fn support(s: &Superellipsoid, p: &Pose, n: Vec3) -> Vec3 { p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n))) }

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let eps: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(0.5);
    let reps: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(100);
    let warm_start = args.get(3).map_or(true, |a| a != "cold");
    let s = Superellipsoid::paper_family(1.0, 1.5, eps).unwrap();
    let shape = Shape::Superellipsoid(s);
    let mut rng = Rng(0xbe_4c4);
    let cases: Vec<(Pose, Pose, WarmStart)> = (0..64)
        .map(|_| {
            let pi = Pose { position: Vec3::ZERO, orientation: rng.quat() };
            let qj = rng.quat();
            let n = rng.unit();
            let delta = 10f64.powf(-4.0 + 2.0 * rng.next());
            let zero = Pose { position: Vec3::ZERO, orientation: qj };
            let pj = Pose { position: support(&s, &pi, n) - support(&s, &zero, -n) - n * delta, orientation: qj };
            let before = Pose { position: pj.position - n * 1e-4, orientation: Quat::from_axis_angle(rng.unit(), 1e-3).mul(qj) };
            let mut warm = WarmStart::default();
            let _ = contact(&shape, &pi, &shape, &before, &mut warm).unwrap();
            (pi, pj, warm)
        })
        .collect();
    let mut iters = 0u64;
    for _ in 0..reps {
        for (pi, pj, w) in &cases {
            let mut w = if warm_start { *w } else { WarmStart::default() };
            if let Some(c) = black_box(contact(&shape, pi, &shape, pj, &mut w).unwrap()) { iters += u64::from(c.iterations); }
        }
    }
    println!("eps {eps} reps {reps} warm {warm_start} mean iterations {:.3}", iters as f64 / (64 * reps.max(1)) as f64);
}
