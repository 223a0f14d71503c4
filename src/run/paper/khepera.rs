//! `tth paper --env khepera`: the three phases in the simulator, a new run or one resumed
//! from its checkpoints, with a checkpoint written after each phase into the run's directory.

use super::inputs::{paper_maze_texts, phases_config};
use super::request::{DEFAULT_SEED, PaperRequest};
use crate::error::RunError;
use crate::khepera_run::{cli_error, load_latest, load_senses, save};
use crate::out_dir::{HeldDir, lock_dir};
use crate::progress::Progress;
use std::path::{Path, PathBuf};
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, PaperRun};
use tth_maze::TrialRule;
use tth_maze::fewest::demonstration;
use tth_maze::path_events;
use tth_path::paper::vocabulary;
use tth_rl::Phase;
use tth_rl::phases::PhasesOutcome;
use tth_rl::preset::Preset;
use tth_rl::report::{PaperFewest, PaperReport};

/// A finished simulated run: the run with everything it saw, its outcome and report, the
/// preset and rule it ran under (none if they are neither of the named ones), and the
/// directory its files go into, held until they are written.
#[derive(Debug)]
pub struct KheperaOutcome {
    pub state: PaperRun,
    pub outcome: PhasesOutcome,
    pub report: PaperReport,
    pub preset: Option<Preset>,
    pub rule: Option<TrialRule>,
    pub dir: Option<PathBuf>,
    pub lock: Option<HeldDir>,
}

/// Runs (or resumes) the simulated paper; `progress` hears of every phase.
pub fn run_khepera(
    request: &PaperRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<KheperaOutcome, RunError> {
    // A new run's trials end by the rule asked for; a resumed run's by its own
    // (`PaperRun::env`, which `worlds` uses).
    let setup = KheperaSetup {
        env: EnvConfig::for_rule(request.rule),
        ..KheperaSetup::default()
    };
    let (mut state, dir, lock) = match &request.resume {
        Some(dir) => resumed(request, dir)?,
        None => started(request, &setup, progress)?,
    };
    let mut worlds = state.worlds(&setup).map_err(cli_error)?;
    let done = state.run.last_done().map_or(0, |p| p.number() as u64);
    progress(Progress::new(done, 3, ""));
    while let Some(phase) = state.run.next_phase() {
        let doing = match phase {
            Phase::Imitation => "imitation: training the TTH on the recorded events",
            Phase::Bootstrap => "bootstrapping: Q-learning trials in the maze",
            Phase::Adaptation => "adaptation: continual learning in the changed maze",
        };
        progress(Progress::new(phase.number() as u64 - 1, 3, doing));
        state.advance(&mut worlds).map_err(cli_error)?;
        if let Some(dir) = &dir {
            save(dir, phase, &state)?;
        }
        progress(Progress::new(phase.number() as u64, 3, doing));
    }
    finished(request, state, dir, lock)
}

/// The fewest units for the run's tasks: the events the learner perceived on the original
/// (what it was taught), the grid planner's path on the changed maze (a maze that cannot be
/// read or solved counts as an empty task: the run has refused it before).
fn fewest(state: &PaperRun) -> PaperFewest {
    let changed = state.changed.parse().ok().and_then(|m| path_events(&m));
    PaperFewest::of(
        &state.run.demo,
        &demonstration(&changed.unwrap_or_default()),
    )
}

/// The outcome of a run whose phases are done, and its report.
fn finished(
    request: &PaperRequest,
    state: PaperRun,
    dir: Option<PathBuf>,
    lock: Option<HeldDir>,
) -> Result<KheperaOutcome, RunError> {
    let outcome = state
        .run
        .outcome()
        .ok_or_else(|| RunError::Failure("the run ended before its last phase".into()))?;
    let mut report = PaperReport::new(&outcome, &state.run.demo, "khepera", &vocabulary());
    // A resumed run goes on with the parameters it was started with: its preset is the one
    // they are (none if they are neither, as when resumed under other limits).
    let preset = match request.resume {
        None => Some(request.preset),
        Some(_) => Preset::ALL
            .into_iter()
            .find(|&p| phases_config(p, &request.limits).is_ok_and(|c| c == state.run.config)),
    };
    report.preset = preset.map(|p| p.name().to_string());
    let rule = state.env.rule();
    report.trial_rule = Some(rule.map_or("custom", TrialRule::name).to_string());
    report.fewest = Some(fewest(&state));
    Ok(KheperaOutcome {
        state,
        outcome,
        report,
        preset,
        rule,
        dir,
        lock,
    })
}

type Started = (PaperRun, Option<PathBuf>, Option<HeldDir>);

/// The run saved in `dir`, its directory held.
fn resumed(request: &PaperRequest, dir: &Path) -> Result<Started, RunError> {
    if !dir.is_dir() {
        return Err(RunError::BadInput(format!(
            "{}: no checkpoint to resume from (there is no such directory)",
            dir.display()
        )));
    }
    let lock = lock_dir(dir)?;
    let state = load_latest(dir, &request.limits)?;
    if let Some(seed) = request.seed
        && seed != state.run.seed
    {
        return Err(RunError::BadInput(format!(
            "{}: the run there has seed {}, not {seed} (leave out --seed to continue it)",
            dir.display(),
            state.run.seed,
        )));
    }
    Ok((state, Some(dir.to_path_buf()), Some(lock)))
}

/// A new run: both mazes and the senses checked before the long work starts, the output
/// directory held, the learner following the teacher.
fn started(
    request: &PaperRequest,
    setup: &KheperaSetup,
    progress: &mut dyn FnMut(Progress),
) -> Result<Started, RunError> {
    let limits = &request.limits;
    let (maze, changed) = paper_maze_texts(request)?;
    let saved = load_senses(request.perception.as_deref(), limits)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    progress(Progress::new(0, 3, "following the teacher"));
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let config = phases_config(request.preset, limits)?;
    let state =
        PaperRun::with_senses(maze, changed, setup, config, saved, seed).map_err(cli_error)?;
    Ok((state, request.out.clone(), lock))
}
