//! `tth sequences`' work: every seed of the TTH, then of the Elman baseline, under the plan's
//! protocol, gathered into the task's report.

use super::request::{SequencesRequest, Task};
use crate::cmd::CliError;
use crate::progress::Progress;
use tth_sequences::SequenceError;
use tth_sequences::benchmark::{self, RunRecord};
use tth_sequences::epochs::EpochProtocol;
use tth_sequences::gap::GapTask;
use tth_sequences::report::{ModelReport, TaskReport};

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
) -> Result<TaskReport, CliError> {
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
            super::render::criterion_words(plan.reading.criterion)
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
) -> Result<Vec<RunRecord>, CliError> {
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
        .map_err(|e| CliError::Failure(format!("{name}, seed {seed}: {e}")))?;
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
