use curvdem::lab::protocol::{Rig, WallStress};
use curvdem::lab::specimen::*;
use curvdem::lab::triaxial::*;
use curvdem::lab::world_rig::DemRig;
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (mu, step, damp) = (args[0], args[1], args[2]);
    let mut scene = Scene { particles: 200, ..Scene::default() };
    scene.material.local_damping = damp;
    let sp = generate(&SpecimenConfig::paper(Group::G1, 200)).unwrap();
    let mut rig = DemRig::new(&sp, scene.params(ModelName::LS1), 2650e6, 0.2).unwrap();
    rig.set_friction(mu);
    let vs = sp.solid_volume();
    let v = step * 0.725e-3 / rig.dt();
    rig.set_wall_velocities([v, -v, v, -v, v, -v]);
    for k in 0..400 {
        if let Err(e) = rig.step(500) { println!("{e}"); break; }
        let (lo, hi) = rig.walls(); let d = hi - lo;
        let e = d.x*d.y*d.z/vs - 1.0;
        let w = rig.snapshot_wall_stress();
        if k % 10 == 0 { println!("{k} e {e:.4} sw {:.0} ke {:.3e} nc {}", w[0], rig.kinetic_energy(), rig.world.contacts().len()); }
        if e < 0.6 || w[0] > 1e6 {
            println!("stop e {e} world box vol {:e} mine {:e}", rig.world.box_volume(), d.x*d.y*d.z);
            let pos = rig.world.positions(); let sh = rig.world.shapes();
            let r: Vec<f64> = sh.iter().map(|s| match s { curvdem_kernels::shape::Shape::Sphere(s) => s.radius, _ => 0.0 }).collect();
            let vsw: f64 = r.iter().map(|r| 4.0/3.0*std::f64::consts::PI*r*r*r).sum();
            let mut n = 0; let mut maxo: f64 = 0.0;
            for i in 0..pos.len() { for j in i+1..pos.len() { let o = r[i]+r[j]-(pos[i]-pos[j]).norm(); if o > 0.0 { n += 1; maxo = maxo.max(o/r[i]); } } }
            let outside = (0..pos.len()).filter(|&i| (0..3).any(|a| pos[i][a] < lo[a] || pos[i][a] > hi[a])).count();
            println!("vs world {vsw:e} mine {vs:e} contacts brute {n} max overlap/r {maxo:.4} outside {outside}");
            for c in rig.world.contacts().iter().take(5) { println!("{:?}", c); }
            break; }
    }
}
