//! The network as an SVG diagram in the style of the paper's Fig. 2: inputs along the bottom,
//! outputs along the top, each high-level unit drawn beside the connection it modifies with an
//! arrow onto it. Units carry the paper's numbers (inputs 0.., outputs next, then high-level
//! units); connections are labelled with their weights, negative ones dashed. Every label is
//! placed by [`Placer`]: on its own line, off the other labels and nodes, off every crossing of
//! lines and, where there is room, off the other lines; the legend is wrapped to the frame.

use super::labels::{Bounds, Placer, Point, Segment, baseline_for, text_width, wrap};
use std::collections::HashMap;
use std::fmt::Write;
use tth_core::{LinkRecord, NetworkRecord};

/// Weights smaller than this are not drawn (unless a unit sits on them): they do nothing
/// visible and would hide the structure.
const DRAW_THRESHOLD: f64 = 0.05;
const SPACING: f64 = 150.0;
const MARGIN: f64 = 90.0;
const RADIUS: f64 = 20.0;
/// Where along a modified connection (from the input) its unit's arrow lands.
const HOOK: f64 = 0.62;
/// The font sizes of unit names, weights and the legend.
const NAME_SIZE: f64 = 13.0;
const WEIGHT_SIZE: f64 = 11.0;
const LEGEND_SIZE: f64 = 11.0;
/// Where along its connection (from the input) a weight's label may go, in order of preference:
/// near the receiving end, where connections from one input fan apart, then back along it.
const LABEL_AT: [f64; 17] = [
    0.78, 0.72, 0.84, 0.66, 0.9, 0.6, 0.54, 0.48, 0.42, 0.36, 0.3, 0.25, 0.2, 0.15, 0.94, 0.12, 0.5,
];
const LEGEND: &str = "inputs below, outputs above; high-level units (yellow) point at the weight \
                      they modify; negative weights dashed; |w| < 0.05 not drawn";

/// Where every unit sits, and where each high-level unit's arrow lands.
struct Layout {
    width: f64,
    /// The bottom of the drawing proper; the legend goes below it.
    height: f64,
    at: HashMap<usize, Point>,
    /// (where the arrow lands, the unit's number).
    hooks: Vec<(Point, usize)>,
}

/// A connection drawn: its ends and its weight.
struct Link {
    from: Point,
    to: Point,
    weight: f64,
}

