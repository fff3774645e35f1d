//! The paper's figures as SVG, from the CSV records of one or more run directories: analogues
//! of Fig. 2 (GSD), Fig. 4 (q/p and εv against εz), Fig. 5 (q/p at small strains), Fig. 9
//! (⟨fn⟩ and Z), Fig. 6 (Kn, ks histograms) and Fig. 8 (PDF of fn/⟨fn⟩) from the contact
//! snapshots, Fig. 10 (ζs, ζw), Fig. 11 (Ac, Abv), Fig. 12 (Af) and Fig. 13 (extension
//! and constant b). One chart per file; the paper's panels (a)–(c) are the groups G1–G3.

use crate::error::{Error, Result};
use crate::gsd::{empirical_passing, Gsd};
use crate::record::{read_records, Record};
use crate::plot::{Axis, Chart, Series, Style};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One shear run found on disk: group, model, loading, records.
#[derive(Clone, Debug)]
pub struct Run {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// `compression`, `extension`, `constant-b`.
    pub loading: String,
    /// The records.
    pub records: Vec<Record>,
}

/// Parses a record file name `G1-HM-compression.csv`.
pub fn parse_run_name(name: &str) -> Option<(String, String, String)> {
    let stem = name.strip_suffix(".csv")?;
    let mut it = stem.splitn(3, '-');
    let (g, m, l) = (it.next()?, it.next()?, it.next()?);
    let ok_g = matches!(g, "G1" | "G2" | "G3");
    let ok_m = matches!(m, "HM" | "LS1" | "LS2");
    let ok_l = matches!(l, "compression" | "extension" | "constant-b");
    (ok_g && ok_m && ok_l).then(|| (g.to_string(), m.to_string(), l.to_string()))
}

/// Finds every run in the directories (sorted by group, loading, model).
pub fn find_runs(dirs: &[PathBuf]) -> Result<Vec<Run>> {
    let mut runs = Vec::new();
    for d in dirs {
        let rd = std::fs::read_dir(d).map_err(|e| Error::io("reading", d, e))?;
        let mut names: Vec<String> = rd.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect();
        names.sort();
        for n in names {
            if let Some((group, model, loading)) = parse_run_name(&n) {
                let records = read_records(&d.join(&n))?;
                if !records.is_empty() { runs.push(Run { group, model, loading, records }); }
            }
        }
    }
    runs.sort_by(|a, b| (&a.group, &a.loading, &a.model).cmp(&(&b.group, &b.loading, &b.model)));
    Ok(runs)
}

fn pts(r: &Run, x: impl Fn(&Record) -> f64, y: impl Fn(&Record) -> f64) -> Vec<(f64, f64)> { r.records.iter().map(|q| (x(q), y(q))).collect() }

/// |εz| as a percentage, the paper's axis.
fn ez_pct(r: &Record) -> f64 { 100.0 * r.ez.abs() }

type Field = fn(&Record) -> f64;

/// One chart of a quantity against |εz| for every model of a group and loading.
fn chart(title: String, ylabel: &str, runs: &[&Run], fields: &[(&str, Field, Style)], xmax: Option<f64>) -> Chart {
    let mut x = Axis::linear("axial strain |εz| (%)");
    if let Some(m) = xmax { x = x.with_range(0.0, m); }
    let mut c = Chart::new(title, x, Axis::linear(ylabel));
    for r in runs {
        for (label, f, style) in fields {
            let p: Vec<(f64, f64)> = pts(r, ez_pct, f).into_iter().filter(|&(x, _)| xmax.is_none_or(|m| x <= m)).collect();
            let name = if label.is_empty() { format!("{}-{}", r.group, r.model) } else { format!("{} {}-{}", label, r.group, r.model) };
            c = c.with(Series::new(name, p, *style));
        }
    }
    c
}

