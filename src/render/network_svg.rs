//! The network as an SVG diagram in the style of the paper's Fig. 2: inputs along the bottom,
//! outputs along the top, each high-level unit drawn beside the connection it modifies with an
//! arrow onto it. Units carry the paper's numbers (inputs 0.., outputs next, then high-level
//! units); connections are labelled with their weights, negative ones dashed.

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

/// Draws `net`; `input_names` and `output_names` label the units when given (may be empty).
pub fn network_svg(net: &NetworkRecord, input_names: &[String], output_names: &[String]) -> String {
    let outputs: Vec<_> = net.units.iter().filter(|u| u.output.is_some()).collect();
    let columns = net.inputs.len().max(outputs.len()).max(1) as f64;
    let width = 2.0 * MARGIN + (columns - 1.0) * SPACING;
    let height = 380.0 + 90.0 * net.max_height.saturating_sub(1) as f64;
    let row_x = |i: usize, n: usize| width / 2.0 + (i as f64 - (n as f64 - 1.0) / 2.0) * SPACING;
    let (top, bottom) = (70.0, height - 70.0);
    let mut at: HashMap<usize, (f64, f64)> = HashMap::new();
    for (j, input) in net.inputs.iter().enumerate() {
        at.insert(input.number, (row_x(j, net.inputs.len()), bottom));
    }
    for (k, unit) in outputs.iter().enumerate() {
        at.insert(unit.number, (row_x(k, outputs.len()), top));
    }
    // High-level units in creation order: the unit whose weight a unit modifies is placed
    // before it.
    let mut hooks: Vec<((f64, f64), usize)> = Vec::new();
    let mut placed: Vec<(f64, f64)> = Vec::new();
    for unit in net.units.iter().filter(|u| u.output.is_none()) {
        let Some(LinkRecord { to, from }) = unit.modifies else {
            continue;
        };
        let (Some(&(x1, y1)), Some(&(x2, y2))) = (at.get(&from), at.get(&to)) else {
            continue;
        };
        // The hook sits on the connection nearer its receiving end, where connections from
        // one input fan apart; the unit hangs below it, to the right, clear of earlier units
        // at about the same height.
        let hook = (x1 + HOOK * (x2 - x1), y1 + HOOK * (y2 - y1));
        let clear_of_units = |(x, y): (f64, f64), placed: &[(f64, f64)]| {
            placed
                .iter()
                .all(|&(px, py)| (px - x).abs() >= 2.0 * RADIUS + 8.0 || (py - y).abs() >= 44.0)
        };
        let clear_of_lines = |p: (f64, f64), at: &HashMap<usize, (f64, f64)>| {
            drawn_links(net, at).all(|(a, b)| distance_to_segment(p, a, b) >= RADIUS + 4.0)
        };
        // The nearest spot beside the hook (below or above it, right or left) clear of units
        // and of connections; failing that, the nearest clear of units.
        let spots: Vec<(f64, f64)> = (0..10)
            .flat_map(|k| {
                let dx = 30.0 + 10.0 * k as f64;
                [48.0, -48.0]
                    .into_iter()
                    .flat_map(move |dy| [(hook.0 + dx, hook.1 + dy), (hook.0 - dx, hook.1 + dy)])
            })
            .collect();
        let (x, y) = spots
            .iter()
            .take(16)
            .copied()
            .find(|&p| clear_of_units(p, &placed) && clear_of_lines(p, &at))
            .or_else(|| spots.iter().copied().find(|&p| clear_of_units(p, &placed)))
            .unwrap_or((hook.0 + 30.0, hook.1 + 48.0));
        placed.push((x, y));
        at.insert(unit.number, (x, y));
        let mid = hook;
        hooks.push((mid, unit.number));
    }
    let mut svg = String::new();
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
    // Connections: input -> unit, drawn first so that units sit on top of them.
    let modified: Vec<(usize, usize)> = net
        .units
        .iter()
        .filter_map(|u| u.modifies.map(|l| (l.to, l.from)))
        .collect();
    for unit in &net.units {
        let Some(&(x2, y2)) = at.get(&unit.number) else {
            continue;
        };
        for (j, &w) in unit.weights.iter().enumerate() {
            let carries_unit = modified.contains(&(unit.number, j));
            if w.abs() < DRAW_THRESHOLD && !carries_unit {
                continue;
            }
            let (x1, y1) = at[&net.inputs[j].number];
            let stroke_width = 1.0 + 1.2 * w.abs().min(2.0);
            let (colour, dash) = if w < 0.0 {
                ("#c0392b", r#" stroke-dasharray="6 4""#)
            } else {
                ("#333333", "")
            };
            let _ = writeln!(
                svg,
                r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="{stroke_width:.2}"{dash}/>"#
            );
            // The weight's label sits near the receiving end, where lines fan apart.
            let (lx, ly) = (x1 + 0.78 * (x2 - x1), y1 + 0.78 * (y2 - y1));
            let _ = writeln!(
                svg,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" fill="{colour}" text-anchor="middle">{w:.2}</text>"#,
                lx + 4.0,
                ly - 4.0
            );
        }
    }
    for &((mx, my), number) in &hooks {
        let (ux, uy) = at[&number];
        let (dx, dy) = (mx - ux, my - uy);
        let len = (dx * dx + dy * dy).sqrt().max(1.0);
        let (sx, sy) = (ux + dx / len * RADIUS, uy + dy / len * RADIUS);
        let _ = writeln!(
            svg,
            r##"<line x1="{sx:.1}" y1="{sy:.1}" x2="{mx:.1}" y2="{my:.1}" stroke="#b7791f" stroke-width="2" marker-end="url(#arrow)"/>"##
        );
    }
    let mut node = |number: usize, fill: &str, name: Option<&String>, below: bool| {
        let (x, y) = at[&number];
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
            let _ = writeln!(
                svg,
                r#"<text x="{x:.1}" y="{ny:.1}" text-anchor="middle">{}</text>"#,
                escape(name)
            );
        }
    };
    for (j, input) in net.inputs.iter().enumerate() {
        let bias = input.bias.map(|b| format!("bias {b}"));
        node(
            input.number,
            "#e3ecfb",
            bias.as_ref().or(input_names.get(j)),
            true,
        );
    }
    for unit in &net.units {
        match unit.output {
            Some(k) => node(unit.number, "#fbe3e3", output_names.get(k), false),
            None => node(unit.number, "#fdf1c7", None, false),
        }
    }
    let _ = writeln!(
        svg,
        r##"<text x="10" y="{:.1}" font-size="11" fill="#555">inputs below, outputs above; high-level units (yellow) point at the weight they modify; negative weights dashed; |w| &lt; {DRAW_THRESHOLD} not drawn</text>"##,
        height - 10.0
    );
    svg.push_str("</svg>\n");
    svg
}

/// The connections drawn between already placed units: `(from, to)` positions.
fn drawn_links<'a>(
    net: &'a NetworkRecord,
    at: &'a HashMap<usize, (f64, f64)>,
) -> impl Iterator<Item = ((f64, f64), (f64, f64))> + 'a {
    net.units.iter().flat_map(move |unit| {
        let to = at.get(&unit.number).copied();
        unit.weights.iter().enumerate().filter_map(move |(j, &w)| {
            let carried = net.units.iter().any(|u| {
                u.modifies
                    .is_some_and(|l| l.to == unit.number && l.from == j)
            });
            let from = at.get(&net.inputs[j].number).copied();
            match (from, to) {
                (Some(a), Some(b)) if w.abs() >= DRAW_THRESHOLD || carried => Some((a, b)),
                _ => None,
            }
        })
    })
}

fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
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
