//! The paper in the simulator: what the learner gets from the teacher (trained senses and the
//! recorded significant events), and the environments the three phases of
//! [`tth_rl::phases`] run in. The phases themselves are the same runner as the abstract task's;
//! only the world differs.

use super::env::{EnvConfig, KheperaEnv};
use super::follower::Event;
use super::imitation::{ImitationConfig, ImitationRun, Sensing, run_imitation};
use super::senses::{SavedSenses, Senses, SensesReport};
use super::training::train_saved;
use super::world::SimConfig;
use serde::{Deserialize, Serialize};
use tth_maze::Maze;
use tth_rl::imitation::{DemoStep, Demonstration};

/// Everything about the simulated set-up of the paper's experiments.
#[derive(Debug, Clone, Default)]
pub struct KheperaSetup {
    pub sim: SimConfig,
    pub imitation: ImitationConfig,
    pub env: EnvConfig,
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

/// Where the learner went, drawn in the pictures: recorded after each phase.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trails {
    /// The learner's greedy path in the original maze after imitation and after bootstrapping.
    pub after_imitation: Vec<(f64, f64)>,
    pub after_bootstrap: Vec<(f64, f64)>,
    /// LTM's greedy path in the changed maze, and the check back in the original one.
    pub after_adaptation: Vec<(f64, f64)>,
    pub original_check: Vec<(f64, f64)>,
    /// The first rewarded adaptation trial that took a detour (more decisions than the
    /// changed maze's optimal path), and its decisions; empty if none did.
    pub adaptation_detour: Vec<(f64, f64)>,
    pub detour_decisions: usize,
}

/// A maze as the user gave it: a name for messages and the file's text (kept, so that a
/// resumed run uses exactly the mazes it started with).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MazeText {
    pub name: String,
    pub text: String,
}

impl MazeText {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        MazeText {
            name: name.into(),
            text: text.into(),
        }
    }

    /// The parsed maze, which must have a way from the start to a goal. Errors read
    /// `NAME:LINE:COL: what is wrong`.
    pub fn parse(&self) -> Result<Maze, PaperError> {
        tth_maze::input::parse(&self.name, &self.text).map_err(|e| PaperError::Maze(e.to_string()))
    }
}

