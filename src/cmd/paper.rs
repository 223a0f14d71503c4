//! `tth paper`: the paper's three phases (imitation, bootstrapping by Q-learning, continual
//! adaptation to a changed task), printed as the paper's tables (Figs. 2, 3 and 6).
//!
//! `--env abstract` runs them on the decision-level path tasks: task files
//! (`data/tasks/*.json`) or maze grids reduced to their optimal path's events, the paper's
//! Fig. 1 and Fig. 5 tasks by default; `--env khepera` needs the simulator.

use super::CliError;
use crate::fsio::{Files, lock_dir, read_input, write_atomic};
use crate::khepera_run::{
    FIG1_MAZE, FIG5_MAZE, checkpoint_names, cli_error, load_latest, load_senses, save,
};
use crate::limits::LimitArgs;
use crate::render::paper_pictures::{self, paper_pictures};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tth_input::Limits;
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperRun};
use tth_khepera::run::grid_timing;
use tth_maze::TrialRule;
use tth_maze::vocab::{Action, Sensation};
use tth_maze::{AddedAction, Maze};
use tth_path::PathTask;
use tth_path::paper::vocabulary;
use tth_path::paper::{run_paper, run_paper_on_grid};
use tth_rl::Phase;
use tth_rl::phases::{PhasesConfig, Preset};
use tth_rl::report::NamedEvent;
use tth_rl::report::PaperReport;

const DEFAULT_SEED: u64 = 1;

/// Where the learner lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EnvKind {
    /// The simulated Khepera robot in a maze.
    Khepera,
    /// The decision-level task: the maze reduced to its decision points.
    Abstract,
}

/// The named parameter sets of the three phases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    /// The paper's parameters (reproduces Figs. 2, 3 and 6).
    Paper,
    /// The robust setting.
    Robust,
}

impl PresetArg {
    fn preset(self) -> Preset {
        match self {
            PresetArg::Paper => Preset::Paper,
            PresetArg::Robust => Preset::Robust,
        }
    }

