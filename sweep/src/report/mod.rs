//! The report of a folder of records, computed from the records alone: success with Wilson
//! intervals and trials and units by quartiles, per learner and maze kind and per number of
//! events; for sequences of two or more tasks the accuracy matrix, its relearning trials, and
//! the transfer measures of [`crate::stats`]. Sequences of different lengths (pairs, lifelong
//! sequences) are never pooled, and neither are solvable and aliased sequences (one network on
//! the events can, or cannot, solve every task: [`RunRecord::aliasing`]): every table is split
//! by that class, `unknown` for records that carry no verdict. [`Report::markdown`] ([`markdown`]) is the summary a paper can
//! cite; the `tth` binary draws the pictures from the same values.

// `Report::markdown` and its helpers (`markdown::rate_text`, ..): they build on this module,
// never the other way.
mod detours;
pub mod markdown;
mod refused;

pub use detours::DetourTrials;
use detours::detour_trials;
pub use refused::RefusedGrowth;
use refused::refused_growth;

use crate::record::RunRecord;
use crate::stats::{Mean, Quartiles, Transfer, quantile, transfer, wilson};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

/// `k` of `n`, with its Wilson interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rate {
    pub k: usize,
    pub n: usize,
    pub low: f64,
    pub high: f64,
}

impl Rate {
    pub fn of(k: usize, n: usize) -> Rate {
        let (low, high) = wilson(k, n);
        Rate { k, n, low, high }
    }

    pub fn share(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            self.k as f64 / self.n as f64
        }
    }
}

/// One learner on one kind of maze (`kind` "all": every kind), sequences of `tasks` tasks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Group {
    pub learner: String,
    pub kind: String,
    pub tasks: usize,
    /// `solvable`, `aliased` or `unknown` ([`RunRecord::solvability`]).
    pub solvable: String,
    pub runs: usize,
    /// Every task learned in its turn and every task still solved at the end.
    pub success: Rate,
    pub learned: Rate,
    pub retained: Rate,
    /// Of the runs that learned every task in its turn, those that still solve every task at
    /// the end: old behaviour kept while new was added.
    pub kept_of_learned: Rate,
    /// Trials to learn the first task (unsolved: infinite).
    pub first_trials: Option<Quartiles>,
    /// Trials to learn each later task, all later tasks pooled.
    pub later_trials: Option<Quartiles>,
    /// High-level units at the end.
    pub units: Option<Quartiles>,
    /// Runs stopped by an error.
    pub errors: usize,
    /// Units against the fewest, by stage (absent in reports from before it was kept).
    #[serde(default)]
    pub vs_fewest: Option<VsFewest>,
}

/// Success of one learner at one number of events, sequences of `tasks` tasks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ByEvents {
    pub learner: String,
    pub tasks: usize,
    pub solvable: String,
    pub events: usize,
    pub success: Rate,
    /// Units against the fewest ([`RunRecord::units_excess`]), over the runs that finished
    /// every stage and have a fewest (absent in reports from before it was kept).
    #[serde(default)]
    pub vs_fewest: Option<VsFewest>,
}

/// High-level units at the end of a run against the fewest found for all its tasks: medians
/// over `n` runs. With it, by stage: the units after the first task against the fewest for
/// that task alone (for a learner that imitates and bootstraps, the paper's Fig. 3), and the
/// units the later tasks added (none, in the paper's Fig. 6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VsFewest {
    pub n: usize,
    pub units: f64,
    pub fewest: f64,
    /// The median of each run's units less its fewest, and its quartiles.
    pub excess: Quartiles,
    /// Each run's units after its first task less the fewest for that task alone (absent in
    /// reports from before it was kept).
    #[serde(default)]
    pub first_excess: Option<Quartiles>,
    /// Each run's units at the end less its units after the first task (absent for one-task
    /// sequences and in reports from before it was kept).
    #[serde(default)]
    pub added: Option<Quartiles>,
}

