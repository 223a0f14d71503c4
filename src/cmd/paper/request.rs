//! The flags of `tth paper` and the request they make.

use crate::cmd::CliError;
use crate::limits::LimitArgs;
use crate::render::paper_pictures;
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};
use tth::fsio::Files;
use tth::khepera_run::checkpoint_names;
use tth::run::paper::{EnvKind, PaperRequest};
use tth_maze::{AddedAction, AddedSense, TrialRule};
use tth_rl::preset::Preset;

/// The report and the tables a run writes into its directory.
pub const REPORTS: [&str; 2] = ["report.json", "tables.txt"];

/// Where the learner lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EnvArg {
    /// The simulated Khepera robot in a maze.
    Khepera,
    /// The decision-level task: the maze reduced to its decision points.
    Abstract,
}

impl EnvArg {
    fn kind(self) -> EnvKind {
        match self {
            EnvArg::Khepera => EnvKind::Khepera,
            EnvArg::Abstract => EnvKind::Abstract,
        }
    }
}

/// The named parameter sets of the three phases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    /// The default: the paper's figures with its units, and nearly every solvable changed
    /// maze learned (PhasesConfig::standard).
    Standard,
    /// The paper's own parameters (its Figs. 2, 3 and 6; few changed mazes learned).
    Paper,
    /// For long paths and changed mazes, growing more units.
    Robust,
}

impl PresetArg {
    fn preset(self) -> Preset {
        match self {
            PresetArg::Standard => Preset::Standard,
            PresetArg::Paper => Preset::Paper,
            PresetArg::Robust => Preset::Robust,
        }
    }
}

/// How a trial ends (`tth_maze::TrialRule`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TrialRuleArg {
    /// The paper's: a trial ends at `stop`, on a collision, or when its decision or time
    /// budget runs out; a wrong turn is lived through.
    Paper,
    /// Not the paper's: a behaviour that makes no progress ends the trial.
    NoProgress,
}

impl TrialRuleArg {
    fn rule(self) -> TrialRule {
        match self {
            TrialRuleArg::Paper => TrialRule::Paper,
            TrialRuleArg::NoProgress => TrialRule::NoProgress,
        }
    }
}

/// A behaviour added in mid-life (`tth_maze::AddedAction`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AddedActionArg {
    /// A half turn on the spot, then on to the next decision point.
    TurnBack,
}

impl AddedActionArg {
    fn action(self) -> AddedAction {
        match self {
            AddedActionArg::TurnBack => AddedAction::TurnBack,
        }
    }
}

