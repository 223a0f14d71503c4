//! What a finished run leaves: one [`RunRecord`], one JSON line of `runs.jsonl`. Everything the
//! report computes comes from these records alone.

use crate::plan::RunEntry;
use serde::{Deserialize, Serialize};
use tth_maze::TrialRule;
use tth_maze::{AddedAction, AddedSense, Aliasing};

/// The version of the record format; a reader refuses records of a newer one.
pub const RECORD_FORMAT: u32 = 1;

/// Which program made a record.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Versions {
    /// The `tth` workspace version.
    pub tth: String,
    /// [`RECORD_FORMAT`] when written.
    pub record: u32,
}

impl Versions {
    pub fn current() -> Versions {
        Versions {
            tth: env!("CARGO_PKG_VERSION").to_string(),
            record: RECORD_FORMAT,
        }
    }
}

/// The rule of records written before they named theirs.
fn no_progress() -> TrialRule {
    TrialRule::NoProgress
}

/// One trial, as `[decisions, reward, high-level units after it, largest TD error]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrialRow(pub usize, pub f64, pub usize, pub f64);

impl TrialRow {
    pub fn solved(&self) -> bool {
        self.1 > 0.0
    }
}

/// A stage's trials: a summary always, and every trial's row when the plan keeps them
/// (`keep_trials`, on by default; a big plan of learners from scratch, 20,000 trials a task,
/// turns it off to keep its records small).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trials {
    /// How many trials.
    pub count: usize,
    /// Decisions over all of them.
    pub decisions: usize,
    /// The (1-based) trials that earned reward.
    pub rewarded: Vec<usize>,
    /// `[trial, units]` after the first trial and after each trial that changed them.
    pub units: Vec<(usize, usize)>,
    /// The largest TD error of the last trial.
    pub last_error: f64,
    /// Every trial, if kept.
    pub rows: Option<Vec<TrialRow>>,
    /// How many trials ended each way (`stop_rewarded`, `collision`, ...: the environment's
    /// word, else the learner's loop's, as `tth paper --json` names them).
    #[serde(default)]
    pub endings: std::collections::BTreeMap<String, usize>,
    /// How each trial ended, beside `rows` (kept when they are).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ends: Option<Vec<String>>,
}

impl Trials {
    /// No trials yet; `keep`: keep every row.
    pub fn new(keep: bool) -> Trials {
        Trials {
            rows: keep.then(Vec::new),
            ends: keep.then(Vec::new),
            ..Trials::default()
        }
    }

    /// Adds the next trial, which ended as `end` says.
    pub fn push(&mut self, row: TrialRow, end: &str) {
        *self.endings.entry(end.to_string()).or_default() += 1;
        if let Some(ends) = &mut self.ends {
            ends.push(end.to_string());
        }
        self.count += 1;
        self.decisions += row.0;
        if row.solved() {
            self.rewarded.push(self.count);
        }
        if self.units.last().is_none_or(|&(_, u)| u != row.2) {
            self.units.push((self.count, row.2));
        }
        self.last_error = row.3;
        if let Some(rows) = &mut self.rows {
            rows.push(row);
        }
    }
}

/// Imitation of a task's demonstration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ImitationRecord {
    pub epochs: u64,
    pub converged: bool,
    pub units: usize,
}

/// The paper's bootstrapping after imitation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BootstrapRecord {
    pub trials: Trials,
    /// The trial after which the utilities had converged.
    pub converged_at: Option<usize>,
}

