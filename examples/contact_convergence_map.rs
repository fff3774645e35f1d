//! Convergence map of the superellipsoid contact solver: fraction converged, iterations (cold
//! and warm-started) and error against a brute-force reference, over ε ∈ [0.3, 1.9],
//! η ∈ [1, 3], random orientations and δ/r ∈ [1e-8, 0.1].
//!
//! Each case builds a common-normal configuration of two paper-family superellipsoids (radius
//! 1 and 0.7–1.3, the same ε and η) with overlap δ0 along a random normal n, by placing body j
//! so that its support point with normal −n lies δ0 behind body i's support point with
//! normal n. The reference δ is min(δ0, brute force), the brute force being the smallest
//! overlap h_i(n) + h_j(−n) over a 2000-direction Fibonacci sphere. "Warm" starts from the
//! solution one step earlier (j rotated by 1e-3 rad, moved by 1e-4 r). Seeded, deterministic.
//!
//! Run: `cargo run --release --example contact_convergence_map -- reference/charts`
//! (writes contact_convergence.csv, contact_convergence.svg, contact_error.svg,
//! contact_fraction.svg there).

use curvdem_lab::plot::{Axis, Chart, Series, Style};
use curvdem_kernels::geom::common_normal::fibonacci_direction;
use curvdem_kernels::geom::{contact, ContactStatus, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Error, Quat, Vec3};
use std::fmt::Write as _;
use curvdem_lab::rng::SplitMix;

/// Cases per (ε, η, δ decade) cell.
const CASES: usize = 40;
/// Directions of the brute-force reference.
const BRUTE: u32 = 2000;
/// A brute-force direction beating the kernel's δ by more than this (relative to r) counts
/// as a wrong (non-global) contact.
const BRUTE_SLACK: f64 = 1e-12;


fn support(s: &Superellipsoid, p: &Pose, n: Vec3) -> Vec3 {
    p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n)))
}

#[derive(Default, Clone)]
struct Cell {
    eps: f64,
    eta: f64,
    decade: i32,
    cases: usize,
    converged: usize,
    fallback: usize,
    failed: usize,
    missed: usize,
    non_global: usize,
    separated_ref: usize,
    false_contact: usize,
    iter_cold_sum: u64,
    iter_cold_max: u32,
    iter_warm_sum: u64,
    iter_warm_max: u32,
    abs_err_max: f64,
    rel_err_max: f64,
}

