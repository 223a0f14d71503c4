//! Line charts as SVG text: learning curves (reward and units against trials) for the paper's
//! phases. Written directly, with no plotting crate, so that no system font library is needed.

use super::labels::text_width;
use std::fmt::Write;

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub colour: &'static str,
    /// Points `(x, y)` in data coordinates, in x order.
    pub points: Vec<(f64, f64)>,
}

/// A chart with one x axis and one y axis.
#[derive(Debug, Clone)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
}

const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 360.0;
const LEFT: f64 = 64.0;
const RIGHT: f64 = 150.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 52.0;

/// Round tick spacing for a range: 1, 2 or 5 times a power of ten, about five ticks.
pub(crate) fn tick_step(span: f64) -> f64 {
    if span <= 0.0 || !span.is_finite() {
        return 1.0;
    }
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let unit = raw / magnitude;
    let nice = if unit < 1.5 {
        1.0
    } else if unit < 3.5 {
        2.0
    } else if unit < 7.5 {
        5.0
    } else {
        10.0
    };
    nice * magnitude
}

pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Where a plot sits in its SVG document: its left and top edges and its size.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Area {
    pub left: f64,
    pub top: f64,
    pub w: f64,
    pub h: f64,
}

/// Opens an SVG document of `width` x `height` on white with `title` centred on `title_x`, or
/// as near it as keeps the title inside the document (smaller than 15 only when it is wider
/// than the document).
pub(crate) fn open_svg(svg: &mut String, width: f64, height: f64, title_x: f64, title: &str) {
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let chars = title.chars().count().max(1);
    let size = ((width - 20.0) / text_width(chars, 1.0)).clamp(8.0, 15.0);
    let half = text_width(chars, size) / 2.0;
    let x = title_x.min(width - 10.0 - half).max(10.0 + half);
    let _ = writeln!(
        svg,
        r#"<text x="{x:.1}" y="22" text-anchor="middle" font-size="{size:.1}">{}</text>"#,
        escape(title)
    );
}

/// The room a legend of `labels` needs right of the plot: a 20-unit line sample, the text at
/// 12 units, margins.
pub(crate) fn legend_room<'a>(labels: impl Iterator<Item = &'a str>, least: f64) -> f64 {
    let longest = labels.map(|l| l.chars().count()).max().unwrap_or(0);
    least.max(14.0 + 26.0 + text_width(longest, 12.0) + 10.0)
}

/// A horizontal grid line across `area` at `y` (document units) with its label on the left.
pub(crate) fn y_tick(svg: &mut String, area: Area, y: f64, label: &str) {
    let _ = writeln!(
        svg,
        r##"<line x1="{0}" y1="{1:.1}" x2="{2:.1}" y2="{1:.1}" stroke="#ddd"/><text x="{3}" y="{4:.1}" text-anchor="end">{5}</text>"##,
        area.left,
        y,
        area.left + area.w,
        area.left - 6.0,
        y + 4.0,
        label
    );
}

/// The plot's frame, and the axis labels (the x label near the document's bottom, `height`).
pub(crate) fn frame(svg: &mut String, area: Area, height: f64, x_label: &str, y_label: &str) {
    let Area { left, top, w, h } = area;
    let _ = writeln!(
        svg,
        r##"<rect x="{left}" y="{top}" width="{w}" height="{h}" fill="none" stroke="#333"/>"##
    );
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        left + w / 2.0,
        height - 12.0,
        escape(x_label)
    );
    let _ = writeln!(
        svg,
        r#"<text x="16" y="{0}" text-anchor="middle" transform="rotate(-90 16 {0})">{1}</text>"#,
        top + h / 2.0,
        escape(y_label)
    );
}

/// The data's range, widened to a drawable one: (x0, x1, y0, y1), y from 0 or below.
fn bounds(series: &[Series]) -> (f64, f64, f64, f64) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, 0.0f64, f64::MIN);
    for &(x, y) in series.iter().flat_map(|s| s.points.iter()) {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if x1 - x0 < 1e-9 {
        x1 = x0 + 1.0;
    }
    if y1 - y0 < 1e-9 {
        y1 = y0 + 1.0;
    }
    (x0, x1, y0, y1)
}

/// Where a chart's data lands: its range and the plot area it is drawn in.
struct Scale {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    area: Area,
}

impl Scale {
    fn px(&self, x: f64) -> f64 {
        self.area.left + (x - self.x0) / (self.x1 - self.x0) * self.area.w
    }

