//! The T-maze with a corridor of length `N`, in Bakker's (2002, "Reinforcement learning with
//! long short-term memory") variant: the agent starts at the west end of a corridor and sees
//! there a signal, up or down; it needs `N` moves east to reach the junction at the east end,
//! and must then turn north if the signal was up, south if it was down.
//!
//! ```text
//!                          N
//!  S  c  c  ...  c  c  J        (S: start with the signal, c: corridor, J: junction)
//!                          S
//! ```
//!
//! Four observations, seen one-hot: the start with the signal up, the start with it down, the
//! corridor (identical in all its `N - 1` cells), the junction. Bakker codes the same four as
//! three bits (011, 110, 101, 010). Actions: north, east, south, west. Rewards as Bakker's:
//! 4 for turning the right way at the junction, -0.1 for the wrong way (both end the episode),
//! -0.1 for standing still (moving into a wall), 0 for any other move. Two start states (the
//! signal up or down), each equally likely. The optimal path is `N` moves east and the right
//! turn: return `4 gamma^N` from either start.

use tth_rl::{DeterministicPomdp, PomdpEnv, PomdpStep};

/// The actions, in the order of the network's outputs.
pub const ACTIONS: [&str; 4] = ["north", "east", "south", "west"];
const NORTH: usize = 0;
const EAST: usize = 1;
const SOUTH: usize = 2;
const WEST: usize = 3;

/// The reward for turning the right way.
pub const GOAL_REWARD: f64 = 4.0;
/// The reward for turning the wrong way, and for moving into a wall.
pub const PENALTY: f64 = -0.1;

/// The longest corridor offered.
pub const MAX_LENGTH: usize = 1000;

/// Observations: the start with either signal, the corridor, the junction.
const START_UP: usize = 0;
const START_DOWN: usize = 1;
const CORRIDOR: usize = 2;
const JUNCTION: usize = 3;

/// A state: the position along the corridor (0 the start, `N` the junction) and whether the
/// signal said up.
pub type State = (usize, bool);

/// The T-maze of a given length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TMaze {
    length: usize,
}

impl TMaze {
    /// The T-maze whose junction is `length` moves from the start, or `None` outside
    /// `1..=MAX_LENGTH`.
    pub fn new(length: usize) -> Option<TMaze> {
        (1..=MAX_LENGTH)
            .contains(&length)
            .then_some(TMaze { length })
    }

    /// Moves from the start to the junction.
    pub fn length(&self) -> usize {
        self.length
    }

    /// The environment: episodes cut short after `max_steps` decisions.
    pub fn env(self, max_steps: usize) -> PomdpEnv<TMaze> {
        PomdpEnv::new(self, max_steps)
    }
}

fn step(next: State, reward: f64, terminal: bool) -> PomdpStep<State> {
    PomdpStep {
        next,
        reward,
        terminal,
    }
}

impl DeterministicPomdp for TMaze {
    type State = State;

    fn starts(&self) -> Vec<State> {
        vec![(0, true), (0, false)]
    }

    fn action_names(&self) -> Vec<String> {
        ACTIONS.iter().map(|a| a.to_string()).collect()
    }

    fn observations(&self) -> usize {
        4
    }

    fn observe(&self, (position, up): State) -> usize {
        match position {
            0 if up => START_UP,
            0 => START_DOWN,
            p if p == self.length => JUNCTION,
            _ => CORRIDOR,
        }
    }

    fn transition(&self, (position, up): State, action: usize) -> PomdpStep<State> {
        let here = (position, up);
        let bump = step(here, PENALTY, false);
        if position == self.length {
            return match action {
                NORTH | SOUTH => {
                    let right = (action == NORTH) == up;
                    step(here, if right { GOAL_REWARD } else { PENALTY }, true)
                }
                WEST => step((position - 1, up), 0.0, false),
                _ => bump,
            };
        }
        match action {
            EAST => step((position + 1, up), 0.0, false),
            WEST if position > 0 => step((position - 1, up), 0.0, false),
            _ => bump,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_signal_is_seen_at_the_start_only() {
        let m = TMaze::new(4).unwrap();
        assert!(TMaze::new(0).is_none());
        assert_ne!(m.observe((0, true)), m.observe((0, false)));
        for p in 1..4 {
            assert_eq!(m.observe((p, true)), CORRIDOR);
            assert_eq!(m.observe((p, false)), CORRIDOR);
        }
        assert_eq!(m.observe((4, true)), m.observe((4, false)));
        // N moves east, then the right turn.
        for up in [true, false] {
            let mut s = (0, up);
            for _ in 0..4 {
                let t = m.transition(s, EAST);
                assert!(!t.terminal && t.reward == 0.0);
                s = t.next;
            }
            let turn = m.transition(s, if up { NORTH } else { SOUTH });
            assert!(turn.terminal && turn.reward == GOAL_REWARD);
            let wrong = m.transition(s, if up { SOUTH } else { NORTH });
            assert!(wrong.terminal && wrong.reward == PENALTY);
            assert_eq!(m.transition(s, EAST), step(s, PENALTY, false));
        }
        assert_eq!(
            m.transition((0, true), WEST),
            step((0, true), PENALTY, false)
        );
        assert_eq!(
            m.transition((2, true), NORTH),
            step((2, true), PENALTY, false)
        );
    }
}
