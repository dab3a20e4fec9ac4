//! Log–log line charts as SVG, for the benchmark figures (the command line's figures live in its
//! own crate and draw the study's tables, not benchmark points).

use std::fmt::Write as _;

/// One curve: its label and its (x, y) points, both positive.
pub struct Series {
    /// The legend's text.
    pub label: String,
    /// The points, drawn in order.
    pub points: Vec<(f64, f64)>,
}

/// One log–log panel.
pub struct Chart {
    /// The panel's title.
    pub title: String,
    /// The x axis' label.
    pub x_label: String,
    /// The y axis' label.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// A dashed vertical line at this x (a target), if any.
    pub marker_x: Option<f64>,
}

const COLOURS: [&str; 4] = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"];
const PANEL_W: f64 = 460.0;
const PANEL_H: f64 = 300.0;
const MARGIN_L: f64 = 70.0;
const MARGIN_B: f64 = 50.0;
const MARGIN_T: f64 = 30.0;

/// The decades that cover `[lo, hi]`.
fn decades(lo: f64, hi: f64) -> (i32, i32) {
    let a = lo.log10().floor() as i32;
    let b = hi.log10().ceil() as i32;
    (a, if b > a { b } else { a + 1 })
}

/// `10^e` as a label: "1e-6", "0.01", "1", "100", "1e5".
fn decade_label(e: i32) -> String {
    match e {
        -2..=2 => format!("{}", 10f64.powi(e)),
        _ => format!("1e{e}"),
    }
}

fn panel(out: &mut String, chart: &Chart, x0: f64, y0: f64) {
    let finite = |v: f64| v.is_finite() && v > 0.0;
    let points: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|&(x, y)| finite(x) && finite(y))
        .collect();
    let (x_lo, x_hi) = points
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (y_lo, y_hi) = points
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let (xa, xb) = decades(x_lo.min(chart.marker_x.unwrap_or(x_lo)), x_hi);
    let (ya, yb) = decades(y_lo, y_hi);
    let w = PANEL_W - MARGIN_L - 20.0;
    let h = PANEL_H - MARGIN_T - MARGIN_B;
    let px = |x: f64| x0 + MARGIN_L + (x.log10() - xa as f64) / (xb - xa) as f64 * w;
    let py = |y: f64| y0 + MARGIN_T + h - (y.log10() - ya as f64) / (yb - ya) as f64 * h;
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-size="13" text-anchor="middle">{}</text>"#,
        x0 + MARGIN_L + w / 2.0,
        y0 + 18.0,
        chart.title
    );
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{w}" height="{h}" fill="none" stroke="#444"/>"##,
        x0 + MARGIN_L,
        y0 + MARGIN_T
    );
    for e in xa..=xb {
        let x = px(10f64.powi(e));
        let _ = writeln!(
            out,
            r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#ddd"/><text x="{x}" y="{}" font-size="11" text-anchor="middle">{}</text>"##,
            y0 + MARGIN_T,
            y0 + MARGIN_T + h,
            y0 + MARGIN_T + h + 15.0,
            decade_label(e)
        );
    }
    for e in ya..=yb {
        let y = py(10f64.powi(e));
        let _ = writeln!(
            out,
            r##"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/><text x="{}" y="{}" font-size="11" text-anchor="end">{}</text>"##,
            x0 + MARGIN_L,
            x0 + MARGIN_L + w,
            x0 + MARGIN_L - 5.0,
            y + 4.0,
            decade_label(e)
        );
    }
    if let Some(m) = chart.marker_x {
        let x = px(m);
        let _ = writeln!(
            out,
            r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#d62728" stroke-dasharray="5,4"/>"##,
            y0 + MARGIN_T,
            y0 + MARGIN_T + h
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-size="11" text-anchor="middle">{}</text>"#,
        x0 + MARGIN_L + w / 2.0,
        y0 + PANEL_H - 12.0,
        chart.x_label
    );
    let _ = writeln!(
        out,
        r#"<text transform="translate({},{}) rotate(-90)" font-size="11" text-anchor="middle">{}</text>"#,
        x0 + 16.0,
        y0 + MARGIN_T + h / 2.0,
        chart.y_label
    );
    for (series, colour) in chart.series.iter().zip(COLOURS.iter().cycle()) {
        let path: Vec<String> = series
            .points
            .iter()
            .filter(|&&(x, y)| finite(x) && finite(y))
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        let _ = writeln!(
            out,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.8"/>"#,
            path.join(" ")
        );
        for p in &path {
            let (x, y) = p.split_once(',').unwrap_or(("0", "0"));
            let _ = writeln!(out, r#"<circle cx="{x}" cy="{y}" r="3" fill="{colour}"/>"#);
        }
    }
}

/// The charts on a grid of `columns`, titled, with one legend of the first chart's series below.
pub fn render(title: &str, charts: &[Chart], columns: usize) -> String {
    let rows = charts.len().div_ceil(columns);
    let width = PANEL_W * columns as f64;
    let height = 40.0 + PANEL_H * rows as f64 + 40.0;
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif">"#
    );
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        out,
        r#"<text x="{}" y="24" font-size="15" text-anchor="middle">{title}</text>"#,
        width / 2.0
    );
    for (i, chart) in charts.iter().enumerate() {
        let (row, column) = (i / columns, i % columns);
        panel(
            &mut out,
            chart,
            PANEL_W * column as f64,
            40.0 + PANEL_H * row as f64,
        );
    }
    if let Some(first) = charts.first() {
        let y = height - 18.0;
        for (k, (series, colour)) in first.series.iter().zip(COLOURS.iter().cycle()).enumerate() {
            let x = width / 2.0 - 150.0 + 110.0 * k as f64;
            let _ = writeln!(
                out,
                r#"<circle cx="{x}" cy="{y}" r="4" fill="{colour}"/><text x="{}" y="{}" font-size="12">{}</text>"#,
                x + 8.0,
                y + 4.0,
                series.label
            );
        }
        let _ = writeln!(
            out,
            r##"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="#d62728" stroke-dasharray="5,4"/><text x="{}" y="{}" font-size="12">5e-5 target</text>"##,
            width / 2.0 + 190.0,
            width / 2.0 + 215.0,
            width / 2.0 + 220.0,
            y + 4.0
        );
    }
    out.push_str("</svg>\n");
    out
}