/// Writes every figure the runs allow into `out`; returns the number of files.
pub fn write_all(dirs: &[PathBuf], out: &Path) -> Result<usize> {
    let runs = find_runs(dirs)?;
    if runs.is_empty() { return Err(Error::NoRuns { dirs: dirs.to_vec() }); }
    std::fs::create_dir_all(out).map_err(|e| Error::io("creating", out, e))?;
    let mut by: BTreeMap<(String, String), Vec<&Run>> = BTreeMap::new();
    for r in &runs {
        by.entry((r.group.clone(), r.loading.clone())).or_default().push(r);
    }
    let mut n = 0;
    let mut put = |name: String, c: Chart| -> Result<()> {
        c.write(&out.join(name)).map_err(Error::Write)?;
        n += 1;
        Ok(())
    };
    for ((g, l), rs) in &by {
        let (prefix, what) = match l.as_str() {
            "compression" => ("fig4", "axisymmetric compression"),
            "extension" => ("fig13a", "axisymmetric extension"),
            _ => ("fig13b", "constant-b compression"),
        };
        put(format!("{prefix}_{g}_{l}_qp.svg"), chart(format!("{g}: q/p, {what}"), "q/p", rs, &[("", |r| r.qp, Style::Line)], None))?;
        put(format!("{prefix}_{g}_{l}_ev.svg"), chart(format!("{g}: volumetric strain, {what}"), "εv (%)", rs, &[("", |r| 100.0 * r.ev, Style::Line)], None))?;
        if l != "compression" { continue; }
        put(format!("fig5_{g}_small_strain_qp.svg"), chart(format!("{g}: q/p at small strains"), "q/p", rs, &[("", |r| r.qp, Style::LinePoints)], Some(1.0)))?;
        put(format!("fig9_{g}_mean_fn.svg"), chart(format!("{g}: mean normal contact force"), "⟨fn⟩ (N)", rs, &[("", |r| r.mean_fn, Style::Line)], None))?;
        put(format!("fig9_{g}_z.svg"), chart(format!("{g}: mean coordination number"), "Z", rs, &[("", |r| r.z, Style::Line)], None))?;
        put(format!("fig10_{g}_zeta.svg"), chart(format!("{g}: sliding (ζs) and weak (ζw) contact proportions"), "proportion", rs, &[("ζs", |r| r.zeta_s, Style::Line), ("ζw", |r| r.zeta_w, Style::Dashed)], None))?;
        put(format!("fig11_{g}_ac_abv.svg"), chart(format!("{g}: contact normal (Ac) and branch vector (Abv) anisotropy"), "anisotropy", rs, &[("Ac", |r| r.a_c, Style::Line), ("Abv", |r| r.a_bv, Style::Dashed)], None))?;
        put(format!("fig12_{g}_af.svg"), chart(format!("{g}: contact force anisotropy Af"), "Af", rs, &[("", |r| r.a_f, Style::Line)], None))?;
        put(format!("stiffness_{g}.svg"), chart(format!("{g}: mean contact stiffness"), "N/m", rs, &[("Kn", |r| r.mean_kn, Style::Line), ("ks", |r| r.mean_ks, Style::Dashed)], None))?;
    }
    // Fig. 6 (stiffness histograms) and Fig. 8 (PDF of fn/⟨fn⟩) from the contact snapshots.
    for ((g, l), rs) in &by {
        if l != "compression" { continue; }
        for when in ["start", "end"] {
            let (mut kn, mut ks, mut fnp) = (
                Chart::new(format!("{g}: normal-secant stiffness Kn, {when} of shear"), Axis::log("Kn (N/m)"), Axis::linear("fraction of contacts per bin (30 log bins)")),
                Chart::new(format!("{g}: tangential stiffness ks, {when} of shear"), Axis::log("ks (N/m)"), Axis::linear("fraction of contacts per bin (30 log bins)")),
                Chart::new(format!("{g}: PDF of fn/⟨fn⟩, {when} of shear"), Axis::linear("fn/⟨fn⟩"), Axis::log("PDF")),
            );
            let mut any = false;
            let mut stiff: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
            for r in rs {
                let Some(dir) = dirs.iter().find(|d| d.join(format!("{}-{}-{}.csv", r.group, r.model, r.loading)).exists()) else { continue };
                let path = dir.join(format!("{}-{}-{}_{when}_contacts.csv", r.group, r.model, r.loading));
                let Ok(cols) = read_columns(&path, &["fn", "kn", "ks"]) else { continue };
                if cols[0].is_empty() { continue; }
                any = true;
                let name = format!("{}-{}", r.group, r.model);
                let mean = cols[0].iter().sum::<f64>() / cols[0].len() as f64;
                let norm: Vec<f64> = cols[0].iter().map(|f| f / mean).collect();
                fnp = fnp.with(Series::new(name.clone(), histogram(&norm, 30), Style::LinePoints));
                stiff.push((name, cols[1].clone(), cols[2].clone()));
            }
            // Kn, ks: one shared log grid, so that a constant LS sample and a spread HM one
            // are both readable (a linear density gave LS a spike and flattened HM).
            for (chart, col) in [(&mut kn, 1usize), (&mut ks, 2)] {
                let samples: Vec<&[f64]> = stiff.iter().map(|s| if col == 1 { &s.1[..] } else { &s.2[..] }).collect();
                for ((name, ..), (h, x)) in stiff.iter().zip(histograms_log_shared(&samples, 30).into_iter().zip(&samples)) {
                    let bad = x.iter().filter(|&&v| !(v > 0.0 && v.is_finite())).count();
                    let label = if bad > 0 { format!("{name} ({bad} ≤ 0 not shown)") } else { name.clone() };
                    chart.series.push(Series::new(label, h, Style::LinePoints));
                }
            }
            if any {
                put(format!("fig6_{g}_kn_{when}.svg"), kn)?;
                put(format!("fig6_{g}_ks_{when}.svg"), ks)?;
                put(format!("fig8_{g}_fn_pdf_{when}.svg"), fnp)?;
            }
        }
    }
    // Fig. 2: the generated GSD against the target curve, from the first start snapshot.
    for d in dirs {
        let Ok(rd) = std::fs::read_dir(d) else { continue };
        let mut names: Vec<PathBuf> = rd.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.to_string_lossy().ends_with("_start_particles.csv")).collect();
        names.sort();
        if let Some(p) = names.first() {
            let diam = read_diameters(p)?;
            let target = Gsd::ottawa_20_30();
            let (lo, hi) = target.range();
            let curve: Vec<(f64, f64)> = (0..=50).map(|i| lo + (hi - lo) * i as f64 / 50.0).map(|x| (1e3 * x, 100.0 * target.passing(x))).collect();
            let emp: Vec<(f64, f64)> = empirical_passing(&diam).into_iter().map(|(x, y)| (1e3 * x, 100.0 * y)).collect();
            let c = Chart::new("Grain size distribution (Ottawa 20–30 analogue)", Axis::linear("volume-equivalent diameter (mm)"), Axis::linear("percent finer by mass"))
                .with(Series::new("target curve", curve, Style::Line))
                .with(Series::new(format!("generated ({} grains)", diam.len()), emp, Style::Dashed));
            put("fig2_gsd.svg".into(), c)?;
            break;
        }
    }
    Ok(n)
}

