//! The maze file format of docs/reference/formats.md, with errors that name the line and column.

use super::grid::{Cell, Heading, Maze, Pos};

/// What is wrong with a maze file, and where (1-based line and column).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{line}:{col}: {message}")]
pub struct MazeError {
    pub line: usize,
    pub col: usize,
    pub message: String,
}

fn err(line: usize, col: usize, message: impl Into<String>) -> MazeError {
    MazeError {
        line,
        col,
        message: message.into(),
    }
}

/// Parses a maze file's text.
pub fn parse_maze(text: &str) -> Result<Maze, MazeError> {
    let lines: Vec<&str> = text.lines().collect();
    let (header, first) = parse_header(&lines)?;
    let rows = grid_rows(&lines, first)?;
    let grid = parse_cells(&rows, first)?;
    check_closed(&rows, &grid, first)?;
    let Some(start) = grid.start else {
        return Err(err(first + 1, 1, "no start `S` in the grid"));
    };
    if grid.goals.is_empty() {
        return Err(err(first + 1, 1, "no goal `G` in the grid"));
    }
    let maze = Maze {
        name: header.name,
        cell_mm: header.cell_mm,
        heading: header.heading,
        rows: rows.len(),
        cols: grid.cols,
        cells: grid.cells,
        start,
        goals: grid.goals,
    };
    check_start_open(&maze, header.heading_at, first)?;
    Ok(maze)
}

/// The header's settings, each at its default unless a line gave it.
struct Header {
    name: String,
    cell_mm: f64,
    heading: Heading,
    /// Where `heading` was given, to point at it if the start faces a wall.
    heading_at: Option<(usize, usize)>,
}

/// The header (`key = value` lines, blank lines and `;` comments) up to `---`, and the index
/// of the grid's first line.
fn parse_header(lines: &[&str]) -> Result<(Header, usize), MazeError> {
    let mut header = Header {
        name: String::from("maze"),
        cell_mm: 150.0,
        heading: Heading::North,
        heading_at: None,
    };
    for (i, raw) in lines.iter().enumerate() {
        let line = raw.trim_end_matches('\r');
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with(';') {
            continue;
        }
        if trimmed == "---" {
            return Ok((header, i + 1));
        }
        parse_setting(&mut header, line, i + 1)?;
    }
    Err(err(lines.len().max(1), 1, "no `---` line before the grid"))
}

/// One `key = value` line of the header (line `line_no`).
fn parse_setting(header: &mut Header, line: &str, line_no: usize) -> Result<(), MazeError> {
    // Columns count characters, as an editor shows them.
    let indent = |s: &str| s.chars().count() - s.trim_start().chars().count();
    let key_col = indent(line) + 1;
    let Some(eq) = line.find('=') else {
        return Err(err(line_no, key_col, "expected `key = value` or `---`"));
    };
    let key = line[..eq].trim();
    let value_raw = &line[eq + 1..];
    let value = value_raw.trim();
    let value_col = line[..eq].chars().count() + 2 + indent(value_raw);
    match key {
        "name" => header.name = value.to_string(),
        "cell_mm" => {
            header.cell_mm = value
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && (100.0..=1000.0).contains(v))
                .ok_or_else(|| {
                    err(
                        line_no,
                        value_col,
                        format!("cell_mm must be a number from 100 to 1000, not `{value}`"),
                    )
                })?
        }
        "heading" => {
            header.heading_at = Some((line_no, value_col));
            header.heading = Heading::from_name(value).ok_or_else(|| {
                err(
                    line_no,
                    value_col,
                    format!("heading must be north, east, south or west, not `{value}`"),
                )
            })?
        }
        _ => {
            return Err(err(
                line_no,
                key_col,
                format!("unknown header key `{key}` (expected name, cell_mm or heading)"),
            ));
        }
    }
    Ok(())
}

/// The grid: every line after `---` up to trailing blank lines, not empty and not over a
/// million cells.
fn grid_rows<'a>(lines: &[&'a str], first: usize) -> Result<Vec<&'a str>, MazeError> {
    let mut rows: Vec<&str> = lines[first..]
        .iter()
        .map(|l| l.trim_end_matches('\r'))
        .collect();
    while rows.last().is_some_and(|l| l.trim().is_empty()) {
        rows.pop();
    }
    if rows.is_empty() {
        return Err(err(first + 1, 1, "the grid is empty"));
    }
    let n_cols = rows.iter().map(|r| r.chars().count()).max().unwrap_or(0);
    if rows.len() * n_cols > 1_000_000 {
        return Err(err(
            first + 1,
            1,
            "the grid is too large (over a million cells)",
        ));
    }
    Ok(rows)
}

/// The grid's cells (walls where a short line has none), its start and its goals.
struct Grid {
    cols: usize,
    cells: Vec<Cell>,
    start: Option<Pos>,
    goals: Vec<Pos>,
}