/// How a learner learned one task of its sequence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageRecord {
    /// The task's place in the sequence (0: the first).
    pub task: usize,
    pub imitation: Option<ImitationRecord>,
    pub bootstrap: Option<BootstrapRecord>,
    /// The learner's own trials on this task (after imitation and bootstrapping, if any).
    pub trials: Trials,
    /// Trials after which the greedy policy first solved the task (0: before any).
    pub solved_at: Option<usize>,
    /// Trials after which the greedy path was solved with every TD error below tolerance.
    pub converged_at: Option<usize>,
    /// Trials the task took to learn by the learner's criterion: bootstrapping's trials to
    /// convergence where bootstrapping was the stage, else `solved_at` or `converged_at`; 0 for
    /// a task learned by imitation alone. `None`: not learned within the budget.
    pub trials_to_learn: Option<usize>,
    /// The greedy policy solves the task at the end of the stage: earns the reward with no
    /// tie for the best utility broken on the way.
    pub learned: bool,
    /// The tied decisions of the greedy path at the end of the stage, if it earned the
    /// reward (0 if it did not): more than 0 with `learned` false is a path that reached the
    /// goal only through ties broken at random. 0 in records from before it was kept.
    #[serde(default)]
    pub tied_decisions: usize,
    /// The greedy checks of the stage's trials (before the first trial and after each) that
    /// earned the reward only through a tie, so were not counted as solved (the Python
    /// peers' `lucky_checks`). 0 in records from before it was kept.
    #[serde(default)]
    pub lucky_checks: usize,
    /// Episodes of the task the learner ran at the stage's end to cut its solved path's
    /// detours before keeping it (`continual-lifelong`, [`tth_rl::continual::shortest_way`]):
    /// trials beside `trials`. Left out of the record when 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub shortcut_trials: usize,
    /// Episodes of the task the continual learner ran during the stage to cut its successes'
    /// detours before replaying them into LTM ([`tth_rl::continual::ReplayReport`]'s
    /// `shortcut_trials`, summed): trials beside `trials`. Left out of the record when 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub detour_trials: usize,
    /// High-level units at the end of the stage (LTM's for the continual learner).
    pub units: usize,
    /// Units the network that decides (LTM for the continual learner) was refused by its cap
    /// (its growth settings' `max_units` or `max_height`) from the run's start to the
    /// stage's end: the engine's count. Left out of the record when 0 (and 0 in records from
    /// before it was kept), so records of runs that never met a cap are as they were.
    #[serde(default, skip_serializing_if = "is_zero_u64")]
    pub refused_growth: u64,
    /// The utility of the action chosen at each decision of the greedy path at the end (the
    /// numbers of the paper's Figs. 3 and 6; empty for tabular learners).
    pub utilities: Vec<f64>,
    /// Successful trials replayed into LTM during the stage (the continual learner).
    pub replays: usize,
    pub seconds: f64,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

fn is_zero_u64(n: &u64) -> bool {
    *n == 0
}

/// A finished run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub id: String,
    /// The hash of the plan the run belongs to.
    pub plan: String,
    pub entry: RunEntry,
    pub versions: Versions,
    /// How the run's trials ended (`paper`, `no-progress`): the entry's rule, said in so many
    /// words (records before the field are `no-progress`'s).
    #[serde(default = "no_progress")]
    pub trial_rule: TrialRule,
    /// Whether the learner, before learning anything, solves each task (the baseline `b_i` of
    /// forward transfer).
    pub initial: Vec<bool>,
    pub stages: Vec<StageRecord>,
    /// `solved[j][i]`: after learning task `j`, the greedy policy solves task `i` (every task,
    /// later ones included: the accuracy matrix `R_{j,i}` of the report).
    pub solved: Vec<Vec<bool>>,
    /// `tied[j][i]`: the tied decisions of the greedy path checked for `solved[j][i]`, if it
    /// earned the reward (0 if it did not); a path through a tie is not solved, so more than
    /// 0 where `solved[j][i]` is false is a goal reached only through ties. Empty in records
    /// from before it was kept (whose `solved` counted such a path as solved).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tied: Vec<Vec<usize>>,
    /// `relearn[j][i]` for `i < j` (when the plan asks): trials a copy of the learner needed
    /// after task `j` to solve task `i` again; 0 if still solved, `null` if not within the
    /// budget.
    pub relearn: Option<Vec<Vec<Option<usize>>>>,
    /// Relearnings stopped by an error (numerical trouble on the copy, a lost teacher): each
    /// counts as not relearned (`null` in `relearn`) and its message is kept here; the run
    /// itself goes on, the copy being thrown away.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub relearn_errors: Vec<String>,
    /// Whether one network that sees the events can solve every task of the sequence (the
    /// grid's optimal paths, `tth maze check A B ...`), and the first conflict if not; the
    /// report never pools solvable and aliased sequences. `None`: a record from before it was
    /// kept, or a maze without a way to its goal.
    #[serde(default)]
    pub aliasing: Option<Aliasing>,
    /// `fewest_units[j]`: the fewest high-level units found for one network that fits the
    /// exact utilities of tasks `0..=j` learned in turn (`tth_maze::fewest_for_mazes` on the
    /// grids' optimal paths; an upper bound on the true minimum), `null` where none fitted
    /// (an aliased set among them). Absent in records from before it was kept.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fewest_units: Option<Vec<Option<usize>>>,
    /// The behaviour gained in mid-life, if the plan asked for one: the check that it kept
    /// every earlier path, and how the paths at the end use it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_action: Option<AddedActionRecord>,
    /// The sensation gained in mid-life at the first conflict, if the plan asked for one and
    /// a task conflicted: the check that it kept every earlier path, and whether the tasks are
    /// solvable with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_sense: Option<AddedSenseRecord>,
    /// Why the run stopped before its last task (numerical trouble, a lost teacher), if it did.
    pub error: Option<String>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
}

