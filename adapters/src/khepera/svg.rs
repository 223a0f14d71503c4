//! Pictures as SVG text: the maze (walls, lamps, start, goal) and robots' trajectories.
//! World y grows northwards; SVG y grows downwards, so y is flipped.

use crate::maze::{Cell, Maze};
use std::fmt::Write;

/// One trajectory to draw.
#[derive(Debug, Clone)]
pub struct Track<'a> {
    pub label: &'a str,
    pub colour: &'a str,
    pub points: &'a [(f64, f64)],
}

/// The maze with `tracks` drawn over it, one pixel a millimetre divided by `scale`.
pub fn maze_svg(maze: &Maze, tracks: &[Track<'_>]) -> String {
    let scale = 0.4;
    let (w, h) = (
        maze.cols as f64 * maze.cell_mm,
        maze.rows as f64 * maze.cell_mm,
    );
    let fy = |y: f64| h - y;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="0 0 {w} {}">"#,
        w * scale,
        (h + 60.0) * scale,
        h + 60.0
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let c = maze.cell_mm;
    for r in 0..maze.rows {
        for col in 0..maze.cols {
            let (x, y) = (col as f64 * c, r as f64 * c);
            match maze.cell((r, col)) {
                Cell::Wall => {
                    let _ = writeln!(
                        s,
                        r##"<rect x="{x}" y="{y}" width="{c}" height="{c}" fill="#555"/>"##
                    );
                }
                Cell::Lamp => {
                    let _ = writeln!(
                        s,
                        r##"<rect x="{x}" y="{y}" width="{c}" height="{c}" fill="#555"/><circle cx="{}" cy="{}" r="{}" fill="#ffd400" stroke="#b38f00"/>"##,
                        x + c / 2.0,
                        y + c / 2.0,
                        c / 4.0
                    );
                }
                Cell::Free => {}
            }
        }
    }
    for &(gr, gc) in &maze.goals {
        let _ = writeln!(
            s,
            r##"<rect x="{}" y="{}" width="{c}" height="{c}" fill="#9be59b"/>"##,
            gc as f64 * c,
            gr as f64 * c
        );
    }
    let (sx, sy) = maze.centre(maze.start);
    let _ = writeln!(
        s,
        r##"<circle cx="{sx:.1}" cy="{:.1}" r="{}" fill="none" stroke="#1f5fbf" stroke-width="6"/>"##,
        fy(sy),
        c / 3.0
    );
    for (k, t) in tracks.iter().enumerate() {
        if t.points.is_empty() {
            continue;
        }
        let mut d = String::new();
        for (i, (x, y)) in t.points.iter().enumerate() {
            let _ = write!(d, "{}{x:.1},{:.1} ", if i == 0 { "M" } else { "L" }, fy(*y));
        }
        let _ = writeln!(
            s,
            r#"<path d="{d}" fill="none" stroke="{}" stroke-width="5" stroke-opacity="0.8"/>"#,
            t.colour
        );
        if let Some((x, y)) = t.points.last() {
            let _ = writeln!(
                s,
                r#"<circle cx="{x:.1}" cy="{:.1}" r="27.5" fill="{}" fill-opacity="0.5"/>"#,
                fy(*y),
                t.colour
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" font-size="40" fill="{}">{}</text>"#,
            20.0 + k as f64 * 400.0,
            h + 45.0,
            t.colour,
            escape(t.label)
        );
    }
    s.push_str("</svg>\n");
    s
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
