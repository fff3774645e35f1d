//! The Hertz impact theory of the cross-check (closed forms in
//! `curvdem_harness::cases::impact::spec`) against the 30-digit quadrature/root-finding
//! reference `reference/vectors/hertz_impact.csv`.

use curvdem_harness::cases::impact::spec::chung_ooi_cases;
use curvdem_harness::tol::CLOSED_FORM_REL;

#[test]
fn closed_form_impact_theory_matches_quadrature_reference() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/reference/vectors/hertz_impact.csv")).unwrap();
    let cases = chung_ooi_cases();
    let mut seen = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let c = cases.iter().find(|c| c.name == f[0]).unwrap_or_else(|| panic!("no case {}", f[0]));
        let th = c.theory(false);
        for (got, want, what) in [(th.delta_max, f[2], "delta_max"), (th.f_max, f[3], "f_max"), (th.t_c, f[4], "t_c")] {
            let want: f64 = want.parse().unwrap();
            let rel = ((got - want) / want).abs();
            assert!(rel <= CLOSED_FORM_REL, "{} {what}: {got:e} vs {want:e} (rel {rel:e})", c.name);
        }
        seen += 1;
    }
    assert_eq!(seen, cases.len());
}
