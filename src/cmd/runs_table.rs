//! The table of runs the text reports share (`bench-rl`'s learners, `sequences`' models): a
//! title, a header of right-aligned columns, a line per run, each indented by two spaces.

use std::fmt::{Display, Write};

/// Appends to `s` a blank line, `title`, the header (the columns' `names`) and one line per
/// row: its cells right-aligned to their column's width (`widths`), then its note (often
/// empty).
pub fn runs_table(
    s: &mut String,
    title: &str,
    (names, widths): (&[&str], &[usize]),
    rows: impl IntoIterator<Item = (Vec<String>, String)>,
) {
    let line = |s: &mut String, cells: &[&str], note: &str| {
        for (cell, width) in cells.iter().zip(widths) {
            let _ = write!(s, " {cell:>width$}");
        }
        let _ = writeln!(s, "{note}");
    };
    let _ = writeln!(s, "\n{title}");
    s.push(' ');
    line(s, names, "");
    for (cells, note) in rows {
        s.push(' ');
        line(
            s,
            &cells.iter().map(String::as_str).collect::<Vec<_>>(),
            &note,
        );
    }
}

/// A row's cells as text.
pub fn cells(values: &[&dyn Display]) -> Vec<String> {
    values.iter().map(|v| v.to_string()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lines are those the reports wrote with one format string each before they shared
    /// this table (`bench-rl`'s, a failure's note included).
    #[test]
    fn rows_read_as_the_reports_wrote_them() {
        let mut s = String::new();
        let row = cells(&[&7, &"yes", &1234, &56, &3, &2]);
        let names = ["seed", "optimal", "steps", "trials", "units", "height"];
        let rows = [(row, "  failed: diverged".to_string())];
        runs_table(&mut s, "tth", (&names, &[6, 7, 9, 7, 6, 7]), rows);
        let mut old = String::from("\ntth\n");
        old += &format!(
            "  {:>6} {:>7} {:>9} {:>7} {:>6} {:>7}\n",
            "seed", "optimal", "steps", "trials", "units", "height"
        );
        old += &format!(
            "  {:>6} {:>7} {:>9} {:>7} {:>6} {:>7}{}\n",
            7, "yes", 1234, 56, 3, 2, "  failed: diverged"
        );
        assert_eq!(s, old);
        let mut s = String::new();
        let row = cells(&[&format!("{:.1}%", 99.25), &format!("{:.3}", 0.5)]);
        runs_table(
            &mut s,
            "m",
            (&["test", "seconds"], &[9, 9]),
            [(row, String::new())],
        );
        let old = format!(
            "\nm\n  {:>9} {:>9}\n  {:>8.1}% {:>9.3}\n",
            "test", "seconds", 99.25, 0.5
        );
        assert_eq!(s, old);
    }
}
