//! A plan's `[[generated]]` tables: maze families made by the generator, one sequence per
//! change or one lifelong sequence of changes in turn, counted before any is generated.

use super::limits::{MAX_LIFELONG, MAX_RUNS};
use super::place::{Placer, PlanError};
use super::seeds::Seeds;
use super::spec::{MazeFile, SourceInfo, TaskSequence};
use serde::Deserialize;
use toml::Spanned;
use tth_maze::Maze;
use tth_maze::family::{Change, Kind, MAX_EVENTS, MIN_EVENTS, generate_family, generate_sequence};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct GeneratedFile {
    pub(super) kinds: Option<Vec<Spanned<String>>>,
    pub(super) events: Spanned<Vec<usize>>,
    pub(super) seeds: Seeds,
    pub(super) changes: Option<Vec<Change>>,
    pub(super) lifelong: Option<Spanned<usize>>,
    /// Lifelong sequences whose tasks one network on the events can all solve (a lamp changed
    /// where two paths part): on unless `false`.
    pub(super) observable: Option<Spanned<bool>>,
    /// Only these learners run on these mazes.
    pub(super) learners: Option<Vec<Spanned<String>>>,
}

/// A generated maze as the plan keeps it: its name and its text.
fn generated(maze: &Maze) -> MazeFile {
    MazeFile {
        name: maze.name.clone(),
        text: maze.to_text(),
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
pub(super) fn families_of(g: &GeneratedFile) -> usize {
    let kinds = g.kinds.as_ref().map_or(Kind::ALL.len(), Vec::len);
    kinds
        .saturating_mul(g.events.get_ref().len())
        .saturating_mul(g.seeds.0.len())
}

/// The mazes a generated entry makes, from its counts alone (nothing generated).
pub(super) fn generated_tasks(
    entry: &Spanned<GeneratedFile>,
    placer: &Placer,
) -> Result<usize, PlanError> {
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

/// The sequences one `[[generated]]` table gives, calling `progress(1)` after each family.
pub(super) fn generated_source(
    entry: &Spanned<GeneratedFile>,
    placer: &Placer,
    progress: &mut dyn FnMut(usize),
) -> Result<Vec<TaskSequence>, PlanError> {
    let g = entry.get_ref();
    let kinds = kinds_of(g, placer)?;
    let events = events_of(g, placer)?;
    let sequences = sequences_of(g, placer)?;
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
                let family = (kind, n, seed);
                out.extend(family_sequences(family, &sequences, &only).map_err(fail)?);
                progress(1);
            }
        }
    }
    Ok(out)
}

/// The maze kinds a table names (every kind if it names none), a name unknown placed.
fn kinds_of(g: &GeneratedFile, placer: &Placer) -> Result<Vec<Kind>, PlanError> {
    Ok(match &g.kinds {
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
    })
}

/// The event counts a table asks for, each within the generator's range.
fn events_of(g: &GeneratedFile, placer: &Placer) -> Result<Vec<usize>, PlanError> {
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
    Ok(events)
}

/// Which sequences each family of a table gives: one per change, or one lifelong sequence.
fn sequences_of(g: &GeneratedFile, placer: &Placer) -> Result<Sequences, PlanError> {
    Ok(match (&g.changes, &g.lifelong) {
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
    })
}

/// The sequences of one family (`kind`, events, seed), run by the learners `only` names.
fn family_sequences(
    (kind, n, seed): (Kind, usize, u64),
    sequences: &Sequences,
    only: &Option<Vec<String>>,
) -> Result<Vec<TaskSequence>, tth_maze::family::GenError> {
    let info = |sequence: String| SourceInfo {
        kind: kind.name().into(),
        events: n,
        family_seed: Some(seed),
        sequence,
    };
    let mut out = Vec::new();
    match sequences {
        Sequences::Lifelong(tasks, observable) => {
            let lifelong = generate_sequence(kind, n, seed, *tasks, *observable)?;
            out.push(TaskSequence {
                learners: only.clone(),
                add_action: None,
                info: info("lifelong".into()),
                tasks: lifelong.mazes.iter().map(generated).collect(),
            });
        }
        Sequences::Changes(changes) => {
            let family = generate_family(kind, n, seed)?;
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
    Ok(out)
}
