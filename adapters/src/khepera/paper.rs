//! The paper in the simulator: what the learner gets from the teacher (trained senses and the
//! recorded significant events), and the environments the three phases of
//! [`tth_rl::phases`] run in. The phases themselves are the same runner as the abstract task's;
//! only the world differs.

use super::env::{EnvConfig, KheperaEnv};
use super::imitation::{Event, ImitationConfig, ImitationRun, Sensing, run_imitation};
use super::senses::{Senses, SensesReport, train_senses};
use super::world::SimConfig;
use crate::maze::Maze;
use serde::{Deserialize, Serialize};
use tth_rl::imitation::{DemoStep, Demonstration};

/// Everything about the simulated set-up of the paper's experiments.
#[derive(Debug, Clone)]
pub struct KheperaSetup {
    pub sim: SimConfig,
    pub imitation: ImitationConfig,
    pub env: EnvConfig,
}

impl Default for KheperaSetup {
    fn default() -> Self {
        KheperaSetup {
            sim: SimConfig::default(),
            imitation: ImitationConfig::default(),
            env: EnvConfig::default(),
        }
    }
}

/// What imitation in the simulator produced, before any TTH learning: the trained senses, how
/// well they did on held-out readings, and the tour the learner recorded behind the teacher.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Apprenticeship {
    pub senses: Senses,
    pub senses_report: SensesReport,
    /// The events the learner perceived, in order.
    pub events: Vec<Event>,
    /// The teacher's true events (for evaluation only).
    pub truth: Vec<Event>,
    pub reached_goal: bool,
    pub teacher_trail: Vec<(f64, f64)>,
    pub learner_trail: Vec<(f64, f64)>,
    /// Mean and largest |distance - set distance| while the learner followed, mm.
    pub follow_error_mm: (f64, f64),
}

/// Why the simulated set-up could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    #[error("maze `{0}` has no way from the start to a goal")]
    NoPath(String),
    #[error("the learner did not reach the goal behind the teacher in maze `{0}`")]
    LostTeacher(String),
}

impl Apprenticeship {
    /// The recorded events as a demonstration for the TTH (one-hot sensations, action indices).
    pub fn demonstration(&self) -> Demonstration {
        demonstration(&self.events)
    }

    /// Whether the learner perceived exactly what the teacher did.
    pub fn events_match_truth(&self) -> bool {
        self.events == self.truth
    }
}

/// Events as a demonstration.
pub fn demonstration(events: &[Event]) -> Demonstration {
    Demonstration {
        steps: events
            .iter()
            .map(|e| DemoStep {
                observation: e.sensation.one_hot().to_vec(),
                action: e.action.index(),
            })
            .collect(),
    }
}

/// Trains the learner's senses on simulated readings (generated mazes, never `maze`), then lets
/// it follow the teacher through `maze` and record the significant events.
pub fn apprentice(
    maze: &Maze,
    setup: &KheperaSetup,
    seed: u64,
) -> Result<Apprenticeship, SetupError> {
    let (senses, senses_report) = train_senses(seed, &setup.sim);
    follow_teacher(maze, setup, senses, senses_report, seed)
}

/// The learner, with senses already trained, follows the teacher through `maze`.
pub fn follow_teacher(
    maze: &Maze,
    setup: &KheperaSetup,
    senses: Senses,
    senses_report: SensesReport,
    seed: u64,
) -> Result<Apprenticeship, SetupError> {
    let run: ImitationRun = run_imitation(
        maze,
        &setup.sim,
        &setup.imitation,
        Sensing::Trained(&senses),
        seed,
        false,
    )
    .ok_or_else(|| SetupError::NoPath(maze.name.clone()))?;
    if !run.reached_goal {
        return Err(SetupError::LostTeacher(maze.name.clone()));
    }
    let fe = &run.follow_errors;
    let follow_error_mm = (
        fe.iter().sum::<f64>() / fe.len().max(1) as f64,
        fe.iter().copied().fold(0.0, f64::max),
    );
    Ok(Apprenticeship {
        senses,
        senses_report,
        events: run.events,
        truth: run.truth,
        reached_goal: run.reached_goal,
        teacher_trail: run.teacher_trail,
        learner_trail: run.learner_trail,
        follow_error_mm,
    })
}

/// The learner alone in `maze`, perceiving with its trained light classifier.
pub fn environment(maze: &Maze, setup: &KheperaSetup, senses: &Senses) -> KheperaEnv {
    KheperaEnv::new(
        maze.clone(),
        setup.sim.clone(),
        senses.light.clone(),
        setup.env,
    )
}