fn main() {
    let out_dir = std::env::args().nth(1).unwrap_or_else(|| "reference/charts".into());
    let epss = [0.3, 0.4, 0.5, 0.7, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8, 1.9];
    let etas = [1.0, 1.5, 2.0, 3.0];
    let mut rng = SplitMix::new(0x000c_047a_c7a9);
    let mut cells = Vec::new();
    for &eps in &epss {
        for &eta in &etas {
            for decade in -8..=-1 {
                let mut c = Cell { eps, eta, decade, ..Cell::default() };
                for _ in 0..CASES {
                    let rj = 0.7 + 0.6 * rng.next();
                    let si = Superellipsoid::paper_family(1.0, eta, eps).unwrap();
                    let sj = Superellipsoid::paper_family(rj, eta, eps).unwrap();
                    let pi = Pose { position: Vec3::new(rng.next(), rng.next(), rng.next()), orientation: rng.quat() };
                    let qj = rng.quat();
                    let n = rng.unit();
                    let d0 = 10f64.powf(decade as f64 + rng.next().min(0.999)).min(0.1);
                    let zero = Pose { position: Vec3::ZERO, orientation: qj };
                    let pj = Pose { position: support(&si, &pi, n) - support(&sj, &zero, -n) - n * d0, orientation: qj };
                    let before = Pose { position: pj.position - n * 1e-4, orientation: Quat::from_axis_angle(rng.unit(), 1e-3).mul(qj) };
                    let (a, b) = (Shape::Superellipsoid(si), Shape::Superellipsoid(sj));
                    let brute = (0..BRUTE)
                        .map(|k| { let m = fibonacci_direction(k, BRUTE); m.dot(support(&si, &pi, m) - support(&sj, &pj, -m)) })
                        .fold(d0, f64::min);
                    c.cases += 1;
                    let mut warm = WarmStart::default();
                    let _ = contact(&a, &pi, &b, &before, &mut warm);
                    let warm_res = contact(&a, &pi, &b, &pj, &mut warm);
                    let mut cold_warm = WarmStart::default();
                    let cold = contact(&a, &pi, &b, &pj, &mut cold_warm);
                    // A "separated" answer carries its separating direction (stored in the warm
                    // start): if g < 0 there, the brute force merely missed that direction.
                    let cert = if let (Ok(None), true) = (&cold, cold_warm.valid) {
                        let m = pi.orientation.rotate(cold_warm.normal_body_i);
                        m.dot(support(&si, &pi, m) - support(&sj, &pj, -m)) < 0.0
                    } else { false };
                    let separated_ref = brute < 0.0 || cert;
                    if separated_ref { c.separated_ref += 1; }
                    match cold {
                        Ok(Some(_)) if separated_ref => c.false_contact += 1,
                        Ok(None) if separated_ref => c.converged += 1,
                        Ok(Some(k)) => {
                            c.converged += 1;
                            if k.status == ContactStatus::Fallback { c.fallback += 1; }
                            c.iter_cold_sum += k.iterations as u64;
                            c.iter_cold_max = c.iter_cold_max.max(k.iterations);
                            if k.delta > brute + BRUTE_SLACK { c.non_global += 1; }
                            let e = (k.delta - brute).abs();
                            c.abs_err_max = c.abs_err_max.max(e);
                            c.rel_err_max = c.rel_err_max.max(e / brute);
                        }
                        Ok(None) => c.missed += 1,
                        Err(Error::NotConverged { .. }) => c.failed += 1,
                        Err(e) => panic!("unexpected error {e}"),
                    }
                    if let (Ok(Some(k)), false) = (warm_res, separated_ref) {
                        c.iter_warm_sum += k.iterations as u64;
                        c.iter_warm_max = c.iter_warm_max.max(k.iterations);
                    }
                }
                cells.push(c);
            }
        }
    }
    let mut csv = String::new();
    csv.push_str("# Convergence map of the superellipsoid contact solver; made by examples/contact_convergence_map.rs (seeded).\n");
    csv.push_str("# converged = cold solve gave the right answer (the contact, or none when the brute force or the kernel's own separating direction, re-checked, shows g < 0: separated_ref);\n");
    csv.push_str("# missed = overlapping pair reported as separated; false_contact = separated pair reported as a contact; non_global = a brute-force direction beat the kernel's delta by > 1e-12 r;\n");
    csv.push_str("# errors vs min(constructed, brute force), relative to r = 1. Sharp shapes (eps -> 2): constructed common-normal configurations can be separated, hence separated_ref.\n");
    csv.push_str("eps,eta,delta_decade,cases,separated_ref,converged_fraction,fallback_fraction,failed,missed,false_contact,non_global,mean_iter_cold,max_iter_cold,mean_iter_warm,max_iter_warm,max_abs_err,max_rel_err\n");
    for c in &cells {
        let conv = c.converged.max(1) as f64;
        writeln!(csv, "{},{},{},{},{},{:.6},{:.6},{},{},{},{},{:.3},{},{:.3},{},{:.3e},{:.3e}",
            c.eps, c.eta, c.decade, c.cases, c.separated_ref, c.converged as f64 / c.cases as f64, c.fallback as f64 / c.cases as f64, c.failed, c.missed, c.false_contact, c.non_global,
            c.iter_cold_sum as f64 / conv, c.iter_cold_max, c.iter_warm_sum as f64 / conv, c.iter_warm_max, c.abs_err_max, c.rel_err_max).unwrap();
    }
    std::fs::create_dir_all(&out_dir).unwrap();
    std::fs::write(format!("{out_dir}/contact_convergence.csv"), &csv).unwrap();
    // Summary on stderr.
    let tot: usize = cells.iter().map(|c| c.cases).sum();
    let conv: usize = cells.iter().map(|c| c.converged).sum();
    let fb: usize = cells.iter().map(|c| c.fallback).sum();
    let ng: usize = cells.iter().map(|c| c.non_global).sum();
    let fail: usize = cells.iter().map(|c| c.failed + c.missed + c.false_contact).sum();
    let sep: usize = cells.iter().map(|c| c.separated_ref).sum();
    eprintln!("separated by brute force: {sep}; failed {}, missed {}, false contacts {}", cells.iter().map(|c| c.failed).sum::<usize>(), cells.iter().map(|c| c.missed).sum::<usize>(), cells.iter().map(|c| c.false_contact).sum::<usize>());
    let paper: Vec<&Cell> = cells.iter().filter(|c| c.eps >= 0.5 && c.eps <= 1.4 && c.eta <= 1.5).collect();
    let pt: usize = paper.iter().map(|c| c.cases).sum();
    let pc: usize = paper.iter().map(|c| c.converged - c.fallback - c.non_global).sum();
    let pw: f64 = paper.iter().map(|c| c.iter_warm_sum as f64).sum::<f64>() / paper.iter().map(|c| c.converged).sum::<usize>() as f64;
    eprintln!("cases {tot}: right answer {conv} ({:.4} %), via fallback {fb}, failed/missed/false {fail}, non-global {ng}", 100.0 * conv as f64 / tot as f64);
    eprintln!("paper range (eps 0.5-1.4, eta 1-1.5): {pt} cases, right answer by Newton without fallback, global {:.4} %, mean warm iterations {pw:.2}", 100.0 * pc as f64 / pt as f64);
    eprintln!("max rel error {:.2e}, max abs error {:.2e}", cells.iter().map(|c| c.rel_err_max).fold(0.0, f64::max), cells.iter().map(|c| c.abs_err_max).fold(0.0, f64::max));
    // Charts.
    let styles = [Style::LinePoints, Style::Line, Style::Dashed, Style::Points];
    let mut ch = Chart::new("Contact solver: mean cold-start iterations (all δ/r)", Axis::linear("ε"), Axis::linear("mean Newton iterations"));
    for (k, &eta) in etas.iter().enumerate() {
        let pts = epss.iter().map(|&e| {
            let cs: Vec<&Cell> = cells.iter().filter(|c| c.eps == e && c.eta == eta).collect();
            (e, cs.iter().map(|c| c.iter_cold_sum as f64).sum::<f64>() / cs.iter().map(|c| c.converged.max(1)).sum::<usize>() as f64)
        }).collect();
        ch = ch.with(Series::new(format!("η = {eta}"), pts, styles[k % 4]));
    }
    ch.write(std::path::Path::new(&format!("{out_dir}/contact_convergence.svg"))).unwrap();
    let mut ch = Chart::new("Contact solver: max |δ − δ_ref| / r", Axis::log("δ/r"), Axis::log("max abs error / r (floored at 1e-18)"));
    for (k, &e) in [0.3, 0.5, 1.0, 1.4, 1.9].iter().enumerate() {
        let pts = (-8..=-1).map(|d| {
            let m = cells.iter().filter(|c| c.eps == e && c.decade == d).map(|c| c.abs_err_max).fold(0.0, f64::max);
            (10f64.powi(d), m.max(1e-18))
        }).collect();
        ch = ch.with(Series::new(format!("ε = {e}"), pts, styles[k % 4]));
    }
    ch.write(std::path::Path::new(&format!("{out_dir}/contact_error.svg"))).unwrap();
    let mut ch = Chart::new("Contact solver: fraction right and global (cold start, all η)", Axis::linear("ε"), Axis::linear("fraction").with_range(0.5, 1.0));
    for (k, d) in [-8, -6, -4, -2, -1].iter().enumerate() {
        let pts = epss.iter().map(|&e| {
            let cs: Vec<&Cell> = cells.iter().filter(|c| c.eps == e && c.decade == *d).collect();
            let ok: usize = cs.iter().map(|c| c.converged - c.non_global).sum();
            (e, ok as f64 / cs.iter().map(|c| c.cases).sum::<usize>() as f64)
        }).collect();
        ch = ch.with(Series::new(format!("δ/r ~ 1e{d}"), pts, styles[k % 4]));
    }
    ch.write(std::path::Path::new(&format!("{out_dir}/contact_fraction.svg"))).unwrap();
}
