//! Overlays of the codes' curves, drawn with the shared chart writer (`curvdem-output`).

use curvdem_output::plot::{Axis, Chart, Series, OVERLAY_STYLES};

/// An SVG line chart of labelled curves on linear axes; overlaid curves cycle through
/// solid, dashed, dotted and dash-dot lines so that coinciding codes stay visible.
pub fn line_chart(title: &str, xlabel: &str, ylabel: &str, curves: &[(&str, Vec<(f64, f64)>)]) -> String {
    let mut chart = Chart::new(title, Axis::linear(xlabel), Axis::linear(ylabel));
    for (k, (label, points)) in curves.iter().enumerate() {
        chart.series.push(Series::new(*label, points.clone(), OVERLAY_STYLES[k % OVERLAY_STYLES.len()]));
    }
    chart.to_svg()
}
