//! The pictures of a sweep's report: success against the number of events (with Wilson
//! intervals), the distribution of trials per learner (box plots on a log scale), and each
//! accuracy matrix as a heat map.

use super::charts::{Area, escape, frame, legend_room, open_svg, tick_step, trim, y_tick};
use super::labels::text_width;
use std::fmt::Write;
use tth_sweep::report::{Lifelong, Report};
use tth_sweep::stats::Quartiles;

const COLOURS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];
const WIDTH: f64 = 720.0;
const HEIGHT: f64 = 380.0;
const LEFT: f64 = 64.0;
const RIGHT: f64 = 170.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 56.0;

/// Every picture of `report`: file name and SVG text.
pub fn pictures(report: &Report) -> Vec<(String, String)> {
    let mut out = Vec::new();
    // Solvable and aliased sequences apart, as in every table of the report.
    let lengths: std::collections::BTreeSet<(usize, &str)> = report
        .by_events
        .iter()
        .map(|b| (b.tasks, b.solvable.as_str()))
        .collect();
    for (tasks, class) in lengths {
        let name = format!("success-by-events-{tasks}-tasks-{class}.svg");
        out.push((name, success_by_events(report, tasks, class)));
    }
    if !report.later_trials.is_empty() {
        out.push(("trials-by-learner.svg".into(), trials_by_learner(report)));
    }
    for l in &report.lifelong {
        let name = format!(
            "transfer-{}-{}-tasks-{}.svg",
            file_safe(&l.learner),
            l.tasks,
            l.solvable
        );
        out.push((name, heat_map(l)));
    }
    out
}

fn file_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The plot area of a chart of `height` with `right` units of room on its right.
fn area(right: f64, height: f64) -> Area {
    Area {
        left: LEFT,
        top: TOP,
        w: WIDTH - LEFT - right,
        h: height - TOP - BOTTOM,
    }
}

/// The `k`-th entry of the legend right of the plot, `right` units wide.
fn legend(svg: &mut String, right: f64, k: usize, colour: &str, label: &str) {
    let (lx, ly) = (WIDTH - right + 14.0, TOP + 14.0 + 20.0 * k as f64);
    let _ = writeln!(
        svg,
        r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{colour}" stroke-width="3"/><text x="{}" y="{}">{}</text>"#,
        lx + 20.0,
        lx + 26.0,
        ly + 4.0,
        escape(label)
    );
}

/// Success share against events on sequences of `tasks` tasks of one class (`solvable`,
/// `aliased`, `unknown`), one line per learner, Wilson intervals as bars.
fn success_by_events(report: &Report, tasks: usize, class: &str) -> String {
    let by_events: Vec<&tth_sweep::report::ByEvents> = report
        .by_events
        .iter()
        .filter(|b| b.tasks == tasks && b.solvable == class)
        .collect();
    let mut learners: Vec<&str> = Vec::new();
    for b in &by_events {
        if !learners.contains(&b.learner.as_str()) {
            learners.push(&b.learner);
        }
    }
    let (x0, x1) = by_events.iter().fold((f64::MAX, f64::MIN), |(a, b), e| {
        (a.min(e.events as f64), b.max(e.events as f64))
    });
    let (x0, x1) = if x1 > x0 {
        (x0 - 0.5, x1 + 0.5)
    } else {
        (x0 - 1.0, x0 + 1.0)
    };
    let right = legend_room(learners.iter().copied(), RIGHT);
    let plot = area(right, HEIGHT);
    let (w, h) = (plot.w, plot.h);
    let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * w;
    let py = |y: f64| TOP + h - y * h;
    let mut svg = String::new();
    let title = format!(
        "Success against the number of events, {tasks} tasks, {class} sequences (95 % Wilson \
         intervals)"
    );
    open_svg(&mut svg, WIDTH, HEIGHT, LEFT + w / 2.0, &title);
    for k in 0..=5 {
        let y = k as f64 / 5.0;
        y_tick(&mut svg, plot, py(y), &trim(y));
    }
    event_ticks(&mut svg, (x0, x1), &px, TOP + h + 16.0);
    frame(
        &mut svg,
        plot,
        HEIGHT,
        "significant events on the first task's optimal path",
        "share of runs that succeeded",
    );
    for (k, learner) in learners.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        // Spread the learners a little so that their bars do not overlap.
        let dx = (k as f64 - (learners.len() as f64 - 1.0) / 2.0) * 0.08;
        let points: Vec<(f64, &tth_sweep::report::Rate)> = by_events
            .iter()
            .filter(|b| b.learner == *learner)
            .map(|b| (b.events as f64 + dx, &b.success))
            .collect();
        let at = |x: f64, y: f64| (px(x), py(y));
        rates_line(&mut svg, &points, colour, &at);
        legend(&mut svg, right, k, colour, learner);
    }
    svg.push_str("</svg>\n");
    svg
}