/// Relative width of the single bin of a constant sample in [`histogram`].
pub const CONSTANT_BIN_WIDTH: f64 = 1e-3;

/// A probability-density histogram: `(bin centre, density)` over `bins` equal bins spanning
/// the data. A constant sample `v` gives one bin of width `CONSTANT_BIN_WIDTH · |v|` (1e-3
/// if `v = 0`) around it, so the density still integrates to 1 in the sample's own units.
pub fn histogram(x: &[f64], bins: usize) -> Vec<(f64, f64)> {
    if x.is_empty() || bins == 0 { return Vec::new(); }
    let lo = x.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if !(hi > lo) {
        let w = if lo != 0.0 { CONSTANT_BIN_WIDTH * lo.abs() } else { CONSTANT_BIN_WIDTH };
        return vec![(lo, 1.0 / w)];
    }
    let w = (hi - lo) / bins as f64;
    let mut c = vec![0usize; bins];
    for &v in x {
        c[(((v - lo) / w) as usize).min(bins - 1)] += 1;
    }
    let n = x.len() as f64;
    c.iter().enumerate().map(|(i, &k)| (lo + (i as f64 + 0.5) * w, k as f64 / (n * w))).collect()
}

/// Histograms of several samples on one shared grid of `bins` logarithmic bins spanning the
/// positive values of all of them (one decade around the value when they are all equal):
/// per sample `(geometric bin centre, fraction of the sample in the bin)`, empty bins
/// included. Samples of different scales (HM spread over a decade, LS constant) are drawn
/// on one log axis, each with its own shape: a constant sample is one bin holding fraction 1,
/// disjoint samples each keep their spread. Non-positive values are outside every bin (they
/// lower the sample's total below 1; the caller reports them).
pub fn histograms_log_shared(samples: &[&[f64]], bins: usize) -> Vec<Vec<(f64, f64)>> {
    let pos = || samples.iter().flat_map(|s| s.iter().copied()).filter(|&v| v > 0.0 && v.is_finite());
    let lo = pos().fold(f64::INFINITY, f64::min);
    let hi = pos().fold(f64::NEG_INFINITY, f64::max);
    if bins == 0 || !lo.is_finite() {
        return samples.iter().map(|_| Vec::new()).collect();
    }
    let (a, b) = if hi > lo { (lo.log10(), hi.log10()) } else { (lo.log10() - 0.5, lo.log10() + 0.5) };
    let w = (b - a) / bins as f64;
    samples
        .iter()
        .map(|s| {
            let mut c = vec![0usize; bins];
            for &v in s.iter().filter(|&&v| v > 0.0 && v.is_finite()) {
                c[(((v.log10() - a) / w) as usize).min(bins - 1)] += 1;
            }
            let n = s.len().max(1) as f64;
            c.iter().enumerate().map(|(i, &k)| (10f64.powf(a + (i as f64 + 0.5) * w), k as f64 / n)).collect()
        })
        .collect()
}

