//! Summaries over a learner's runs on a task, and the `tth bench-rl --json` report.

use super::agent::LearnerSpec;
use super::run::RunRecord;
use super::task::Task;
use serde::{Deserialize, Serialize};

/// The median and range of a learner's runs: steps over the runs (an unsolved run counts as
/// more than any budget, so a median over fewer than half solved is none), units over all.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Runs made (`run_count` in JSON, where the learner's report lists the `runs`).
    #[serde(rename = "run_count")]
    pub runs: usize,
    pub solved_runs: usize,
    /// The median of the steps, unsolved runs counted as larger than any; the lower middle
    /// value for an even count, so always a count that happened.
    pub median_steps: Option<u64>,
    /// The fewest and the most steps among the solved runs.
    pub min_steps: Option<u64>,
    pub max_steps: Option<u64>,
    pub median_units: usize,
    pub min_units: usize,
    pub max_units: usize,
    /// Runs that failed on numerical trouble (diverged).
    pub failed_runs: usize,
}

fn lower_median<T: Copy + Ord>(mut v: Vec<T>) -> Option<T> {
    v.sort();
    v.get(v.len().saturating_sub(1) / 2).copied()
}

impl Summary {
    pub fn of(runs: &[RunRecord]) -> Summary {
        let solved: Vec<u64> = runs.iter().filter(|r| r.solved).map(|r| r.steps).collect();
        let steps: Vec<Option<u64>> = runs.iter().map(|r| r.solved.then_some(r.steps)).collect();
        let median_steps = lower_median(steps.iter().map(|s| s.unwrap_or(u64::MAX)).collect())
            .filter(|&m| m != u64::MAX);
        let units: Vec<usize> = runs.iter().map(|r| r.units).collect();
        Summary {
            runs: runs.len(),
            solved_runs: solved.len(),
            median_steps,
            min_steps: solved.iter().min().copied(),
            max_steps: solved.iter().max().copied(),
            median_units: lower_median(units.clone()).unwrap_or(0),
            min_units: units.iter().min().copied().unwrap_or(0),
            max_units: units.iter().max().copied().unwrap_or(0),
            failed_runs: runs.iter().filter(|r| r.failure.is_some()).count(),
        }
    }

    /// `median (min-max)`, with `>budget` for a run that did not get there.
    pub fn steps_cell(&self, budget: u64) -> String {
        let Some(m) = self.median_steps else {
            return format!("not within {budget}");
        };
        let max = if self.solved_runs < self.runs {
            format!(">{budget}")
        } else {
            self.max_steps.unwrap_or(m).to_string()
        };
        format!("{m} ({}-{max})", self.min_steps.unwrap_or(m))
    }

    /// `solved/runs`: the runs whose greedy policy became optimal.
    pub fn solved_cell(&self) -> String {
        format!("{}/{}", self.solved_runs, self.runs)
    }

    /// `median (min-max)` of the units (or table entries) grown.
    pub fn units_cell(&self) -> String {
        format!(
            "{} ({}-{})",
            self.median_units, self.min_units, self.max_units
        )
    }
}

/// One learner's runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearnerReport {
    /// `tth`, `window-1`, ...
    pub learner: String,
    pub settings: LearnerSpec,
    pub runs: Vec<RunRecord>,
    #[serde(flatten)]
    pub summary: Summary,
}

impl LearnerReport {
    pub fn new(settings: LearnerSpec, runs: Vec<RunRecord>) -> Self {
        LearnerReport {
            learner: settings.name(),
            summary: Summary::of(&runs),
            settings,
            runs,
        }
    }
}

/// The `tth bench-rl --json` report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BenchReport {
    pub task: Task,
    pub name: String,
    pub gamma: f64,
    /// The optimal mean discounted return from the start states (the cheese maze and the
    /// T-maze), or the optimal value of the Tiger problem's first decision.
    pub optimum: f64,
    /// Environment steps a run may spend.
    pub budget: u64,
    pub learners: Vec<LearnerReport>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, solved: bool, steps: u64, units: usize) -> RunRecord {
        RunRecord {
            seed,
            solved,
            steps,
            trials: 1,
            units,
            height: 1,
            failure: None,
        }
    }

    #[test]
    fn unsolved_runs_count_as_larger_than_any() {
        let s = Summary::of(&[
            run(1, true, 30, 2),
            run(2, false, 99, 9),
            run(3, true, 10, 4),
        ]);
        assert_eq!(
            (s.median_steps, s.min_steps, s.max_steps),
            (Some(30), Some(10), Some(30))
        );
        assert_eq!((s.median_units, s.min_units, s.max_units), (4, 2, 9));
        assert_eq!(s.steps_cell(100), "30 (10->100)");
        let none = Summary::of(&[run(1, false, 5, 0), run(2, false, 5, 0), run(3, true, 4, 0)]);
        assert_eq!(none.median_steps, None);
        assert_eq!(none.steps_cell(5), "not within 5");
        let all = Summary::of(&[run(1, true, 7, 0), run(2, true, 3, 0)]);
        assert_eq!(all.steps_cell(9), "3 (3-7)");
    }
}
