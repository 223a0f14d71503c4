//! A paper run to make, as a plain struct: where it runs, on which mazes (or which run to
//! resume), with which parameters, trial rule and variant, and the combinations no run can
//! take refused.

use crate::error::RunError;
use std::path::PathBuf;
use tth_input::Limits;
use tth_maze::{AddedAction, AddedSense, TrialRule};
use tth_rl::preset::Preset;

/// The seed of a new run when none is given.
pub const DEFAULT_SEED: u64 = 1;

/// Where the learner lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvKind {
    /// The simulated Khepera robot in a maze.
    Khepera,
    /// The decision-level task: the maze reduced to its decision points.
    Abstract,
}

/// A paper run to make: where, on which mazes (or which run to resume), with which
/// parameters and trial rule. `out` is the directory the run holds (and, in the simulator,
/// writes a checkpoint into after each phase); the reports in it are the caller's to write.
#[derive(Debug, Clone)]
pub struct PaperRequest {
    /// The original maze (a grid; with the abstract environment also a task file); `None`:
    /// the paper's Fig. 1.
    pub maze: Option<PathBuf>,
    /// The changed maze adapted to in the last phase; `None`: the paper's Fig. 5.
    pub changed: Option<PathBuf>,
    pub env: EnvKind,
    /// The parameters of a new run (a resumed one goes on with its own).
    pub preset: Preset,
    /// The rule of a new run (a resumed one goes on with its own).
    pub rule: TrialRule,
    /// `None`: [`DEFAULT_SEED`], or a resumed run's own.
    pub seed: Option<u64>,
    pub out: Option<PathBuf>,
    /// A simulated run's directory to resume from its latest checkpoint.
    pub resume: Option<PathBuf>,
    /// The learner's trained senses (`None`: the built-in ones).
    pub perception: Option<PathBuf>,
    /// The behaviour added after adaptation, and the maze learned with it (`None`: the
    /// built-in `mazes/fig1-back.maze`).
    pub add_action: Option<AddedAction>,
    pub then: Option<PathBuf>,
    /// The sensation added where the two mazes' demonstrations conflict.
    pub add_sense: Option<AddedSense>,
    pub limits: Limits,
}

impl PaperRequest {
    /// The paper's run in `env` on its own mazes, with the default (standard) preset and the
    /// paper's trial rule, seed 1, nothing written.
    pub fn new(env: EnvKind) -> Self {
        PaperRequest {
            maze: None,
            changed: None,
            env,
            preset: Preset::Standard,
            rule: TrialRule::DEFAULT,
            seed: None,
            out: None,
            resume: None,
            perception: None,
            add_action: None,
            then: None,
            add_sense: None,
            limits: Limits::DEFAULT,
        }
    }

    /// Refuses the combinations the run cannot take (the flags' names in the messages, as
    /// the command line gives them).
    pub fn check(&self) -> Result<(), RunError> {
        // The command line's parser refuses these two before a request is made.
        if self.add_action.is_some() && self.add_sense.is_some() {
            return Err(RunError::BadInput(
                "--add-action and --add-sense are two variants: give one".into(),
            ));
        }
        if self.then.is_some() && self.add_action.is_none() {
            return Err(RunError::BadInput("--then needs --add-action".into()));
        }
        if self.add_action.is_some() && self.env == EnvKind::Khepera {
            return Err(RunError::BadInput(
                "--add-action needs --env abstract: the simulator has no turn_back behaviour yet"
                    .into(),
            ));
        }
        if self.resume.is_some() {
            if self.env == EnvKind::Abstract {
                return Err(RunError::BadInput(
                    "--resume is not supported with --env abstract (a run takes well under a \
                     second)"
                        .into(),
                ));
            }
            if self.maze.is_some() || self.changed.is_some() || self.perception.is_some() {
                return Err(RunError::BadInput(
                    "--resume continues a run with its own mazes and senses: leave out --maze, \
                     --changed and --perception"
                        .into(),
                ));
            }
        }
        Ok(())
    }
}
