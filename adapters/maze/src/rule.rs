//! How a trial in a maze ends: the [`TrialRule`] every maze environment follows (the
//! simulator's `KheperaEnv` in `tth-khepera`, the grid's [`GridEnv`](crate::env::GridEnv),
//! the Gymnasium environments, the sweeps), and the names of the ways a trial ends
//! ([`TrialEnding`]), which records and reports carry.
//!
//! The default rule lives here and nowhere else: [`TrialRule::DEFAULT`].

use serde::{Deserialize, Serialize};

/// How a trial ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrialRule {
    /// The paper's (Fig. 4: "if a = stop go to 2 else go to 3"): a trial ends when the robot
    /// chooses `stop` (rewarded only inside the goal area), on a collision (the bump flag), or
    /// when its decision or time budget runs out (truncated). A wrong turn is the next decision
    /// point; a wrong corridor is driven to its end; turning round is two turns.
    Paper,
    /// Not the paper's: as above, but a behaviour that makes no progress (a turn to face a
    /// wall, a move into a blocked way) ends the trial without reward, collisions do not end
    /// it, and the budget is 20 decisions.
    NoProgress,
}

impl Default for TrialRule {
    fn default() -> Self {
        TrialRule::DEFAULT
    }
}

impl TrialRule {
    /// The one place the default rule is chosen: every `Default`, flag and plan field takes
    /// it from here.
    pub const DEFAULT: TrialRule = TrialRule::Paper;

    /// Both rules, the paper's first.
    pub const ALL: [TrialRule; 2] = [TrialRule::Paper, TrialRule::NoProgress];

    /// The name on the command line, in plans and in reports.
    pub fn name(self) -> &'static str {
        match self {
            TrialRule::Paper => "paper",
            TrialRule::NoProgress => "no-progress",
        }
    }

    /// The rule of `name` (as [`TrialRule::name`] writes it).
    pub fn from_name(name: &str) -> Option<TrialRule> {
        TrialRule::ALL.into_iter().find(|r| r.name() == name)
    }

    /// Whether this is the paper's rule (reports label the other as not the paper's).
    pub fn is_papers(self) -> bool {
        self == TrialRule::Paper
    }

    /// The decisions after which a trial is truncated.
    pub fn max_decisions(self) -> usize {
        match self {
            TrialRule::Paper => 100,
            TrialRule::NoProgress => 20,
        }
    }

    /// The robot's time, in control steps of 100 ms, after which a trial is truncated (ten
    /// minutes: far more than 100 decisions take in the shipped and generated mazes, so that
    /// the decision budget is the one that binds; it catches a behaviour that never reaches a
    /// decision point).
    pub fn max_steps(self) -> usize {
        6_000
    }

    /// A collision (the bump flag) ends the trial.
    pub fn ends_on_collision(self) -> bool {
        self == TrialRule::Paper
    }

    /// A behaviour that leaves the robot where it was ends the trial.
    pub fn ends_on_no_progress(self) -> bool {
        self == TrialRule::NoProgress
    }
}

impl std::fmt::Display for TrialRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// How one trial in a maze ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrialEnding {
    /// `stop` inside the goal area: rewarded (terminated).
    StopRewarded,
    /// `stop` outside the goal area: no reward (terminated).
    StopOutsideGoal,
    /// The robot touched a wall (terminated; the paper's rule only).
    Collision,
    /// The decision budget ran out (truncated).
    DecisionBudget,
    /// The time budget ran out (truncated).
    TimeBudget,
    /// A behaviour made no progress (terminated; the `no-progress` rule only).
    NoProgress,
}

impl TrialEnding {
    /// Every ending, in the order reports list them.
    pub const ALL: [TrialEnding; 6] = [
        TrialEnding::StopRewarded,
        TrialEnding::StopOutsideGoal,
        TrialEnding::Collision,
        TrialEnding::DecisionBudget,
        TrialEnding::TimeBudget,
        TrialEnding::NoProgress,
    ];

    /// The name records and reports carry.
    pub fn name(self) -> &'static str {
        match self {
            TrialEnding::StopRewarded => "stop_rewarded",
            TrialEnding::StopOutsideGoal => "stop_outside_goal",
            TrialEnding::Collision => "collision",
            TrialEnding::DecisionBudget => "decision_budget",
            TrialEnding::TimeBudget => "time_budget",
            TrialEnding::NoProgress => "no_progress",
        }
    }

    /// The ending of `name`.
    pub fn from_name(name: &str) -> Option<TrialEnding> {
        TrialEnding::ALL.into_iter().find(|e| e.name() == name)
    }

    /// A budget cut the trial short (Gymnasium's `truncated`), rather than the task's logic.
    pub fn truncated(self) -> bool {
        matches!(self, TrialEnding::DecisionBudget | TrialEnding::TimeBudget)
    }

    /// Gymnasium's `(terminated, truncated)` for a step that ended this way, or went on.
    pub fn flags(ending: Option<TrialEnding>) -> (bool, bool) {
        match ending {
            None => (false, false),
            Some(e) => (!e.truncated(), e.truncated()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_read_back_and_budgets_are_the_rules() {
        for r in TrialRule::ALL {
            assert_eq!(TrialRule::from_name(r.name()), Some(r));
        }
        for e in TrialEnding::ALL {
            assert_eq!(TrialEnding::from_name(e.name()), Some(e));
        }
        assert_eq!(TrialRule::from_name("physical"), None);
        assert_eq!(TrialRule::Paper.max_decisions(), 100);
        assert_eq!(TrialRule::NoProgress.max_decisions(), 20);
        assert!(TrialRule::Paper.ends_on_collision() && !TrialRule::Paper.ends_on_no_progress());
        assert!(
            !TrialRule::NoProgress.ends_on_collision()
                && TrialRule::NoProgress.ends_on_no_progress()
        );
        assert!(TrialEnding::DecisionBudget.truncated() && TrialEnding::TimeBudget.truncated());
        assert!(!TrialEnding::Collision.truncated());
        assert_eq!(TrialRule::default(), TrialRule::DEFAULT);
    }
}
