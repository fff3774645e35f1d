//! A small, dependency-free SVG chart writer: line and scatter series on linear or log axes,
//! with ticks, labels and a legend. Enough for the reproduction figures and the
//! speed-against-accuracy charts; deterministic output (same data, same bytes).

use std::fmt::Write as _;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A polyline through the points in order.
    Line,
    /// A dashed polyline.
    Dashed,
    /// A dotted polyline.
    Dotted,
    /// A dash-dot polyline.
    DashDot,
    /// Markers only.
    Points,
    /// A polyline with markers.
    LinePoints,
}

/// One data series.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// (x, y) points; non-finite points (and, on log axes, non-positive ones) are skipped.
    pub points: Vec<(f64, f64)>,
    /// Drawing style.
    pub style: Style,
}

impl Series {
    /// A series from points.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Series { name: name.into(), points, style }
    }
}

/// An axis: label, scale and optional fixed range.
#[derive(Clone, Debug, Default)]
pub struct Axis {
    /// Axis label.
    pub label: String,
    /// Logarithmic (base 10) when true.
    pub log: bool,
    /// Fixed (min, max); computed from the data when `None`.
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// A linear axis.
    pub fn linear(label: impl Into<String>) -> Self { Axis { label: label.into(), log: false, range: None } }
    /// A log10 axis.
    pub fn log(label: impl Into<String>) -> Self { Axis { label: label.into(), log: true, range: None } }
    /// With a fixed range.
    pub fn with_range(mut self, lo: f64, hi: f64) -> Self { self.range = Some((lo, hi)); self }
}

/// A chart with one plotting area.
#[derive(Clone, Debug)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Data.
    pub series: Vec<Series>,
    /// Extra horizontal reference lines (y value, label), drawn dotted.
    pub hlines: Vec<(f64, String)>,
}

const PALETTE: [&str; 8] = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 420.0;
const LEFT: f64 = 78.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 36.0;
const BOTTOM: f64 = 56.0;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn tick_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let s = format!("{v:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
        if s.is_empty() || s == "-" { "0".into() } else { s }
    } else {
        let e = a.log10().floor() as i32;
        let m = v / 10f64.powi(e);
        if (m.abs() - 1.0).abs() < 1e-9 { format!("{}1e{e}", if v < 0.0 { "-" } else { "" }) } else { format!("{m:.2}e{e}") }
    }
}

/// "Nice" linear ticks covering [lo, hi].
fn linear_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).abs().max(1e-300);
    let raw = span / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| span / s <= 7.0).unwrap_or(10.0 * mag);
    let start = (lo / step).ceil() * step;
    let mut t = Vec::new();
    let mut v = start;
    while v <= hi + step * 1e-9 && t.len() < 50 {
        t.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        v += step;
    }
    t
}

struct Scale {
    lo: f64,
    hi: f64,
    log: bool,
    p0: f64,
    p1: f64,
}

impl Scale {
    fn map(&self, v: f64) -> f64 {
        let (a, b, x) = if self.log { (self.lo.log10(), self.hi.log10(), v.log10()) } else { (self.lo, self.hi, v) };
        self.p0 + (x - a) / (b - a) * (self.p1 - self.p0)
    }
    fn ticks(&self) -> Vec<f64> {
        if self.log {
            let a = self.lo.log10().floor() as i32;
            let b = self.hi.log10().ceil() as i32;
            let stride = ((b - a) / 8).max(1);
            (a..=b).step_by(stride as usize).map(|e| 10f64.powi(e)).filter(|&v| v >= self.lo * 0.999 && v <= self.hi * 1.001).collect()
        } else {
            linear_ticks(self.lo, self.hi)
        }
    }
}

/// The `stroke-dasharray` attribute of a line style.
fn dash_attr(style: Style) -> &'static str {
    match style {
        Style::Dashed => r#" stroke-dasharray="6,4""#,
        Style::Dotted => r#" stroke-dasharray="1.5,3""#,
        Style::DashDot => r#" stroke-dasharray="8,3,2,3""#,
        Style::Line | Style::Points | Style::LinePoints => "",
    }
}

