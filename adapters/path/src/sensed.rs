//! The paper's run on the maze grids with a sensation added in mid-life when a conflict is
//! found: what `tth paper --env abstract --add-sense corridor_length` runs. The runner is
//! the grid's and the simulator's one ([`tth_maze::sensed_phases`]); here its worlds are the
//! grids and both demonstrations the grid planner's optimal paths.

use super::paper::vocabulary;
use super::task::PathTask;
use tth_maze::rule::TrialRule;
use tth_maze::sensed_phases::{SensedStart, phases_with_sense};
use tth_maze::{AddedSense, GridEnv, Maze, Timing};
use tth_rl::phases::PhasesConfig;
use tth_rl::report::PaperReport;

pub use tth_maze::sensed_phases::{AddedSenseReport, PaperWithSense};

/// The paper's three phases on `original` and `changed` under `rule`, with `sense` added
/// before adaptation if their demonstrations conflict. `None` if a maze has no way to a goal.
pub fn run_paper_with_sense(
    original: &Maze,
    changed: &Maze,
    sense: AddedSense,
    (rule, timing): (TrialRule, Timing),
    config: &PhasesConfig,
    seed: u64,
) -> tth_rl::Result<Option<PaperWithSense>> {
    let (Some(task), Some(changed_task)) =
        (PathTask::from_maze(original), PathTask::from_maze(changed))
    else {
        return Ok(None);
    };
    let demo = task.demonstration();
    let start = SensedStart {
        original: GridEnv::new(original.clone(), rule, timing),
        changed: GridEnv::new(changed.clone(), rule, timing),
        demo: &demo,
        changed_demo: &changed_task.demonstration(),
        mazes: (original, changed),
    };
    let (outcome, summary) = phases_with_sense(start, sense, config, seed).map_err(|(_, e)| e)?;
    let mut report = PaperReport::new(&outcome, &demo, "abstract", &vocabulary());
    report.trial_rule = Some(rule.name().to_string());
    Ok(Some(PaperWithSense {
        outcome,
        report,
        summary,
    }))
}
