//! The paper's three phases with a sensation added in mid-life where a conflict is found, on
//! any world that can gain the sense ([`GainsSense`]: the grid's [`GridEnv`], the simulator's
//! `KheperaEnv`): what `tth paper --add-sense` runs in either. After bootstrapping on the
//! original, the teacher's demonstration there and the changed maze's are compared
//! (`Demonstration::conflict_with`, the checker's rule); where they conflict, the sense joins
//! the network as a new input ([`tth_rl::sensation`]) before adaptation, the original's
//! learned greedy path is checked unchanged to the bit, and the lesson LTM keeps is that path
//! as the robot now perceives it. Where they do not conflict, nothing is added and the run is
//! the paper's. One runner for both worlds, so that the grid's run and the simulator's differ
//! only in the world and where the demonstrations come from.

use crate::env::GridEnv;
use crate::grid::Maze;
use crate::sense::{AddedSense, solvable_with};
use serde::Serialize;
use tth_rl::env::{Environment, Episode};
use tth_rl::imitation::Demonstration;
use tth_rl::phases::{
    PhasesConfig, PhasesOutcome, adaptation_phase, bootstrap_phase, imitation_phase,
};
use tth_rl::report::PaperReport;
use tth_rl::rollout::greedy_rollout;
use tth_rl::sensation::{add_input_columns, stored_path, unchanged_inputs};
use tth_rl::{Phase, RlError, Rollout};

/// A world that can gain a sensation in mid-life: its first observation column back.
pub trait GainsSense: Environment {
    fn gain_sense(&mut self, sense: AddedSense) -> usize;

    /// `self` with `senses` added, in order (a world built with its senses, as a plan or a
    /// test asks for it).
    fn with_senses(mut self, senses: &[AddedSense]) -> Self
    where
        Self: Sized,
    {
        for &s in senses {
            self.gain_sense(s);
        }
        self
    }
}

impl GainsSense for GridEnv {
    fn gain_sense(&mut self, sense: AddedSense) -> usize {
        self.add_sense(sense)
    }
}

/// The report of the sense's part (the `added_sense` object of `tth paper`'s JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AddedSenseReport {
    /// The sense (`corridor_length`).
    pub sense: String,
    /// The first decision (1-based) at which the changed maze's demonstration parts from the
    /// original's after the same events, if they conflict.
    pub conflict_at: Option<usize>,
    /// Whether the sense joined (only at a conflict).
    pub added: bool,
    /// Its first input column (0-based; the paper's four sensations are 0-3) and its columns.
    pub first_column: Option<usize>,
    pub columns: usize,
    /// The learned greedy paths checked unchanged to the bit (the original's), and their
    /// decisions.
    pub paths_checked: usize,
    pub decisions_checked: usize,
    /// Whether one network that sees the events and the sense can solve both mazes (the
    /// checker on the grids, [`solvable_with`]).
    pub solvable_with_sense: bool,
    /// Whether both mazes are solved at the end (the changed one, then the original).
    pub changed_solved: bool,
    pub original_solved: bool,
}

/// The paper's run with the sense: what `tth paper --add-sense` prints
/// ([`PaperWithSense::text`]) and writes ([`PaperWithSense::json`]).
#[derive(Debug, Clone)]
pub struct PaperWithSense {
    pub outcome: PhasesOutcome,
    /// The paper's report (the caller may name the preset in it).
    pub report: PaperReport,
    pub summary: AddedSenseReport,
}

#[derive(Debug, Serialize)]
struct PaperWithSenseJson<'a> {
    #[serde(flatten)]
    paper: &'a PaperReport,
    added_sense: &'a AddedSenseReport,
}

impl PaperWithSense {
    /// The paper's tables, then the sense's section.
    pub fn text(&self) -> String {
        PaperReport::text(&self.outcome, &self.report) + &self.summary.text()
    }

    /// The report as `--json` writes it.
    pub fn json(&self) -> serde_json::Result<String> {
        serde_json::to_string_pretty(&PaperWithSenseJson {
            paper: &self.report,
            added_sense: &self.summary,
        })
    }
}

/// What the sensed run starts from: the two worlds (without the sense), the teacher's
/// demonstration on the original (what imitation learns) and the changed maze's (what the
/// conflict is looked for in), and the two mazes' grids (for the checker).
#[derive(Debug)]
pub struct SensedStart<'a, E> {
    pub original: E,
    pub changed: E,
    pub demo: &'a Demonstration,
    pub changed_demo: &'a Demonstration,
    pub mazes: (&'a Maze, &'a Maze),
}