impl VsFewest {
    /// Of `runs`, those that have an excess; `None` if none has.
    pub fn of<'a>(runs: impl IntoIterator<Item = &'a RunRecord>) -> Option<VsFewest> {
        let with: Vec<&RunRecord> = runs
            .into_iter()
            .filter(|r| r.units_excess().is_some())
            .collect();
        let end = |r: &RunRecord| r.stages.last().map_or(0, |s| s.units) as f64;
        let first_units = |r: &RunRecord| r.stages.first().map_or(0, |s| s.units) as f64;
        let first_excess: Vec<f64> = with
            .iter()
            .filter_map(|r| {
                let fewest = r.fewest_units.as_ref()?.first().copied().flatten()?;
                Some(first_units(r) - fewest as f64)
            })
            .collect();
        let added: Vec<f64> = with
            .iter()
            .filter(|r| r.stages.len() >= 2)
            .map(|r| end(r) - first_units(r))
            .collect();
        let excess: Vec<f64> = with
            .iter()
            .filter_map(|r| r.units_excess())
            .map(|e| e as f64)
            .collect();
        let median = |v: Vec<f64>| quantile(&v, 0.5);
        Some(VsFewest {
            n: with.len(),
            units: median(with.iter().map(|r| end(r)).collect())?,
            fewest: median(with.iter().zip(&excess).map(|(r, e)| end(r) - e).collect())?,
            excess: Quartiles::of(&excess)?,
            first_excess: Quartiles::of(&first_excess),
            added: Quartiles::of(&added),
        })
    }
}

/// The accuracy matrix of one learner over sequences of `tasks` tasks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lifelong {
    pub learner: String,
    pub tasks: usize,
    pub solvable: String,
    pub runs: usize,
    /// `accuracy[j][i]`: share of runs whose greedy policy solves task `i` after task `j`.
    pub accuracy: Vec<Vec<f64>>,
    /// Share of runs that solved each task before learning anything.
    pub baseline: Vec<f64>,
    /// Median trials to relearn task `i` after task `j` (`i < j`; 0 if still solved;
    /// infinite if more than half never did), where the plan measured it.
    pub relearn: Option<Vec<Vec<f64>>>,
    /// Per-run measures, as mean and 95 % interval over runs.
    pub acc: Mean,
    pub bwt: Mean,
    pub fwt: Mean,
    pub forgetting: Mean,
    /// The measures of the mean matrix (equal to the means for ACC, BWT and FWT).
    pub of_mean: Transfer,
    /// Old behaviour kept: of the earlier tasks (all but the last) solved right after they
    /// were learned, the share still solved after the last task (pooled over runs).
    pub kept: Rate,
}

/// Everything the report shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub name: String,
    pub plan: String,
    pub runs: usize,
    /// The sum of the runs' wall-clock times: the core-hours the sweep took.
    pub core_hours: f64,
    pub groups: Vec<Group>,
    pub by_events: Vec<ByEvents>,
    pub lifelong: Vec<Lifelong>,
    /// Trials to learn each later task, per learner and class (`learner (solvable)`: for the
    /// distributions' picture).
    pub later_trials: Vec<(String, Vec<f64>)>,
    /// Errors by kind (the message with its numbers as `#`), most common first: runs stopped
    /// by one, and relearnings (on a copy) that counted as not relearned.
    pub errors: Vec<(String, usize)>,
    /// Per learner whose runs met a unit cap: the runs that were refused growth and the
    /// refusals in all (the engine's count at each run's end). Empty, and left out, when no
    /// run was refused any.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub refused_growth: Vec<RefusedGrowth>,
    /// Per learner that cut detours: the episodes the cuts ran beside the trials to learn
    /// ([`DetourTrials`]). Empty, and left out, when no run ran any.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub detour_trials: Vec<DetourTrials>,
    /// One line per run, for plans of at most [`RUN_TABLE_LIMIT`] runs.
    pub run_lines: Vec<RunLine>,
}

/// Plans of at most this many runs list every run in the report.
pub const RUN_TABLE_LIMIT: usize = 60;

/// One run in a few numbers: per task, trials to learn it and units after it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunLine {
    pub learner: String,
    pub tasks: Vec<String>,
    pub seed: u64,
    /// `solvable`, `aliased` or `unknown`.
    pub solvable: String,
    /// Per task: what it took and left.
    pub stages: Vec<StageLine>,
    /// Every task still solved at the end.
    pub kept: bool,
    pub error: Option<String>,
}

