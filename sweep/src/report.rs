//! The report of a folder of records, computed from the records alone: success with Wilson
//! intervals and trials and units by quartiles, per learner and maze kind and per number of
//! events; for sequences of two or more tasks the accuracy matrix, its relearning trials, and
//! the transfer measures of [`crate::stats`]. [`Report::markdown`] is the summary a paper can
//! cite; the `tth` binary draws the pictures from the same values.

use crate::record::RunRecord;
use crate::stats::{Mean, Quartiles, Transfer, quantile, transfer, wilson};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::fmt::Write;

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

/// One learner on one kind of maze (`kind` "all": every kind).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Group {
    pub learner: String,
    pub kind: String,
    pub runs: usize,
    /// Every task learned in its turn and every task still solved at the end.
    pub success: Rate,
    pub learned: Rate,
    pub retained: Rate,
    /// Trials to learn the first task (unsolved: infinite).
    pub first_trials: Option<Quartiles>,
    /// Trials to learn each later task, all later tasks pooled.
    pub later_trials: Option<Quartiles>,
    /// High-level units at the end.
    pub units: Option<Quartiles>,
    /// Runs stopped by an error.
    pub errors: usize,
}

/// Success of one learner at one number of events.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ByEvents {
    pub learner: String,
    pub events: usize,
    pub success: Rate,
}

/// The accuracy matrix of one learner over sequences of `tasks` tasks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lifelong {
    pub learner: String,
    pub tasks: usize,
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
    /// Trials to learn each later task, per learner (for the distributions' picture).
    pub later_trials: Vec<(String, Vec<f64>)>,
    /// The most common errors: message and count.
    pub errors: Vec<(String, usize)>,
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
    /// Per task: what it took and left.
    pub stages: Vec<StageLine>,
    /// Every task still solved at the end.
    pub kept: bool,
    pub error: Option<String>,
}

/// One task of a run: imitation epochs (if it imitated), trials to learn it (`None`: not
/// learned), units after it, decisions on the greedy path and their utilities' largest
/// distance from `gamma^(T-t)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageLine {
    pub epochs: Option<u64>,
    pub trials: Option<usize>,
    pub units: usize,
    pub steps: usize,
    pub deviation: Option<f64>,
}

/// The largest distance of a greedy path's chosen utilities from `gamma^(T-t)`, what
/// Q-learning converges to on a path of `T` decisions (the paper's Figs. 3 and 6).
pub fn deviation(utilities: &[f64], gamma: f64) -> Option<f64> {
    let n = utilities.len();
    (n > 0).then(|| {
        utilities
            .iter()
            .enumerate()
            .map(|(t, u)| (u - gamma.powi((n - 1 - t) as i32)).abs())
            .fold(0.0, f64::max)
    })
}

