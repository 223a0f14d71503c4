//! `tth paper --env abstract --add-action turn-back` end to end: the paper's run on the grids,
//! then the new behaviour added, both learned paths unchanged, and the maze that needs it
//! (`mazes/fig1-back.maze`, built in) learned after; the JSON's `added_action` object; the
//! errors for bad values.

mod common;

use common::{abstract_paper, refused, scratch, tth};

/// With the robust preset and with the default (standard) one: `tth paper --env abstract
/// --trial-rule no-progress --preset standard --add-action turn-back`, 2026-12-25.
#[test]
fn turn_back_is_added_after_adaptation_and_the_maze_behind_is_learned_with_it() {
    for preset in ["robust", "standard"] {
        turn_back_learned(preset);
    }
}

fn turn_back_learned(preset: &str) {
    let (text, report) = abstract_paper(
        &format!("added-action-{preset}"),
        &[
            "--trial-rule",
            "no-progress",
            "--preset",
            preset,
            "--add-action",
            "turn-back",
        ],
    );
    assert!(
        text.contains("2 learned greedy paths (15 decisions) unchanged to the bit"),
        "{text}"
    );
    let added = &report["added_action"];
    assert_eq!(added["action"], "turn_back");
    assert_eq!(added["output"], 4);
    assert_eq!(added["maze"], "fig1-back");
    assert_eq!(added["solved"], true);
    assert!(added["uses_added"].as_u64().unwrap() >= 1);
    assert_eq!(added["solves_earlier"], serde_json::json!([true, true]));
    let outputs = added["outputs"].as_array().unwrap();
    assert!(outputs.iter().all(|row| row.as_array().unwrap().len() == 5));
    let events = added["events"].as_array().unwrap();
    assert!(events.iter().any(|e| e["action"] == "turn_back"), "{added}");
    assert_eq!(report["adaptation"]["solves_original"], true);
}

#[test]
fn bad_values_and_combinations_are_refused() {
    let out = tth(&["paper", "--env", "abstract", "--add-action", "turn-around"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("turn-back"));
    let out = tth(&["paper", "--env", "abstract", "--then", "mazes/fig1.maze"]);
    assert_eq!(out.status.code(), Some(2));
    let out = tth(&["paper", "--add-action", "turn-back"]);
    refused(&out, "--add-action needs --env abstract", "simulator");
    let dir = scratch("added-action-task");
    let task = dir.join("task.json");
    let fig1 = tth_path::PathTask::fig1();
    std::fs::write(&task, serde_json::to_string(&fig1).unwrap()).unwrap();
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--add-action",
        "turn-back",
        "--then",
        task.to_str().unwrap(),
    ]);
    refused(&out, "", "--then is a task file");
}