/// Draws `net`; `input_names` and `output_names` label the units when given (may be empty).
pub fn network_svg(net: &NetworkRecord, input_names: &[String], output_names: &[String]) -> String {
    let layout = layout(net);
    let links = drawn_links(net, &layout.at);
    let legend = wrap(
        LEGEND,
        ((layout.width - 20.0) / text_width(1, LEGEND_SIZE)) as usize,
    );
    let height = layout.height + 16.0 * legend.len() as f64 + 6.0;
    let mut svg = String::new();
    open(&mut svg, layout.width, height);
    let segments = segments(&links, &layout);
    let frame = Bounds {
        x0: 0.0,
        y0: 0.0,
        x1: layout.width,
        y1: layout.height,
    };
    let mut placer = Placer::new(frame, segments);
    draw_links(&mut svg, &links);
    draw_hooks(&mut svg, &layout);
    draw_nodes(
        &mut svg,
        net,
        &layout,
        input_names,
        output_names,
        &mut placer,
    );
    draw_weights(&mut svg, &links, &mut placer);
    for (k, line) in legend.iter().enumerate() {
        let _ = writeln!(
            svg,
            r##"<text x="10" y="{:.1}" font-size="{LEGEND_SIZE}" fill="#555">{}</text>"##,
            layout.height + 16.0 * (k as f64 + 1.0) - 4.0,
            escape(line)
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// Inputs along the bottom, outputs along the top, high-level units beside their hooks.
fn layout(net: &NetworkRecord) -> Layout {
    let outputs: Vec<_> = net.units.iter().filter(|u| u.output.is_some()).collect();
    let columns = net.inputs.len().max(outputs.len()).max(1) as f64;
    let width = 2.0 * MARGIN + (columns - 1.0) * SPACING;
    let height = 380.0 + 90.0 * net.max_height.saturating_sub(1) as f64;
    let row_x = |i: usize, n: usize| width / 2.0 + (i as f64 - (n as f64 - 1.0) / 2.0) * SPACING;
    let (top, bottom) = (70.0, height - 70.0);
    let mut at: HashMap<usize, Point> = HashMap::new();
    for (j, input) in net.inputs.iter().enumerate() {
        at.insert(input.number, (row_x(j, net.inputs.len()), bottom));
    }
    for (k, unit) in outputs.iter().enumerate() {
        at.insert(unit.number, (row_x(k, outputs.len()), top));
    }
    // High-level units in creation order: the unit whose weight a unit modifies is placed
    // before it.
    let mut hooks = Vec::new();
    let mut placed: Vec<Point> = Vec::new();
    for unit in net.units.iter().filter(|u| u.output.is_none()) {
        let Some(LinkRecord { to, from }) = unit.modifies else {
            continue;
        };
        let (Some(&(x1, y1)), Some(&(x2, y2))) = (at.get(&from), at.get(&to)) else {
            continue;
        };
        let hook = (x1 + HOOK * (x2 - x1), y1 + HOOK * (y2 - y1));
        let spot = unit_spot(net, &at, &placed, hook, width);
        placed.push(spot);
        at.insert(unit.number, spot);
        hooks.push((hook, unit.number));
    }
    Layout {
        width,
        height,
        at,
        hooks,
    }
}

/// The nearest spot beside `hook` (below or above it, right or left) clear of the units placed
/// and of the connections, inside the frame; failing that, the nearest clear of units.
fn unit_spot(
    net: &NetworkRecord,
    at: &HashMap<usize, Point>,
    placed: &[Point],
    hook: Point,
    width: f64,
) -> Point {
    let clear_of_units = |(x, y): Point| {
        (RADIUS + 4.0..=width - RADIUS - 4.0).contains(&x)
            && placed
                .iter()
                .all(|&(px, py)| (px - x).abs() >= 2.0 * RADIUS + 8.0 || (py - y).abs() >= 44.0)
    };
    let clear_of_lines = |p: Point| {
        drawn_links(net, at)
            .iter()
            .all(|l| distance_to_segment(p, l.from, l.to) >= RADIUS + 4.0)
    };
    let spots: Vec<Point> = (0..10)
        .flat_map(|k| {
            let dx = 30.0 + 10.0 * k as f64;
            [48.0, -48.0]
                .into_iter()
                .flat_map(move |dy| [(hook.0 + dx, hook.1 + dy), (hook.0 - dx, hook.1 + dy)])
        })
        .collect();
    spots
        .iter()
        .take(16)
        .copied()
        .find(|&p| clear_of_units(p) && clear_of_lines(p))
        .or_else(|| spots.iter().copied().find(|&p| clear_of_units(p)))
        .unwrap_or((hook.0 + 30.0, hook.1 + 48.0))
}

/// The connections drawn between placed units, in the order they are drawn.
fn drawn_links(net: &NetworkRecord, at: &HashMap<usize, Point>) -> Vec<Link> {
    let carried = |to: usize, from: usize| {
        net.units
            .iter()
            .any(|u| u.modifies == Some(LinkRecord { to, from }))
    };
    let mut links = Vec::new();
    for unit in &net.units {
        let Some(&to) = at.get(&unit.number) else {
            continue;
        };
        for (j, &weight) in unit.weights.iter().enumerate() {
            let Some(&from) = at.get(&net.inputs[j].number) else {
                continue;
            };
            if weight.abs() >= DRAW_THRESHOLD || carried(unit.number, j) {
                links.push(Link { from, to, weight });
            }
        }
    }
    links
}

/// Every line the picture draws, each owned by its connection or its arrow.
fn segments(links: &[Link], layout: &Layout) -> Vec<Segment> {
    let arrows = layout
        .hooks
        .iter()
        .map(|&(hook, number)| (arrow_start(layout, hook, number), hook));
    links
        .iter()
        .map(|l| (l.from, l.to))
        .chain(arrows)
        .enumerate()
        .map(|(owner, (a, b))| Segment { a, b, owner })
        .collect()
}

fn open(svg: &mut String, width: f64, height: f64) {
    let _ = writeln!(
        svg,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="Helvetica, Arial, sans-serif" font-size="13">"##
    );
    svg.push_str(concat!(
        r##"<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">"##,
        r##"<path d="M0,0 L10,5 L0,10 z" fill="#b7791f"/></marker></defs>"##,
        "\n",
        r##"<rect width="100%" height="100%" fill="white"/>"##,
        "\n"
    ));
}

fn colour(weight: f64) -> &'static str {
    if weight < 0.0 { "#c0392b" } else { "#333333" }
}

/// Connections first, so that units and labels sit on top of them.
fn draw_links(svg: &mut String, links: &[Link]) {
    for l in links {
        let ((x1, y1), (x2, y2)) = (l.from, l.to);
        let stroke_width = 1.0 + 1.2 * l.weight.abs().min(2.0);
        let dash = if l.weight < 0.0 {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = writeln!(
            svg,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{}" stroke-width="{stroke_width:.2}"{dash}/>"#,
            colour(l.weight)
        );
    }
}

/// Where a unit's arrow leaves its circle, towards `hook`.
fn arrow_start(layout: &Layout, hook: Point, number: usize) -> Point {
    let (ux, uy) = layout.at[&number];
    let (dx, dy) = (hook.0 - ux, hook.1 - uy);
    let len = (dx * dx + dy * dy).sqrt().max(1.0);
    (ux + dx / len * RADIUS, uy + dy / len * RADIUS)
}

fn draw_hooks(svg: &mut String, layout: &Layout) {
    for &(hook, number) in &layout.hooks {
        let (sx, sy) = arrow_start(layout, hook, number);
        let _ = writeln!(
            svg,
            r##"<line x1="{sx:.1}" y1="{sy:.1}" x2="{:.1}" y2="{:.1}" stroke="#b7791f" stroke-width="2" marker-end="url(#arrow)"/>"##,
            hook.0, hook.1
        );
    }
}

/// Every unit as a numbered circle, inputs and outputs with their names; each taken from the
/// labels' room.
fn draw_nodes(
    svg: &mut String,
    net: &NetworkRecord,
    layout: &Layout,
    input_names: &[String],
    output_names: &[String],
    placer: &mut Placer,
) {
    let mut node = |number: usize, fill: &str, name: Option<&String>, below: bool| {
        let (x, y) = layout.at[&number];
        placer.take(Bounds::centred(
            (x, y),
            2.0 * RADIUS + 2.0,
            2.0 * RADIUS + 2.0,
        ));
        let _ = writeln!(
            svg,
            r##"<circle cx="{x:.1}" cy="{y:.1}" r="{RADIUS}" fill="{fill}" stroke="#222" stroke-width="1.5"/><text x="{x:.1}" y="{:.1}" text-anchor="middle" font-weight="bold">{number}</text>"##,
            y + 4.5
        );
        if let Some(name) = name.filter(|n| !n.is_empty()) {
            let ny = if below {
                y + RADIUS + 17.0
            } else {
                y - RADIUS - 9.0
            };
            placer.take(Bounds::of_text(x, ny, NAME_SIZE, name.chars().count()));
            let _ = writeln!(
                svg,
                r#"<text x="{x:.1}" y="{ny:.1}" text-anchor="middle">{}</text>"#,
                escape(name)
            );
        }
    };
    for (j, input) in net.inputs.iter().enumerate() {
        let bias = input.bias.map(|b| format!("bias {b}"));
        let name = bias.as_ref().or(input_names.get(j));
        node(input.number, "#e3ecfb", name, true);
    }
    for unit in &net.units {
        match unit.output {
            Some(k) => node(unit.number, "#fbe3e3", output_names.get(k), false),
            None => node(unit.number, "#fdf1c7", None, false),
        }
    }
}

/// Each connection's weight on its own line, where [`Placer`] finds room; on a white halo so
/// that the line under it does not cut the digits.
fn draw_weights(svg: &mut String, links: &[Link], placer: &mut Placer) {
    for (owner, l) in links.iter().enumerate() {
        let text = format!("{:.2}", l.weight);
        let (w, h) = (
            text_width(text.chars().count(), WEIGHT_SIZE),
            WEIGHT_SIZE * 0.97,
        );
        let along = |t: f64| {
            (
                l.from.0 + t * (l.to.0 - l.from.0),
                l.from.1 + t * (l.to.1 - l.from.1),
            )
        };
        // On the line first; then beside it, one and two label heights off, either side.
        let (dx, dy) = (l.to.0 - l.from.0, l.to.1 - l.from.1);
        let len = (dx * dx + dy * dy).sqrt().max(1.0);
        let normal = (-dy / len, dx / len);
        let candidates: Vec<Bounds> = [0.0, 1.0, -1.0, 2.0, -2.0]
            .iter()
            .flat_map(|&k| {
                LABEL_AT.iter().map(move |&t| {
                    let (x, y) = along(t);
                    let off = k * (h + 2.0);
                    Bounds::centred((x + off * normal.0, y + off * normal.1), w, h)
                })
            })
            .collect();
        let at = placer.place(&candidates, owner);
        let (cx, cy) = ((at.x0 + at.x1) / 2.0, (at.y0 + at.y1) / 2.0);
        let _ = writeln!(
            svg,
            r#"<text x="{cx:.1}" y="{:.1}" font-size="{WEIGHT_SIZE}" fill="{}" text-anchor="middle" stroke="white" stroke-width="3" paint-order="stroke">{text}</text>"#,
            baseline_for(cy, WEIGHT_SIZE),
            colour(l.weight)
        );
    }
}

fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = (dx * dx + dy * dy).max(1e-9);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0);
    let (cx, cy) = (a.0 + t * dx, a.1 + t * dy);
    ((p.0 - cx).powi(2) + (p.1 - cy).powi(2)).sqrt()
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