/// The sensation of `--add-sense`, by its table or its flag name.
fn parse_sense(name: &str) -> Result<AddedSense, String> {
    AddedSense::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = AddedSense::ALL.iter().map(|s| s.name()).collect();
        format!("no sense `{name}`; the senses are {}", known.join(", "))
    })
}

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// The original maze (a grid, as mazes/fig1.maze; with --env abstract also a task file,
    /// as data/tasks/fig1.json).
    #[arg(long, value_name = "FILE")]
    maze: Option<PathBuf>,
    /// The changed task adapted to in the last phase (default: the paper's Fig. 5).
    #[arg(long, value_name = "FILE")]
    changed: Option<PathBuf>,
    /// The simulator or the decision-level abstraction.
    #[arg(long, value_enum, default_value = "khepera")]
    env: EnvArg,
    /// The learners' parameters: `standard` (the default: the paper's figures and units, and
    /// nearly every solvable changed maze), `paper` (the paper's own parameters), or `robust`
    /// (long paths and changed mazes, more units). The tables' first line names the preset.
    /// Not with --resume, which goes on with the run's own.
    #[arg(
        long,
        value_enum,
        default_value = "standard",
        conflicts_with = "resume"
    )]
    preset: PresetArg,
    /// How a trial ends: `paper` (at `stop`, a collision or a budget, as the paper's Fig. 4;
    /// with --env abstract it needs maze grids, not task files) or `no-progress` (not the
    /// paper's: a behaviour that makes no progress ends the trial) [default: the library's,
    /// `tth_maze::TrialRule::DEFAULT`]. Not with --resume, which goes on with the run's own.
    #[arg(long, value_enum, conflicts_with = "resume")]
    trial_rule: Option<TrialRuleArg>,
    /// Seeds every random choice [default: 1, or with --resume the run's own].
    #[arg(long)]
    seed: Option<u64>,
    /// Writes report.json and tables.txt into this directory (and, with the simulator, the
    /// pictures and a checkpoint after each phase), holding it against a second run while it
    /// works (DIR/tth.lock). Not with --resume, which writes into the directory it resumes.
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    out: Option<PathBuf>,
    /// Writes the JSON report to this file.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Resumes a run from its checkpoints, with its own seed and mazes, and writes the rest
    /// of its files there.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// A behaviour added in mid-life, after adaptation (--env abstract, on the maze grids):
    /// `turn-back`, one behaviour for the two turns of turning round. It joins the network as
    /// a new output; the greedy paths learned on both mazes are checked unchanged to the bit,
    /// then the maze of --then is learned with it.
    #[arg(long, value_enum, value_name = "ACTION", conflicts_with = "resume")]
    add_action: Option<AddedActionArg>,
    /// The maze learned after --add-action [default: the built-in mazes/fig1-back.maze, fig1
    /// started facing its dead end, which under the no-progress rule only turn_back solves].
    #[arg(long, value_name = "FILE", requires = "add_action")]
    then: Option<PathBuf>,
    /// A sensation added in mid-life where a conflict is found: `corridor_length`, the
    /// corridor driven since the last decision, short or long (on the grids its cells; in the
    /// simulator the wheel encoders' distance). If the changed maze's demonstration conflicts
    /// with the original's, it joins the network as a new input before adaptation, the
    /// original's learned greedy path checked unchanged to the bit. A simulated run with it
    /// writes no checkpoints.
    #[arg(long, value_name = "SENSE", value_parser = parse_sense, conflicts_with_all = ["resume", "add_action"])]
    add_sense: Option<AddedSense>,
    /// The learner's trained senses (written by `tth perception`; default: the built-in ones,
    /// trained with seed 1).
    #[arg(long, value_name = "FILE")]
    perception: Option<PathBuf>,
    #[command(flatten)]
    limits: LimitArgs,
}

/// The request of the flags and the JSON file to write: its files checked (no output on an
/// input), and the combinations the run cannot take refused.
pub fn request(args: PaperArgs) -> Result<(PaperRequest, Option<PathBuf>), CliError> {
    let request = PaperRequest {
        rule: args
            .trial_rule
            .map_or(TrialRule::DEFAULT, TrialRuleArg::rule),
        limits: args.limits.limits(),
        maze: args.maze,
        changed: args.changed,
        env: args.env.kind(),
        preset: args.preset.preset(),
        seed: args.seed,
        out: args.out,
        resume: args.resume,
        perception: args.perception,
        add_action: args.add_action.map(AddedActionArg::action),
        then: args.then,
        add_sense: args.add_sense,
    };
    files(&request, args.json.as_deref()).check()?;
    request.check()?;
    Ok((request, args.json))
}

/// What a run reads and writes: the mazes (or the checkpoints it resumes), and the files of
/// its directory and `--json`.
fn files(request: &PaperRequest, json: Option<&Path>) -> Files {
    let owned = |names: &[&str]| names.iter().map(|n| n.to_string()).collect::<Vec<_>>();
    let mut written = owned(&REPORTS);
    written.push(tth_core::DirLock::FILE_NAME.to_string());
    if request.env == EnvKind::Khepera {
        written.extend(owned(&paper_pictures::NAMES));
    }
    let checkpoints = checkpoint_names();
    let mut files = Files::default()
        .read("--maze", request.maze.as_deref())
        .read("--changed", request.changed.as_deref())
        .read("--then", request.then.as_deref())
        .read("--perception", request.perception.as_deref())
        .read_in("--resume", request.resume.as_deref(), &checkpoints)
        .write("--json", json)
        .write_in("--out", request.out.as_deref(), &written)
        .write_in("--resume", request.resume.as_deref(), &written);
    if request.env == EnvKind::Khepera {
        files = files.write_in("--out", request.out.as_deref(), &checkpoints);
    }
    files
}
