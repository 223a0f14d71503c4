//! `tth maze check A B ...` (solvable or aliased, the first conflict) and `tth maze generate
//! --lifelong K` (keepable sequences by default) through the binary, checked against the
//! library's verdict on the same files.

mod common;

use common::{succeeded, tth};
use std::path::{Path, PathBuf};
use tth_maze::{Aliasing, Maze, parse_maze};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-aliasing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn shipped(name: &str) -> String {
    format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"))
}

/// The sequence `--lifelong` wrote into `dir`, in task order, as the files it printed.
fn written(stdout: &[u8]) -> Vec<PathBuf> {
    String::from_utf8_lossy(stdout)
        .lines()
        .map(PathBuf::from)
        .collect()
}

fn read(path: &Path) -> Maze {
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn lifelong(dir: &Path, extra: &[&str]) -> Vec<PathBuf> {
    let base = [
        "maze",
        "generate",
        "--kind",
        "corners",
        "--events",
        "6",
        "--seed",
        "2",
        "--lifelong",
        "6",
        "--out",
        dir.to_str().unwrap(),
    ];
    let out = tth(&[&base[..], extra].concat());
    succeeded(&out);
    let files = written(&out.stdout);
    assert_eq!(files.len(), 6);
    assert!(files[0].ends_with("corners-6e-s2-task0.maze"), "{files:?}");
    files
}

fn check(files: &[PathBuf], json: &Path) -> (String, serde_json::Value) {
    let mut args: Vec<&str> = vec!["maze", "check"];
    args.extend(files.iter().map(|f| f.to_str().unwrap()));
    args.extend(["--json", json.to_str().unwrap()]);
    let out = tth(&args);
    succeeded(&out);
    let report = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    (String::from_utf8_lossy(&out.stdout).into_owned(), report)
}

#[test]
fn the_papers_two_mazes_are_solvable_by_one_network() {
    let files = [
        PathBuf::from(shipped("fig1")),
        PathBuf::from(shipped("fig5")),
    ];
    let (text, json) = check(&files, &scratch("figs.json"));
    assert!(text.contains("solvable: one network that sees the events can solve all 2 tasks (1 pairs, none aliased)"), "{text}");
    assert_eq!(json["aliasing"]["solvable"], true);
    assert_eq!(json["mazes"].as_array().unwrap().len(), 2);
    assert_eq!(json["mazes"][0]["events"].as_array().unwrap().len(), 7);
}

#[test]
fn a_lifelong_sequence_is_keepable_by_default_and_aliased_as_drawn() {
    let kept = lifelong(&scratch("observable"), &[]);
    let (text, json) = check(&kept, &scratch("observable.json"));
    assert!(
        text.contains("solvable:") && text.contains("15 pairs, none aliased"),
        "{text}"
    );
    assert_eq!(json["aliasing"]["aliased_pairs"], 0);
    let mazes: Vec<Maze> = kept.iter().map(|f| read(f)).collect();
    assert!(Aliasing::of_mazes(&mazes).unwrap().solvable);

    let drawn = lifelong(&scratch("drawn"), &["--observable", "false"]);
    let mazes: Vec<Maze> = drawn.iter().map(|f| read(f)).collect();
    let verdict = Aliasing::of_mazes(&mazes).unwrap();
    assert!(!verdict.solvable, "this seed's sequence aliases as drawn");
    let (text, json) = check(&drawn, &scratch("drawn.json"));
    let c = verdict.conflict.as_ref().unwrap();
    assert_eq!(json["aliasing"]["aliased_pairs"], verdict.aliased_pairs);
    assert_eq!(json["aliasing"]["conflict"]["decision"], c.decision);
    assert_eq!(json["aliasing"]["conflict"]["first"], c.first);
    assert_eq!(json["aliasing"]["conflict"]["second"], c.second);
    assert!(text.contains(&format!(
        "aliased: no network that sees the events can solve all 6 tasks ({} of 15 pairs alias)",
        verdict.aliased_pairs
    )));
    let line = format!(
        "{:>3}  {:<12} {} in {}, {} in {}",
        c.decision + 1,
        c.sensation.name(),
        c.actions[0].name(),
        drawn[c.first].display(),
        c.actions[1].name(),
        drawn[c.second].display()
    );
    assert!(text.contains(&line), "{line} in\n{text}");
    // The shared history is printed before it, event by event.
    assert!(text.contains(&format!(
        "show the same {} events, then the same sensation at event {}",
        c.decision,
        c.decision + 1
    )));
}

#[test]
fn lifelong_needs_a_directory_and_a_sensible_length() {
    let out = tth(&[
        "maze",
        "generate",
        "--kind",
        "mixed",
        "--events",
        "6",
        "--lifelong",
        "4",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--out DIR"));
    let dir = scratch("one");
    let out = tth(&[
        "maze",
        "generate",
        "--kind",
        "mixed",
        "--events",
        "6",
        "--lifelong",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("from 2 to 64 tasks, not 1"));
    assert!(!dir.exists());
    let out = tth(&[
        "maze",
        "generate",
        "--kind",
        "mixed",
        "--events",
        "6",
        "--observable",
        "false",
    ]);
    assert_eq!(out.status.code(), Some(2));
}
