//! Whether a sketch is a sound maze, and its optimal path if so: the planner itself is the
//! judge of every layout the generator draws.

use super::sketch::{At, Frame, Sketch};
use crate::facts::ambiguous_cells;
use crate::plan::plan;
use crate::vocab::{Action, Sensation};

/// The sensations and actions of the optimal path of a sound sketch (every cell beside at
/// most one lamp, the start facing an open way); `None` if unsound or unsolvable.
pub(super) fn judge(sketch: &Sketch) -> Option<Vec<(Sensation, Action)>> {
    Some(
        judge_at(sketch)?
            .into_iter()
            .map(|(_, s, a)| (s, a))
            .collect(),
    )
}

/// [`judge`] with the cell of the sketch where each event happens.
pub(super) fn judge_at(sketch: &Sketch) -> Option<Vec<(At, Sensation, Action)>> {
    let frame = Frame::around([sketch]);
    let maze = sketch.render("", frame);
    if !maze.open(maze.start, maze.heading) || !ambiguous_cells(&maze).is_empty() {
        return None;
    }
    let back = |(r, c): (usize, usize)| (r as i32 + frame.top, c as i32 + frame.left);
    Some(
        plan(&maze)?
            .iter()
            .map(|e| (back(e.pos), e.sensation, e.action))
            .collect(),
    )
}
