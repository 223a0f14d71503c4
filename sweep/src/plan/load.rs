//! Reading a plan file (the plan loader beside `tth_input`'s, to the same
//! standards): TOML as [`super`] shows it, every mistake reported once as
//! `FILE:LINE:COL: what is wrong` (the plan's place, or the maze file's own), within the
//! input limits and limits of its own that keep a typo from asking for billions of runs.

use super::midlife::MidlifeAction;
use super::seeds::Seeds;
use super::spec::{EnvKind, MazeFile, Plan, SourceInfo, TaskSequence};
use crate::learner::{LearnerSpec, PRESETS, Start, Until};
use serde::Deserialize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;
use tth_input::{InputError, Limits, text};
use tth_maze::AddedSense;
use tth_maze::TrialRule;
use tth_maze::family::{Change, Kind, MAX_EVENTS, MIN_EVENTS, generate_family, generate_sequence};
use tth_maze::{Maze, parse_maze, plan};
use tth_rl::{ExplorationConfig, PhasesConfig, ReplayConfig};

/// The most tasks of a lifelong sequence.
pub const MAX_LIFELONG: usize = 64;
/// The most runs a plan may expand to.
pub const MAX_RUNS: usize = 1_000_000;
/// The most tasks (mazes) a plan's sequences may hold together, counted before any is read
/// or generated: each is kept in memory as text (a few kilobytes) for the whole sweep, and
/// generating one takes milliseconds.
pub const MAX_TASKS: usize = 200_000;

/// What is wrong with a plan: the input loaders' error, placed in the plan or in a maze file.
pub type PlanError = InputError;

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
struct FilesFile {
    /// One sequence, in this order (globs expand in sorted order, in place).
    tasks: Option<Vec<Spanned<String>>>,
    /// Every file matched: a sequence of one task.
    each: Option<Vec<Spanned<String>>>,
    /// Only these learners run on these mazes.
    learners: Option<Vec<Spanned<String>>>,
    /// A behaviour the learner gains before one of the tasks.
    add_action: Option<Spanned<MidlifeAction>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GeneratedFile {
    kinds: Option<Vec<Spanned<String>>>,
    events: Spanned<Vec<usize>>,
    seeds: Seeds,
    changes: Option<Vec<Change>>,
    lifelong: Option<Spanned<usize>>,
    /// Lifelong sequences whose tasks one network on the events can all solve (a lamp changed
    /// where two paths part): on unless `false`.
    observable: Option<Spanned<bool>>,
    /// Only these learners run on these mazes.
    learners: Option<Vec<Spanned<String>>>,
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

/// The plan file's text and name, for placing errors.
struct Placer<'a> {
    file: &'a str,
    text: &'a str,
}

impl Placer<'_> {
    fn at(&self, span: Range<usize>, message: impl AsRef<str>) -> PlanError {
        InputError::at(
            self.file,
            text::line_col(self.text.as_bytes(), span.start),
            message,
        )
    }

    fn file(&self, message: impl AsRef<str>) -> PlanError {
        InputError::file(self.file, message)
    }
}

