//! `tth maze generate` and `tth maze check` through the binary, and `tth paper --env abstract`
//! on maze grids: generated files read back with the events asked for, the changed version's
//! events differ, the paper's grids give the paper's tasks, and bad input ends with exit code
//! 2 and the file, line and column.

mod common;

use common::tth;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-maze-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn shipped(name: &str) -> String {
    format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"))
}

/// The (sensation, action) rows of the events table `tth maze check` prints.
fn rows(stdout: &[u8]) -> Vec<(String, String)> {
    String::from_utf8_lossy(stdout)
        .lines()
        .filter_map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w.len() == 3 && w[0].parse::<usize>().is_ok())
                .then(|| (w[1].to_string(), w[2].to_string()))
        })
        .collect()
}

fn ok(out: &std::process::Output) {
    common::succeeded(out);
}

#[test]
fn generate_writes_a_maze_whose_check_prints_the_events_asked_for() {
    let file = scratch("crossing.maze");
    let args = ["maze", "generate", "--kind", "crossing", "--events", "11"];
    let printed = tth(&[&args[..], &["--seed", "2"]].concat());
    ok(&printed);
    let written = tth(&[&args[..], &["--seed", "2", "--out", file.to_str().unwrap()]].concat());
    ok(&written);
    assert!(written.stdout.is_empty());
    assert_eq!(std::fs::read(&file).unwrap(), printed.stdout);
    let json = scratch("crossing.json");
    let check = tth(&[
        "maze",
        "check",
        file.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    ok(&check);
    let events = rows(&check.stdout);
    assert_eq!(events.len(), 11);
    assert_eq!(events[0], ("no_light".into(), "move_forward".into()));
    assert_eq!(events[10], ("light_ahead".into(), "stop".into()));
    let facts: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(facts["name"], "crossing-11e-s2");
    assert_eq!(facts["events"].as_array().unwrap().len(), 11);
    assert_eq!(facts["events"][10]["action"], "stop");
    assert_eq!(facts["start_faces_open"], true);
    assert_eq!(facts["ambiguous_cells"].as_array().unwrap().len(), 0);

    let moved = scratch("crossing-goal.maze");
    ok(&tth(&[
        &args[..],
        &[
            "--seed",
            "2",
            "--changed",
            "goal",
            "--out",
            moved.to_str().unwrap(),
        ],
    ]
    .concat()));
    let check = tth(&["maze", "check", moved.to_str().unwrap()]);
    ok(&check);
    assert_ne!(rows(&check.stdout), events);
}

#[test]
fn check_prints_the_papers_seven_events_for_fig1() {
    let out = tth(&["maze", "check", &shipped("fig1")]);
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("11 rows x 11 columns of 150 mm cells"),
        "{text}"
    );
    assert!(
        text.contains("optimal path: 24 cells, 7 significant events"),
        "{text}"
    );
    let pairs: Vec<(&str, &str)> = [
        ("no_light", "move_forward"),
        ("light_left", "turn_right"),
        ("no_light", "turn_right"),
        ("light_left", "turn_right"),
        ("light_right", "turn_left"),
        ("no_light", "turn_left"),
        ("light_ahead", "stop"),
    ]
    .to_vec();
    let got = rows(&out.stdout);
    let got: Vec<(&str, &str)> = got.iter().map(|(s, a)| (&s[..], &a[..])).collect();
    assert_eq!(got, pairs);
}

#[test]
fn bad_mazes_and_flags_are_bad_input() {
    let bad = scratch("bad.maze");
    std::fs::write(&bad, "name = x\n---\n#####\n#S?G#\n#####\n").unwrap();
    let json = scratch("never.json");
    let out = tth(&[
        "maze",
        "check",
        bad.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        err.trim(),
        format!(
            "tth: {}:4:3: unknown symbol `?` (expected # . S G L)",
            bad.display()
        )
    );
    assert!(!json.exists());

    let shut = scratch("shut.maze");
    std::fs::write(&shut, "heading = east\n---\n#######\n#S.#.G#\n#######\n").unwrap();
    let out = tth(&["maze", "check", shut.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no way from the start to a goal"));

    let out = tth(&["maze", "generate", "--kind", "mixed", "--events", "3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("from 4 to 24, not 3"));
    let out = tth(&["maze", "generate", "--kind", "spiral", "--events", "5"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn abstract_paper_on_grids_is_the_paper_on_task_files() {
    let on_grids = tth(&[
        "paper",
        "--env",
        "abstract",
        "--maze",
        &shipped("fig1"),
        "--changed",
        &shipped("fig5"),
    ]);
    ok(&on_grids);
    let on_tasks = tth(&["paper", "--env", "abstract"]);
    ok(&on_tasks);
    assert_eq!(on_grids.stdout, on_tasks.stdout);
}

#[test]
fn abstract_paper_learns_the_events_of_a_generated_maze_and_refuses_a_bad_one() {
    let original = scratch("mixed.maze");
    let changed = scratch("mixed-start.maze");
    let generate = |extra: &[&str], file: &PathBuf| {
        let base = [
            "maze", "generate", "--kind", "mixed", "--events", "6", "--seed", "3",
        ];
        ok(&tth(&[
            &base[..],
            extra,
            &["--out", file.to_str().unwrap()],
        ]
        .concat()));
    };
    generate(&[], &original);
    generate(&["--changed", "start"], &changed);
    let json = scratch("mixed-report.json");
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--maze",
        original.to_str().unwrap(),
        "--changed",
        changed.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    ok(&out);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let learned: Vec<(String, String)> = report["imitation"]["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["sensation"].as_str().unwrap().to_string(),
                e["action"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let check = tth(&["maze", "check", original.to_str().unwrap()]);
    assert_eq!(learned, rows(&check.stdout));
    assert_eq!(learned.len(), 6);

    let bad = scratch("open.maze");
    std::fs::write(&bad, "heading = east\n---\n#####\n#S.G.\n#####\n").unwrap();
    let never = scratch("never-report.json");
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--maze",
        bad.to_str().unwrap(),
        "--json",
        never.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with(&format!("tth: {}:4:5: open border", bad.display())),
        "{err}"
    );
    assert!(!never.exists());
}