/// Named numeric columns of a CSV file.
pub fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>> {
    let mut r = csv::Reader::from_path(path).map_err(|e| Error::parse_file(path, e))?;
    let h = r.headers().map_err(|e| Error::parse_file(path, e))?.clone();
    let idx: Vec<usize> = names.iter().map(|n| h.iter().position(|c| c == *n).ok_or_else(|| Error::input(path.display().to_string(), format!("no `{n}` column")))).collect::<Result<_, _>>()?;
    let mut out = vec![Vec::new(); names.len()];
    for row in r.records() {
        let row = row.map_err(|e| Error::parse_file(path, e))?;
        for (k, &i) in idx.iter().enumerate() {
            out[k].push(row.get(i).unwrap_or("").parse::<f64>().map_err(|e| Error::parse_file(path, e))?);
        }
    }
    Ok(out)
}

/// Volume-equivalent diameters from a particle snapshot CSV (column `volume`).
pub fn read_diameters(path: &Path) -> Result<Vec<f64>> {
    let mut r = csv::Reader::from_path(path).map_err(|e| Error::parse_file(path, e))?;
    let h = r.headers().map_err(|e| Error::parse_file(path, e))?.clone();
    let iv = h.iter().position(|c| c == "volume").ok_or_else(|| Error::input(path.display().to_string(), "no `volume` column"))?;
    let mut out = Vec::new();
    for row in r.records() {
        let row = row.map_err(|e| Error::parse_file(path, e))?;
        let v: f64 = row.get(iv).unwrap_or("").parse().map_err(|e| Error::parse_file(path, e))?;
        out.push((6.0 * v / std::f64::consts::PI).cbrt());
    }
    Ok(out)
}
