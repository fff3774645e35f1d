//! Renders a sample chart so that its look can be checked by eye (`target/plot_smoke.svg`),
//! and checks its structure.
use curvdem::plot::{Axis, Chart, Series, Style};

#[test]
fn sample_chart_has_axes_legend_and_series() {
    let xs: Vec<f64> = (0..=40).map(|i| i as f64 * 0.01).collect();
    let a: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.4 + 0.5 * (1.0 - (-40.0 * x).exp()) - 0.3 * x)).collect();
    let b: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.35 + 0.45 * (1.0 - (-25.0 * x).exp()) - 0.2 * x)).collect();
    let mut c = Chart::new("q/p against axial strain", Axis::linear("axial strain"), Axis::linear("q/p"))
        .with(Series::new("HM", a, Style::Line))
        .with(Series::new("LS1", b, Style::Dashed));
    c.hlines.push((0.6, "reference".into()));
    let svg = c.to_svg();
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("plot_smoke.svg");
    c.write(&out).unwrap();
    assert_eq!(std::fs::read_to_string(&out).unwrap(), svg);
    assert_eq!(svg.matches("<path").count(), 2);
    assert!(svg.contains("stroke-dasharray=\"6,4\""));
    assert!(svg.contains(">HM</text>") && svg.contains(">LS1</text>") && svg.contains(">reference</text>"));
}