fn run_line(r: &RunRecord) -> RunLine {
    let gamma = r.entry.learner.phases.bootstrap.q.gamma;
    RunLine {
        learner: r.entry.learner.name.clone(),
        tasks: r.entry.tasks.iter().map(|t| t.name.clone()).collect(),
        seed: r.entry.seed,
        stages: r
            .stages
            .iter()
            .map(|s| StageLine {
                epochs: s.imitation.map(|i| i.epochs),
                trials: s.trials_to_learn,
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
fn ordered<'a>(values: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for v in values {
        if !out.iter().any(|o| o == v) {
            out.push(v.to_string());
        }
    }
    out
}

fn group(learner: &str, kind: &str, runs: &[&RunRecord]) -> Group {
    let n = runs.len();
    let count = |f: &dyn Fn(&RunRecord) -> bool| runs.iter().filter(|r| f(r)).count();
    let first: Vec<f64> = runs.iter().map(|r| first_trials(r)).collect();
    let later: Vec<f64> = runs.iter().flat_map(|r| later_trials(r)).collect();
    let units: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.stages.last().map(|s| s.units as f64))
        .collect();
    Group {
        learner: learner.into(),
        kind: kind.into(),
        runs: n,
        success: Rate::of(count(&|r| r.success()), n),
        learned: Rate::of(count(&|r| r.learned_all()), n),
        retained: Rate::of(count(&|r| r.retained_all()), n),
        first_trials: Quartiles::of(&first),
        later_trials: Quartiles::of(&later),
        units: Quartiles::of(&units),
        errors: count(&|r| r.error.is_some()),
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

fn lifelong(learner: &str, tasks: usize, runs: &[&RunRecord]) -> Option<Lifelong> {
    let n = runs.len();
    if n == 0 {
        return None;
    }
    let mut per_run = Vec::new();
    let mut accuracy = vec![vec![0.0; tasks]; tasks];
    let mut baseline = vec![0.0; tasks];
    for r in runs {
        let b: Vec<f64> = (0..tasks)
            .map(|i| f64::from(u8::from(r.initial.get(i).copied().unwrap_or(false))))
            .collect();
        let m = matrix(r, tasks);
        per_run.extend(transfer(&m, &b));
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
        runs: n,
        of_mean: transfer(&accuracy, &baseline)?,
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
        let of = |learner: &str| -> Vec<&RunRecord> {
            records
                .iter()
                .filter(|r| r.entry.learner.name == learner)
                .collect()
        };
        let mut groups = Vec::new();
        let mut by_events = Vec::new();
        let mut lifelongs = Vec::new();
        let mut later = Vec::new();
        for learner in &learners {
            let mine = of(learner);
            for kind in &kinds {
                let runs: Vec<&RunRecord> = mine
                    .iter()
                    .copied()
                    .filter(|r| &r.entry.source.kind == kind)
                    .collect();
                if !runs.is_empty() {
                    groups.push(group(learner, kind, &runs));
                }
            }
            if kinds.len() > 1 {
                groups.push(group(learner, "all", &mine));
            }
            let events: BTreeSet<usize> = mine.iter().map(|r| r.entry.source.events).collect();
            for e in events {
                let at: Vec<&&RunRecord> =
                    mine.iter().filter(|r| r.entry.source.events == e).collect();
                let k = at.iter().filter(|r| r.success()).count();
                by_events.push(ByEvents {
                    learner: learner.clone(),
                    events: e,
                    success: Rate::of(k, at.len()),
                });
            }
            let lengths: BTreeSet<usize> = mine.iter().map(|r| r.entry.tasks.len()).collect();
            for t in lengths.into_iter().filter(|&t| t >= 2) {
                let runs: Vec<&RunRecord> = mine
                    .iter()
                    .copied()
                    .filter(|r| r.entry.tasks.len() == t)
                    .collect();
                lifelongs.extend(lifelong(learner, t, &runs));
            }
            let values: Vec<f64> = mine.iter().flat_map(|r| later_trials(r)).collect();
            if !values.is_empty() {
                later.push((learner.clone(), values));
            }
        }
        let mut errors: Vec<(String, usize)> = Vec::new();
        for e in records.iter().filter_map(|r| r.error.as_deref()) {
            // The message without the run's own details: what comes after the task's name.
            let gist = e.split_once("): ").map_or(e, |(_, rest)| rest).to_string();
            match errors.iter_mut().find(|(m, _)| *m == gist) {
                Some((_, n)) => *n += 1,
                None => errors.push((gist, 1)),
            }
        }
        errors.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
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
            run_lines: if records.len() <= RUN_TABLE_LIMIT {
                records.iter().map(run_line).collect()
            } else {
                Vec::new()
            },
        }
    }
}

/// `k/n = p % (low-high %)`.
pub fn rate_text(r: &Rate) -> String {
    if r.n == 0 {
        return "-".into();
    }
    format!(
        "{}/{} = {:.0} % ({:.0}-{:.0} %)",
        r.k,
        r.n,
        100.0 * r.share(),
        100.0 * r.low,
        100.0 * r.high
    )
}

fn number(v: f64) -> String {
    if v.is_infinite() {
        "never".into()
    } else if v.fract() == 0.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// `median [q1, q3] (min-max)`.
pub fn quartiles_text(q: &Option<Quartiles>) -> String {
    q.map_or("-".into(), |q| {
        format!(
            "{} [{}, {}] ({}-{})",
            number(q.median),
            number(q.q1),
            number(q.q3),
            number(q.min),
            number(q.max)
        )
    })
}

fn mean_text(m: &Mean) -> String {
    format!("{:+.2} ({:+.2} to {:+.2})", m.mean, m.low, m.high)
}

impl Report {
    /// The summary in Markdown: tables with intervals and the definitions used.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# Sweep `{}`\n", self.name);
        let _ = writeln!(
            s,
            "{} runs (plan {}), {:.3} core-hours (the sum of the runs' wall-clock times). Rates \
             carry 95 % Wilson intervals; trials are median [first quartile, third quartile] \
             (least-most of the runs that got there), quantiles interpolated (Hyndman and Fan's type 7), \"never\" where \
             the runs beyond that quantile did not get there.\n",
            self.runs, self.plan, self.core_hours
        );
        let _ = writeln!(s, "## Success by learner and maze kind\n");
        let _ = writeln!(
            s,
            "Success: every task of the sequence learned in its turn (the greedy policy solves \
             it) and every task still solved after the last one.\n"
        );
        let _ = writeln!(
            s,
            "| learner | maze kind | runs | success | learned every task | kept every task | trials, first task | trials, each later task | units at the end |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
        for g in &self.groups {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                g.learner,
                g.kind,
                g.runs,
                rate_text(&g.success),
                rate_text(&g.learned),
                rate_text(&g.retained),
                quartiles_text(&g.first_trials),
                quartiles_text(&g.later_trials),
                quartiles_text(&g.units)
            );
        }
        let events: BTreeSet<usize> = self.by_events.iter().map(|b| b.events).collect();
        if events.len() > 1 {
            let _ = writeln!(s, "\n## Success against the number of events\n");
            let head: Vec<String> = events.iter().map(|e| format!("{e} events")).collect();
            let _ = writeln!(s, "| learner | {} |", head.join(" | "));
            let _ = writeln!(s, "|---|{}", "---|".repeat(events.len()));
            for learner in ordered(self.by_events.iter().map(|b| b.learner.as_str())) {
                let cells: Vec<String> = events
                    .iter()
                    .map(|e| {
                        self.by_events
                            .iter()
                            .find(|b| b.learner == learner && b.events == *e)
                            .map_or("-".into(), |b| rate_text(&b.success))
                    })
                    .collect();
                let _ = writeln!(s, "| {learner} | {} |", cells.join(" | "));
            }
        }
        if !self.lifelong.is_empty() {
            self.transfer_markdown(&mut s);
        }
        if !self.run_lines.is_empty() {
            self.runs_markdown(&mut s);
        }
        if !self.errors.is_empty() {
            let _ = writeln!(s, "\n## Runs stopped by an error\n");
            for (m, n) in &self.errors {
                let _ = writeln!(s, "- {n} x {m}");
            }
        }
        s
    }

    fn runs_markdown(&self, s: &mut String) {
        let _ = writeln!(
            s,
            "\n## Every run\n\nPer task: imitation epochs, trials to learn it, high-level units \
             after it, decisions on the greedy path, and \"dev\", the largest distance of their \
             utilities from gamma^(T-t).\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | seed | per task | all kept |\n|---|---|---|---|---|"
        );
        for l in &self.run_lines {
            let stages: Vec<String> = l
                .stages
                .iter()
                .map(|st| {
                    let epochs = st.epochs.map_or(String::new(), |e| format!("{e} epochs, "));
                    let trials = st
                        .trials
                        .map_or("not learned".into(), |t| format!("{t} trials"));
                    let dev = st.deviation.map_or(String::new(), |d| {
                        format!(", {} steps, dev {d:.3}", st.steps)
                    });
                    format!("{epochs}{trials}, {} units{dev}", st.units)
                })
                .collect();
            let kept = match &l.error {
                Some(e) => format!("stopped: {e}"),
                None if l.kept => "yes".into(),
                None => "no".into(),
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {kept} |",
                l.learner,
                l.tasks.join(" -> "),
                l.seed,
                stages.join("; ")
            );
        }
    }

    fn transfer_markdown(&self, s: &mut String) {
        let _ = writeln!(s, "\n## Keeping old tasks while learning new ones\n");
        let _ = writeln!(
            s,
            "`R[i][j]`: the share of runs whose greedy policy solves task `j` after learning \
             task `i` (tasks numbered from 1 in the sequence); `b[j]`: the share before \
             anything is learned. Per run (R of 0 or 1), Lopez-Paz and Ranzato (2017): ACC = \
             mean over j of R[T][j]; BWT = mean over j < T of R[T][j] - R[j][j] (negative: \
             forgetting); FWT = mean over j > 1 of R[j-1][j] - b[j]; forgetting (Chaudhry et al. \
             2018) = mean over j < T of the largest R[l][j] - R[T][j] for j <= l < T. Means over \
             runs with 95 % normal intervals. A run stopped by an error solves nothing from \
             then on.\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | runs | ACC | BWT | FWT | forgetting |\n|---|---|---|---|---|---|---|"
        );
        for l in &self.lifelong {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} |",
                l.learner,
                l.tasks,
                l.runs,
                mean_text(&l.acc),
                mean_text(&l.bwt),
                mean_text(&l.fwt),
                mean_text(&l.forgetting)
            );
        }
        for l in self.lifelong.iter().filter(|l| l.tasks >= 3) {
            let _ = writeln!(
                s,
                "\n### {}: after learning task i (rows), task j solved (columns), {} runs\n",
                l.learner, l.runs
            );
            let head: Vec<String> = (1..=l.tasks).map(|j| format!("task {j}")).collect();
            let _ = writeln!(s, "| after | {} |", head.join(" | "));
            let _ = writeln!(s, "|---|{}", "---|".repeat(l.tasks));
            let base: Vec<String> = l.baseline.iter().map(|b| format!("{b:.2}")).collect();
            let _ = writeln!(s, "| nothing | {} |", base.join(" | "));
            for (i, row) in l.accuracy.iter().enumerate() {
                let cells: Vec<String> = row
                    .iter()
                    .enumerate()
                    .map(
                        |(j, v)| match l.relearn.as_ref().and_then(|r| r[i].get(j)) {
                            Some(t) if *v < 1.0 => format!("{v:.2} (relearned in {})", number(*t)),
                            _ => format!("{v:.2}"),
                        },
                    )
                    .collect();
                let _ = writeln!(s, "| task {} | {} |", i + 1, cells.join(" | "));
            }
        }
        if self
            .lifelong
            .iter()
            .any(|l| l.relearn.is_some() && l.tasks >= 3)
        {
            let _ = writeln!(
                s,
                "\n\"relearned in n\": the median trials a copy of the learner took, at that \
                 point, to solve the task again (0 where it was still solved)."
            );
        }
    }
}