    fn name(self) -> &'static str {
        self.preset().name()
    }

    /// A line before the tables naming a preset other than the paper's (whose output stays
    /// the paper's tables alone).
    fn header(self) -> String {
        match self {
            PresetArg::Paper => String::new(),
            PresetArg::Robust => "Parameters: the robust preset (not the paper's)\n\n".into(),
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

/// A line before the tables naming a rule other than the paper's.
fn rule_header(rule: TrialRule) -> String {
    if rule.is_papers() {
        String::new()
    } else {
        format!(
            "Trial rule: {} (not the paper's: a behaviour that makes no progress ends the trial)\n\n",
            rule.name()
        )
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

/// The built-in maze learned after `--add-action`.
const FIG1_BACK_MAZE: &str = include_str!("../../mazes/fig1-back.maze");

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
    env: EnvKind,
    /// The learners' parameters: the paper's, or the robust setting for long paths and
    /// changed mazes (normalised steps, lesson replay, the continual learner's systematic
    /// search). Not with --resume, which goes on with the run's own.
    #[arg(long, value_enum, default_value = "paper", conflicts_with = "resume")]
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
    /// The learner's trained senses (written by `tth perception`; default: the built-in ones,
    /// trained with seed 1).
    #[arg(long, value_name = "FILE")]
    perception: Option<PathBuf>,
    #[command(flatten)]
    limits: LimitArgs,
}

/// Reads a decision-level task: a task file (JSON, as data/tasks/fig1.json), or a maze grid
/// whose optimal path's significant events make the task.
fn read_task(path: &Path, limits: &Limits) -> Result<(PathTask, Option<Maze>), CliError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_path::input::load_with_maze(&path.display().to_string(), &bytes, limits)
        .map_err(|e| CliError::BadInput(e.to_string()))
}

/// The maze of `path` for the grid environment, or the built-in one; a task file is refused
/// (it has only the right path's decisions, not the corridors a wrong turn leads into).
fn read_grid(
    path: Option<&Path>,
    flag: &str,
    name: &str,
    builtin: &str,
    limits: &Limits,
) -> Result<Maze, CliError> {
    match path {
        Some(p) => match read_task(p, limits)? {
            (_, Some(maze)) => Ok(maze),
            (_, None) => Err(CliError::BadInput(format!(
                "{}: {flag} is a task file, which has only the right path's decisions; the \
                 paper's trial rule and --add-action need the maze grid (or use --trial-rule \
                 no-progress without --add-action)",
                p.display()
            ))),
        },
        None => tth_maze::input::parse(name, builtin).map_err(|e| CliError::Failure(e.to_string())),
    }
}

/// The preset's configuration with the unit cap applied to both networks' growth.
/// Checked by tth-rl's one validation of the settings (the one plans and the Python package
/// use), against the task's four sensations and four actions: a limit flag can take a
/// setting out of range (`--max-units` past the engine's cap).
fn phases_config(preset: PresetArg, limits: &Limits) -> Result<PhasesConfig, CliError> {
    let mut config = preset.preset().config();
    config.network.growth = limits.cap_growth(config.network.growth);
    config.utilities_growth = limits.cap_growth(config.utilities_growth);
    config
        .validate_for(Sensation::ALL.len(), Action::ALL.len())
        .map_err(|e| CliError::BadInput(format!("the {} preset: {e}", preset.name())))?;
    Ok(config)
}

/// The report and the tables a run writes into its directory.
const REPORTS: [&str; 2] = ["report.json", "tables.txt"];

pub fn run(args: PaperArgs) -> Result<(), CliError> {
    files(&args).check()?;
    match args.env {
        EnvKind::Khepera => run_khepera(&args),
        EnvKind::Abstract => run_abstract(&args),
    }
}

/// What a run reads and writes: the mazes (or the checkpoints it resumes), and the files of
/// its directory and `--json`.
fn files(args: &PaperArgs) -> Files {
    let owned = |names: &[&str]| names.iter().map(|n| n.to_string()).collect::<Vec<_>>();
    let mut written = owned(&REPORTS);
    written.push(tth_core::DirLock::FILE_NAME.to_string());
    if args.env == EnvKind::Khepera {
        written.extend(owned(&paper_pictures::NAMES));
    }
    let checkpoints = checkpoint_names();
    let mut files = Files::default()
        .read("--maze", args.maze.as_deref())
        .read("--changed", args.changed.as_deref())
        .read("--then", args.then.as_deref())
        .read("--perception", args.perception.as_deref())
        .read_in("--resume", args.resume.as_deref(), &checkpoints)
        .write("--json", args.json.as_deref())
        .write_in("--out", args.out.as_deref(), &written)
        .write_in("--resume", args.resume.as_deref(), &written);
    if args.env == EnvKind::Khepera {
        files = files.write_in("--out", args.out.as_deref(), &checkpoints);
    }
    files
}

fn run_abstract(args: &PaperArgs) -> Result<(), CliError> {
    if args.resume.is_some() {
        return Err(CliError::BadInput(
            "--resume is not supported with --env abstract (a run takes well under a second)"
                .into(),
        ));
    }
    let rule = args
        .trial_rule
        .map_or(TrialRule::DEFAULT, TrialRuleArg::rule);
    if let Some(action) = args.add_action {
        return run_added_action(args, action.action(), rule);
    }
    let limits = args.limits.limits();
    let config = phases_config(args.preset, &limits)?;
    let seed = args.seed.unwrap_or(DEFAULT_SEED);
    // The inputs are read and checked before the directory is taken and the run starts.
    enum Inputs {
        Tasks(PathTask, PathTask),
        Grids(Maze, Maze),
    }
    let inputs = if rule == TrialRule::NoProgress {
        // The decision-level task, as before the grid: any wrong action ends the trial.
        let original = match &args.maze {
            Some(p) => read_task(p, &limits)?.0,
            None => PathTask::fig1(),
        };
        let changed = match &args.changed {
            Some(p) => read_task(p, &limits)?.0,
            None => PathTask::fig5(),
        };
        Inputs::Tasks(original, changed)
    } else {
        let original = read_grid(
            args.maze.as_deref(),
            "--maze",
            "mazes/fig1.maze",
            FIG1_MAZE,
            &limits,
        )?;
        let changed = read_grid(
            args.changed.as_deref(),
            "--changed",
            "mazes/fig5.maze",
            FIG5_MAZE,
            &limits,
        )?;
        Inputs::Grids(original, changed)
    };
    let _lock = args.out.as_deref().map(lock_dir).transpose()?;
    let run = match &inputs {
        Inputs::Tasks(original, changed) => run_paper(original, changed, &config, seed).map(Some),
        Inputs::Grids(original, changed) => {
            let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
            run_paper_on_grid(original, changed, rule, timing, &config, seed)
        }
    };
    let (outcome, mut report) = run
        .map_err(|e| CliError::Failure(format!("the run failed: {e}")))?
        .ok_or_else(|| CliError::BadInput("the maze has no way from the start to a goal".into()))?;
    report.trial_rule = Some(rule.name().to_string());
    note_unit_cap(&report, &limits);
    report.preset = Some(args.preset.name().to_string());
    let text = rule_header(rule) + &args.preset.header() + &PaperReport::text(&outcome, &report);
    let json = serde_json::to_string_pretty(&report)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    if let Some(dir) = &args.out {
        write_reports(dir, &json, &text)?;
    }
    if let Some(path) = &args.json {
        write_atomic(path, json.as_bytes())?;
    }
    out!("{text}");
    Ok(())
}

/// `--add-action`: the paper's run on the grids under either rule (`tth_path::added`), then
/// the behaviour added and `--then` learned with it.
fn run_added_action(
    args: &PaperArgs,
    action: AddedAction,
    rule: TrialRule,
) -> Result<(), CliError> {
    let limits = args.limits.limits();
    let config = phases_config(args.preset, &limits)?;
    let grid = |path: &Option<PathBuf>, flag, name, builtin| {
        read_grid(path.as_deref(), flag, name, builtin, &limits)
    };
    let original = grid(&args.maze, "--maze", "mazes/fig1.maze", FIG1_MAZE)?;
    let changed = grid(&args.changed, "--changed", "mazes/fig5.maze", FIG5_MAZE)?;
    let then = grid(&args.then, "--then", "mazes/fig1-back.maze", FIG1_BACK_MAZE)?;
    let _lock = args.out.as_deref().map(lock_dir).transpose()?;
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let seed = args.seed.unwrap_or(DEFAULT_SEED);
    let mut run = tth_path::added::run_paper_then_add_action(
        &original, &changed, &then, action, rule, timing, &config, seed,
    )
    .map_err(|e| CliError::Failure(format!("the run failed: {e}")))?
    .ok_or_else(|| CliError::BadInput("the maze has no way from the start to a goal".into()))?;
    note_unit_cap(&run.report, &limits);
    run.report.preset = Some(args.preset.name().to_string());
    let text = rule_header(rule) + &args.preset.header() + &run.text();
    let json = run
        .json()
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    if let Some(dir) = &args.out {
        write_reports(dir, &json, &text)?;
    }
    if let Some(path) = &args.json {
        write_atomic(path, json.as_bytes())?;
    }
    out!("{text}");
    Ok(())
}

/// The report and the tables, into the run's directory.
fn write_reports(dir: &Path, json: &str, text: &str) -> Result<(), CliError> {
    let [report, tables] = REPORTS;
    write_atomic(&dir.join(report), json.as_bytes())?;
    write_atomic(&dir.join(tables), text.as_bytes())
}

/// Says on standard error when the unit cap refused growth (the report's
/// `adaptation.refused_growth` counts the refusals over the network's whole life).
fn note_unit_cap(report: &PaperReport, limits: &Limits) {
    let refused = report.adaptation.refused_growth;
    if refused > 0 {
        note!(
            "the unit cap of {} units was reached and refused {refused} creations; the network \
             may be too small (raise it with --max-units)",
            limits.max_units
        );
    }
}

/// The simulated report: the abstract report's fields, and what perception and following did.
#[derive(Debug, Serialize)]
struct KheperaReport<'a> {
    #[serde(flatten)]
    paper: &'a PaperReport,
    maze: &'a str,
    changed: &'a str,
    perception: &'a tth_khepera::senses::SensesReport,
    follow_error_mm: FollowError,
    /// The events the learner perceived equal the teacher's true actions.
    events_match_teacher: bool,
    teacher_events: Vec<NamedEvent>,
}

#[derive(Debug, Serialize)]
struct FollowError {
    mean: f64,
    max: f64,
}

fn run_khepera(args: &PaperArgs) -> Result<(), CliError> {
    if args.add_action.is_some() {
        return Err(CliError::BadInput(
            "--add-action needs --env abstract: the simulator has no turn_back behaviour yet"
                .into(),
        ));
    }
    let started = Instant::now();
    // A new run's trials end by the rule asked for; a resumed run's by its own
    // (`PaperRun::env`, which `worlds` uses).
    let rule = args
        .trial_rule
        .map_or(TrialRule::DEFAULT, TrialRuleArg::rule);
    let setup = KheperaSetup {
        env: EnvConfig::for_rule(rule),
        ..KheperaSetup::default()
    };
    let limits = args.limits.limits();
    let (mut state, dir, _lock) = match &args.resume {
        Some(dir) => {
            if args.maze.is_some() || args.changed.is_some() || args.perception.is_some() {
                return Err(CliError::BadInput(
                    "--resume continues a run with its own mazes and senses: leave out --maze, \
                     --changed and --perception"
                        .into(),
                ));
            }
            if !dir.is_dir() {
                return Err(CliError::BadInput(format!(
                    "{}: no checkpoint to resume from (there is no such directory)",
                    dir.display()
                )));
            }
            let lock = lock_dir(dir)?;
            let state = load_latest(dir, &limits)?;
            if let Some(seed) = args.seed
                && seed != state.run.seed
            {
                return Err(CliError::BadInput(format!(
                    "{}: the run there has seed {}, not {seed} (leave out --seed to continue it)",
                    dir.display(),
                    state.run.seed,
                )));
            }
            (state, Some(dir.clone()), Some(lock))
        }
        None => {
            // Both mazes are checked before the long work starts.
            let maze = maze_text(args.maze.as_deref(), "mazes/fig1.maze", FIG1_MAZE, &limits)?;
            let changed = maze_text(
                args.changed.as_deref(),
                "mazes/fig5.maze",
                FIG5_MAZE,
                &limits,
            )?;
            let saved = load_senses(args.perception.as_deref(), &limits)?;
            let lock = args.out.as_deref().map(lock_dir).transpose()?;
            let bar = progress_bar();
            bar.set_message("following the teacher");
            let seed = args.seed.unwrap_or(DEFAULT_SEED);
            let state = PaperRun::with_senses(
                maze,
                changed,
                &setup,
                phases_config(args.preset, &limits)?,
                saved,
                seed,
            )
            .map_err(cli_error)?;
            bar.finish_and_clear();
            (state, args.out.clone(), lock)
        }
    };
    let mut worlds = state.worlds(&setup).map_err(cli_error)?;
    let bar = progress_bar();
    bar.set_position(state.run.last_done().map_or(0, |p| p.number() as u64));
    while let Some(phase) = state.run.next_phase() {
        bar.set_message(match phase {
            Phase::Imitation => "imitation: training the TTH on the recorded events",
            Phase::Bootstrap => "bootstrapping: Q-learning trials in the maze",
            Phase::Adaptation => "adaptation: continual learning in the changed maze",
        });
        state.advance(&mut worlds).map_err(cli_error)?;
        if let Some(dir) = &dir {
            save(dir, phase, &state)?;
        }
        bar.set_position(phase.number() as u64);
    }
    bar.finish_and_clear();
    let outcome = state
        .run
        .outcome()
        .ok_or_else(|| CliError::Failure("the run ended before its last phase".into()))?;
    let mut report = PaperReport::new(&outcome, &state.run.demo, "khepera", &vocabulary());
    // A resumed run goes on with the parameters it was started with: its preset is the one
    // they are (none if they are neither, as when resumed under other limits).
    let preset = match args.resume {
        None => Some(args.preset),
        Some(_) => [PresetArg::Paper, PresetArg::Robust]
            .into_iter()
            .find(|&p| phases_config(p, &limits).is_ok_and(|c| c == state.run.config)),
    };
    report.preset = preset.map(|p| p.name().to_string());
    let run_rule = state.env.rule();
    report.trial_rule = Some(run_rule.map_or("custom", TrialRule::name).to_string());
    note_unit_cap(&report, &limits);
    let a = &state.apprenticeship;
    let names = |events: &[tth_khepera::follower::Event]| -> Vec<NamedEvent> {
        events
            .iter()
            .map(|e| NamedEvent {
                sensation: e.sensation.name().to_string(),
                action: e.action.name().to_string(),
            })
            .collect()
    };
    let full = KheperaReport {
        paper: &report,
        maze: &state.maze.name,
        changed: &state.changed.name,
        perception: &a.senses_report,
        follow_error_mm: FollowError {
            mean: a.follow_error_mm.0,
            max: a.follow_error_mm.1,
        },
        events_match_teacher: a.events_match_truth(),
        teacher_events: names(&a.truth),
    };
    let mut text = format!(
        "The learner followed the teacher through {} and recorded {} events ({} the teacher's \
         true actions)\nperception on held-out readings: light {:.1} %, turn recall {:.1} % \
         ({} false); following error mean {:.1} mm\n\n",
        state.maze.name,
        a.events.len(),
        if a.events_match_truth() {
            "equal to"
        } else {
            "NOT equal to"
        },
        100.0 * a.senses_report.light_accuracy,
        100.0 * a.senses_report.turn_recall,
        a.senses_report.false_detections,
        a.follow_error_mm.0
    );
    text.push_str(&run_rule.map_or(String::new(), rule_header));
    text.push_str(&preset.map_or(String::new(), PresetArg::header));
    text.push_str(&PaperReport::text(&outcome, &report));
    let json = serde_json::to_string_pretty(&full)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    if let Some(dir) = &dir {
        write_reports(dir, &json, &text)?;
        let original = state.maze.parse().map_err(cli_error)?;
        let changed = state.changed.parse().map_err(cli_error)?;
        for (name, svg) in paper_pictures(&state, &original, &changed) {
            write_atomic(&dir.join(name), svg.as_bytes())?;
        }
    }
    if let Some(path) = &args.json {
        write_atomic(path, json.as_bytes())?;
    }
    out!("{text}");
    outln!("\n(took {:.1} s)", started.elapsed().as_secs_f64());
    Ok(())
}

/// The maze file the user named (checked), or the built-in one.
fn maze_text(
    path: Option<&Path>,
    name: &str,
    builtin: &str,
    limits: &Limits,
) -> Result<MazeText, CliError> {
    Ok(match path {
        Some(p) => {
            let shown = p.display().to_string();
            let bytes = read_input(p, limits.max_file_bytes)?;
            let (_, text) = tth_maze::input::load(&shown, &bytes, limits)
                .map_err(|e| CliError::BadInput(e.to_string()))?;
            MazeText::new(shown, text)
        }
        None => MazeText::new(name, builtin),
    })
}

/// A bar over the three phases; indicatif hides it when stderr is not a terminal.
fn progress_bar() -> ProgressBar {
    let bar = ProgressBar::new(3);
    bar.set_style(
        ProgressStyle::with_template("{spinner} phase {pos}/{len} [{bar:20}] {msg} ({elapsed})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar
}
