//! The ranges every count of the settings is checked against, in a leaf so that any part's
//! validation can name them (they are re-exported where they were first, in
//! [`phases`](crate::phases)).

/// The most trials (or decisions, or replay sweeps) any count of the settings may name.
pub const MAX_TRIALS: usize = 10_000_000;

/// The most restarts at a smaller rate any part may take (each halves the rate: 60 halvings
/// take any rate below the smallest step that still changes a weight).
pub const MAX_RESTARTS: usize = 60;
