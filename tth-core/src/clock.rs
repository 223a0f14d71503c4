//! What one step of the hierarchy's memory is. Ring's units look back one step each: a unit
//! of height `tau` carries what the network saw `tau` steps ago, so a cue that must cross a
//! stretch of `N` identical observations (the T-maze's corridor) needs a chain of about `N`
//! units, each grown only after it has seen the conflict on many trials.
//!
//! [`Clock::InputChanges`] (opt-in) counts time in changes of the input instead: while the
//! input vector repeats exactly, the high-level units' previous activations and the input
//! history stay where they were when the repetition began, so a repeated observation is one
//! step of the hierarchy however long it lasts. Outputs are still computed, and learned, at
//! every step; Ring's rule is unchanged on the compressed time line (it is the exact gradient
//! of the network that sees each run of identical inputs as one step). What it cannot do is
//! count: every step of a run sees the same context.

use serde::{Deserialize, Serialize};

/// When the hierarchy's memory moves one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Clock {
    /// At every step (Ring's rule as published).
    #[default]
    EveryStep,
    /// Only at steps whose input differs from the previous step's (and at the first step after
    /// a reset); a repeated input holds the previous activations and the input history.
    InputChanges,
}

impl Clock {
    /// The largest delayed learn [`Clock::InputChanges`] allows: which of the last steps moved
    /// the clock is kept as bits of one word.
    pub const MAX_LAG_ON_CHANGES: usize = 63;
}

/// Which recent steps moved the clock, so that a delayed learn finds the inputs of the step it
/// learns (a network with [`Clock::EveryStep`] never reads it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub(crate) struct ClockState {
    /// Bit `k` set if the step `k` steps ago (0 = the last) moved the clock.
    moved: u64,
    /// No step since the last reset: the next one moves the clock whatever its input.
    fresh: bool,
}

impl ClockState {
    /// As after a reset.
    pub fn new() -> Self {
        ClockState {
            moved: 0,
            fresh: true,
        }
    }

    /// Whether the next step, with input `input` after the newest input `last`, moves the
    /// clock under `clock`.
    #[inline]
    pub fn moves(&self, clock: Clock, last: &[f64], input: &[f64]) -> bool {
        match clock {
            Clock::EveryStep => true,
            Clock::InputChanges => self.fresh || last != input,
        }
    }

    /// Records a step that did or did not move the clock.
    #[inline]
    pub fn record(&mut self, moved: bool) {
        self.moved = (self.moved << 1) | u64::from(moved);
        self.fresh = false;
    }

    /// How many clock steps back the input of the step `lag` steps ago lies (`lag` itself
    /// under [`Clock::EveryStep`]).
    #[inline]
    pub fn age(&self, clock: Clock, lag: usize) -> usize {
        match clock {
            Clock::EveryStep => lag,
            Clock::InputChanges => {
                let mask = if lag >= 64 {
                    u64::MAX
                } else {
                    (1u64 << lag) - 1
                };
                (self.moved & mask).count_ones() as usize
            }
        }
    }

    /// Forgets the past, as a reset does.
    pub fn reset(&mut self) {
        *self = ClockState::new();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_inputs_hold_the_clock() {
        let mut c = ClockState::new();
        let (a, b) = ([1.0, 0.0], [0.0, 1.0]);
        // The first step after a reset moves, even on an input equal to the (cleared) last.
        assert!(c.moves(Clock::InputChanges, &[0.0, 0.0], &[0.0, 0.0]));
        c.record(true);
        assert!(!c.moves(Clock::InputChanges, &a, &a));
        assert!(c.moves(Clock::InputChanges, &a, &b));
        assert!(c.moves(Clock::EveryStep, &a, &a));
        // Steps: moved, held, held, moved.
        c.record(false);
        c.record(false);
        c.record(true);
        assert_eq!(c.age(Clock::InputChanges, 0), 0);
        assert_eq!(c.age(Clock::InputChanges, 1), 1);
        assert_eq!(c.age(Clock::InputChanges, 2), 1);
        assert_eq!(c.age(Clock::InputChanges, 3), 1);
        assert_eq!(c.age(Clock::InputChanges, 4), 2);
        assert_eq!(c.age(Clock::EveryStep, 3), 3);
        c.reset();
        assert_eq!(c, ClockState::new());
    }
}