/// What gaining a behaviour in mid-life did to a run. A path that changed is the run's error
/// (`error`), so a record with this object and no error kept every earlier path to the bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AddedActionRecord {
    pub action: AddedAction,
    /// The task it joined before (0-based).
    pub before: usize,
    /// Its output index (0-based; the paper's four are 0-3).
    pub output: usize,
    /// The greedy paths of tasks `0..before` compared before and after it joined: every
    /// decision, reward and old utility the same to the bit, its utility below the chosen one.
    pub paths_checked: usize,
    pub decisions_checked: usize,
    /// Per task, the decisions of the greedy path after the last task that take it.
    pub uses: Vec<usize>,
}

/// What gaining a sensation in mid-life did to a run. A path that changed is the run's error
/// (`error`), so a record with this object and no error kept every earlier path to the bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AddedSenseRecord {
    pub sense: AddedSense,
    /// The task it joined before (0-based): the first whose demonstration conflicts with an
    /// earlier task's.
    pub before: usize,
    /// That earlier task, and the decision of the conflict (0-based).
    pub conflict_with: usize,
    pub decision: usize,
    /// Its first input column (0-based; the paper's four sensations are 0-3) and its columns.
    pub first_column: usize,
    pub columns: usize,
    /// The earlier tasks' greedy paths checked unchanged, their decisions, and the solved
    /// ones kept as the successes LTM replays.
    pub paths_checked: usize,
    pub decisions_checked: usize,
    pub paths_kept: usize,
    /// Whether one network perceiving with the sense can solve every task of the sequence
    /// (the grid checker on the optimal paths with the sense's columns).
    pub solvable_with_sense: bool,
}

impl RunRecord {
    /// Every task learned in its stage, and every task still solved at the end.
    pub fn success(&self) -> bool {
        self.error.is_none() && self.learned_all() && self.retained_all()
    }

    /// Every task's stage ended with the task solved (and no stage is missing).
    pub fn learned_all(&self) -> bool {
        self.stages.len() == self.entry.tasks.len() && self.stages.iter().all(|s| s.learned)
    }

    /// After the last stage, every task is solved.
    pub fn retained_all(&self) -> bool {
        self.stages.len() == self.entry.tasks.len()
            && self.solved.last().is_some_and(|row| row.iter().all(|&s| s))
    }

    /// The record as one line of `runs.jsonl`, newline included, checked to read back. JSON
    /// has no NaN or infinity (serde writes them as `null`, which no reader takes back): a
    /// record holding one (a diverged TD error, a utility) would poison every later read of
    /// the folder. It is replaced by the run's record without its stages and results, its
    /// error saying why, which reads back; if even that does not (a non-finite number in
    /// the entry itself), the error says so and nothing is written.
    pub fn to_line(&self) -> Result<Vec<u8>, String> {
        let encode = |r: &RunRecord| -> Result<Vec<u8>, String> {
            let mut line = serde_json::to_vec(r).map_err(|e| e.to_string())?;
            serde_json::from_slice::<RunRecord>(&line).map_err(|e| e.to_string())?;
            line.push(b'\n');
            Ok(line)
        };
        match encode(self) {
            Ok(line) => Ok(line),
            Err(why) => {
                let mut stripped = RunRecord {
                    stages: Vec::new(),
                    solved: Vec::new(),
                    tied: Vec::new(),
                    relearn: None,
                    relearn_errors: Vec::new(),
                    error: Some(format!(
                        "the record would not read back ({why}: a non-finite number); {}",
                        self.error
                            .as_deref()
                            .unwrap_or("the run ended without an error")
                    )),
                    ..self.clone()
                };
                if !stripped.seconds.is_finite() {
                    stripped.seconds = 0.0;
                }
                encode(&stripped)
                    .map_err(|e| format!("run {}: its record would not read back: {e}", self.id))
            }
        }
    }

    /// The units at the end of the last stage less the fewest found for all its tasks, if the
    /// run finished every stage and a fewest was found.
    pub fn units_excess(&self) -> Option<i64> {
        if self.stages.len() != self.entry.tasks.len() {
            return None;
        }
        let fewest = (*self
            .fewest_units
            .as_ref()?
            .get(self.stages.len().checked_sub(1)?)?)?;
        Some(self.stages.last()?.units as i64 - fewest as i64)
    }

    /// Which of the report's classes the run's sequence is in: `solvable`, `aliased`, or
    /// `unknown` (no verdict recorded).
    pub fn solvability(&self) -> &'static str {
        match &self.aliasing {
            Some(a) if a.solvable => "solvable",
            Some(_) => "aliased",
            None => "unknown",
        }
    }

    /// The record with every wall-clock time set to zero: what two runs of the same entry
    /// must agree on.
    pub fn without_times(&self) -> RunRecord {
        let mut r = self.clone();
        r.seconds = 0.0;
        for s in &mut r.stages {
            s.seconds = 0.0;
        }
        r
    }
}
