//! Summaries of many runs and the published figures they are set beside: the body of the
//! `tth sequences --json` report.

use super::benchmark::RunRecord;
use serde::{Deserialize, Serialize};

/// Mean, sample standard deviation and best (smallest) presentations over the solved runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub solved_runs: usize,
    pub mean_presentations: Option<f64>,
    pub sd_presentations: Option<f64>,
    pub best_presentations: Option<u64>,
    pub mean_units: f64,
    pub mean_test_accuracy: f64,
    pub mean_seconds: f64,
}

impl Summary {
    pub fn of(runs: &[RunRecord]) -> Summary {
        let solved: Vec<f64> = runs
            .iter()
            .filter(|r| r.solved)
            .map(|r| r.presentations as f64)
            .collect();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let m = mean(&solved);
        let sd = m.map(|m| {
            let n = solved.len();
            if n < 2 {
                0.0
            } else {
                (solved.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
            }
        });
        let all =
            |f: fn(&RunRecord) -> f64| mean(&runs.iter().map(f).collect::<Vec<_>>()).unwrap_or(0.0);
        Summary {
            solved_runs: solved.len(),
            mean_presentations: m,
            sd_presentations: sd,
            best_presentations: runs
                .iter()
                .filter(|r| r.solved)
                .map(|r| r.presentations)
                .min(),
            mean_units: all(|r| r.high_level_units as f64),
            mean_test_accuracy: all(|r| r.test_accuracy),
            mean_seconds: all(|r| r.seconds),
        }
    }
}

/// One model's runs on a task, with their summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelReport {
    pub model: String,
    /// The parameters, in words.
    pub parameters: String,
    /// Presentations allowed per run before it counts as failed.
    pub budget: u64,
    pub runs: Vec<RunRecord>,
    #[serde(flatten)]
    pub summary: Summary,
}

impl ModelReport {
    pub fn new(model: &str, parameters: String, budget: u64, runs: Vec<RunRecord>) -> Self {
        ModelReport {
            model: model.into(),
            parameters,
            budget,
            summary: Summary::of(&runs),
            runs,
        }
    }
}

/// The `tth sequences --json` report: the TTH's runs flattened at the top, baselines beside.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskReport {
    pub task: String,
    pub protocol: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap: Option<usize>,
    #[serde(flatten)]
    pub tth: ModelReport,
    pub baselines: Vec<ModelReport>,
    pub published: Vec<Published>,
}

/// A published figure to compare with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Published {
    pub source: String,
    pub model: String,
    pub presentations: String,
    pub units: String,
}

fn published(source: &str, model: &str, presentations: &str, units: &str) -> Published {
    Published {
        source: source.into(),
        model: model.into(),
        presentations: presentations.into(),
        units: units.into(),
    }
}

/// Ring's (1993) TTH figures for a gap task: `(epochs, units)`.
pub fn ring_gap(gap: usize) -> Option<(u64, usize)> {
    match gap {
        2 => Some((4, 10)),
        4 => Some((6, 15)),
        6 => Some((8, 19)),
        8 => Some((10, 23)),
        10 => Some((12, 27)),
        24 => Some((26, 49)),
        _ => None,
    }
}

/// The published figures for the Reber grammar under Ring's protocol.
pub fn published_reber() -> Vec<Published> {
    vec![
        published(
            "Ring 1993",
            "TTH",
            "206.3 mean (sd 16.7), best 176; 128/128 test",
            "40 (cap)",
        ),
        published("Ring 1993", "Elman", "20,000 best", "15 hidden"),
        published("Ring 1993", "RTRL", "19,000 best", "2 hidden"),
        published(
            "Ring 1993",
            "recurrent cascade-correlation",
            "25,000 mean",
            "2-3 hidden",
        ),
    ]
}

/// The published figures for a gap task (Mozer 1992; Ring 1993).
pub fn published_gap(gap: usize) -> Vec<Published> {
    let mozer = match gap {
        2 => Some(("468", "328")),
        4 => Some(("7,406", "584")),
        6 => Some(("9,830", "992")),
        8 => Some((">10,000", "1,312")),
        10 => Some((">10,000", "1,630")),
        _ => None,
    };
    let mut out = Vec::new();
    if let Some((epochs, units)) = ring_gap(gap) {
        out.push(published(
            "Ring 1993",
            "TTH",
            &format!("{epochs} epochs"),
            &units.to_string(),
        ));
    }
    if let Some((standard, mozer)) = mozer {
        out.push(published(
            "Mozer 1992",
            "standard recurrent net",
            &format!("{standard} epochs"),
            "-",
        ));
        out.push(published(
            "Mozer 1992",
            "Mozer's network",
            &format!("{mozer} epochs"),
            "-",
        ));
    }
    out
}

/// The published figures for the embedded Reber grammar (Hochreiter and Schmidhuber 1997).
pub fn published_embedded_reber() -> Vec<Published> {
    let hs = "Hochreiter and Schmidhuber 1997";
    vec![
        published(
            hs,
            "LSTM (best)",
            "8,440 (3,800-24,100), 100 % success",
            "-",
        ),
        published(hs, "RTRL", "25,000, some fraction", "12 hidden"),
        published(hs, "Elman", "> 200,000, 0 % success", "15 hidden"),
        published(
            hs,
            "recurrent cascade-correlation",
            "182,000, 50 % success",
            "-",
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, solved: bool, presentations: u64) -> RunRecord {
        RunRecord {
            seed,
            solved,
            presentations,
            high_level_units: 4,
            max_height: 2,
            refused_units: 0,
            test_accuracy: 1.0,
            seconds: 0.5,
        }
    }

    #[test]
    fn summary_counts_solved_runs_only() {
        let s = Summary::of(&[run(1, true, 10), run(2, true, 20), run(3, false, 99)]);
        assert_eq!(s.solved_runs, 2);
        assert_eq!(s.mean_presentations, Some(15.0));
        assert!((s.sd_presentations.unwrap() - 50f64.sqrt()).abs() < 1e-12);
        assert_eq!(s.best_presentations, Some(10));
        let none = Summary::of(&[run(1, false, 5)]);
        assert_eq!(none.mean_presentations, None);
    }
}