/// Line styles to tell overlaid curves apart, in order of use.
pub const OVERLAY_STYLES: [Style; 4] = [Style::Line, Style::Dashed, Style::Dotted, Style::DashDot];

/// The drawn pixels of a series: its points, and for lines 8 samples per segment.
fn sample_path(pts: &[(f64, f64)], points_only: bool) -> Vec<(f64, f64)> {
    if points_only || pts.len() < 2 {
        return pts.to_vec();
    }
    let mut v = Vec::with_capacity(8 * pts.len());
    for w in pts.windows(2) {
        for k in 0..8 {
            let t = k as f64 / 8.0;
            v.push((w[0].0 + t * (w[1].0 - w[0].0), w[0].1 + t * (w[1].1 - w[0].1)));
        }
    }
    v.push(pts[pts.len() - 1]);
    v
}

/// The top-left corner of a `w` × `h` legend inside `area` (x0, top, x1, bottom), 6 px from
/// its edges: of the four corners the one covering the fewest of the `drawn` pixels, in the
/// order top-left, top-right, bottom-right, bottom-left on ties.
pub fn legend_corner(drawn: &[(f64, f64)], area: (f64, f64, f64, f64), w: f64, h: f64) -> (f64, f64) {
    let (x0, top, x1, bottom) = area;
    let m = 6.0;
    let corners = [(x0 + m, top + m), (x1 - m - w, top + m), (x1 - m - w, bottom - m - h), (x0 + m, bottom - m - h)];
    let covered = |(cx, cy): (f64, f64)| drawn.iter().filter(|&&(px, py)| px >= cx - 3.0 && px <= cx + w + 3.0 && py >= cy - 3.0 && py <= cy + h + 3.0).count();
    let mut best = corners[0];
    let mut best_n = covered(best);
    for &c in &corners[1..] {
        let n = covered(c);
        if n < best_n {
            best = c;
            best_n = n;
        }
    }
    best
}

fn usable(v: f64, log: bool) -> bool { v.is_finite() && (!log || v > 0.0) }

