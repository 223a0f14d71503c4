//! A plan's `[[files]]` tables: maze files named by path or glob (relative to the plan's
//! folder), read and checked by the maze loader, as one sequence or one task per file.

use super::midlife::MidlifeAction;
use super::place::{Placer, PlanError, read};
use super::spec::{MazeFile, SourceInfo, TaskSequence};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;
use tth_input::Limits;
use tth_maze::{parse_maze, plan};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FilesFile {
    /// One sequence, in this order (globs expand in sorted order, in place).
    pub(super) tasks: Option<Vec<Spanned<String>>>,
    /// Every file matched: a sequence of one task.
    pub(super) each: Option<Vec<Spanned<String>>>,
    /// Only these learners run on these mazes.
    pub(super) learners: Option<Vec<Spanned<String>>>,
    /// A behaviour the learner gains before one of the tasks.
    pub(super) add_action: Option<Spanned<MidlifeAction>>,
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

/// The sequences one `[[files]]` table gives.
pub(super) fn files_source(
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
