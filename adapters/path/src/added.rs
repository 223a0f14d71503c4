//! The paper's run on the maze grids, then a behaviour added in mid-life: what
//! `tth paper --env abstract --add-action turn-back` runs. After adaptation, the new action
//! joins both memories ([`tth_rl::midlife`]); the greedy paths on the original and the changed
//! maze are checked unchanged to the bit; then a third maze (by default
//! `mazes/fig1-back.maze`, whose way begins behind the robot) is learned with it.

use super::paper::{run_paper_on_grid, sensation_name};
use serde::Serialize;
use tth_maze::rule::TrialRule;
use tth_maze::{AddedAction, GridEnv, Maze, Timing};
use tth_rl::env::{Environment, Episode};
use tth_rl::midlife::{AddedActionOutcome, add_action_phase};
use tth_rl::phases::{PhasesConfig, PhasesOutcome};
use tth_rl::report::{NamedEvent, PaperReport};
use tth_rl::{Learner, Rollout};

/// The report of the mid-life stage (the `added_action` object of `tth paper`'s JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AddedActionReport {
    /// The behaviour added (`turn_back`).
    pub action: String,
    /// Its output index (0-based; the paper's four are 0-3).
    pub output: usize,
    /// The learned greedy paths checked unchanged to the bit (the original's, the changed
    /// maze's), and their decisions.
    pub paths_checked: usize,
    pub decisions_checked: usize,
    /// The maze learned after.
    pub maze: String,
    /// Trials on it: until LTM's greedy path solved it, or all of them.
    pub trials: usize,
    pub solved: bool,
    /// Decisions of its greedy path that take the new action.
    pub uses_added: usize,
    /// Its greedy path's events and utilities.
    pub events: Vec<NamedEvent>,
    pub outputs: Vec<Vec<f64>>,
    /// LTM's high-level units at the end.
    pub high_level_units: usize,
    /// Whether the original and the changed maze are still solved afterwards.
    pub solves_earlier: Vec<bool>,
}

/// The paper's run on the grids, then the mid-life stage: what `tth paper --add-action` prints
/// ([`PaperThenAdded::text`]) and writes ([`PaperThenAdded::json`]).
#[derive(Debug, Clone)]
pub struct PaperThenAdded {
    pub outcome: PhasesOutcome,
    /// The paper's report (the caller may name the preset and the rule in it).
    pub report: PaperReport,
    pub added: AddedActionOutcome,
    pub summary: AddedActionReport,
}

/// The JSON of [`PaperThenAdded`]: the paper's report with an `added_action` object.
#[derive(Debug, Serialize)]
struct PaperThenAddedJson<'a> {
    #[serde(flatten)]
    paper: &'a PaperReport,
    added_action: &'a AddedActionReport,
}

impl PaperThenAdded {
    /// The paper's tables, then the mid-life stage's section and its greedy path's table.
    pub fn text(&self) -> String {
        PaperReport::text(&self.outcome, &self.report) + &self.summary.text(&self.added.rollout)
    }

    /// The report as `--json` writes it.
    pub fn json(&self) -> serde_json::Result<String> {
        serde_json::to_string_pretty(&PaperThenAddedJson {
            paper: &self.report,
            added_action: &self.summary,
        })
    }
}

/// The paper's run on `original` and `changed` under `rule`, then `action` added and `then`
/// learned with it (at most the adaptation phase's trials). `None` if the original has no
/// way to a goal.
#[allow(clippy::too_many_arguments)]
pub fn run_paper_then_add_action(
    original: &Maze,
    changed: &Maze,
    then: &Maze,
    action: AddedAction,
    rule: TrialRule,
    timing: Timing,
    config: &PhasesConfig,
    seed: u64,
) -> tth_rl::Result<Option<PaperThenAdded>> {
    let Some((outcome, report)) = run_paper_on_grid(original, changed, rule, timing, config, seed)?
    else {
        return Ok(None);
    };
    let max_steps = config.continual.q.max_steps;
    let learner = outcome.adaptation.learner.clone();
    let mut envs = [original, changed].map(|m| GridEnv::new(m.clone(), rule, timing));
    let before = envs
        .iter_mut()
        .map(|env| learner.greedy(env, Episode::default(), max_steps))
        .collect::<tth_rl::Result<Vec<Rollout>>>()?;
    let [mut a, mut b] = envs.map(|env| env.with_actions(&[action]));
    let mut next = GridEnv::new(then.clone(), rule, timing).with_actions(&[action]);
    let added = add_action_phase(
        learner,
        &before,
        &mut [&mut a, &mut b],
        &mut next,
        config.adaptation_max_trials,
        max_steps,
        seed,
    )?;
    let summary = AddedActionReport::new(&added, action, then, &next.action_names());
    Ok(Some(PaperThenAdded {
        outcome,
        report,
        added,
        summary,
    }))
}

impl AddedActionReport {
    /// The report of `added` (`action` added, then `then` learned; `names` its actions).
    fn new(added: &AddedActionOutcome, action: AddedAction, then: &Maze, names: &[String]) -> Self {
        AddedActionReport {
            action: action.name().to_string(),
            output: added.action,
            paths_checked: added.paths_checked,
            decisions_checked: added.decisions_checked,
            maze: then.name.clone(),
            trials: added.solved_at.unwrap_or(added.log.len()),
            solved: added.solved_at.is_some(),
            uses_added: added.uses_added,
            events: added
                .rollout
                .rows
                .iter()
                .map(|r| NamedEvent {
                    sensation: sensation_name(&r.input),
                    action: names
                        .get(r.action)
                        .cloned()
                        .unwrap_or_else(|| format!("action {}", r.action)),
                })
                .collect(),
            outputs: added.rollout.outputs(),
            high_level_units: added.learner.ltm().high_level_units(),
            solves_earlier: added.solves_earlier.clone(),
        }
    }
}

impl AddedActionReport {
    /// The section `tth paper` prints after the paper's tables.
    pub fn text(&self, rollout: &Rollout) -> String {
        let yes = |b: bool| if b { "yes" } else { "NO" };
        let mut s = format!(
            "\nMid-life: action {} added (output {}, utility {} on every sensation until it \
             learns); {} learned greedy paths ({} decisions) unchanged to the bit\n\
             {} learned with it: {} trials, solved {}, {} high-level units, {} taken {} times; \
             original still solved: {}, changed still solved: {}\n",
            self.action,
            self.output + 1,
            tth_rl::midlife::ADDED_START_UTILITY,
            self.paths_checked,
            self.decisions_checked,
            self.maze,
            self.trials,
            self.solved,
            self.high_level_units,
            self.action,
            self.uses_added,
            yes(self.solves_earlier.first().copied().unwrap_or(false)),
            yes(self.solves_earlier.get(1).copied().unwrap_or(false)),
        );
        s.push_str(&rollout.paper_table());
        s
    }
}
