//! The paper's figures as SVG, from the CSV records of one or more run directories: analogues
//! of Fig. 2 (GSD), Fig. 4 (q/p and εv against εz), Fig. 5 (q/p at small strains), Fig. 9
//! (⟨fn⟩ and Z), Fig. 10 (ζs, ζw), Fig. 11 (Ac, Abv), Fig. 12 (Af) and Fig. 13 (extension
//! and constant b). One chart per file; the paper's panels (a)–(c) are the groups G1–G3.

use crate::lab::gsd::{empirical_passing, Gsd};
use crate::lab::record::{read_records, Record};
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
pub fn find_runs(dirs: &[PathBuf]) -> Result<Vec<Run>, String> {
    let mut runs = Vec::new();
    for d in dirs {
        let rd = std::fs::read_dir(d).map_err(|e| format!("{}: {e}", d.display()))?;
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
pub fn write_all(dirs: &[PathBuf], out: &Path) -> Result<usize, String> {
    let runs = find_runs(dirs)?;
    if runs.is_empty() { return Err(format!("no run records (G?-MODEL-LOADING.csv) in {dirs:?}")); }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut by: BTreeMap<(String, String), Vec<&Run>> = BTreeMap::new();
    for r in &runs {
        by.entry((r.group.clone(), r.loading.clone())).or_default().push(r);
    }
    let mut n = 0;
    let mut put = |name: String, c: Chart| -> Result<(), String> {
        c.write(&out.join(name)).map_err(|e| e.to_string())?;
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

/// Volume-equivalent diameters from a particle snapshot CSV (column `volume`).
pub fn read_diameters(path: &Path) -> Result<Vec<f64>, String> {
    let mut r = csv::Reader::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let h = r.headers().map_err(|e| e.to_string())?.clone();
    let iv = h.iter().position(|c| c == "volume").ok_or_else(|| format!("{}: no `volume` column", path.display()))?;
    let mut out = Vec::new();
    for row in r.records() {
        let row = row.map_err(|e| e.to_string())?;
        let v: f64 = row.get(iv).unwrap_or("").parse().map_err(|e| format!("{}: {e}", path.display()))?;
        out.push((6.0 * v / std::f64::consts::PI).cbrt());
    }
    Ok(out)
}
