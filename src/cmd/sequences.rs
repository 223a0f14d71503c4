//! `tth sequences`: Ring's benchmark sequences, several seeded runs of the TTH and of an Elman
//! baseline under the published protocol, printed beside the published figures.

use super::CliError;
use crate::fsio::write_atomic;
use crate::limits::LimitArgs;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use tth_sequences::benchmark::{self, RunRecord, TthSetup};
use tth_sequences::elman::ElmanConfig;
use tth_sequences::epochs::EpochProtocol;
use tth_sequences::gap::{GapTask, MAX_GAP};
use tth_sequences::reading::ReberReading;
use tth_sequences::reber::SYMBOLS;
use tth_sequences::report::{self, ModelReport, Published, TaskReport};
use tth_sequences::{Criterion, SequenceError};

/// Training strings a TTH run may take on the Reber grammar before it counts as failed.
const TTH_REBER_BUDGET: u64 = 20_000;
/// Epochs a TTH run may take on a gap task.
const TTH_GAP_BUDGET: u64 = 1_000;
/// Passes over the 256 training strings of the embedded grammar (51,200 presentations).
const EMBEDDED_PASSES: u64 = 200;

/// The output layer of `tth sequences reber` when `--output` is not given: on Ring's stated
/// reading the lowest mean strings to the criterion of the three on the selection seeds
/// 101-140 (`cargo run --release --example reber_surprise`); on every other reading Ring's
/// linear outputs, since those readings answer open points of his network (its growth test
/// among them, which the surprise-gated softmax replaces by its own).
fn default_output(reading: &ReberReading) -> Output {
    if *reading == ReberReading::ring_stated() {
        Output::SoftmaxSurprise
    } else {
        Output::Linear
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Task {
    /// The Reber grammar, Ring's continuous-stream protocol.
    Reber,
    /// The embedded Reber grammar, Hochreiter and Schmidhuber's protocol.
    EmbeddedReber,
    /// Mozer's variable-gap task (give the gap with --gap).
    Gap,
}

/// The output layers `--output` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Output {
    /// Ring's linear outputs, squared error.
    Linear,
    /// A softmax over the outputs, cross-entropy.
    Softmax,
    /// The softmax, growing only where the symbol that came was a surprise (its own
    /// parameters).
    SoftmaxSurprise,
}

#[derive(Debug, Args)]
pub struct SequencesArgs {
    /// The benchmark.
    #[arg(value_enum)]
    task: Task,
    /// Symbols between the two triggers (gap task only).
    #[arg(long)]
    gap: Option<usize>,
    /// Runs, with seeds seed, seed+1, ...
    #[arg(long, default_value_t = 10)]
    runs: u64,
    /// The first run's seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write the report as JSON to this file.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Presentations the Elman baseline may take per run (strings for the Reber grammars,
    /// epochs for the gap tasks).
    #[arg(long, default_value_t = 50_000)]
    elman_budget: u64,
    /// Train the Elman baseline the original way, errors stopping at the context units,
    /// instead of back-propagating through each string.
    #[arg(long)]
    elman_copy_back: bool,
    /// Skip the Elman baseline.
    #[arg(long)]
    no_baseline: bool,
    /// The reading of Ring's Reber protocol: `ring-stated` (his benchmark: the target is the
    /// symbol that came), `legal-set` (a different, easier task: targets 1 on every legal
    /// successor, which carry the grammar's hidden state), or one of the combinations named
    /// as `targets/criterion/units/test/initial`, for example `set/threshold-0.3/one/theta-1/zero`
    /// (docs/sequences.md lists them). `ring-stated` when not given.
    #[arg(long)]
    reading: Option<String>,
    /// The TTH's output layer on the Reber grammar: `softmax-surprise` (a softmax with
    /// cross-entropy, adding units only at steps where the symbol that came was not among its
    /// two most active outputs, at its own eta, sigma and Theta; the default on Ring's stated
    /// reading, chosen there on seeds 101-140 as the lowest mean of the three), `linear`
    /// (Ring's, squared error, his parameters; the default of every other reading, whose growth
    /// tests are answers for his network) or `softmax` (the softmax with Ring's growth, at its
    /// own learning rate).
    #[arg(long, value_enum)]
    output: Option<Output>,
    /// The same as `--reading ring-stated` (kept for scripts written before `--reading`).
    #[arg(long, hide = true)]
    published_parameters: bool,
    #[command(flatten)]
    limits: LimitArgs,
}

/// One experiment: how to run a seed of each model, and what to print.
struct Plan {
    task: &'static str,
    protocol: &'static str,
    title: String,
    gap: Option<usize>,
    tth: TthSetup,
    /// The Reber grammar's reading of Ring's protocol (its initial weights are drawn per seed).
    reading: ReberReading,
    tth_budget: u64,
    elman: ElmanConfig,
    published: Vec<Published>,
}

fn plan(args: &SequencesArgs) -> Result<Plan, CliError> {
    if args.runs == 0 {
        return Err(CliError::BadInput("--runs: must be at least 1".into()));
    }
    super::check_seed_range(args.seed, args.runs)?;
    if args.elman_budget == 0 {
        return Err(CliError::BadInput(
            "--elman-budget: must be at least 1".into(),
        ));
    }
    if args.gap.is_some() && args.task != Task::Gap {
        return Err(CliError::BadInput(
            "--gap: only the gap task takes a gap".into(),
        ));
    }
    let reading = match &args.reading {
        Some(name) => ReberReading::from_name(name).ok_or_else(|| {
            CliError::BadInput(format!(
                "--reading {name}: not a reading of Ring's protocol (try ring-stated or legal-set)"
            ))
        })?,
        None => ReberReading::ring_stated(),
    };
    // Any reading named on another task is refused, the default's name too: only the Reber
    // grammar has readings of Ring's protocol.
    if args.task != Task::Reber && (args.published_parameters || args.reading.is_some()) {
        return Err(CliError::BadInput(
            "--reading: only the Reber grammar has readings of Ring's protocol".into(),
        ));
    }
    if args.task != Task::Reber && args.output.is_some() {
        return Err(CliError::BadInput(
            "--output: only the Reber grammar has a choice of output layer (chosen for it)".into(),
        ));
    }
    let elman = if args.elman_copy_back {
        ElmanConfig::copy_back(SYMBOLS.len())
    } else {
        ElmanConfig::reber(SYMBOLS.len())
    };
    let mut plan = match args.task {
        Task::Reber => Plan {
            task: "reber",
            protocol: "ring1993",
            title: "Reber grammar: one continuous stream, online; until 100 strings in a row are \
                    entirely correct, then 128 fresh strings"
                .into(),
            gap: None,
            tth: match args.output.unwrap_or_else(|| default_output(&reading)) {
                Output::Linear => reading.setup(args.seed),
                Output::Softmax => reading.with_softmax(args.seed),
                Output::SoftmaxSurprise => reading.with_surprise(args.seed),
            },
            reading,
            tth_budget: TTH_REBER_BUDGET,
            elman,
            published: report::published_reber(),
        },
        Task::EmbeddedReber => Plan {
            task: "embedded-reber",
            protocol: "hochreiter1997",
            title: "Embedded Reber grammar: 256 training and 256 test strings, reset after each; \
                    until every prediction of both sets is right"
                .into(),
            gap: None,
            tth: TthSetup::embedded_reber(),
            reading,
            tth_budget: EMBEDDED_PASSES,
            elman,
            published: report::published_embedded_reber(),
        },
        Task::Gap => {
            let gap = args
                .gap
                .ok_or_else(|| CliError::BadInput("--gap N: the gap task needs a gap".into()))?;
            let task = GapTask::new(gap).ok_or_else(|| {
                CliError::BadInput(format!("--gap {gap}: must be between 1 and {MAX_GAP}"))
            })?;
            Plan {
                task: "gap",
                protocol: "mozer1992",
                title: format!(
                    "Variable-gap task, gap {gap}: X and Y sequences alternate ({} symbols); \
                     epochs until every element after the first is predicted",
                    task.alphabet()
                ),
                gap: Some(gap),
                tth: TthSetup::gap(task),
                reading,
                tth_budget: TTH_GAP_BUDGET,
                elman: ElmanConfig {
                    symbols: task.alphabet(),
                    ..elman
                },
                published: report::published_gap(gap),
            }
        }
    };
    plan.tth.config.growth = args.limits.limits().cap_growth(plan.tth.config.growth);
    Ok(plan)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Model {
    Tth,
    Elman,
}

fn run_one(
    plan: &Plan,
    model: Model,
    budget: u64,
    seed: u64,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    match (plan.task, model) {
        ("reber", Model::Tth) => {
            // The plan's TTH (with the limits' cap), its initial weights drawn for the seed.
            let mut setup = plan.tth.clone();
            setup.config.initial_weights = plan.reading.initial_weights(seed);
            benchmark::reber_tth(&setup, seed, &plan.reading.protocol(budget), progress)
        }
        ("reber", Model::Elman) => {
            benchmark::reber_elman(&plan.elman, seed, &plan.reading.protocol(budget), progress)
        }
        ("embedded-reber", Model::Tth) => benchmark::embedded_reber_tth(
            &plan.tth,
            seed,
            &EpochProtocol::embedded_reber(budget),
            progress,
        ),
        ("embedded-reber", Model::Elman) => benchmark::embedded_reber_elman(
            &plan.elman,
            seed,
            &EpochProtocol::embedded_reber(budget.div_ceil(256)),
            progress,
        ),
        (_, m) => {
            let task = GapTask::new(plan.gap.unwrap_or(1)).expect("validated in plan");
            let protocol = EpochProtocol::gap(budget);
            match m {
                Model::Tth => benchmark::gap_tth(&plan.tth, task, seed, &protocol, progress),
                Model::Elman => benchmark::gap_elman(&plan.elman, task, seed, &protocol, progress),
            }
        }
    }
}

fn run_model(
    plan: &Plan,
    model: Model,
    budget: u64,
    args: &SequencesArgs,
    bar: &ProgressBar,
) -> Result<Vec<RunRecord>, CliError> {
    let name = match model {
        Model::Tth => "TTH",
        Model::Elman => "Elman",
    };
    let mut runs = Vec::new();
    // `plan` checked that the last seed does not wrap.
    for seed in args.seed..=args.seed + (args.runs - 1) {
        bar.set_message(format!("{name}, seed {seed}"));
        let mut last_shown = 0;
        let record = run_one(plan, model, budget, seed, &mut |done| {
            if done >= last_shown + 100 || done < 100 {
                bar.set_message(format!("{name}, seed {seed}: {done}"));
                last_shown = done;
            }
        })
        .map_err(|e| CliError::Failure(format!("{name}, seed {seed}: {e}")))?;
        bar.inc(1);
        runs.push(record);
    }
    Ok(runs)
}

fn print_runs(report: &ModelReport, unit: &str) {
    outln!("\n{}: {}", report.model, report.parameters);
    outln!(
        "  {:>6} {:>7} {:>10} {:>6} {:>7} {:>9} {:>9}",
        "seed",
        "solved",
        unit,
        "units",
        "height",
        "test",
        "seconds"
    );
    let capped = report.runs.iter().filter(|r| r.refused_units > 0).count();
    for r in &report.runs {
        outln!(
            "  {:>6} {:>7} {:>10} {:>6} {:>7} {:>8.1}% {:>9.3}",
            r.seed,
            if r.solved { "yes" } else { "no" },
            r.presentations,
            r.high_level_units,
            r.max_height,
            100.0 * r.test_accuracy,
            r.seconds
        );
    }
    let s = &report.summary;
    match (
        s.mean_presentations,
        s.sd_presentations,
        s.best_presentations,
    ) {
        (Some(m), Some(sd), Some(best)) => outln!(
            "  {}/{} solved; {unit}: mean {m:.1} (sd {sd:.1}), best {best}; units {:.1}; \
             test {:.1}%; {:.3} s a run",
            s.solved_runs,
            report.runs.len(),
            s.mean_units,
            100.0 * s.mean_test_accuracy,
            s.mean_seconds
        ),
        _ => outln!(
            "  0/{} solved within {} {unit}; units {:.1}; test {:.1}%; {:.3} s a run",
            report.runs.len(),
            report.budget,
            s.mean_units,
            100.0 * s.mean_test_accuracy,
            s.mean_seconds
        ),
    }
    if capped > 0 {
        outln!(
            "  the unit cap refused new units in {capped} of {} runs",
            report.runs.len()
        );
        note!(
            "{}: the unit cap was reached in {capped} of {} runs (`refused_units` in the JSON \
             report)",
            report.model,
            report.runs.len()
        );
    }
}

fn criterion_words(c: Criterion) -> String {
    match c {
        Criterion::TopK => "right when the k most active outputs are the k legal successors".into(),
        Criterion::MostActiveLegal => "right when the most active output is legal".into(),
        Criterion::Threshold(t) => format!("right when exactly the legal outputs exceed {t}"),
    }
}

pub fn run(args: SequencesArgs) -> Result<(), CliError> {
    let plan = plan(&args)?;
    let models = if args.no_baseline { 1 } else { 2 };
    let bar = ProgressBar::new(args.runs * models);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} runs  {msg}").expect("a valid template"),
    );
    let tth_runs = run_model(&plan, Model::Tth, plan.tth_budget, &args, &bar)?;
    let mut baselines = Vec::new();
    if !args.no_baseline {
        let runs = run_model(&plan, Model::Elman, args.elman_budget, &args, &bar)?;
        let e = &plan.elman;
        baselines.push(ModelReport::new(
            "elman",
            format!(
                "{} hidden (tanh), softmax outputs, {}, eta {}",
                e.hidden,
                if e.through_time {
                    "BPTT over each string"
                } else {
                    "copy-back (no gradient through time)"
                },
                e.learning_rate
            ),
            args.elman_budget,
            runs,
        ));
    }
    bar.finish_and_clear();
    let tth_budget = match args.task {
        Task::EmbeddedReber => plan.tth_budget * 256,
        _ => plan.tth_budget,
    };
    let parameters = match args.task {
        Task::Reber => format!(
            "reading {}: {}, judged {}",
            plan.reading.name(),
            plan.tth.describe(),
            criterion_words(plan.reading.criterion)
        ),
        _ => plan.tth.describe(),
    };
    let report = TaskReport {
        task: plan.task.into(),
        protocol: plan.protocol.into(),
        gap: plan.gap,
        tth: ModelReport::new("tth", parameters, tth_budget, tth_runs),
        baselines,
        published: plan.published.clone(),
    };
    let unit = if args.task == Task::Gap {
        "epochs"
    } else {
        "strings"
    };
    outln!("{}", plan.title);
    print_runs(&report.tth, unit);
    for b in &report.baselines {
        print_runs(b, unit);
    }
    outln!("\nPublished:");
    for p in &report.published {
        outln!(
            "  {:<32} {:<30} {:<45} {}",
            p.source,
            p.model,
            p.presentations,
            p.units
        );
    }
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
        write_atomic(path, text.as_bytes())?;
    }
    Ok(())
}