/// The x axis' labels of event counts from `x0` to `x1`, at the height `y`.
fn event_ticks(svg: &mut String, (x0, x1): (f64, f64), px: &dyn Fn(f64) -> f64, y: f64) {
    let step = tick_step(x1 - x0).max(1.0);
    let mut x = (x0 / step).ceil() * step;
    while x <= x1 {
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="{y:.1}" text-anchor="middle">{}</text>"#,
            px(x),
            trim(x)
        );
        x += step;
    }
}

/// One learner's success shares as a line, each with its interval as a bar; `at` places a
/// point (events, share) in the document.
fn rates_line(
    svg: &mut String,
    points: &[(f64, &tth_sweep::report::Rate)],
    colour: &str,
    at: &dyn Fn(f64, f64) -> (f64, f64),
) {
    let line: Vec<String> = points
        .iter()
        .map(|(x, r)| {
            let (px, py) = at(*x, r.share());
            format!("{px:.1},{py:.1}")
        })
        .collect();
    let _ = writeln!(
        svg,
        r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"/>"#,
        line.join(" ")
    );
    for (x, r) in points {
        let (px, share) = at(*x, r.share());
        let (low, high) = (at(*x, r.low).1, at(*x, r.high).1);
        let _ = writeln!(
            svg,
            r#"<line x1="{px:.1}" y1="{low:.1}" x2="{px:.1}" y2="{high:.1}" stroke="{colour}"/><circle cx="{px:.1}" cy="{share:.1}" r="3" fill="{colour}"/>"#,
        );
    }
}

