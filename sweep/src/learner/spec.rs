//! What a plan names as a learner ([`LearnerSpec`]) and the named presets.

use serde::{Deserialize, Serialize};
use tth_rl::{ExplorationConfig, PhasesConfig, ReplayConfig, ReplayOrder};

/// How a learner begins on the first task.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Start {
    /// A fresh network trained on the teacher's demonstration of the first task.
    Imitation,
    /// A zero network (or an empty table): everything from trials.
    Scratch,
}

/// How a learner learns from trials (or, for imitation, from each task's demonstration).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The paper's LTM/STM learner.
    Continual,
    /// Plain online Q-learning on one network.
    Q,
    /// Q-learning with experience replay and lessons (`replay`; the first task's
    /// demonstration is the lesson when the learner imitated).
    QReplay,
    /// Supervised training on each new task's demonstration, continuing the same network.
    Imitation,
    /// One utility per (observation, action).
    Tabular,
    /// One utility per (last `window` observations, action).
    Windowed,
}

/// When a task counts as learned and its trials stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Until {
    /// The greedy policy (no learning, no exploration) earns the reward.
    Solved,
    /// Solved, and every temporal-difference error along the greedy path is below the
    /// bootstrapping tolerance (0.01 by default). Tabular learners stop at solved.
    Converged,
}

/// A learner, every choice resolved: what a run's id is computed from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnerSpec {
    /// The label in records and reports.
    pub name: String,
    pub start: Start,
    /// The paper's greedy bootstrapping after imitation, on the first task.
    pub bootstrap: bool,
    pub method: Method,
    pub until: Until,
    /// The most trials per task (and per relearning).
    pub max_trials: usize,
    /// How Q-learning and tabular trials choose actions (the continual learner's own choice is
    /// in `phases.continual`; bootstrapping's in `phases.bootstrap`).
    pub exploration: ExplorationConfig,
    /// The windowed baseline's number of observations.
    pub window: Option<usize>,
    /// Every parameter of the networks and phases: `network` (a `TthConfig`), `imitation`,
    /// `utilities_growth`, `bootstrap`, `continual`.
    pub phases: PhasesConfig,
    /// What `q-replay` replays after every trial (none for every other method; the
    /// continual learner's own replay is in `phases.continual`). Left out of the record when
    /// off, so that the other learners' run ids stay what they were.
    #[serde(default, skip_serializing_if = "no_replay")]
    pub replay: ReplayConfig,
    /// The continual learner keeps each task's way (its solved greedy path with the detours
    /// cut, [`tth_rl::continual::shortest_way`]), up to this many tasks, and replays them all
    /// at the end of each task ([`tth_rl::continual::TaskMemory`]); 0: none.
    /// Left out of the record when 0, so that the other learners' run ids stay what they were.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub tasks_kept: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// The tasks `continual-lifelong` keeps a path of: four times the longest sequence the
/// validation runs (16 tasks).
pub const TASKS_KEPT: usize = 64;

fn no_replay(replay: &ReplayConfig) -> bool {
    *replay == ReplayConfig::default()
}

/// The maze task's observations (the paper's four sensations) and actions (its four
/// behaviours): every network of a plan has these widths.
const OBSERVATIONS: usize = tth_maze::vocab::Sensation::ALL.len();
const ACTIONS: usize = tth_maze::vocab::Action::ALL.len();

/// The names of the presets.
pub const PRESETS: [&str; 10] = [
    "continual",
    "continual-paper",
    "continual-robust",
    "continual-lifelong",
    "q",
    "q-replay",
    "scratch",
    "imitation-only",
    "tabular",
    "windowed",
];