/// Reads the grid's symbols (the grid starting at line index `first`).
fn parse_cells(rows: &[&str], first: usize) -> Result<Grid, MazeError> {
    let n_cols = rows.iter().map(|r| r.chars().count()).max().unwrap_or(0);
    let mut cells = vec![Cell::Wall; rows.len() * n_cols];
    let mut start: Option<Pos> = None;
    let mut goals = Vec::new();
    for (r, row) in rows.iter().enumerate() {
        for (c, ch) in row.chars().enumerate() {
            let (line_no, col) = (first + r + 1, c + 1);
            let cell = match ch {
                '#' => Cell::Wall,
                'L' => Cell::Lamp,
                '.' => Cell::Free,
                'S' => {
                    if start.is_some() {
                        return Err(err(line_no, col, "more than one start `S`"));
                    }
                    start = Some((r, c));
                    Cell::Free
                }
                'G' => {
                    goals.push((r, c));
                    Cell::Free
                }
                other => {
                    return Err(err(
                        line_no,
                        col,
                        format!("unknown symbol `{other}` (expected # . S G L)"),
                    ));
                }
            };
            cells[r * n_cols + c] = cell;
        }
    }
    Ok(Grid {
        cols: n_cols,
        cells,
        start,
        goals,
    })
}

/// Closed: no free cell on the grid's edge or beside a cell missing from a short line.
fn check_closed(rows: &[&str], grid: &Grid, first: usize) -> Result<(), MazeError> {
    let (n_rows, n_cols) = (rows.len(), grid.cols);
    for (r, row) in rows.iter().enumerate() {
        let len = row.chars().count();
        for c in 0..len {
            if !grid.cells[r * n_cols + c].is_free() {
                continue;
            }
            let above = r > 0 && c < rows[r - 1].chars().count();
            let below = r + 1 < n_rows && c < rows[r + 1].chars().count();
            if !above || !below || c == 0 || c + 1 >= len {
                return Err(err(
                    first + r + 1,
                    c + 1,
                    "open border: a free cell must be enclosed by walls",
                ));
            }
        }
    }
    Ok(())
}

/// The robot starts facing `heading`, and the start is its first event: facing a wall it
/// could neither move nor perceive a first decision, so such a maze is refused here.
fn check_start_open(
    maze: &Maze,
    heading_at: Option<(usize, usize)>,
    first: usize,
) -> Result<(), MazeError> {
    let (start, heading) = (maze.start, maze.heading);
    if maze.open(start, heading) {
        return Ok(());
    }
    let s_at = (first + start.0 + 1, start.1 + 1);
    let (line, col) = heading_at.unwrap_or(s_at);
    let given = if heading_at.is_some() {
        ""
    } else {
        " (the default)"
    };
    Err(err(
        line,
        col,
        format!(
            "the start `S` (line {}, column {}) faces a wall to the {}{given}: set `heading` \
             to a side that is open",
            s_at.0,
            s_at.1,
            heading.name()
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(text: &str) -> (usize, usize, String) {
        let e = parse_maze(text).unwrap_err();
        (e.line, e.col, e.message)
    }

    #[test]
    fn parses_a_small_maze() {
        let m = parse_maze("name = t\nheading = east\n---\n#####\n#S.G#\n#####\n").unwrap();
        assert_eq!(
            (m.rows, m.cols, m.start, m.heading),
            (3, 5, (1, 1), Heading::East)
        );
        assert_eq!(m.goals, vec![(1, 3)]);
        assert_eq!(parse_maze(&m.to_text()).unwrap(), m);
    }

    #[test]
    fn errors_name_line_and_column() {
        assert_eq!(at("---\n#####\n#..G#\n#####\n").0, 2);
        assert!(at("---\n#####\n#..G#\n#####\n").2.contains("no start"));
        let (l, c, m) = at("---\n#####\n#S.G.\n#####\n");
        assert_eq!((l, c), (3, 5));
        assert!(m.contains("open border"));
        let (l, c, m) = at("---\n#####\n#SxG#\n#####\n");
        assert_eq!((l, c), (3, 3));
        assert!(m.contains("unknown symbol"));
        let (l, c, m) = at("name = a\n  colour = red\n---\n#####\n#S.G#\n#####\n");
        assert_eq!((l, c), (2, 3));
        assert!(m.contains("unknown header key"));
        let (l, c, m) = at("---\n#####\n#SSG#\n#####\n");
        assert_eq!((l, c), (3, 3));
        assert!(m.contains("more than one"));
        assert!(at("---\n#####\n#S..#\n#####\n").2.contains("no goal"));
        let (l, c, _) = at("heading = up\n---\n#####\n#S.G#\n#####\n");
        assert_eq!((l, c), (1, 11));
        // Columns count characters, not bytes.
        let (l, c, _) = at("name = é\nheading = ïp\n---\n#####\n#S.G#\n#####\n");
        assert_eq!((l, c), (2, 11));
        // A start facing a wall: at the heading line, or at the `S` for the default.
        let (l, c, m) = at("heading = east\n---\n#####\n#G.S#\n#####\n");
        assert_eq!((l, c), (1, 11));
        assert!(m.contains("faces a wall to the east"), "{m}");
        let (l, c, m) = at("---\n#####\n#G.S#\n#####\n");
        assert_eq!((l, c), (3, 4));
        assert!(m.contains("(the default)"), "{m}");
        // A free cell under a short line is open.
        let (l, c, _) = at("---\n###\n#S.G#\n#####\n");
        assert_eq!((l, c), (3, 4));
    }
}