/// One task of a run: imitation epochs (if it imitated), trials to learn it (`None`: not
/// learned) and the episodes spent beside them cutting successes' detours, units after it,
/// decisions on the greedy path and their utilities' largest distance from `gamma^(T-t)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageLine {
    pub epochs: Option<u64>,
    pub trials: Option<usize>,
    /// The stage's `detour_trials` (episodes of the task run to cut the successes' detours
    /// before LTM replayed them): trials beside `trials`, which a stage's cost counts too.
    #[serde(default)]
    pub detour_trials: usize,
    pub units: usize,
    pub steps: usize,
    pub deviation: Option<f64>,
}

/// The largest distance of a greedy path's chosen utilities from `gamma^(T-t)` (the paper's
/// Figs. 3 and 6), as `tth_rl` measures it.
pub use tth_rl::rollout::deviation;

fn run_line(r: &RunRecord) -> RunLine {
    let gamma = r.entry.learner.phases.bootstrap.q.gamma;
    RunLine {
        learner: r.entry.learner.name.clone(),
        tasks: r.entry.tasks.iter().map(|t| t.name.clone()).collect(),
        seed: r.entry.seed,
        solvable: r.solvability().into(),
        stages: r
            .stages
            .iter()
            .map(|s| StageLine {
                epochs: s.imitation.map(|i| i.epochs),
                trials: s.trials_to_learn,
                detour_trials: s.detour_trials,
                units: s.units,
                steps: s.utilities.len(),
                deviation: deviation(&s.utilities, gamma),
            })
            .collect(),
        kept: r.retained_all(),
        error: r.error.clone(),
    }
}

/// Trials as a number, `None` (never) as infinity.
fn trials(t: Option<usize>) -> f64 {
    t.map_or(f64::INFINITY, |t| t as f64)
}

fn first_trials(r: &RunRecord) -> f64 {
    trials(r.stages.first().and_then(|s| s.trials_to_learn))
}

/// Trials of every later task; a task the run never reached counts as never learned.
fn later_trials(r: &RunRecord) -> Vec<f64> {
    (1..r.entry.tasks.len())
        .map(|j| trials(r.stages.get(j).and_then(|s| s.trials_to_learn)))
        .collect()
}

/// Values in first-seen order.
pub(crate) fn ordered<'a>(values: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for v in values {
        if !out.iter().any(|o| o == v) {
            out.push(v.to_string());
        }
    }
    out
}

fn group(learner: &str, kind: &str, class: &str, tasks: usize, runs: &[&RunRecord]) -> Group {
    let n = runs.len();
    let count = |f: &dyn Fn(&RunRecord) -> bool| runs.iter().filter(|r| f(r)).count();
    let first: Vec<f64> = runs.iter().map(|r| first_trials(r)).collect();
    let later: Vec<f64> = runs.iter().flat_map(|r| later_trials(r)).collect();
    let units: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.stages.last().map(|s| s.units as f64))
        .collect();
    let success = count(&|r| r.success());
    let learned = count(&|r| r.learned_all());
    Group {
        learner: learner.into(),
        kind: kind.into(),
        tasks,
        solvable: class.into(),
        runs: n,
        success: Rate::of(success, n),
        learned: Rate::of(learned, n),
        retained: Rate::of(count(&|r| r.retained_all()), n),
        kept_of_learned: Rate::of(success, learned),
        first_trials: Quartiles::of(&first),
        later_trials: Quartiles::of(&later),
        units: Quartiles::of(&units),
        errors: count(&|r| r.error.is_some()),
        vs_fewest: VsFewest::of(runs.iter().copied()),
    }
}

/// A run's accuracy matrix, `tasks` rows: a run stopped by an error solves nothing from the
/// task it stopped at on.
fn matrix(r: &RunRecord, tasks: usize) -> Vec<Vec<f64>> {
    (0..tasks)
        .map(|j| {
            (0..tasks)
                .map(|i| {
                    let solved = r.solved.get(j).and_then(|row| row.get(i));
                    f64::from(u8::from(solved.copied().unwrap_or(false)))
                })
                .collect()
        })
        .collect()
}