    fn py(&self, y: f64) -> f64 {
        self.area.top + self.area.h - (y - self.y0) / (self.y1 - self.y0) * self.area.h
    }
}

/// The grid lines and tick labels of both axes.
fn grid(svg: &mut String, s: &Scale, xs: f64, ys: f64) {
    let mut y = (s.y0 / ys).ceil() * ys;
    while y <= s.y1 + 1e-9 {
        y_tick(svg, s.area, s.py(y), &trim(y));
        y += ys;
    }
    let bottom = s.area.top + s.area.h;
    let mut x = (s.x0 / xs).ceil() * xs;
    while x <= s.x1 + 1e-9 {
        let _ = writeln!(
            svg,
            r##"<line x1="{0:.1}" y1="{TOP}" x2="{0:.1}" y2="{1:.1}" stroke="#eee"/><text x="{0:.1}" y="{2:.1}" text-anchor="middle">{3}</text>"##,
            s.px(x),
            bottom,
            bottom + 16.0,
            trim(x)
        );
        x += xs;
    }
}

/// One series: its line, its markers and its legend entry (the `k`th, at `lx`).
fn draw_series(svg: &mut String, s: &Scale, series: &Series, k: usize, lx: f64) {
    let path: Vec<String> = series
        .points
        .iter()
        .map(|&(x, y)| format!("{:.1},{:.1}", s.px(x), s.py(y)))
        .collect();
    let _ = writeln!(
        svg,
        r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
        path.join(" "),
        series.colour
    );
    for &(x, y) in &series.points {
        let _ = writeln!(
            svg,
            r#"<circle cx="{:.1}" cy="{:.1}" r="2.5" fill="{}"/>"#,
            s.px(x),
            s.py(y),
            series.colour
        );
    }
    let ly = TOP + 14.0 + 20.0 * k as f64;
    let _ = writeln!(
        svg,
        r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{}" stroke-width="3"/><text x="{}" y="{}">{}</text>"#,
        lx + 20.0,
        series.colour,
        lx + 26.0,
        ly + 4.0,
        escape(&series.label)
    );
}

impl Chart {
    /// The chart as a complete SVG document.
    pub fn to_svg(&self) -> String {
        let (x0, x1, y0, y1) = bounds(&self.series);
        let (xs, ys) = (tick_step(x1 - x0), tick_step(y1 - y0));
        let y1 = (y1 / ys).ceil() * ys;
        let right = legend_room(self.series.iter().map(|s| s.label.as_str()), RIGHT);
        let area = Area {
            left: LEFT,
            top: TOP,
            w: WIDTH - LEFT - right,
            h: HEIGHT - TOP - BOTTOM,
        };
        let scale = Scale {
            x0,
            x1,
            y0,
            y1,
            area,
        };
        let mut svg = String::new();
        open_svg(&mut svg, WIDTH, HEIGHT, LEFT + area.w / 2.0, &self.title);
        grid(&mut svg, &scale, xs, ys);
        frame(&mut svg, area, HEIGHT, &self.x_label, &self.y_label);
        for (k, s) in self.series.iter().enumerate() {
            draw_series(&mut svg, &scale, s, k, WIDTH - right + 14.0);
        }
        svg.push_str("</svg>\n");
        svg
    }
}

/// A tick label without a trailing ".0" or float noise.
pub(crate) fn trim(v: f64) -> String {
    let r = (v * 1e6).round() / 1e6;
    if r.fract() == 0.0 {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round() {
        assert_eq!(tick_step(10.0), 2.0);
        assert_eq!(tick_step(1.0), 0.2);
        assert_eq!(tick_step(37.0), 5.0);
        assert_eq!(tick_step(40.0), 10.0);
        assert_eq!(trim(0.30000000000000004), "0.3");
    }

    #[test]
    fn a_chart_draws_every_series_and_point() {
        let chart = Chart {
            title: "reward <per> trial".into(),
            x_label: "trial".into(),
            y_label: "reward".into(),
            series: vec![
                Series {
                    label: "reward".into(),
                    colour: "#1f77b4",
                    points: vec![(1.0, 0.0), (2.0, 0.0), (3.0, 1.0)],
                },
                Series {
                    label: "units".into(),
                    colour: "#d62728",
                    points: vec![(1.0, 3.0), (3.0, 5.0)],
                },
            ],
        };
        let svg = chart.to_svg();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert_eq!(svg.matches("<circle").count(), 5);
        assert!(svg.contains("reward &lt;per&gt; trial"));
    }
}
