//! `curvdem study dt` refuses bad inputs before preparing anything, naming the field and its
//! range (the study itself is run by the command; its output is committed under
//! `reference/charts/dt_*`).

use curvdem_lab::study::dt::DtStudy;

fn err(s: DtStudy) -> String { s.validate().unwrap_err().to_string() }

/// Each case fails if the check is missing (the study would start a preparation of minutes).
#[test]
fn bad_study_inputs_are_refused_naming_the_field() {
    let d = DtStudy::default();
    assert!(d.validate().is_ok());
    let e = err(DtStudy { reference: 0.05, ..d.clone() });
    assert!(e.contains("reference") && e.contains("0.05"), "{e}");
    let e = err(DtStudy { fractions: vec![0.1, 0.0], ..d.clone() });
    assert!(e.contains("fractions") && e.contains("0 < fraction <= 10"), "{e}");
    let e = err(DtStudy { strain: 0.5, ..d.clone() });
    assert!(e.contains("strain") && e.contains("0 < strain <= 0.4"), "{e}");
    let e = err(DtStudy { particles: 8, ..d.clone() });
    assert!(e.contains("particles") && e.contains("27"), "{e}");
    let e = err(DtStudy { model_fraction: 1.5, ..d.clone() });
    assert!(e.contains("model_fraction"), "{e}");
    let e = err(DtStudy { groups: vec![], ..d });
    assert!(e.contains("groups"), "{e}");
}

#[test]
fn thread_count_is_checked() {
    let e = err(DtStudy { threads: 0, ..DtStudy::default() });
    assert!(e.contains("threads") && e.contains("1 <= threads <= 64"), "{e}");
}
