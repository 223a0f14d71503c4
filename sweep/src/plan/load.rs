//! Reading a plan file (the plan loader beside `tth_input`'s, to the same
//! standards): TOML as [`super`] shows it, every mistake reported once as
//! `FILE:LINE:COL: what is wrong` (the plan's place, or the maze file's own), within the
//! input limits and limits of its own that keep a typo from asking for billions of runs.
//! The plan's top level and its learners are read here; its `[[files]]` tables in `files`,
//! its `[[generated]]` tables in `generated`, both placing errors through `place`.

use super::files::{FilesFile, files_source};
use super::generated::{GeneratedFile, families_of, generated_source, generated_tasks};
use super::place::{Placer, read};
use super::seeds::Seeds;
use super::spec::{EnvKind, Plan, TaskSequence};
use crate::learner::{LearnerSpec, PRESETS, Start, Until};
use serde::Deserialize;
use std::path::Path;
use toml::Spanned;
use tth_input::{Limits, text};
use tth_maze::AddedSense;
use tth_maze::TrialRule;
use tth_rl::{ExplorationConfig, PhasesConfig, ReplayConfig};

pub use super::limits::{MAX_LIFELONG, MAX_RUNS, MAX_TASKS};
pub use super::place::PlanError;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    name: Option<String>,
    env: Option<EnvKind>,
    seeds: Spanned<Seeds>,
    perception_seed: Option<u64>,
    relearn: Option<bool>,
    keep_trials: Option<bool>,
    trial_rule: Option<TrialRule>,
    /// A sensation the learner gains in mid-life when a task conflicts with an earlier one.
    add_sense: Option<Spanned<AddedSense>>,
    #[serde(default)]
    files: Vec<Spanned<FilesFile>>,
    #[serde(default)]
    generated: Vec<Spanned<GeneratedFile>>,
    learners: Spanned<Vec<LearnerFile>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LearnerFile {
    name: Spanned<String>,
    learner: Option<Spanned<String>>,
    start: Option<Spanned<Start>>,
    bootstrap: Option<Spanned<bool>>,
    until: Option<Until>,
    max_trials: Option<Spanned<usize>>,
    exploration: Option<Spanned<ExplorationConfig>>,
    window: Option<Spanned<usize>>,
    phases: Option<Spanned<PhasesConfig>>,
    replay: Option<Spanned<ReplayConfig>>,
}

/// Reads the plan at `path`, and every maze file it names (relative to the plan's folder).
pub fn load_plan(path: &Path, limits: &Limits) -> Result<Plan, PlanError> {
    load_plan_with(path, limits, &|_, _| {})
}

/// [`load_plan`], calling `progress(done, total)` as the generated families are made (the
/// slow part of a large plan: each family is generated and checked by the planner).
pub fn load_plan_with(
    path: &Path,
    limits: &Limits,
    progress: &dyn Fn(usize, usize),
) -> Result<Plan, PlanError> {
    let bytes = read(path, limits)?;
    let folder = path.parent().unwrap_or(Path::new(""));
    let stem = path
        .file_stem()
        .map_or("plan".into(), |s| s.to_string_lossy().into_owned());
    parse_plan(
        &path.display().to_string(),
        &bytes,
        folder,
        &stem,
        limits,
        progress,
    )
}

/// A plan from its bytes: `file` names it in messages, maze paths are relative to `folder`,
/// `stem` is its name when it gives none (what the fuzz campaign feeds any bytes).
pub fn parse_plan(
    file: &str,
    bytes: &[u8],
    folder: &Path,
    stem: &str,
    limits: &Limits,
    progress: &dyn Fn(usize, usize),
) -> Result<Plan, PlanError> {
    limits.check_size(file, bytes.len() as u64)?;
    let file = file.to_string();
    let text = text::decode(&file, bytes)?;
    let placer = Placer { file: &file, text };
    let raw: PlanFile = toml::from_str(text).map_err(|e| {
        let message = e.message().trim_end().to_string();
        match e.span() {
            Some(span) => placer.at(span, message),
            None => placer.file(message),
        }
    })?;
    check_generated_size(&raw, &placer)?;
    let sequences = sequences(&raw, folder, &placer, limits, progress)?;
    let learners = learners(&raw.learners, &placer)?;
    check_learner_filters(&raw, &learners, &placer)?;
    let plan = Plan {
        name: raw.name.unwrap_or_else(|| stem.to_string()),
        env: raw.env.unwrap_or(EnvKind::Abstract),
        seeds: raw.seeds.get_ref().0.clone(),
        perception_seed: raw.perception_seed.unwrap_or(1),
        relearn: raw.relearn.unwrap_or(false),
        keep_trials: raw.keep_trials.unwrap_or(true),
        trial_rule: raw.trial_rule.unwrap_or_default(),
        add_sense: raw.add_sense.map(|s| s.into_inner()),
        sequences,
        learners,
    };
    let runs = plan.sequences.len() * plan.seeds.len() * plan.learners.len();
    if runs > MAX_RUNS {
        return Err(placer.at(
            raw.seeds.span(),
            format!("the plan expands to {runs} runs, over the limit of {MAX_RUNS}"),
        ));
    }
    Ok(plan)
}