/// The bytes of a regular file within the size limit (FIFOs, devices and directories refused
/// by name).
fn read(path: &Path, limits: &Limits) -> Result<Vec<u8>, PlanError> {
    tth_input::file::read_file(path, limits.max_file_bytes)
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
    let folder = folder.to_path_buf();
    // Counted before anything is generated: a plan within the run limit can still ask for
    // millions of mazes.
    let mut tasks = 0usize;
    for entry in &raw.generated {
        tasks = tasks.saturating_add(generated_tasks(entry, &placer)?);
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
    if let (Some(EnvKind::Khepera), Some(add)) = (raw.env, &raw.add_sense) {
        return Err(placer.at(
            add.span(),
            "add_sense needs env = \"abstract\": the simulator has no corridor_length sense",
        ));
    }
    let mut sequences = Vec::new();
    for entry in &raw.files {
        if let (Some(EnvKind::Khepera), Some(add)) = (raw.env, &entry.get_ref().add_action) {
            return Err(placer.at(
                add.span(),
                "add_action needs env = \"abstract\": the simulator has no turn_back behaviour",
            ));
        }
        sequences.extend(files_source(entry, &folder, &placer, limits)?);
    }
    let families: usize = raw.generated.iter().map(|g| families_of(g.get_ref())).sum();
    let mut done = 0;
    for entry in &raw.generated {
        sequences.extend(generated_source(entry, &placer, &mut |n| {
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
    let learners = learners(&raw.learners, &placer)?;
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

/// The files a plan's entry names: globs (`*` and `?` in the file name) in sorted order.
fn matches(
    pattern: &Spanned<String>,
    folder: &Path,
    placer: &Placer,
) -> Result<Vec<PathBuf>, PlanError> {
    let written = Path::new(pattern.get_ref());
    let full = folder.join(written);
    let name = full
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if !name.contains(['*', '?']) {
        return Ok(vec![full]);
    }
    let dir = full.parent().unwrap_or(Path::new("")).to_path_buf();
    let listing = std::fs::read_dir(if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        &dir
    })
    .map_err(|e| {
        placer.at(
            pattern.span(),
            format!("cannot list {}: {e}", dir.display()),
        )
    })?;
    let mut found: Vec<PathBuf> = listing
        .filter_map(|e| e.ok())
        .filter(|e| glob_match(&name, &e.file_name().to_string_lossy()))
        .map(|e| dir.join(e.file_name()))
        .collect();
    found.sort();
    if found.is_empty() {
        return Err(placer.at(
            pattern.span(),
            format!("no file matches `{}`", pattern.get_ref()),
        ));
    }
    Ok(found)
}

/// Whether `name` matches `pattern`, where `*` is any run of characters and `?` one.
fn glob_match(pattern: &str, name: &str) -> bool {
    let (p, n): (Vec<char>, Vec<char>) = (pattern.chars().collect(), name.chars().collect());
    // Classic two-pointer match with backtracking to the last star.
    let (mut i, mut j, mut star, mut mark) = (0, 0, None, 0);
    while j < n.len() {
        if i < p.len() && (p[i] == '?' || p[i] == n[j]) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == '*' {
            star = Some(i);
            mark = j;
            i += 1;
        } else if let Some(s) = star {
            i = s + 1;
            mark += 1;
            j = mark;
        } else {
            return false;
        }
    }
    p[i..].iter().all(|&c| c == '*')
}

/// A maze file, read and checked by the maze loader. A file that cannot be read is placed
/// where the plan names it (`pattern`); a maze that does not parse, at its own line and
/// column.
fn maze_file(
    path: &Path,
    limits: &Limits,
    pattern: &Spanned<String>,
    placer: &Placer,
) -> Result<MazeFile, PlanError> {
    let bytes = read(path, limits).map_err(|e| placer.at(pattern.span(), e.to_string()))?;
    let (_, text) = tth_maze::input::load(&path.display().to_string(), &bytes, limits)?;
    let name = path
        .file_stem()
        .map_or("maze".into(), |s| s.to_string_lossy().into_owned());
    Ok(MazeFile { name, text })
}

/// The number of significant events on a maze's optimal path.
fn events_of(text: &str) -> usize {
    parse_maze(text)
        .ok()
        .and_then(|m| plan(&m))
        .map_or(0, |p| p.len())
}

fn generated(maze: &Maze) -> MazeFile {
    MazeFile {
        name: maze.name.clone(),
        text: maze.to_text(),
    }
}

fn files_source(
    spanned: &Spanned<FilesFile>,
    folder: &Path,
    placer: &Placer,
    limits: &Limits,
) -> Result<Vec<TaskSequence>, PlanError> {
    let entry = spanned.get_ref();
    let only = entry
        .learners
        .as_ref()
        .map(|v| v.iter().map(|n| n.get_ref().clone()).collect());
    let sequence = |tasks: Vec<MazeFile>, name: &str| TaskSequence {
        learners: Clone::clone(&only),
        add_action: entry.add_action.as_ref().map(|a| *a.get_ref()),
        info: SourceInfo {
            kind: "file".into(),
            events: events_of(&tasks[0].text),
            family_seed: None,
            sequence: name.into(),
        },
        tasks,
    };
    let read_all = |patterns: &[Spanned<String>]| -> Result<Vec<MazeFile>, PlanError> {
        let mut out = Vec::new();
        for p in patterns {
            for path in matches(p, folder, placer)? {
                out.push(maze_file(&path, limits, p, placer)?);
            }
        }
        Ok(out)
    };
    match (&entry.tasks, &entry.each) {
        (Some(tasks), None) if !tasks.is_empty() => {
            let tasks = read_all(tasks)?;
            if let Some(add) = &entry.add_action {
                (add.get_ref().check(tasks.len())).map_err(|e| placer.at(add.span(), e))?;
            }
            let name = if tasks.len() == 1 { "single" } else { "files" };
            Ok(vec![sequence(tasks, name)])
        }
        (None, Some(_)) if entry.add_action.is_some() => Err(placer.at(
            spanned.span(),
            "add_action needs a sequence of tasks (`tasks`), not one task per file (`each`)",
        )),
        (None, Some(each)) if !each.is_empty() => Ok(read_all(each)?
            .into_iter()
            .map(|m| sequence(vec![m], "single"))
            .collect()),
        _ => Err(placer.at(
            spanned.span(),
            "each [[files]] table needs either `tasks` (one sequence) or `each` (one task per \
             file), not empty and not both",
        )),
    }
}

/// Which sequences a generated family gives.
enum Sequences {
    /// One sequence per change: the original, then the changed version (none: the original
    /// alone).
    Changes(Vec<Change>),
    /// One sequence of this many tasks, changes in turn.
    Lifelong(usize, bool),
}

/// The families a generated entry makes: one per kind, event count and seed.
fn families_of(g: &GeneratedFile) -> usize {
    let kinds = g.kinds.as_ref().map_or(Kind::ALL.len(), Vec::len);
    kinds
        .saturating_mul(g.events.get_ref().len())
        .saturating_mul(g.seeds.0.len())
}

/// The mazes a generated entry makes, from its counts alone (nothing generated).
fn generated_tasks(entry: &Spanned<GeneratedFile>, placer: &Placer) -> Result<usize, PlanError> {
    let g = entry.get_ref();
    let per_family = match (&g.changes, &g.lifelong) {
        (_, Some(l)) => *l.get_ref(),
        (Some(c), None) if c.is_empty() => 1,
        (Some(c), None) => 2 * c.len(),
        (None, None) => 2 * Change::ALL.len(),
    };
    let families = families_of(g);
    if families > MAX_RUNS {
        return Err(placer.at(
            entry.span(),
            format!("{families} families, over {MAX_RUNS}"),
        ));
    }
    Ok(families.saturating_mul(per_family))
}

fn generated_source(
    entry: &Spanned<GeneratedFile>,
    placer: &Placer,
    progress: &mut dyn FnMut(usize),
) -> Result<Vec<TaskSequence>, PlanError> {
    let g = entry.get_ref();
    let kinds = match &g.kinds {
        None => Kind::ALL.to_vec(),
        Some(names) => names
            .iter()
            .map(|n| {
                Kind::from_name(n.get_ref()).ok_or_else(|| {
                    let all: Vec<&str> = Kind::ALL.iter().map(|k| k.name()).collect();
                    placer.at(
                        n.span(),
                        format!(
                            "unknown maze kind `{}` (one of {})",
                            n.get_ref(),
                            all.join(", ")
                        ),
                    )
                })
            })
            .collect::<Result<_, _>>()?,
    };
    let events = g.events.get_ref().clone();
    if events.is_empty()
        || events
            .iter()
            .any(|e| !(MIN_EVENTS..=MAX_EVENTS).contains(e))
    {
        return Err(placer.at(
            g.events.span(),
            format!("events must be a list of numbers from {MIN_EVENTS} to {MAX_EVENTS}"),
        ));
    }
    let sequences = match (&g.changes, &g.lifelong) {
        (Some(_), Some(l)) => {
            return Err(placer.at(l.span(), "`changes` and `lifelong` exclude each other"));
        }
        (_, Some(l)) => {
            let n = *l.get_ref();
            if !(2..=MAX_LIFELONG).contains(&n) {
                return Err(placer.at(
                    l.span(),
                    format!("a lifelong sequence has from 2 to {MAX_LIFELONG} tasks, not {n}"),
                ));
            }
            Sequences::Lifelong(n, g.observable.as_ref().is_none_or(|o| *o.get_ref()))
        }
        (changes, None) => {
            if let Some(o) = &g.observable {
                return Err(placer.at(o.span(), "`observable` is an option of `lifelong`"));
            }
            Sequences::Changes(changes.clone().unwrap_or(Change::ALL.to_vec()))
        }
    };
    let families = kinds.len() * events.len() * g.seeds.0.len();
    if families > MAX_RUNS {
        return Err(placer.at(
            entry.span(),
            format!("{families} families, over {MAX_RUNS}"),
        ));
    }
    let only: Option<Vec<String>> = g
        .learners
        .as_ref()
        .map(|v| v.iter().map(|n| n.get_ref().clone()).collect());
    let mut out = Vec::new();
    for &kind in &kinds {
        for &n in &events {
            for &seed in &g.seeds.0 {
                let fail = |e: tth_maze::family::GenError| {
                    placer.at(entry.span(), format!("the maze generator failed: {e}"))
                };
                let info = |sequence: String| SourceInfo {
                    kind: kind.name().into(),
                    events: n,
                    family_seed: Some(seed),
                    sequence,
                };
                match &sequences {
                    Sequences::Lifelong(tasks, observable) => {
                        let lifelong =
                            generate_sequence(kind, n, seed, *tasks, *observable).map_err(fail)?;
                        out.push(TaskSequence {
                            learners: only.clone(),
                            add_action: None,
                            info: info("lifelong".into()),
                            tasks: lifelong.mazes.iter().map(generated).collect(),
                        });
                    }
                    Sequences::Changes(changes) => {
                        let family = generate_family(kind, n, seed).map_err(fail)?;
                        let original = generated(&family.original);
                        if changes.is_empty() {
                            out.push(TaskSequence {
                                learners: only.clone(),
                                add_action: None,
                                info: info("single".into()),
                                tasks: vec![original.clone()],
                            });
                        }
                        for &c in changes {
                            out.push(TaskSequence {
                                learners: only.clone(),
                                add_action: None,
                                info: info(c.name().into()),
                                tasks: vec![original.clone(), generated(family.get(Some(c)))],
                            });
                        }
                    }
                }
                progress(1);
            }
        }
    }
    Ok(out)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn globs_match_stars_and_single_characters() {
        assert!(glob_match("fig*.maze", "fig1-walls.maze"));
        assert!(glob_match("fig?.maze", "fig5.maze"));
        assert!(!glob_match("fig?.maze", "fig15.maze"));
        assert!(glob_match("*", "anything"));
        assert!(!glob_match("*.maze", "fig1.json"));
    }
}
