//! `tth paper --env khepera`: the paper in the simulator, one phase at a time, with a
//! checkpoint after each phase so that `--resume DIR` continues from the last one finished and
//! ends exactly as an uninterrupted run would.

use crate::cmd::CliError;
use crate::fsio::{read_bytes, write_atomic};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use tth_adapters::khepera::env::KheperaEnv;
use tth_adapters::khepera::paper::{Apprenticeship, KheperaSetup, apprentice, environment};
use tth_adapters::maze::{Maze, parse_maze, plan};
use tth_core::envelope;
use tth_rl::{Phase, PhasedRun, PhasesConfig};

/// The shipped mazes, built in so that `tth paper` runs from any directory.
pub const FIG1_MAZE: &str = include_str!("../mazes/fig1.maze");
pub const FIG5_MAZE: &str = include_str!("../mazes/fig5.maze");

/// A maze and where it came from (for messages).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MazeSource {
    pub name: String,
    pub text: String,
}

impl MazeSource {
    pub fn builtin(name: &str, text: &str) -> Self {
        MazeSource {
            name: name.to_string(),
            text: text.to_string(),
        }
    }

    pub fn file(path: &Path) -> Result<Self, CliError> {
        Ok(MazeSource {
            name: path.display().to_string(),
            text: crate::fsio::read_text(path)?,
        })
    }

    /// The parsed maze, which must have a way from the start to a goal.
    pub fn parse(&self) -> Result<Maze, CliError> {
        let maze =
            parse_maze(&self.text).map_err(|e| CliError::BadInput(format!("{}:{e}", self.name)))?;
        if plan(&maze).is_none() {
            return Err(CliError::BadInput(format!(
                "{}: no way from the start to a goal",
                self.name
            )));
        }
        Ok(maze)
    }
}

/// Where the learner went, drawn in the pictures: recorded after each phase.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trails {
    /// The learner's greedy path in the original maze after imitation and after bootstrapping.
    pub after_imitation: Vec<(f64, f64)>,
    pub after_bootstrap: Vec<(f64, f64)>,
    /// LTM's greedy path in the changed maze, and the check in the original one.
    pub after_adaptation: Vec<(f64, f64)>,
    pub original_check: Vec<(f64, f64)>,
}

/// Everything a simulated run holds, saved after each phase.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PaperState {
    pub maze: MazeSource,
    pub changed: MazeSource,
    pub apprenticeship: Apprenticeship,
    pub run: PhasedRun,
    pub trails: Trails,
}

/// The magic number of a paper checkpoint (a network checkpoint has another).
const MAGIC: [u8; 8] = *b"TTH-PAPR";

/// The checkpoint file of `phase` in `dir`.
pub fn checkpoint_path(dir: &Path, phase: Phase) -> PathBuf {
    dir.join(format!("checkpoint-{}-{}.bin", phase.number(), phase.name()))
}

/// Reads the checkpoint of the latest phase finished in `dir`.
pub fn load_latest(dir: &Path) -> Result<PaperState, CliError> {
    for phase in Phase::ALL.iter().rev() {
        let path = checkpoint_path(dir, *phase);
        if path.exists() {
            let bytes = read_bytes(&path)?;
            return envelope::open(&MAGIC, &bytes)
                .map_err(|e| CliError::BadInput(format!("{}: {e}", path.display())));
        }
    }
    Err(CliError::BadInput(format!(
        "{}: no checkpoint to resume from (checkpoint-N-PHASE.bin, written by --out)",
        dir.display()
    )))
}

fn save(dir: &Path, phase: Phase, state: &PaperState) -> Result<(), CliError> {
    let bytes = envelope::seal(&MAGIC, state)
        .map_err(|e| CliError::Failure(format!("cannot encode the checkpoint: {e}")))?;
    write_atomic(&checkpoint_path(dir, phase), &bytes)
}

/// The two simulated worlds of a run.
pub struct Worlds {
    pub original: KheperaEnv,
    pub changed: KheperaEnv,
}

impl PaperState {
    /// A new run: the learner's senses are trained and it follows the teacher through `maze`.
    pub fn start(
        maze: MazeSource,
        changed: MazeSource,
        setup: &KheperaSetup,
        config: PhasesConfig,
        seed: u64,
    ) -> Result<Self, CliError> {
        let grid = maze.parse()?;
        changed.parse()?;
        let apprenticeship = apprentice(&grid, setup, seed).map_err(|e| {
            CliError::Failure(format!("imitation in the simulator failed: {e}"))
        })?;
        let run = PhasedRun::new(apprenticeship.demonstration(), config, seed);
        Ok(PaperState {
            maze,
            changed,
            apprenticeship,
            run,
            trails: Trails::default(),
        })
    }

    /// The simulated worlds the phases run in, perceiving with the trained senses.
    pub fn worlds(&self, setup: &KheperaSetup) -> Result<Worlds, CliError> {
        let senses = &self.apprenticeship.senses;
        let mut original = environment(&self.maze.parse()?, setup, senses);
        let mut changed = environment(&self.changed.parse()?, setup, senses);
        original.record = true;
        changed.record = true;
        Ok(Worlds { original, changed })
    }

    /// Runs the remaining phases, calling `before` as each starts, and saving a checkpoint in
    /// `dir` after each.
    pub fn finish(
        &mut self,
        worlds: &mut Worlds,
        dir: Option<&Path>,
        mut before: impl FnMut(Phase),
    ) -> Result<(), CliError> {
        while let Some(phase) = self.run.next_phase() {
            before(phase);
            self.run
                .advance(&mut worlds.original, &mut worlds.changed)
                .map_err(|e| CliError::Failure(format!("the {} phase failed: {e}", phase.name())))?;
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
                    self.trails.original_check = trail(&worlds.original);
                }
            }
            if let Some(dir) = dir {
                save(dir, phase, self)?;
            }
        }
        Ok(())
    }
}