fn lifelong(learner: &str, class: &str, tasks: usize, runs: &[&RunRecord]) -> Option<Lifelong> {
    let n = runs.len();
    if n == 0 {
        return None;
    }
    let mut per_run = Vec::new();
    let (mut learned, mut kept) = (0, 0);
    let mut accuracy = vec![vec![0.0; tasks]; tasks];
    let mut baseline = vec![0.0; tasks];
    for r in runs {
        let b: Vec<f64> = (0..tasks)
            .map(|i| f64::from(u8::from(r.initial.get(i).copied().unwrap_or(false))))
            .collect();
        let m = matrix(r, tasks);
        per_run.extend(transfer(&m, &b));
        for (i, row) in m.iter().enumerate().take(tasks - 1) {
            if row[i] == 1.0 {
                learned += 1;
                kept += usize::from(m[tasks - 1][i] == 1.0);
            }
        }
        for j in 0..tasks {
            baseline[j] += b[j] / n as f64;
            for i in 0..tasks {
                accuracy[j][i] += m[j][i] / n as f64;
            }
        }
    }
    let relearn = runs.iter().all(|r| r.relearn.is_some()).then(|| {
        (0..tasks)
            .map(|j| {
                (0..j)
                    .map(|i| {
                        let values: Vec<f64> = runs
                            .iter()
                            .map(|r| {
                                let rows = r.relearn.as_ref().expect("checked");
                                trials(rows.get(j).and_then(|row| row[i]))
                            })
                            .collect();
                        quantile(&values, 0.5).unwrap_or(f64::INFINITY)
                    })
                    .collect()
            })
            .collect()
    });
    let measure = |f: &dyn Fn(&Transfer) -> f64| {
        Mean::of(&per_run.iter().map(f).collect::<Vec<_>>()).expect("one run at least")
    };
    Some(Lifelong {
        learner: learner.into(),
        tasks,
        solvable: class.into(),
        runs: n,
        of_mean: transfer(&accuracy, &baseline)?,
        kept: Rate::of(kept, learned),
        accuracy,
        baseline,
        relearn,
        acc: measure(&|t| t.acc),
        bwt: measure(&|t| t.bwt),
        fwt: measure(&|t| t.fwt),
        forgetting: measure(&|t| t.forgetting),
    })
}

impl Report {
    /// The report of `records` (one plan's), named `name`.
    pub fn new(name: &str, plan: &str, records: &[RunRecord]) -> Report {
        let learners = ordered(records.iter().map(|r| r.entry.learner.name.as_str()));
        let kinds = ordered(records.iter().map(|r| r.entry.source.kind.as_str()));
        let classes: Vec<String> = ["solvable", "aliased", "unknown"]
            .into_iter()
            .filter(|c| records.iter().any(|r| r.solvability() == *c))
            .map(String::from)
            .collect();
        let of = |learner: &str| -> Vec<&RunRecord> {
            records
                .iter()
                .filter(|r| r.entry.learner.name == learner)
                .collect()
        };
        let mut tables = Tables::default();
        for learner in &learners {
            let mine = of(learner);
            let lengths: BTreeSet<usize> = mine.iter().map(|r| r.entry.tasks.len()).collect();
            for &t in &lengths {
                for class in &classes {
                    let long: Vec<&RunRecord> = mine
                        .iter()
                        .copied()
                        .filter(|r| r.entry.tasks.len() == t && r.solvability() == class)
                        .collect();
                    if !long.is_empty() {
                        tables.add_runs(learner, class, t, &long, &kinds);
                    }
                }
            }
            for class in &classes {
                let values: Vec<f64> = mine
                    .iter()
                    .filter(|r| r.solvability() == class)
                    .flat_map(|r| later_trials(r))
                    .collect();
                if !values.is_empty() {
                    tables.later.push((format!("{learner} ({class})"), values));
                }
            }
        }
        let Tables {
            groups,
            by_events,
            lifelong: lifelongs,
            later,
        } = tables;
        let errors = error_kinds(records);
        Report {
            name: name.into(),
            plan: plan.into(),
            runs: records.len(),
            core_hours: records.iter().map(|r| r.seconds).sum::<f64>() / 3600.0,
            groups,
            by_events,
            lifelong: lifelongs,
            later_trials: later,
            errors,
            refused_growth: refused_growth(records),
            detour_trials: detour_trials(records),
            run_lines: if records.len() <= RUN_TABLE_LIMIT {
                records.iter().map(run_line).collect()
            } else {
                Vec::new()
            },
        }
    }
}