impl LearnerSpec {
    /// The preset called `preset`, labelled `name`; `None` for an unknown preset.
    pub fn preset(preset: &str, name: &str) -> Option<LearnerSpec> {
        let phases = match preset {
            "continual" => PhasesConfig::standard(),
            // Replay multiplies the updates of fixed steps, which diverge on the paper's
            // network (measured: `q-replay` on it stopped at non-finite utilities in every
            // run of plans/rl_comparison.toml); the robust preset's normalised steps do not.
            "continual-robust" | "continual-lifelong" | "q-replay" => PhasesConfig::robust(),
            // The paper's network: `continual-paper` is the paper's learner; `q` and
            // `scratch` are the plain Q-learning baselines on the network the paper used.
            _ => PhasesConfig::paper(),
        };
        let exploration = ExplorationConfig::UtilityProportional {
            min_probability: phases.continual.min_probability,
        };
        let (start, bootstrap, method, max_trials) = match preset {
            // The standard preset's own budget, as it was chosen and judged (100 trials).
            "continual" => (
                Start::Imitation,
                true,
                Method::Continual,
                phases.adaptation_max_trials,
            ),
            // The paper's preset as `continual` was until the standard one became the
            // default: every figure measured so is reproduced under this name.
            "continual-paper" => (Start::Imitation, true, Method::Continual, 500),
            "continual-robust" => (
                Start::Imitation,
                true,
                Method::Continual,
                phases.adaptation_max_trials,
            ),
            // A new task whose successes must not contradict the old tasks' paths takes
            // longer to find: on the lifelong sequences of family seeds 1-10, 500 trials
            // learned every task in its turn in 47 of 54 sequences, 100 in 41 of the same.
            "continual-lifelong" => (Start::Imitation, true, Method::Continual, 500),
            "q" => (Start::Imitation, true, Method::Q, 500),
            "q-replay" => (Start::Imitation, true, Method::QReplay, 500),
            "scratch" => (Start::Scratch, false, Method::Q, 20_000),
            "imitation-only" => (Start::Imitation, false, Method::Imitation, 0),
            "tabular" => (Start::Scratch, false, Method::Tabular, 20_000),
            "windowed" => (Start::Scratch, false, Method::Windowed, 20_000),
            _ => return None,
        };
        Some(LearnerSpec {
            name: name.to_string(),
            start,
            bootstrap,
            method,
            until: Until::Solved,
            max_trials,
            exploration,
            window: (method == Method::Windowed).then_some(1),
            phases,
            replay: match method {
                Method::QReplay => ReplayConfig {
                    trials: 8,
                    passes: 1,
                    lesson_passes: 0,
                    order: ReplayOrder::Backward,
                },
                _ => ReplayConfig::default(),
            },
            tasks_kept: if preset == "continual-lifelong" {
                TASKS_KEPT
            } else {
                0
            },
        })
    }

    /// What is inconsistent in the spec, naming the field.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        let tabular = matches!(self.method, Method::Tabular | Method::Windowed);
        if tabular && self.start == Start::Imitation {
            return Err((
                "start",
                "a tabular learner has no network to imitate with; use start = \"scratch\"".into(),
            ));
        }
        if self.method == Method::Imitation && self.start == Start::Scratch {
            return Err((
                "start",
                "the imitation method starts by imitating; use start = \"imitation\"".into(),
            ));
        }
        if self.bootstrap && self.start == Start::Scratch {
            return Err((
                "bootstrap",
                "bootstrapping follows imitation; a learner from scratch has none".into(),
            ));
        }
        match (self.method, self.replay.is_off()) {
            (Method::QReplay, true) => {
                return Err(("replay", "q-replay needs trials or lesson_passes".into()));
            }
            (Method::QReplay, false) => {}
            _ if !no_replay(&self.replay) => {
                return Err(("replay", "only q-replay replays".into()));
            }
            _ => {}
        }
        if self.tasks_kept > 0 && self.method != Method::Continual {
            return Err((
                "tasks_kept",
                "only the continual learner keeps a path per task".into(),
            ));
        }
        if self.tasks_kept > tth_rl::continual::MAX_TASKS_KEPT {
            return Err((
                "tasks_kept",
                format!("must be at most {}", tth_rl::continual::MAX_TASKS_KEPT),
            ));
        }
        if self.method != Method::Imitation && self.max_trials == 0 {
            return Err(("max_trials", "must be at least 1".into()));
        }
        match (self.method, self.window) {
            (Method::Windowed, None) => {
                return Err((
                    "window",
                    "the windowed learner needs one, from 1 to 3".into(),
                ));
            }
            (Method::Windowed, Some(w)) if !(1..=3).contains(&w) => {
                return Err(("window", format!("must be from 1 to 3, not {w}")));
            }
            (Method::Windowed, Some(_)) | (_, None) => {}
            (_, Some(_)) => {
                return Err(("window", "only the windowed learner has a window".into()));
            }
        }
        if self.max_trials > tth_rl::phases::MAX_TRIALS {
            return Err((
                "max_trials",
                format!("must be at most {}", tth_rl::phases::MAX_TRIALS),
            ));
        }
        self.exploration
            .validate(ACTIONS)
            .map_err(|e| ("exploration", e.to_string()))?;
        self.replay
            .validate()
            .map_err(|e| ("replay", e.to_string()))?;
        // Every network and phase setting through tth-rl's one validation (the one `tth
        // paper` and the Python package use), against the maze task's widths.
        self.phases
            .validate_for(OBSERVATIONS, ACTIONS)
            .map_err(|e| ("phases", e.to_string()))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_resolves_and_checks() {
        for name in PRESETS {
            let spec = LearnerSpec::preset(name, name).unwrap();
            assert_eq!(spec.check(), Ok(()), "{name}");
        }
        assert!(LearnerSpec::preset("sarsa", "x").is_none());
    }
}