/// Box plots of trials to learn each later task, log scale; runs that never got there are
/// counted under each box.
fn trials_by_learner(report: &Report) -> String {
    let n = report.later_trials.len();
    let finite: Vec<f64> = report
        .later_trials
        .iter()
        .flat_map(|(_, v)| v.iter().copied().filter(|x| x.is_finite()))
        .collect();
    let top = finite.iter().copied().fold(1.0f64, f64::max);
    let decades = (top + 1.0).log10().ceil().max(1.0);
    let slot = (WIDTH - LEFT - RIGHT) / n as f64;
    let rows = label_rows(report, slot);
    // Each row of learners' labels below the plot takes two lines.
    let height = HEIGHT + 30.0 * (rows - 1) as f64;
    let plot = area(RIGHT, HEIGHT);
    let h = plot.h;
    let py = |t: f64| TOP + h - (t + 1.0).log10() / decades * h;
    let mut svg = String::new();
    open_svg(
        &mut svg,
        WIDTH,
        height,
        LEFT + plot.w / 2.0,
        "Trials to learn each task after the first",
    );
    let ticks = std::iter::once(0.0).chain((0..decades as i32).map(|d| 10f64.powi(d)));
    for t in ticks {
        y_tick(&mut svg, plot, py(t), &trim(t));
    }
    frame(
        &mut svg,
        plot,
        height,
        "learner (under each: runs that never learned the task)",
        "trials (log scale of trials + 1)",
    );
    for (k, (learner, values)) in report.later_trials.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let cx = LEFT + slot * (k as f64 + 0.5);
        let done: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        let never = values.len() - done.len();
        if let Some(q) = Quartiles::of(&done) {
            let (lo, hi) = done
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
            let bw = (slot * 0.4).min(50.0);
            let _ = writeln!(
                svg,
                r#"<line x1="{cx:.1}" y1="{:.1}" x2="{cx:.1}" y2="{:.1}" stroke="{colour}"/><rect x="{:.1}" y="{:.1}" width="{bw:.1}" height="{:.1}" fill="{colour}" fill-opacity="0.25" stroke="{colour}"/><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{colour}" stroke-width="3"/>"#,
                py(lo),
                py(hi),
                cx - bw / 2.0,
                py(q.q3),
                (py(q.q1) - py(q.q3)).max(1.0),
                cx - bw / 2.0,
                py(q.median),
                cx + bw / 2.0,
                py(q.median)
            );
        }
        let below = TOP + h + 30.0 * (k % rows) as f64;
        // A label longer than its slot, at either end, is moved in to stay on the picture.
        let half = text_width(learner.chars().count(), 12.0) / 2.0 + 2.0;
        let lx = cx.clamp(half, (WIDTH - half).max(half));
        let _ = writeln!(
            svg,
            r##"<text x="{lx:.1}" y="{:.1}" text-anchor="middle" fill="{colour}">{}</text><text x="{cx:.1}" y="{:.1}" text-anchor="middle" fill="#555">{never} never</text>"##,
            below + 16.0,
            escape(learner),
            below + 30.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// How many rows the learners' labels under the box plots need so that neighbours in a row,
/// `rows` slots apart, do not touch: one while every label fits its slot.
fn label_rows(report: &Report, slot: f64) -> usize {
    let widest = report
        .later_trials
        .iter()
        .map(|(learner, values)| {
            let never = format!("{} never", values.len());
            learner.chars().count().max(never.chars().count())
        })
        .max()
        .unwrap_or(0);
    let need = text_width(widest, 12.0) + 6.0;
    ((need / slot).ceil() as usize).max(1)
}

/// The accuracy matrix as a heat map: white 0, dark blue 1, the share written in each cell.
fn heat_map(l: &Lifelong) -> String {
    let cell = 44.0;
    let (left, top) = (96.0, 64.0);
    let width = (left + cell * l.tasks as f64 + 40.0).max(560.0);
    let height = top + cell * (l.tasks + 1) as f64 + 24.0;
    let mut svg = String::new();
    let title = format!(
        "{}: task solved after learning each task ({} {} runs)",
        l.learner, l.runs, l.solvable
    );
    open_svg(&mut svg, width, height, width / 2.0, &title);
    let rows = std::iter::once(("nothing".to_string(), &l.baseline)).chain(
        l.accuracy
            .iter()
            .enumerate()
            .map(|(i, r)| (format!("after {}", i + 1), r)),
    );
    for (i, (label, row)) in rows.enumerate() {
        let y = top + cell * i as f64;
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            left - 6.0,
            y + cell / 2.0 + 4.0,
            escape(&label)
        );
        for (j, v) in row.iter().enumerate() {
            let x = left + cell * j as f64;
            let shade = (255.0 * (1.0 - 0.8 * v.clamp(0.0, 1.0))) as u8;
            let ink = if *v > 0.6 { "white" } else { "black" };
            let _ = writeln!(
                svg,
                r##"<rect x="{x:.1}" y="{y:.1}" width="{cell}" height="{cell}" fill="rgb({shade},{shade},255)" stroke="#fff"/><text x="{:.1}" y="{:.1}" text-anchor="middle" fill="{ink}">{v:.2}</text>"##,
                x + cell / 2.0,
                y + cell / 2.0 + 4.0
            );
        }
    }
    for j in 0..l.tasks {
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">task {}</text>"#,
            left + cell * (j as f64 + 0.5),
            top - 8.0,
            j + 1
        );
    }
    svg.push_str("</svg>\n");
    svg
}
