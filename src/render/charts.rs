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

impl Chart {
    /// The chart as a complete SVG document.
    pub fn to_svg(&self) -> String {
        let points = || self.series.iter().flat_map(|s| s.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, 0.0f64, f64::MIN);
        for &(x, y) in points() {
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
        let (xs, ys) = (tick_step(x1 - x0), tick_step(y1 - y0));
        let y1 = (y1 / ys).ceil() * ys;
        let right = legend_room(self.series.iter().map(|s| s.label.as_str()), RIGHT);
        let plot_w = WIDTH - LEFT - right;
        let plot_h = HEIGHT - TOP - BOTTOM;
        let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * plot_w;
        let py = |y: f64| TOP + plot_h - (y - y0) / (y1 - y0) * plot_h;

        let area = Area {
            left: LEFT,
            top: TOP,
            w: plot_w,
            h: plot_h,
        };
        let mut svg = String::new();
        open_svg(&mut svg, WIDTH, HEIGHT, LEFT + plot_w / 2.0, &self.title);
        // Grid and ticks.
        let mut y = (y0 / ys).ceil() * ys;
        while y <= y1 + 1e-9 {
            y_tick(&mut svg, area, py(y), &trim(y));
            y += ys;
        }
        let mut x = (x0 / xs).ceil() * xs;
        while x <= x1 + 1e-9 {
            let _ = writeln!(
                svg,
                r##"<line x1="{0:.1}" y1="{TOP}" x2="{0:.1}" y2="{1:.1}" stroke="#eee"/><text x="{0:.1}" y="{2:.1}" text-anchor="middle">{3}</text>"##,
                px(x),
                TOP + plot_h,
                TOP + plot_h + 16.0,
                trim(x)
            );
            x += xs;
        }
        frame(&mut svg, area, HEIGHT, &self.x_label, &self.y_label);
        // Lines, markers and the legend.
        for (k, s) in self.series.iter().enumerate() {
            let path: Vec<String> = s
                .points
                .iter()
                .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
                .collect();
            let _ = writeln!(
                svg,
                r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
                path.join(" "),
                s.colour
            );
            for &(x, y) in &s.points {
                let _ = writeln!(
                    svg,
                    r#"<circle cx="{:.1}" cy="{:.1}" r="2.5" fill="{}"/>"#,
                    px(x),
                    py(y),
                    s.colour
                );
            }
            let ly = TOP + 14.0 + 20.0 * k as f64;
            let lx = WIDTH - right + 14.0;
            let _ = writeln!(
                svg,
                r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{}" stroke-width="3"/><text x="{}" y="{}">{}</text>"#,
                lx + 20.0,
                s.colour,
                lx + 26.0,
                ly + 4.0,
                escape(&s.label)
            );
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
