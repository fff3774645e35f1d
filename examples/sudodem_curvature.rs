//! The HM normal stiffness of a consolidated specimen's contacts with the curvatures taken at
//! SudoDEM's points (`curvdem_lab::curvature_error`) against the contact points, and against
//! a constant LS1 stiffness.
//!
//! ```text
//! cargo run --release --example sudodem_curvature -- DIR/G2-HM.world.json [G_Pa nu kn_LS1]
//! cargo run --release --example sudodem_curvature -- DIR/G2-HM-compression_end_contacts.csv
//! ```
//! A `*_contacts.csv` snapshot is read with its sibling `*_particles.csv` (the files
//! `curvdem triaxial` writes at the start and end of each shear).
//! Prints one summary line per file (CSV, header first).

use curvdem_lab::curvature_error::recheck_snapshot;
use curvdem_lab::protocol::Rig;
use curvdem_lab::world_rig::DemRig;
use curvdem_lab::snapshot::{ContactState, ParticleState, Snapshot};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[((v.len() - 1) as f64 * q).round() as usize]
}

/// A snapshot (particles and contacts, no walls) from the CSV pair written by the lab.
fn snapshot_from_csv(contacts: &str) -> Result<Snapshot, String> {
    let particles = contacts.replace("_contacts.csv", "_particles.csv");
    let rows = |p: &str| -> Result<Vec<std::collections::HashMap<String, String>>, String> {
        let mut r = csv::Reader::from_path(p).map_err(|e| format!("{p}: {e}"))?;
        r.deserialize().map(|x| x.map_err(|e| format!("{p}: {e}"))).collect()
    };
    let f = |m: &std::collections::HashMap<String, String>, k: &str| -> Result<f64, String> { m.get(k).ok_or(format!("column {k} missing"))?.parse::<f64>().map_err(|e| format!("{k}: {e}")) };
    let mut s = Snapshot::default();
    for m in rows(&particles)? {
        let (rx, ry, rz, e1, e2) = (f(&m, "rx")?, f(&m, "ry")?, f(&m, "rz")?, f(&m, "eps1")?, f(&m, "eps2")?);
        let shape = if rx == ry && ry == rz && e1 == 1.0 && e2 == 1.0 { Shape::Sphere(Sphere::new(rx).map_err(|e| e.to_string())?) } else { Shape::Superellipsoid(Superellipsoid::new(rx, ry, rz, e1, e2).map_err(|e| e.to_string())?) };
        s.particles.push(ParticleState { shape, position: Vec3::new(f(&m, "x")?, f(&m, "y")?, f(&m, "z")?), orientation: Quat::new(f(&m, "qw")?, f(&m, "qx")?, f(&m, "qy")?, f(&m, "qz")?), velocity: Vec3::ZERO, volume: f(&m, "volume")? });
    }
    for m in rows(contacts)? {
        s.contacts.push(ContactState {
            i: f(&m, "i")? as usize,
            j: f(&m, "j")? as usize,
            point: Vec3::new(f(&m, "px")?, f(&m, "py")?, f(&m, "pz")?),
            normal: Vec3::new(f(&m, "nx")?, f(&m, "ny")?, f(&m, "nz")?),
            delta: f(&m, "delta")?,
            fn_: f(&m, "fn")?,
            ft: Vec3::new(f(&m, "ftx")?, f(&m, "fty")?, f(&m, "ftz")?),
            kn: f(&m, "kn")?,
            ks: f(&m, "ks")?,
            sliding: f(&m, "sliding")? != 0.0,
        });
    }
    Ok(s)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args.first().ok_or("usage: sudodem_curvature WORLD.json [G nu kn_ls1]")?;
    let num = |i: usize, d: f64| args.get(i).map(|s| s.parse::<f64>().map_err(|e| format!("{s}: {e}"))).unwrap_or(Ok(d));
    let mat = ElasticMaterial { shear_modulus: num(1, 29e9)?, poisson: num(2, 0.31)? };
    let kls = num(3, 3e5)?;
    let s = if path.ends_with("_contacts.csv") { snapshot_from_csv(path)? } else { DemRig::from_world(curvdem_lab::checkpoint::load(std::path::Path::new(path))?, 0.2).snapshot() };
    let r = recheck_snapshot(&s, &mat)?;
    if r.is_empty() { return Err("no non-spherical contacts".into()); }
    let n = r.len() as f64;
    let mean = |f: &dyn Fn(&curvdem_lab::curvature_error::Recheck) -> f64| r.iter().map(f).sum::<f64>() / n;
    let mut ratio: Vec<f64> = r.iter().map(|x| x.kn_sudodem / x.kn_contact).collect();
    let stored_dev = r.iter().map(|x| (x.kn_contact / x.kn_stored - 1.0).abs()).fold(0.0, f64::max);
    let err_sudo = mean(&|x| (x.kn_sudodem / x.kn_contact - 1.0).abs());
    let err_ls1 = mean(&|x| (kls / x.kn_contact - 1.0).abs());
    let nearer_ls1 = r.iter().filter(|x| (kls / x.kn_contact - 1.0).abs() < (x.kn_sudodem / x.kn_contact - 1.0).abs()).count() as f64 / n;
    let off20 = ratio.iter().filter(|x| (*x - 1.0).abs() > 0.2).count() as f64 / n;
    let angle = mean(&|x| x.angle.to_degrees());
    // At a fixed contact force (Fn = c δ^(3/2), Kn = c^(2/3) Fn^(1/3)) the stiffness ratio is
    // the fixed-overlap ratio to the power 2/3.
    let ratio_fixed_force = mean(&|x| (x.kn_sudodem / x.kn_contact).powf(2.0 / 3.0));
    println!("file,contacts,kn_stored,kn_contact,kn_sudodem,ks_contact,ks_sudodem,ratio_p05,ratio_p25,ratio_p50,ratio_p75,ratio_p95,ratio_min,ratio_max,frac_off_20pc,mean_abs_err_sudodem,mean_abs_err_ls1,frac_ls1_nearer,mean_angle_deg,mean_ratio_fixed_force,max_rel_dev_recomputed_vs_stored");
    let (p05, p25, p50, p75, p95) = (quantile(&mut ratio, 0.05), quantile(&mut ratio, 0.25), quantile(&mut ratio, 0.5), quantile(&mut ratio, 0.75), quantile(&mut ratio, 0.95));
    println!(
        "{path},{},{:.4e},{:.4e},{:.4e},{:.4e},{:.4e},{p05:.3},{p25:.3},{p50:.3},{p75:.3},{p95:.3},{:.3},{:.3},{off20:.3},{err_sudo:.3},{err_ls1:.3},{nearer_ls1:.3},{angle:.1},{ratio_fixed_force:.4},{stored_dev:.2e}",
        r.len(),
        mean(&|x| x.kn_stored),
        mean(&|x| x.kn_contact),
        mean(&|x| x.kn_sudodem),
        mean(&|x| x.ks_contact),
        mean(&|x| x.ks_sudodem),
        ratio[0],
        ratio[ratio.len() - 1]
    );
    Ok(())
}
