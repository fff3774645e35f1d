//! Prints a fuzz input as Rust for a regression test, plus what the kernel returns on it.
//!
//! Run: `cargo run --manifest-path fuzz/Cargo.toml --bin decode_case -- fuzz/artifacts/contact_geometry/crash-…`

use curvdem_fuzz::decode;
use curvdem_kernels::geom::{contact, Pose, WarmStart};
use curvdem_kernels::shape::Shape;

fn shape_rs(s: &Shape) -> String {
    match s {
        Shape::Sphere(s) => format!("Shape::Sphere(Sphere::new({:?}).unwrap())", s.radius),
        Shape::Superellipsoid(s) => format!("Shape::Superellipsoid(Superellipsoid::new({:?}, {:?}, {:?}, {:?}, {:?}).unwrap())", s.rx, s.ry, s.rz, s.eps1, s.eps2),
        // the decoder draws spheres and superellipsoids only
        other => format!("{other:?}"),
    }
}

fn pose_rs(p: &Pose) -> String {
    let (x, q) = (p.position, p.orientation);
    format!("Pose {{ position: Vec3::new({:?}, {:?}, {:?}), orientation: Quat::new({:?}, {:?}, {:?}, {:?}) }}", x.x, x.y, x.z, q.w, q.x, q.y, q.z)
}

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: decode_case FUZZ_INPUT");
        std::process::exit(2);
    };
    let data = match std::fs::read(&path) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("decode_case: reading {path}: {e}");
            std::process::exit(2);
        }
    };
    let c = decode(&data);
    println!("let si = {};", shape_rs(&c.si));
    println!("let sj = {};", shape_rs(&c.sj));
    println!("let pi = {};", pose_rs(&c.pi));
    println!("let pj = {};", pose_rs(&c.pj));
    println!("let warm_dir = Vec3::new({:?}, {:?}, {:?});", c.warm_dir.x, c.warm_dir.y, c.warm_dir.z);
    println!("// i→j cold: {:?}", contact(&c.si, &c.pi, &c.sj, &c.pj, &mut WarmStart::default()));
    println!("// j→i cold: {:?}", contact(&c.sj, &c.pj, &c.si, &c.pi, &mut WarmStart::default()));
}
