//! The paper in the simulator with a sensation added in mid-life where a conflict is found:
//! what `tth paper --env khepera --add-sense corridor_length` runs. The runner is the grid's
//! ([`tth_maze::sensed_phases`]); here the worlds are the simulator's, the sense read from
//! the robot's odometry ([`crate::odometry_sense`]), the original's demonstration the events
//! the learner perceived behind the teacher (what imitation learns), and the changed maze's
//! the grid planner's optimal path (the paper shows no teacher in the changed maze; where the
//! lamps are perceived right, it is what the robot would perceive there).
//!
//! Not resumable: the phases run in one go (no checkpoints), a few seconds to a few minutes.

use super::env::KheperaEnv;
use super::paper::{KheperaSetup, MazeText, PaperError, environment, follow_teacher};
use super::senses::SavedSenses;
use tth_maze::AddedSense;
use tth_maze::fewest::demonstration;
use tth_maze::path_events;
use tth_maze::sensed_phases::{GainsSense, PaperWithSense, SensedStart, phases_with_sense};
use tth_rl::phases::PhasesConfig;
use tth_rl::report::{PaperFewest, PaperReport, Vocabulary};

impl GainsSense for KheperaEnv {
    fn gain_sense(&mut self, sense: AddedSense) -> usize {
        self.add_sense(sense)
    }
}

/// The paper's three phases in the simulator on `maze` and `changed`, the learner perceiving
/// with `senses` and following the teacher with `seed`, with `sense` added before adaptation
/// if the demonstrations conflict; the report named with `names`.
pub fn run_paper_with_sense(
    (maze, changed): (&MazeText, &MazeText),
    setup: &KheperaSetup,
    config: &PhasesConfig,
    (senses, sense): (SavedSenses, AddedSense),
    names: &Vocabulary,
    seed: u64,
) -> Result<PaperWithSense, PaperError> {
    let (grid, changed_grid) = (maze.parse()?, changed.parse()?);
    let planned = path_events(&changed_grid).ok_or(PaperError::Setup(
        super::paper::SetupError::NoPath(changed_grid.name.clone()),
    ))?;
    let taught = follow_teacher(&grid, setup, senses.senses, senses.report, seed)?;
    let demo = taught.demonstration();
    let changed_demo = demonstration(&planned);
    let start = SensedStart {
        original: environment(&grid, setup, &taught.senses),
        changed: environment(&changed_grid, setup, &taught.senses),
        demo: &demo,
        changed_demo: &changed_demo,
        mazes: (&grid, &changed_grid),
    };
    let (outcome, summary) =
        phases_with_sense(start, sense, config, seed).map_err(|(phase, e)| PaperError::Phase {
            phase: phase.name(),
            reason: e.to_string(),
        })?;
    let mut report = PaperReport::new(&outcome, &demo, "khepera", names);
    report.trial_rule = Some(setup.env.rule().map_or("custom", |r| r.name()).to_string());
    // Units against the fewest a network needs, as `tth paper --env khepera` reports them.
    report.fewest = Some(PaperFewest::of(&demo, &changed_demo));
    Ok(PaperWithSense {
        outcome,
        report,
        summary,
    })
}
