//! `tth sequences`' work: every seed of the TTH, then of the Elman baseline, under the plan's
//! protocol, gathered into the task's report.

use crate::error::RunError;
use crate::progress::Progress;
use tth_sequences::benchmark::{self, RunRecord, TthSetup};
use tth_sequences::elman::ElmanConfig;
use tth_sequences::epochs::EpochProtocol;
use tth_sequences::gap::GapTask;
use tth_sequences::reading::ReberReading;
use tth_sequences::report::{ModelReport, Published, TaskReport};
use tth_sequences::{Criterion, SequenceError};

/// Ring's benchmark sequences.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Task {
    /// The Reber grammar, Ring's continuous-stream protocol.
    Reber,
    /// The embedded Reber grammar, Hochreiter and Schmidhuber's protocol.
    EmbeddedReber,
    /// Mozer's variable-gap task (its gap in the plan).
    Gap,
}

/// One experiment: how to run a seed of each model, and what to print.
#[derive(Debug, Clone)]
pub struct Plan {
    pub task: &'static str,
    pub protocol: &'static str,
    pub title: String,
    pub gap: Option<usize>,
    pub tth: TthSetup,
    /// The Reber grammar's reading of Ring's protocol (its initial weights are drawn per seed).
    pub reading: ReberReading,
    pub tth_budget: u64,
    pub elman: ElmanConfig,
    pub published: Vec<Published>,
}

/// The experiment and its runs: seeds `seed..seed + runs` (`runs` at least 1, the last seed
/// not past `u64::MAX`), the baseline unless left out.
#[derive(Debug, Clone)]
pub struct SequencesRequest {
    pub task: Task,
    pub plan: Plan,
    pub runs: u64,
    pub seed: u64,
    pub elman_budget: u64,
    pub baseline: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Model {
    Tth,
    Elman,
}

impl Model {
    fn name(self) -> &'static str {
        match self {
            Model::Tth => "TTH",
            Model::Elman => "Elman",
        }
    }
}

/// Runs every seed of both models (the baseline unless left out) and reports them beside the
/// published figures; `progress` hears of every run and of every hundred presentations.
pub fn run_sequences(
    request: &SequencesRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<TaskReport, RunError> {
    let plan = &request.plan;
    let total = request.runs * if request.baseline { 2 } else { 1 };
    let mut at = Counter {
        done: 0,
        total,
        progress,
    };
    let tth_runs = run_model(request, Model::Tth, plan.tth_budget, &mut at)?;
    let mut baselines = Vec::new();
    if request.baseline {
        let runs = run_model(request, Model::Elman, request.elman_budget, &mut at)?;
        let e = &plan.elman;
        let parameters = format!(
            "{} hidden (tanh), softmax outputs, {}, eta {}",
            e.hidden,
            if e.through_time {
                "BPTT over each string"
            } else {
                "copy-back (no gradient through time)"
            },
            e.learning_rate
        );
        baselines.push(ModelReport::new(
            "elman",
            parameters,
            request.elman_budget,
            runs,
        ));
    }
    let tth_budget = match request.task {
        Task::EmbeddedReber => plan.tth_budget * 256,
        _ => plan.tth_budget,
    };
    let parameters = match request.task {
        Task::Reber => format!(
            "reading {}: {}, judged {}",
            plan.reading.name(),
            plan.tth.describe(),
            criterion_words(plan.reading.criterion)
        ),
        _ => plan.tth.describe(),
    };
    Ok(TaskReport {
        task: plan.task.into(),
        protocol: plan.protocol.into(),
        gap: plan.gap,
        tth: ModelReport::new("tth", parameters, tth_budget, tth_runs),
        baselines,
        published: plan.published.clone(),
    })
}

/// Runs done of all, and where to say so.
struct Counter<'a> {
    done: u64,
    total: u64,
    progress: &'a mut dyn FnMut(Progress),
}

fn run_model(
    request: &SequencesRequest,
    model: Model,
    budget: u64,
    at: &mut Counter,
) -> Result<Vec<RunRecord>, RunError> {
    let name = model.name();
    let mut runs = Vec::new();
    // The request checked that the last seed does not wrap.
    for seed in request.seed..=request.seed + (request.runs - 1) {
        let (done, total) = (at.done, at.total);
        (at.progress)(Progress::new(done, total, format!("{name}, seed {seed}")));
        let mut last_shown = 0;
        let record = run_one(request, model, budget, seed, &mut |n| {
            if n >= last_shown + 100 || n < 100 {
                (at.progress)(Progress::new(
                    done,
                    total,
                    format!("{name}, seed {seed}: {n}"),
                ));
                last_shown = n;
            }
        })
        .map_err(|e| RunError::Failure(format!("{name}, seed {seed}: {e}")))?;
        at.done += 1;
        (at.progress)(Progress::new(
            at.done,
            total,
            format!("{name}, seed {seed}"),
        ));
        runs.push(record);
    }
    Ok(runs)
}

fn run_one(
    request: &SequencesRequest,
    model: Model,
    budget: u64,
    seed: u64,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let plan = &request.plan;
    match (request.task, model) {
        (Task::Reber, Model::Tth) => {
            // The plan's TTH (with the limits' cap), its initial weights drawn for the seed.
            let mut setup = plan.tth.clone();
            setup.config.initial_weights = plan.reading.initial_weights(seed);
            benchmark::reber_tth(&setup, seed, &plan.reading.protocol(budget), progress)
        }
        (Task::Reber, Model::Elman) => {
            benchmark::reber_elman(&plan.elman, seed, &plan.reading.protocol(budget), progress)
        }
        (Task::EmbeddedReber, Model::Tth) => benchmark::embedded_reber_tth(
            &plan.tth,
            seed,
            &EpochProtocol::embedded_reber(budget),
            progress,
        ),
        (Task::EmbeddedReber, Model::Elman) => benchmark::embedded_reber_elman(
            &plan.elman,
            seed,
            &EpochProtocol::embedded_reber(budget.div_ceil(256)),
            progress,
        ),
        (Task::Gap, m) => {
            let task = GapTask::new(plan.gap.unwrap_or(1)).expect("validated in the request");
            let protocol = EpochProtocol::gap(budget);
            match m {
                Model::Tth => benchmark::gap_tth(&plan.tth, task, seed, &protocol, progress),
                Model::Elman => benchmark::gap_elman(&plan.elman, task, seed, &protocol, progress),
            }
        }
    }
}

/// How the reading judges a prediction, in words.
pub fn criterion_words(c: Criterion) -> String {
    match c {
        Criterion::TopK => "right when the k most active outputs are the k legal successors".into(),
        Criterion::MostActiveLegal => "right when the most active output is legal".into(),
        Criterion::Threshold(t) => format!("right when exactly the legal outputs exceed {t}"),
    }
}