/// The paper's three phases from `start`, with `sense` added before adaptation if the two
/// demonstrations conflict. An error names the phase it stopped in (the check of the
/// original's path is adaptation's).
pub fn phases_with_sense<E: GainsSense>(
    start: SensedStart<'_, E>,
    sense: AddedSense,
    config: &PhasesConfig,
    seed: u64,
) -> Result<(PhasesOutcome, AddedSenseReport), (Phase, RlError)> {
    let SensedStart {
        original: mut a,
        changed: mut b,
        demo,
        ..
    } = start;
    let conflict = demo.conflict_with(start.changed_demo);
    let in_phase = |p: Phase| move |e: RlError| (p, e);
    let (mut net, imitation) = imitation_phase(&mut a, demo, config)
        .and_then(|(net, done)| done.require_converged().map(|()| (net, done)))
        .map_err(in_phase(Phase::Imitation))?;
    let bootstrap = (|| {
        net.set_growth(config.utilities_growth.clone())?;
        bootstrap_phase(net, &mut a, demo, &config.bootstrap, seed)
    })()
    .map_err(in_phase(Phase::Bootstrap))?;
    let (mut net, bootstrap) = bootstrap;
    let mut lesson = bootstrap.lesson(demo);
    let (original, changed) = start.mazes;
    let mut summary = AddedSenseReport {
        sense: sense.name().to_string(),
        conflict_at: conflict.map(|k| k + 1),
        added: conflict.is_some(),
        first_column: None,
        columns: sense.columns(),
        paths_checked: 0,
        decisions_checked: 0,
        solvable_with_sense: solvable_with(&[original.clone(), changed.clone()], &[sense])
            == Ok(true),
        changed_solved: false,
        original_solved: false,
    };
    let adaptation = (|| {
        if conflict.is_some() {
            let max_steps = config.continual.q.max_steps;
            let before = greedy_rollout(&net, &mut a, Episode::default(), max_steps)?;
            summary.first_column = Some(add_input_columns(&mut net, sense.columns()));
            a.gain_sense(sense);
            b.gain_sense(sense);
            let now = greedy_rollout(&net, &mut a, Episode::default(), max_steps)?;
            let now = checked_path(&before, now, sense)?;
            (summary.paths_checked, summary.decisions_checked) = (1, now.rows.len());
            // The lesson was perceived without the sense: LTM keeps the same decisions as the
            // robot now perceives them.
            if lesson.is_some() && now.solved() {
                lesson = Some(stored_path(&now));
            }
        }
        adaptation_phase(net, &mut b, &mut [&mut a], lesson, config, seed)
    })()
    .map_err(in_phase(Phase::Adaptation))?;
    summary.changed_solved = adaptation.rollout.solved();
    summary.original_solved = adaptation.solves_earlier.first() == Some(&true);
    let outcome = PhasesOutcome {
        seed,
        imitation,
        bootstrap,
        adaptation,
    };
    Ok((outcome, summary))
}

/// The original's greedy path before and after the sense joined `net`, checked the same to the
/// bit: the path with the sense, or an error naming the first difference.
fn checked_path(before: &Rollout, after: Rollout, sense: AddedSense) -> tth_rl::Result<Rollout> {
    unchanged_inputs(before, &after).map_err(|why| {
        RlError::NotConverged(format!(
            "adding {sense} changed the original's learned greedy path: {why}"
        ))
    })?;
    Ok(after)
}

impl AddedSenseReport {
    /// The section `tth paper` prints after the paper's tables.
    pub fn text(&self) -> String {
        let yes = |b: bool| if b { "yes" } else { "NO" };
        let Some(k) = self.conflict_at else {
            return format!(
                "\nMid-life: {} not added: the changed maze's demonstration does not conflict \
                 with the original's (one network on the events can solve both)\n",
                self.sense
            );
        };
        format!(
            "\nMid-life: the demonstrations conflict at decision {k}; {} added before adaptation \
             (input {}, weights 0); {} learned greedy path ({} decisions) unchanged to the bit\n\
             solvable with it (the checker): {}; changed solved: {}, original still solved: {}\n",
            self.sense,
            self.first_column.map_or(0, |c| c + 1),
            self.paths_checked,
            self.decisions_checked,
            yes(self.solvable_with_sense),
            yes(self.changed_solved),
            yes(self.original_solved),
        )
    }
}
