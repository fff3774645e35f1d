//! Snapshots of particles and contacts: CSV tables and VTK legacy ASCII (POLYDATA) files that
//! ParaView opens directly.
//!
//! Particles are points with fields `radius` (volume-equivalent), `semi_axes` (rx, ry, rz),
//! `eps` (ε1, ε2 and 0, as a 3-vector), `axis_z` (the body z axis in the world frame, for
//! oriented glyphs), `quat` (w, x, y, z) and `velocity`. Contacts are lines between the two
//! centres (the branch vectors) with cell fields `fn`, `kn`, `ks`, `sliding` and `normal`.

use crate::io_util::write_atomic;
use crate::snapshot::Snapshot;
use curvdem_kernels::shape::Shape;
use curvdem_kernels::Vec3;
use std::fmt::Write as _;
use std::path::Path;

/// (rx, ry, rz, ε1, ε2) of a shape: the half-extents of its body-frame box
/// ([`Shape::broad_phase_bounds`]: a superellipsoid's semi-axes, a sphere's radius thrice) and
/// the superellipsoid exponents. The format's only per-kind registration: a kind without
/// exponents (sphere, capsule) writes (1, 1), so its glyph is the ellipsoid in its box.
pub fn shape_params(s: &Shape) -> (f64, f64, f64, f64, f64) {
    let h = s.broad_phase_bounds().1;
    let (e1, e2) = if let Shape::Superellipsoid(e) = s { (e.eps1, e.eps2) } else { (1.0, 1.0) };
    (h.x, h.y, h.z, e1, e2)
}

/// The particle table: one row per particle.
pub fn particles_csv(s: &Snapshot) -> String {
    let mut o = String::from("id,x,y,z,qw,qx,qy,qz,rx,ry,rz,eps1,eps2,volume,vx,vy,vz\n");
    for (i, p) in s.particles.iter().enumerate() {
        let (rx, ry, rz, e1, e2) = shape_params(&p.shape);
        let (x, q, v) = (p.position, p.orientation, p.velocity);
        let _ = writeln!(
            o,
            "{i},{:e},{:e},{:e},{},{},{},{},{:e},{:e},{:e},{},{},{:e},{:e},{:e},{:e}",
            x.x, x.y, x.z, q.w, q.x, q.y, q.z, rx, ry, rz, e1, e2, p.volume, v.x, v.y, v.z
        );
    }
    o
}

/// The contact table: one row per particle–particle contact.
pub fn contacts_csv(s: &Snapshot) -> String {
    let mut o = String::from("i,j,px,py,pz,nx,ny,nz,delta,fn,ftx,fty,ftz,kn,ks,sliding\n");
    for c in &s.contacts {
        let _ = writeln!(
            o,
            "{},{},{:e},{:e},{:e},{},{},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{}",
            c.i, c.j, c.point.x, c.point.y, c.point.z, c.normal.x, c.normal.y, c.normal.z, c.delta, c.fn_, c.ft.x, c.ft.y, c.ft.z, c.kn, c.ks, c.sliding as u8
        );
    }
    o
}

fn vec_block(o: &mut String, name: &str, v: impl Iterator<Item = Vec3>) {
    let _ = writeln!(o, "VECTORS {name} double");
    for x in v {
        let _ = writeln!(o, "{:e} {:e} {:e}", x.x, x.y, x.z);
    }
}

fn scalar_block(o: &mut String, name: &str, v: impl Iterator<Item = f64>) {
    let _ = writeln!(o, "SCALARS {name} double 1\nLOOKUP_TABLE default");
    for x in v {
        let _ = writeln!(o, "{x:e}");
    }
}

/// Particles as VTK legacy ASCII POLYDATA (points with fields).
pub fn particles_vtk(s: &Snapshot, title: &str) -> String {
    let n = s.particles.len();
    let mut o = format!("# vtk DataFile Version 3.0\n{}\nASCII\nDATASET POLYDATA\nPOINTS {n} double\n", title.replace('\n', " "));
    for p in &s.particles {
        let _ = writeln!(o, "{:e} {:e} {:e}", p.position.x, p.position.y, p.position.z);
    }
    let _ = writeln!(o, "VERTICES {n} {}", 2 * n);
    for i in 0..n {
        let _ = writeln!(o, "1 {i}");
    }
    let _ = writeln!(o, "POINT_DATA {n}");
    scalar_block(&mut o, "radius", s.particles.iter().map(|p| (6.0 * p.volume / std::f64::consts::PI).cbrt() / 2.0));
    vec_block(&mut o, "semi_axes", s.particles.iter().map(|p| {
        let (a, b, c, _, _) = shape_params(&p.shape);
        Vec3::new(a, b, c)
    }));
    vec_block(&mut o, "eps", s.particles.iter().map(|p| {
        let (_, _, _, e1, e2) = shape_params(&p.shape);
        Vec3::new(e1, e2, 0.0)
    }));
    vec_block(&mut o, "axis_z", s.particles.iter().map(|p| p.orientation.rotate(Vec3::Z)));
    vec_block(&mut o, "velocity", s.particles.iter().map(|p| p.velocity));
    let _ = writeln!(o, "FIELD extra 1\nquat 4 {n} double");
    for p in &s.particles {
        let q = p.orientation;
        let _ = writeln!(o, "{} {} {} {}", q.w, q.x, q.y, q.z);
    }
    o
}

/// Contacts as VTK legacy ASCII POLYDATA (branch-vector lines with cell fields).
pub fn contacts_vtk(s: &Snapshot, title: &str) -> String {
    let (n, m) = (s.particles.len(), s.contacts.len());
    let mut o = format!("# vtk DataFile Version 3.0\n{}\nASCII\nDATASET POLYDATA\nPOINTS {n} double\n", title.replace('\n', " "));
    for p in &s.particles {
        let _ = writeln!(o, "{:e} {:e} {:e}", p.position.x, p.position.y, p.position.z);
    }
    let _ = writeln!(o, "LINES {m} {}", 3 * m);
    for c in &s.contacts {
        let _ = writeln!(o, "2 {} {}", c.i, c.j);
    }
    let _ = writeln!(o, "CELL_DATA {m}");
    scalar_block(&mut o, "fn", s.contacts.iter().map(|c| c.fn_));
    scalar_block(&mut o, "kn", s.contacts.iter().map(|c| c.kn));
    scalar_block(&mut o, "ks", s.contacts.iter().map(|c| c.ks));
    scalar_block(&mut o, "sliding", s.contacts.iter().map(|c| c.sliding as u8 as f64));
    vec_block(&mut o, "normal", s.contacts.iter().map(|c| c.normal));
    o
}

/// Writes `<stem>_particles.{csv,vtk}` and `<stem>_contacts.{csv,vtk}` into `dir`.
pub fn write_snapshot(dir: &Path, stem: &str, s: &Snapshot) -> std::io::Result<()> {
    write_atomic(&dir.join(format!("{stem}_particles.csv")), particles_csv(s).as_bytes())?;
    write_atomic(&dir.join(format!("{stem}_contacts.csv")), contacts_csv(s).as_bytes())?;
    write_atomic(&dir.join(format!("{stem}_particles.vtk")), particles_vtk(s, stem).as_bytes())?;
    write_atomic(&dir.join(format!("{stem}_contacts.vtk")), contacts_vtk(s, stem).as_bytes())
}
