//! The plan's own limits, beyond the input limits every loader keeps: they keep a typo from
//! asking for billions of runs or mazes, and are checked before anything is generated.

/// The most tasks of a lifelong sequence.
pub const MAX_LIFELONG: usize = 64;
/// The most runs a plan may expand to.
pub const MAX_RUNS: usize = 1_000_000;
/// The most tasks (mazes) a plan's sequences may hold together, counted before any is read
/// or generated: each is kept in memory as text (a few kilobytes) for the whole sweep, and
/// generating one takes milliseconds.
pub const MAX_TASKS: usize = 200_000;
