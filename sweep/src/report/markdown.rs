//! The report as Markdown: the summary a paper can cite, every figure with its interval and
//! the definitions it uses.

use super::{Rate, Report, ordered};
use crate::stats::{Mean, Quartiles};
use std::collections::BTreeSet;
use std::fmt::Write;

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
        self.groups_markdown(&mut s);
        self.events_markdown(&mut s);
        if self.groups.iter().any(|g| g.vs_fewest.is_some()) {
            self.fewest_by_learner_markdown(&mut s);
        }
        if self.by_events.iter().any(|b| b.vs_fewest.is_some()) {
            self.fewest_markdown(&mut s);
        }
        if !self.lifelong.is_empty() {
            self.transfer_markdown(&mut s);
        }
        if !self.run_lines.is_empty() {
            self.runs_markdown(&mut s);
        }
        self.detours_markdown(&mut s);
        self.errors_markdown(&mut s);
        self.refused_markdown(&mut s);
        s
    }

    /// The episodes the continual learners ran to cut their successes' detours, if any: a
    /// cost in trials beside the trials to learn the tables count.
    fn detours_markdown(&self, s: &mut String) {
        if self.detour_trials.is_empty() {
            return;
        }
        let _ = writeln!(
            s,
            "\n## Detour trials\n\nEpisodes of the task run to cut a success's detours before \
             LTM replayed it (each a trial of the task, beside the trials to learn counted \
             above), per learner over all its runs' stages:\n"
        );
        for d in &self.detour_trials {
            let _ = writeln!(
                s,
                "- {}: {} detour trials over {} stages of {} runs ({} runs cut any)",
                d.learner, d.trials, d.stages, d.runs, d.cut_in
            );
        }
    }

    /// Success by learner and maze kind: one row a group.
    fn groups_markdown(&self, s: &mut String) {
        let _ = writeln!(s, "## Success by learner and maze kind\n");
        let _ = writeln!(
            s,
            "Success: every task of the sequence learned in its turn (the greedy policy solves \
             it) and every task still solved after the last one. Sequences: solvable (one \
             network that sees the events can solve every task), aliased (two tasks show the \
             same events up to a decision that needs different actions: no learner on the \
             events can keep both), or unknown (records without the verdict); never pooled.\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | sequences | maze kind | runs | success | learned every task | kept every task | kept, of those that learned every task | trials, first task | trials, each later task | units at the end |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
        for g in &self.groups {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                g.learner,
                g.tasks,
                g.solvable,
                g.kind,
                g.runs,
                rate_text(&g.success),
                rate_text(&g.learned),
                rate_text(&g.retained),
                rate_text(&g.kept_of_learned),
                quartiles_text(&g.first_trials),
                quartiles_text(&g.later_trials),
                quartiles_text(&g.units)
            );
        }
    }

    /// Success against the number of events, where the runs have more than one.
    fn events_markdown(&self, s: &mut String) {
        let events: BTreeSet<usize> = self.by_events.iter().map(|b| b.events).collect();
        if events.len() > 1 {
            let _ = writeln!(s, "\n## Success against the number of events\n");
            let head: Vec<String> = events.iter().map(|e| format!("{e} events")).collect();
            let _ = writeln!(s, "| learner | tasks | sequences | {} |", head.join(" | "));
            let _ = writeln!(s, "|---|---|---|{}", "---|".repeat(events.len()));
            let lengths: BTreeSet<usize> = self.by_events.iter().map(|b| b.tasks).collect();
            let classes = ordered(self.by_events.iter().map(|b| b.solvable.as_str()));
            for t in lengths {
                for class in &classes {
                    for learner in ordered(self.by_events.iter().map(|b| b.learner.as_str())) {
                        let cells: Vec<String> = events
                            .iter()
                            .map(|e| {
                                self.by_events
                                    .iter()
                                    .find(|b| {
                                        b.learner == learner
                                            && b.tasks == t
                                            && &b.solvable == class
                                            && b.events == *e
                                    })
                                    .map_or("-".into(), |b| rate_text(&b.success))
                            })
                            .collect();
                        if cells.iter().any(|c| c != "-") {
                            let _ = writeln!(
                                s,
                                "| {learner} | {t} | {class} | {} |",
                                cells.join(" | ")
                            );
                        }
                    }
                }
            }
        }
    }

    /// The runs stopped by numerical trouble and the relearnings that were, by kind.
    fn errors_markdown(&self, s: &mut String) {
        if !self.errors.is_empty() {
            let _ = writeln!(
                s,
                "\n## Errors\n\nRuns stopped by numerical trouble (\"stopped\"; such a run \
                 solves nothing from then on), and relearnings on a copy that did (\"not \
                 relearned\"; the run went on), by kind (numbers as #):\n"
            );
            for (m, n) in &self.errors {
                let _ = writeln!(s, "- {n} x {m}");
            }
        }
    }

    /// The runs whose network a unit cap refused growth, if any (their units are the cap's,
    /// not what the task asked for).
    fn refused_markdown(&self, s: &mut String) {
        if self.refused_growth.is_empty() {
            return;
        }
        let _ = writeln!(
            s,
            "\n## Growth refused\n\nRuns whose network that decides was refused units by a \
             cap (its growth settings' `max_units` or `max_height`), and the refusals in all:\n"
        );
        for g in &self.refused_growth {
            let _ = writeln!(
                s,
                "- {}: runs refused {}, refusals {}",
                g.learner, g.runs, g.refusals
            );
        }
    }

    /// Units against the fewest by stage, every number of events and kind pooled (the kind
    /// `all`, or the one kind of a plan that has one).
    fn fewest_by_learner_markdown(&self, s: &mut String) {
        let _ = writeln!(
            s,
            "\n## Units against the fewest, by learner\n\nOver the runs that finished every \
             stage and have a fewest (every kind and number of events): median [quartiles] of \
             the high-level units after the first task less the fewest for that task alone, of \
             the units the later tasks added, and of the units at the end less the fewest for \
             all the tasks (each fewest an upper bound on the true minimum).\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | sequences | runs | after the first task | added by later tasks | at the end | units / fewest |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        let pooled = self.groups.iter().any(|g| g.kind == "all");
        let q = |q: &Option<crate::stats::Quartiles>| {
            q.as_ref().map_or("-".into(), |q| {
                format!("{:+} [{:+}, {:+}]", q.median, q.q1, q.q3)
            })
        };
        for g in &self.groups {
            let Some(v) = &g.vs_fewest else { continue };
            if pooled && g.kind != "all" {
                continue;
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} / {} |",
                g.learner,
                g.tasks,
                g.solvable,
                v.n,
                q(&v.first_excess),
                q(&v.added),
                q(&Some(v.excess)),
                v.units,
                v.fewest
            );
        }
    }

    /// Units at the end against the fewest found for the run's tasks, by events.
    fn fewest_markdown(&self, s: &mut String) {
        let _ = writeln!(
            s,
            "\n## Units against the fewest, by events\n\nHigh-level units at the end of each \
             run that finished every stage, less the fewest found for one network that fits \
             the exact utilities of all its tasks (an upper bound on the true minimum, so the \
             excess is a lower bound): median excess [quartiles] (median units / median \
             fewest, runs).\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | sequences | events | excess | units / fewest |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for b in &self.by_events {
            if let Some(v) = &b.vs_fewest {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {:+} [{:+}, {:+}] | {} / {} ({}) |",
                    b.learner,
                    b.tasks,
                    b.solvable,
                    b.events,
                    v.excess.median,
                    v.excess.q1,
                    v.excess.q3,
                    v.units,
                    v.fewest,
                    v.n
                );
            }
        }
    }

    fn runs_markdown(&self, s: &mut String) {
        let _ = writeln!(
            s,
            "\n## Every run\n\nPer task: imitation epochs, trials to learn it (and beside them \
             the detour trials, episodes run to cut successes' detours before LTM replayed \
             them), high-level units after it, decisions on the greedy path, and \"dev\", the largest distance of their \
             utilities from gamma^(T-t).\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | sequence | seed | per task | all kept |\n|---|---|---|---|---|---|"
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
                    let detours = match st.detour_trials {
                        0 => String::new(),
                        d => format!(" + {d} detour trials"),
                    };
                    let dev = st.deviation.map_or(String::new(), |d| {
                        format!(", {} steps, dev {d:.3}", st.steps)
                    });
                    format!("{epochs}{trials}{detours}, {} units{dev}", st.units)
                })
                .collect();
            let kept = match &l.error {
                Some(e) => format!("stopped: {e}"),
                None if l.kept => "yes".into(),
                None => "no".into(),
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {kept} |",
                l.learner,
                l.tasks.join(" -> "),
                l.solvable,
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
             runs with 95 % normal intervals. Kept: of the earlier tasks (j < T) solved right \
             after they were learned (R[j][j] = 1), the share still solved at the end (R[T][j] \
             = 1), pooled over runs, with its Wilson interval. A run stopped by an error solves \
             nothing from then on.\n"
        );
        let _ = writeln!(
            s,
            "| learner | tasks | sequences | runs | kept | ACC | BWT | FWT | forgetting |\n|---|---|---|---|---|---|---|---|---|"
        );
        for l in &self.lifelong {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                l.learner,
                l.tasks,
                l.solvable,
                l.runs,
                rate_text(&l.kept),
                mean_text(&l.acc),
                mean_text(&l.bwt),
                mean_text(&l.fwt),
                mean_text(&l.forgetting)
            );
        }
        for l in &self.lifelong {
            let _ = writeln!(
                s,
                "\n### {}, {} sequences: after learning task i (rows), task j solved (columns), {} \
                 runs\n",
                l.learner, l.solvable, l.runs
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
        if self.lifelong.iter().any(|l| l.relearn.is_some()) {
            let _ = writeln!(
                s,
                "\n\"relearned in n\": the median trials a copy of the learner took, at that \
                 point, to solve the task again (0 where it was still solved)."
            );
        }
    }
}