/// Why a simulated paper run stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PaperError {
    /// A maze that cannot be used (bad input).
    #[error("{0}")]
    Maze(String),
    /// Imitation in the simulator did not produce a demonstration.
    #[error("imitation in the simulator failed: {0}")]
    Setup(#[from] SetupError),
    /// A phase failed (divergence, no convergence).
    #[error("the {phase} phase failed: {reason}")]
    Phase { phase: &'static str, reason: String },
    /// Saved bytes that are not a run of this program.
    #[error("{0}")]
    Checkpoint(#[from] tth_core::envelope::EnvelopeError),
}

/// Everything a simulated run holds; saved after each phase.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PaperRun {
    pub maze: MazeText,
    pub changed: MazeText,
    pub apprenticeship: Apprenticeship,
    pub run: tth_rl::PhasedRun,
    pub trails: Trails,
    /// How its trials end (the set-up's when it started; a resumed run keeps it).
    pub env: EnvConfig,
}

/// The two simulated worlds of a run.
#[derive(Debug)]
pub struct Worlds {
    pub original: KheperaEnv,
    pub changed: KheperaEnv,
}

/// The magic number of a saved paper run (a network checkpoint has another).
const RUN_MAGIC: [u8; 8] = *b"TTH-PAPR";

impl PaperRun {
    /// A new run: the learner's senses are trained and it follows the teacher through `maze`.
    pub fn start(
        maze: MazeText,
        changed: MazeText,
        setup: &KheperaSetup,
        config: tth_rl::PhasesConfig,
        seed: u64,
    ) -> Result<Self, PaperError> {
        maze.parse()?;
        let senses = train_saved(seed, &setup.sim);
        Self::with_senses(maze, changed, setup, config, senses, seed)
    }

    /// A new run with senses trained before (or loaded): the learner follows the teacher
    /// through `maze`.
    pub fn with_senses(
        maze: MazeText,
        changed: MazeText,
        setup: &KheperaSetup,
        config: tth_rl::PhasesConfig,
        senses: SavedSenses,
        seed: u64,
    ) -> Result<Self, PaperError> {
        let grid = maze.parse()?;
        changed.parse()?;
        let apprenticeship = follow_teacher(&grid, setup, senses.senses, senses.report, seed)?;
        let run = tth_rl::PhasedRun::new(apprenticeship.demonstration(), config, seed);
        Ok(PaperRun {
            maze,
            changed,
            apprenticeship,
            run,
            trails: Trails::default(),
            env: setup.env,
        })
    }

    /// The simulated worlds the phases run in, perceiving with the trained senses and
    /// recording the robot's path for the pictures; trials end as the run's own
    /// [`EnvConfig`] says (the set-up's other parts are `setup`'s).
    pub fn worlds(&self, setup: &KheperaSetup) -> Result<Worlds, PaperError> {
        let setup = &KheperaSetup {
            env: self.env,
            ..setup.clone()
        };
        let senses = &self.apprenticeship.senses;
        let mut original = environment(&self.maze.parse()?, setup, senses);
        let mut changed = environment(&self.changed.parse()?, setup, senses);
        original.record = true;
        changed.record = true;
        Ok(Worlds { original, changed })
    }

    /// Runs the next phase and records where the robot went; `None` when all are done.
    pub fn advance(&mut self, worlds: &mut Worlds) -> Result<Option<tth_rl::Phase>, PaperError> {
        use tth_rl::Phase;
        let Some(phase) = self.run.next_phase() else {
            return Ok(None);
        };
        self.run
            .advance(&mut worlds.original, &mut worlds.changed)
            .map_err(|e| PaperError::Phase {
                phase: phase.name(),
                reason: e.to_string(),
            })?;
        let trail = |env: &KheperaEnv| {
            env.world()
                .map(|w| w.robots[0].trail.clone())
                .unwrap_or_default()
        };
        match phase {
            Phase::Imitation => self.trails.after_imitation = trail(&worlds.original),
            Phase::Bootstrap => self.trails.after_bootstrap = trail(&worlds.original),
            Phase::Adaptation => {
                self.trails.after_adaptation = trail(&worlds.changed);
                if let Some((points, decisions)) = worlds.changed.detour() {
                    self.trails.adaptation_detour = points.to_vec();
                    self.trails.detour_decisions = decisions;
                }
                self.trails.original_check = trail(&worlds.original);
            }
        }
        Ok(Some(phase))
    }

    /// The run as bytes: the project's checkpoint frame (magic, version, checksum) around it.
    pub fn to_bytes(&self) -> Result<Vec<u8>, PaperError> {
        Ok(tth_core::envelope::seal(&RUN_MAGIC, self)?)
    }

    /// A run saved by [`to_bytes`](PaperRun::to_bytes).
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, PaperError> {
        Ok(tth_core::envelope::open(&RUN_MAGIC, bytes)?)
    }
}

/// The whole paper in the simulator for `seed` on the given mazes, without files, the senses
/// trained with `seed` too: what the seed tables run.
pub fn run_paper(
    maze: MazeText,
    changed: MazeText,
    setup: &KheperaSetup,
    seed: u64,
) -> Result<PaperRun, PaperError> {
    PaperRun::start(maze, changed, setup, tth_rl::PhasesConfig::default(), seed)?.finish(setup)
}

impl PaperRun {
    /// Runs every phase not done yet.
    pub fn finish(mut self, setup: &KheperaSetup) -> Result<Self, PaperError> {
        let mut worlds = self.worlds(setup)?;
        while self.advance(&mut worlds)?.is_some() {}
        Ok(self)
    }
}