fn data_range(axis: &Axis, vals: impl Iterator<Item = f64>) -> (f64, f64) {
    if let Some(r) = axis.range {
        return r;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|&v| usable(v, axis.log)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if axis.log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if axis.log {
        let (a, b) = (lo.log10().floor(), hi.log10().ceil());
        let b = if b <= a { a + 1.0 } else { b };
        (10f64.powf(a), 10f64.powf(b))
    } else {
        let pad = if hi > lo { 0.05 * (hi - lo) } else { lo.abs().max(1.0) * 0.1 };
        (lo - pad, hi + pad)
    }
}

impl Chart {
    /// An empty chart.
    pub fn new(title: impl Into<String>, x: Axis, y: Axis) -> Self {
        Chart { title: title.into(), x, y, series: Vec::new(), hlines: Vec::new() }
    }

    /// Adds a series (builder style).
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Renders the chart as a standalone SVG document.
    pub fn to_svg(&self) -> String {
        let (xlo, xhi) = data_range(&self.x, self.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
        let (ylo, yhi) = data_range(&self.y, self.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).chain(self.hlines.iter().map(|h| h.0)));
        let sx = Scale { lo: xlo, hi: xhi, log: self.x.log, p0: LEFT, p1: WIDTH - RIGHT };
        let sy = Scale { lo: ylo, hi: yhi, log: self.y.log, p0: HEIGHT - BOTTOM, p1: TOP };
        let mut o = String::new();
        let _ = writeln!(o, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">"#);
        let _ = writeln!(o, r#"<rect width="100%" height="100%" fill="white"/>"#);
        let _ = writeln!(o, r#"<text x="{}" y="20" text-anchor="middle" font-size="14">{}</text>"#, WIDTH / 2.0, esc(&self.title));
        // Frame and grid.
        let (x0, x1, y0, y1) = (LEFT, WIDTH - RIGHT, HEIGHT - BOTTOM, TOP);
        for t in sx.ticks() {
            let px = sx.map(t);
            let _ = writeln!(o, r##"<line x1="{px:.2}" y1="{y0}" x2="{px:.2}" y2="{y1}" stroke="#e0e0e0"/>"##);
            let _ = writeln!(o, r#"<text x="{px:.2}" y="{}" text-anchor="middle">{}</text>"#, y0 + 16.0, tick_label(t));
        }
        for t in sy.ticks() {
            let py = sy.map(t);
            let _ = writeln!(o, r##"<line x1="{x0}" y1="{py:.2}" x2="{x1}" y2="{py:.2}" stroke="#e0e0e0"/>"##);
            let _ = writeln!(o, r#"<text x="{}" y="{:.2}" text-anchor="end">{}</text>"#, x0 - 6.0, py + 4.0, tick_label(t));
        }
        let _ = writeln!(o, r#"<rect x="{x0}" y="{y1}" width="{}" height="{}" fill="none" stroke="black"/>"#, x1 - x0, y0 - y1);
        let _ = writeln!(o, r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#, (x0 + x1) / 2.0, HEIGHT - 14.0, esc(&self.x.label));
        let _ = writeln!(o, r#"<text x="16" y="{}" text-anchor="middle" transform="rotate(-90 16 {})">{}</text>"#, (y0 + y1) / 2.0, (y0 + y1) / 2.0, esc(&self.y.label));
        let _ = writeln!(o, r#"<clipPath id="plot"><rect x="{x0}" y="{y1}" width="{}" height="{}"/></clipPath>"#, x1 - x0, y0 - y1);
        for (v, label) in &self.hlines {
            if usable(*v, self.y.log) {
                let py = sy.map(*v);
                let _ = writeln!(o, r##"<line x1="{x0}" y1="{py:.2}" x2="{x1}" y2="{py:.2}" stroke="#555" stroke-dasharray="2,3"/>"##);
                let _ = writeln!(o, r##"<text x="{}" y="{:.2}" text-anchor="end" fill="#555">{}</text>"##, x1 - 4.0, py - 4.0, esc(label));
            }
        }
        // Series (pixel points kept for the legend placement).
        let mut drawn: Vec<(f64, f64)> = Vec::new();
        for (k, s) in self.series.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|p| usable(p.0, self.x.log) && usable(p.1, self.y.log))
                .map(|p| (sx.map(p.0), sy.map(p.1)))
                .collect();
            let dash = dash_attr(s.style);
            drawn.extend(sample_path(&pts, matches!(s.style, Style::Points)));
            if matches!(s.style, Style::Line | Style::Dashed | Style::Dotted | Style::DashDot | Style::LinePoints) && pts.len() > 1 {
                let mut d = String::new();
                for (n, (px, py)) in pts.iter().enumerate() {
                    let _ = write!(d, "{}{px:.2},{py:.2}", if n == 0 { "M" } else { " L" });
                }
                let _ = writeln!(o, r#"<path d="{d}" fill="none" stroke="{color}" stroke-width="1.6"{dash} clip-path="url(#plot)"/>"#);
            }
            if matches!(s.style, Style::Points | Style::LinePoints) {
                for (px, py) in &pts {
                    let _ = writeln!(o, r#"<circle cx="{px:.2}" cy="{py:.2}" r="3" fill="{color}" clip-path="url(#plot)"/>"#);
                }
            }
        }
        // Legend: in the corner of the plot area that covers the fewest drawn points, on a
        // white background.
        if !self.series.is_empty() {
            let chars = self.series.iter().map(|s| s.name.chars().count()).max().unwrap_or(0) as f64;
            let (w, h) = (34.0 + 6.6 * chars, 8.0 + 16.0 * self.series.len() as f64);
            let (bx, by) = legend_corner(&drawn, (x0, y1, x1, y0), w, h);
            let _ = writeln!(o, r##"<rect x="{bx:.2}" y="{by:.2}" width="{w:.2}" height="{h:.2}" fill="white" fill-opacity="0.85" stroke="#bbb"/>"##);
            for (k, s) in self.series.iter().enumerate() {
                let color = PALETTE[k % PALETTE.len()];
                let dash = dash_attr(s.style);
                let ly = by + 12.0 + 16.0 * k as f64;
                let lx = bx + 6.0;
                let _ = writeln!(o, r#"<line x1="{lx:.2}" y1="{ly:.2}" x2="{:.2}" y2="{ly:.2}" stroke="{color}" stroke-width="2"{dash}/>"#, lx + 18.0);
                let _ = writeln!(o, r#"<text x="{:.2}" y="{:.2}">{}</text>"#, lx + 24.0, ly + 4.0, esc(&s.name));
            }
        }
        o.push_str("</svg>\n");
        o
    }

    /// Writes the SVG to `path` atomically (temporary file, then rename).
    pub fn write(&self, path: &std::path::Path) -> std::io::Result<()> {
        crate::atomic::write_atomic(path, self.to_svg().as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_contains_each_series_and_skips_unplottable_points() {
        let c = Chart::new("t", Axis::log("x"), Axis::linear("y"))
            .with(Series::new("a", vec![(1.0, 1.0), (10.0, 2.0), (-1.0, 3.0), (f64::NAN, 1.0)], Style::LinePoints))
            .with(Series::new("b<c", vec![(2.0, 0.5)], Style::Points));
        let svg = c.to_svg();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains(">a</text>") && svg.contains("b&lt;c"));
        // Two plottable points of series a (the negative x and NaN are skipped) + one of b.
        assert_eq!(svg.matches("<circle").count(), 3);
        assert!(!svg.contains("NaN"));
    }

    /// Catches a legend drawn at a fixed corner over the data (the top-left one before).
    #[test]
    fn legend_goes_to_the_emptiest_corner() {
        // A falling curve fills the top-left and the bottom-right; the top-right is empty.
        let pts: Vec<(f64, f64)> = (0..=50).map(|i| { let x = i as f64 / 50.0; (x, 1.0 - x) }).collect();
        let svg = Chart::new("t", Axis::linear("x"), Axis::linear("y")).with(Series::new("falling", pts, Style::Line)).to_svg();
        let rect = svg.lines().find(|l| l.contains(r#"fill-opacity="0.85""#)).expect("legend box");
        let x: f64 = rect.split("x=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        let y: f64 = rect.split("y=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
        assert!(x > WIDTH / 2.0 && y < HEIGHT / 2.0, "legend at ({x}, {y}), not top-right");
        // and a rising curve sends it to the top-left
        let pts: Vec<(f64, f64)> = (0..=50).map(|i| { let x = i as f64 / 50.0; (x, x) }).collect();
        let (bx, by) = legend_corner(&sample_path(&pts.iter().map(|&(x, y)| (LEFT + x * 500.0, 364.0 - y * 300.0)).collect::<Vec<_>>(), false), (LEFT, TOP, WIDTH - RIGHT, HEIGHT - BOTTOM), 100.0, 24.0);
        assert!(bx < WIDTH / 2.0 && by < HEIGHT / 2.0, "({bx}, {by})");
    }

    #[test]
    fn linear_ticks_cover_the_range_with_round_steps() {
        let t = linear_ticks(0.0, 0.37);
        assert!(t[0] >= 0.0 && t[t.len() - 1] <= 0.37 + 1e-12);
        assert!(t.len() >= 3 && t.len() <= 8, "{t:?}");
        let step = t[1] - t[0];
        assert!((step - 0.05).abs() < 1e-12 || (step - 0.1).abs() < 1e-12, "{step}");
    }
}
