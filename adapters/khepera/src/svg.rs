//! Pictures as SVG text: the maze (walls, lamps, start, goal) and robots' trajectories.
//! World y grows northwards; SVG y grows downwards, so y is flipped.

use std::fmt::Write;
use tth_maze::{Cell, Maze};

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
    // As wide as the maze, or as its longest label where that is wider.
    let longest = tracks
        .iter()
        .map(|t| legend_width(t.label))
        .fold(0.0, f64::max);
    let view_w = w.max(longest + 40.0);
    let legend = legend_places(tracks, view_w);
    let rows = legend.iter().map(|&(_, row)| row + 1).max().unwrap_or(1);
    let full = h + LEGEND_ROW * rows as f64 + 15.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="0 0 {view_w} {full}">"#,
        view_w * scale,
        full * scale,
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    draw_cells(&mut s, maze);
    draw_goals_and_start(&mut s, maze, h);
    for (k, t) in tracks.iter().enumerate() {
        if !t.points.is_empty() {
            draw_track(&mut s, t, legend[k], h);
        }
    }
    s.push_str("</svg>\n");
    s
}

/// The walls and the lamps, cell by cell.
fn draw_cells(s: &mut String, maze: &Maze) {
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
}

/// The goal cells, and a ring at the start (`h` the maze's height, for the flip of y).
fn draw_goals_and_start(s: &mut String, maze: &Maze, h: f64) {
    let c = maze.cell_mm;
    let fy = |y: f64| h - y;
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
}

/// One trajectory (not empty), its end marked, its label at `place` (x, legend row).
fn draw_track(s: &mut String, t: &Track<'_>, place: (f64, usize), h: f64) {
    let fy = |y: f64| h - y;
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
    let (x, row) = place;
    let _ = writeln!(
        s,
        r#"<text x="{x}" y="{}" font-size="{LEGEND_SIZE}" fill="{}">{}</text>"#,
        h + 45.0 + LEGEND_ROW * row as f64,
        t.colour,
        escape(t.label)
    );
}

/// The legend's font size and the height of one of its rows, in millimetres of the maze.
const LEGEND_SIZE: f64 = 40.0;
const LEGEND_ROW: f64 = 50.0;

/// Where each track's label goes below a picture `w` wide: `(x, row)`, side by side while
/// they fit (a character taken as 0.6 of the font size, the widest common glyphs), else on the
/// next row, so that no label runs past the picture's edge or onto another.
fn legend_places(tracks: &[Track<'_>], w: f64) -> Vec<(f64, usize)> {
    let mut places = Vec::new();
    let (mut x, mut row) = (20.0, 0);
    for t in tracks {
        let width = legend_width(t.label);
        if x > 20.0 && x + width > w - 20.0 {
            (x, row) = (20.0, row + 1);
        }
        places.push((x, row));
        x += width + 60.0;
    }
    places
}

/// A label's width in the legend.
fn legend_width(label: &str) -> f64 {
    label.chars().count() as f64 * 0.6 * LEGEND_SIZE
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
