//! The paper's three phases on decision-level path tasks, with the paper's vocabulary: what
//! `tth paper --env abstract` runs. The Khepera simulator plugs into the same runner
//! ([`tth_rl::phases::run_phases`]) with its own environment and demonstration.

use super::env::PathEnv;
use super::task::PathTask;
use tth_maze::rule::TrialRule;
use tth_maze::vocab::{Action, Sensation};
use tth_maze::{GridEnv, Maze, Timing};
use tth_rl::phases::{PhasesConfig, PhasesOutcome, run_phases};
use tth_rl::report::{PaperReport, Vocabulary};

/// The name of a one-hot sensation vector (the largest component's), for tables and reports.
pub fn sensation_name(observation: &[f64]) -> String {
    let best = tth_rl::explore::argmax(observation);
    match Sensation::from_index(best) {
        Some(s) if observation[best] > 0.0 => s.name().to_string(),
        _ => "none".to_string(),
    }
}

/// The name of action `index`.
pub fn action_name(index: usize) -> String {
    Action::from_index(index).map_or_else(|| format!("action {index}"), |a| a.name().to_string())
}

/// The paper's vocabulary for reports.
pub fn vocabulary() -> Vocabulary<'static> {
    Vocabulary {
        observation: &sensation_name,
        action: &action_name,
    }
}

/// The three phases: imitate the teacher on `original`, bootstrap there, adapt to `changed`.
pub fn run_paper(
    original: &PathTask,
    changed: &PathTask,
    config: &PhasesConfig,
    seed: u64,
) -> tth_rl::Result<(PhasesOutcome, PaperReport)> {
    let demo = original.demonstration();
    let mut original_env = PathEnv::new(original.clone());
    let mut changed_env = PathEnv::new(changed.clone());
    let outcome = run_phases(&mut original_env, &demo, &mut changed_env, config, seed)?;
    let report = PaperReport::new(&outcome, &demo, "abstract", &vocabulary());
    Ok((outcome, report))
}

/// The three phases on the maze grids themselves ([`GridEnv`] under `rule`, moves timed by
/// `timing`): the teacher's demonstration is the original's optimal path, as in
/// [`run_paper`], but a wrong action is lived through as the rule says instead of ending the
/// trial. What `tth paper --env abstract` runs under the paper's rule.
pub fn run_paper_on_grid(
    original: &Maze,
    changed: &Maze,
    rule: TrialRule,
    timing: Timing,
    config: &PhasesConfig,
    seed: u64,
) -> tth_rl::Result<Option<(PhasesOutcome, PaperReport)>> {
    let Some(task) = PathTask::from_maze(original) else {
        return Ok(None);
    };
    let demo = task.demonstration();
    let mut original_env = GridEnv::new(original.clone(), rule, timing);
    let mut changed_env = GridEnv::new(changed.clone(), rule, timing);
    let outcome = run_phases(&mut original_env, &demo, &mut changed_env, config, seed)?;
    let mut report = PaperReport::new(&outcome, &demo, "abstract", &vocabulary());
    report.trial_rule = Some(rule.name().to_string());
    Ok(Some((outcome, report)))
}

#[cfg(test)]
#[path = "figures_tests.rs"]
mod figures_tests;