/// The tables of a report, filled learner by learner.
#[derive(Default)]
struct Tables {
    groups: Vec<Group>,
    by_events: Vec<ByEvents>,
    lifelong: Vec<Lifelong>,
    later: Vec<(String, Vec<f64>)>,
}

impl Tables {
    /// The rows of one learner's runs (`long`, not empty) on sequences of `t` tasks of one
    /// solvability `class`: a group per maze kind (and all kinds together where there are
    /// several), success by events, and the lifelong measures from two tasks up.
    fn add_runs(
        &mut self,
        learner: &str,
        class: &str,
        t: usize,
        long: &[&RunRecord],
        kinds: &[String],
    ) {
        for kind in kinds {
            let runs: Vec<&RunRecord> = long
                .iter()
                .copied()
                .filter(|r| &r.entry.source.kind == kind)
                .collect();
            if !runs.is_empty() {
                self.groups.push(group(learner, kind, class, t, &runs));
            }
        }
        if kinds.len() > 1 {
            self.groups.push(group(learner, "all", class, t, long));
        }
        let events: BTreeSet<usize> = long.iter().map(|r| r.entry.source.events).collect();
        for e in events {
            let at: Vec<&&RunRecord> = long.iter().filter(|r| r.entry.source.events == e).collect();
            let k = at.iter().filter(|r| r.success()).count();
            self.by_events.push(ByEvents {
                learner: learner.into(),
                tasks: t,
                solvable: class.into(),
                events: e,
                success: Rate::of(k, at.len()),
                vs_fewest: VsFewest::of(at.iter().map(|r| **r)),
            });
        }
        if t >= 2 {
            self.lifelong.extend(lifelong(learner, class, t, long));
        }
    }
}

/// The runs' errors (stopped runs and failed relearnings) by kind ([`gist`]), the most
/// frequent first.
fn error_kinds(records: &[RunRecord]) -> Vec<(String, usize)> {
    let mut errors: Vec<(String, usize)> = Vec::new();
    let messages = records.iter().flat_map(|r| {
        let stopped = r.error.iter().map(|e| format!("stopped: {e}"));
        stopped.chain(
            r.relearn_errors
                .iter()
                .map(|e| format!("not relearned: {e}")),
        )
    });
    for e in messages {
        let gist = gist(&e);
        match errors.iter_mut().find(|(m, _)| *m == gist) {
            Some((_, n)) => *n += 1,
            None => errors.push((gist, 1)),
        }
    }
    errors.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    errors
}

/// A message without the run's own numbers (every word with a digit in it becomes `#`), so
/// that the same trouble in different runs counts as one kind.
pub fn gist(message: &str) -> String {
    let words: Vec<String> = message
        .split(' ')
        .map(|w| {
            if w.chars().any(|c| c.is_ascii_digit()) {
                let end = w.trim_end_matches([',', ':', ';', ')', '.']);
                let start = end.trim_start_matches('(');
                format!("{}#{}", &end[..end.len() - start.len()], &w[end.len()..])
            } else {
                w.to_string()
            }
        })
        .collect();
    words.join(" ")
}

#[cfg(test)]
mod tests {
    use super::gist;

    #[test]
    fn a_gist_hides_the_runs_numbers_and_keeps_the_words() {
        assert_eq!(
            gist(
                "task 0 (q): diverged at epoch 13, sequence 1, step 3: output 1 is -1.47e6, more than 1e6 from its target"
            ),
            "task # (q): diverged at epoch #, sequence #, step #: output # is #, more than # from its target"
        );
        assert_eq!(
            gist(
                "trial 344, after 7 steps: utilities became non-finite (LTM, output 1 is inf): learning diverged (4)."
            ),
            "trial #, after # steps: utilities became non-finite (LTM, output # is inf): learning diverged (#)."
        );
    }
}
