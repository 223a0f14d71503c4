//! The paper's vocabulary: four light configurations the robot perceives and four medium-level
//! behaviours it can carry out. Their order is the order of the network's input and output
//! units in the paper's tables (Figs. 2, 3 and 6).

use serde::{Deserialize, Serialize};

/// A light configuration, as the perception network recognises it at a decision point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sensation {
    NoLight,
    LightRight,
    LightLeft,
    LightAhead,
}

/// A medium-level behaviour, the learner's action.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    MoveForward,
    TurnLeft,
    TurnRight,
    Stop,
}

impl Sensation {
    /// All sensations in input-unit order.
    pub const ALL: [Sensation; 4] = [
        Sensation::NoLight,
        Sensation::LightRight,
        Sensation::LightLeft,
        Sensation::LightAhead,
    ];

    /// The input unit of this sensation.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The sensation of input unit `index`, if there is one.
    pub fn from_index(index: usize) -> Option<Sensation> {
        Self::ALL.get(index).copied()
    }

    /// The name used in tables, reports and data files.
    pub fn name(self) -> &'static str {
        match self {
            Sensation::NoLight => "no_light",
            Sensation::LightRight => "light_right",
            Sensation::LightLeft => "light_left",
            Sensation::LightAhead => "light_ahead",
        }
    }

    /// The sensation called `name`.
    pub fn from_name(name: &str) -> Option<Sensation> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The one-hot input vector the paper feeds the network.
    pub fn one_hot(self) -> [f64; 4] {
        let mut v = [0.0; 4];
        v[self.index()] = 1.0;
        v
    }
}

impl Action {
    /// All actions in output-unit order.
    pub const ALL: [Action; 4] = [
        Action::MoveForward,
        Action::TurnLeft,
        Action::TurnRight,
        Action::Stop,
    ];

    /// The output unit of this action.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The action of output unit `index`, if there is one.
    pub fn from_index(index: usize) -> Option<Action> {
        Self::ALL.get(index).copied()
    }

    /// The name used in tables, reports and data files.
    pub fn name(self) -> &'static str {
        match self {
            Action::MoveForward => "move_forward",
            Action::TurnLeft => "turn_left",
            Action::TurnRight => "turn_right",
            Action::Stop => "stop",
        }
    }

    /// The action called `name`.
    pub fn from_name(name: &str) -> Option<Action> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The one-hot target vector of imitation (1 for the action, 0 for the others).
    pub fn one_hot(self) -> [f64; 4] {
        let mut v = [0.0; 4];
        v[self.index()] = 1.0;
        v
    }
}

impl std::fmt::Display for Sensation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::fmt::Display for Action {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_indices_round_trip() {
        for s in Sensation::ALL {
            assert_eq!(Sensation::from_name(s.name()), Some(s));
            assert_eq!(Sensation::from_index(s.index()), Some(s));
        }
        for a in Action::ALL {
            assert_eq!(Action::from_name(a.name()), Some(a));
            assert_eq!(Action::from_index(a.index()), Some(a));
        }
        assert_eq!(Sensation::LightLeft.one_hot(), [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(Action::Stop.index(), 3);
    }
}
