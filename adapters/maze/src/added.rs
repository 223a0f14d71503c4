//! Behaviours added during the robot's life, after the paper's four ([`Action::ALL`]): each
//! takes the next action index of the environment that gains it
//! ([`GridEnv::add_action`](crate::env::GridEnv::add_action)), so a network that learned on
//! the four keeps its output units and gains one.
//!
//! [`AddedAction::TurnBack`] is one behaviour for what takes two turns today: a half turn on
//! the spot, then the corridor behind is driven to the next decision point. Under the
//! `no-progress` rule it is more than a shortcut: the first of the two quarter turns faces a
//! wall in a corridor and ends the trial, so a maze whose way starts behind the robot can be
//! solved only with the new behaviour.
//!
//! [`Action::ALL`]: crate::vocab::Action::ALL

use crate::grid::Heading;
use serde::{Deserialize, Serialize};

/// A behaviour the robot may gain in mid-life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddedAction {
    /// A half turn on the spot, then on to the next decision point.
    TurnBack,
}

impl AddedAction {
    /// Every behaviour that can be added.
    pub const ALL: [AddedAction; 1] = [AddedAction::TurnBack];

    /// The name in tables, reports and data files (as [`Action::name`](crate::vocab::Action::name)).
    pub fn name(self) -> &'static str {
        match self {
            AddedAction::TurnBack => "turn_back",
        }
    }

    /// The name on the command line (`--add-action turn-back`).
    pub fn flag_name(self) -> &'static str {
        match self {
            AddedAction::TurnBack => "turn-back",
        }
    }

    /// The behaviour called `name`, by either its table or its flag name.
    pub fn from_name(name: &str) -> Option<AddedAction> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == name || a.flag_name() == name)
    }

    /// The heading after the behaviour's turn, facing `h`.
    pub fn heading(self, h: Heading) -> Heading {
        match self {
            AddedAction::TurnBack => h.left().left(),
        }
    }

    /// Quarter turns counter-clockwise the behaviour makes on the spot (its odometry and its
    /// time).
    pub fn quarter_turns(self) -> i32 {
        match self {
            AddedAction::TurnBack => 2,
        }
    }
}

impl std::fmt::Display for AddedAction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back_and_turn_back_faces_the_other_way() {
        for a in AddedAction::ALL {
            assert_eq!(AddedAction::from_name(a.name()), Some(a));
            assert_eq!(AddedAction::from_name(a.flag_name()), Some(a));
        }
        assert_eq!(AddedAction::from_name("turn_around"), None);
        for h in Heading::ALL {
            assert_eq!(AddedAction::TurnBack.heading(h), h.right().right());
            assert_ne!(AddedAction::TurnBack.heading(h), h);
        }
    }
}
