//! The flags of `tth sequences` and the request they make: the experiment's plan (task,
//! protocol, both models' set-ups and budgets, the published figures) and the runs to make.

use crate::cmd::CliError;
use crate::limits::LimitArgs;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use tth::run::sequences::{Plan, SequencesRequest, Task};
use tth_sequences::benchmark::TthSetup;
use tth_sequences::elman::ElmanConfig;
use tth_sequences::gap::{GapTask, MAX_GAP};
use tth_sequences::reading::ReberReading;
use tth_sequences::reber::SYMBOLS;
use tth_sequences::report;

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
pub enum TaskName {
    /// The Reber grammar, Ring's continuous-stream protocol.
    Reber,
    /// The embedded Reber grammar, Hochreiter and Schmidhuber's protocol.
    EmbeddedReber,
    /// Mozer's variable-gap task (give the gap with --gap).
    Gap,
}

impl TaskName {
    fn task(self) -> Task {
        match self {
            TaskName::Reber => Task::Reber,
            TaskName::EmbeddedReber => Task::EmbeddedReber,
            TaskName::Gap => Task::Gap,
        }
    }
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
    task: TaskName,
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

/// The request of the flags, and where the JSON goes; a flag the task does not take, or out
/// of range, is refused.
pub fn request(args: SequencesArgs) -> Result<(SequencesRequest, Option<PathBuf>), CliError> {
    let plan = plan(&args)?;
    let request = SequencesRequest {
        task: args.task.task(),
        plan,
        runs: args.runs,
        seed: args.seed,
        elman_budget: args.elman_budget,
        baseline: !args.no_baseline,
    };
    Ok((request, args.json))
}

/// The flags' ranges, and the flags only one task takes.
fn check_flags(args: &SequencesArgs) -> Result<(), CliError> {
    if args.runs == 0 {
        return Err(CliError::BadInput("--runs: must be at least 1".into()));
    }
    crate::cmd::check_seed_range(args.seed, args.runs)?;
    if args.elman_budget == 0 {
        return Err(CliError::BadInput(
            "--elman-budget: must be at least 1".into(),
        ));
    }
    if args.gap.is_some() && args.task != TaskName::Gap {
        return Err(CliError::BadInput(
            "--gap: only the gap task takes a gap".into(),
        ));
    }
    Ok(())
}

/// The reading `--reading` names (Ring's stated one by default), refused on other tasks.
fn reading(args: &SequencesArgs) -> Result<ReberReading, CliError> {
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
    if args.task != TaskName::Reber && (args.published_parameters || args.reading.is_some()) {
        return Err(CliError::BadInput(
            "--reading: only the Reber grammar has readings of Ring's protocol".into(),
        ));
    }
    if args.task != TaskName::Reber && args.output.is_some() {
        return Err(CliError::BadInput(
            "--output: only the Reber grammar has a choice of output layer (chosen for it)".into(),
        ));
    }
    Ok(reading)
}

fn plan(args: &SequencesArgs) -> Result<Plan, CliError> {
    check_flags(args)?;
    let reading = reading(args)?;
    let elman = if args.elman_copy_back {
        ElmanConfig::copy_back(SYMBOLS.len())
    } else {
        ElmanConfig::reber(SYMBOLS.len())
    };
    let mut plan = match args.task {
        TaskName::Reber => Plan {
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
        TaskName::EmbeddedReber => Plan {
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
        TaskName::Gap => gap_plan(args.gap, reading, elman)?,
    };
    plan.tth.config.growth = args.limits.limits().cap_growth(plan.tth.config.growth);
    Ok(plan)
}

/// The variable-gap task's plan (`--gap` is required and in range).
fn gap_plan(
    gap: Option<usize>,
    reading: ReberReading,
    elman: ElmanConfig,
) -> Result<Plan, CliError> {
    let gap = gap.ok_or_else(|| CliError::BadInput("--gap N: the gap task needs a gap".into()))?;
    let task = GapTask::new(gap).ok_or_else(|| {
        CliError::BadInput(format!("--gap {gap}: must be between 1 and {MAX_GAP}"))
    })?;
    Ok(Plan {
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
    })
}