/// Counted before anything is generated: a plan within the run limit can still ask for
/// millions of mazes.
fn check_generated_size(raw: &PlanFile, placer: &Placer) -> Result<(), PlanError> {
    let mut tasks = 0usize;
    for entry in &raw.generated {
        tasks = tasks.saturating_add(generated_tasks(entry, placer)?);
        if tasks > MAX_TASKS {
            return Err(placer.at(
                entry.span(),
                format!(
                    "the plan's generated families hold {tasks} mazes or more, over the limit \
                     of {MAX_TASKS}: fewer kinds, events, seeds or tasks per sequence"
                ),
            ));
        }
    }
    Ok(())
}

/// The task sequences of the plan's `[[files]]` and `[[generated]]` tables (at least one),
/// `progress` hearing of the generated families; the abstract-only action refused for the
/// simulator.
fn sequences(
    raw: &PlanFile,
    folder: &Path,
    placer: &Placer,
    limits: &Limits,
    progress: &dyn Fn(usize, usize),
) -> Result<Vec<TaskSequence>, PlanError> {
    let folder = folder.to_path_buf();
    let mut sequences = Vec::new();
    for entry in &raw.files {
        if let (Some(EnvKind::Khepera), Some(add)) = (raw.env, &entry.get_ref().add_action) {
            return Err(placer.at(
                add.span(),
                "add_action needs env = \"abstract\": the simulator has no turn_back behaviour",
            ));
        }
        sequences.extend(files_source(entry, &folder, placer, limits)?);
    }
    let families: usize = raw.generated.iter().map(|g| families_of(g.get_ref())).sum();
    let mut done = 0;
    for entry in &raw.generated {
        sequences.extend(generated_source(entry, placer, &mut |n| {
            done += n;
            progress(done, families);
        })?);
    }
    if sequences.is_empty() {
        return Err(placer.at(
            0..0,
            "the plan names no mazes: add a [[files]] or a [[generated]] table",
        ));
    }
    Ok(sequences)
}

/// Every learner a `[[files]]` or `[[generated]]` table names is one of the plan's.
fn check_learner_filters(
    raw: &PlanFile,
    learners: &[LearnerSpec],
    placer: &Placer,
) -> Result<(), PlanError> {
    let filters = raw
        .files
        .iter()
        .map(|f| &f.get_ref().learners)
        .chain(raw.generated.iter().map(|g| &g.get_ref().learners));
    for names in filters.flatten().flatten() {
        if !learners.iter().any(|l| &l.name == names.get_ref()) {
            return Err(placer.at(
                names.span(),
                format!("no learner is named `{}`", names.get_ref()),
            ));
        }
    }
    Ok(())
}

fn learners(
    raw: &Spanned<Vec<LearnerFile>>,
    placer: &Placer,
) -> Result<Vec<LearnerSpec>, PlanError> {
    if raw.get_ref().is_empty() {
        return Err(placer.at(raw.span(), "the plan names no learners"));
    }
    let mut specs: Vec<LearnerSpec> = Vec::new();
    for l in raw.get_ref() {
        let name = l.name.get_ref();
        if specs.iter().any(|s| &s.name == name) {
            return Err(placer.at(l.name.span(), format!("learner `{name}` is named twice")));
        }
        let (preset, preset_span) = match &l.learner {
            Some(p) => (p.get_ref().as_str(), p.span()),
            None => (name.as_str(), l.name.span()),
        };
        let mut spec = LearnerSpec::preset(preset, name).ok_or_else(|| {
            placer.at(
                preset_span.clone(),
                format!(
                    "unknown learner `{preset}` (one of {}; name a preset with `learner = ...` \
                     to give it another name)",
                    PRESETS.join(", ")
                ),
            )
        })?;
        if let Some(v) = &l.start {
            spec.start = *v.get_ref();
        }
        if let Some(v) = &l.bootstrap {
            spec.bootstrap = *v.get_ref();
        }
        if let Some(v) = l.until {
            spec.until = v;
        }
        if let Some(v) = &l.max_trials {
            spec.max_trials = *v.get_ref();
        }
        if let Some(v) = &l.exploration {
            spec.exploration = *v.get_ref();
        }
        if let Some(v) = &l.window {
            spec.window = Some(*v.get_ref());
        }
        if let Some(v) = &l.phases {
            spec.phases = v.get_ref().clone();
        }
        if let Some(v) = &l.replay {
            spec.replay = *v.get_ref();
        }
        if let Err((field, why)) = spec.check() {
            let span = match field {
                "start" => l.start.as_ref().map(Spanned::span),
                "bootstrap" => l.bootstrap.as_ref().map(Spanned::span),
                "max_trials" => l.max_trials.as_ref().map(Spanned::span),
                "window" => l.window.as_ref().map(Spanned::span),
                "exploration" => l.exploration.as_ref().map(Spanned::span),
                "replay" => l.replay.as_ref().map(Spanned::span),
                f if f.starts_with("phases") => l.phases.as_ref().map(Spanned::span),
                _ => None,
            }
            .unwrap_or(preset_span);
            let what = if field == "learner" {
                why
            } else {
                format!("{field}: {why}")
            };
            return Err(placer.at(span, format!("learner `{name}`: {what}")));
        }
        specs.push(spec);
    }
    Ok(specs)
}
