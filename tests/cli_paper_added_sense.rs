//! `tth paper --env abstract --add-sense corridor_length` end to end: on an aliased pair of
//! generated mazes (corners, 6 events, family seed 24, the start moved: the same events up to
//! the second decision, turned otherwise) the sense joins before adaptation, the original's
//! learned greedy path checked unchanged to the bit, and both mazes are solved at the end,
//! where without it the paper's preset loses the original; on the paper's Fig. 1 and Fig. 5,
//! which do not conflict, nothing is added; the JSON's `added_sense` object; the errors for bad
//! values.

mod common;

use common::{abstract_paper, refused, scratch, tth};

/// The aliased pair, written by `tth maze generate` into a scratch directory.
fn aliased_pair() -> (String, String) {
    let dir = scratch("added-sense-mazes");
    let (a, b) = (dir.join("c6.maze"), dir.join("c6-start.maze"));
    let make = [
        "maze", "generate", "--kind", "corners", "--events", "6", "--seed", "24",
    ];
    let out = tth(&[&make[..], &["--out", a.to_str().unwrap()]].concat());
    common::succeeded(&out);
    let out = tth(&[
        &make[..],
        &["--changed", "start", "--out", b.to_str().unwrap()],
    ]
    .concat());
    common::succeeded(&out);
    (a.display().to_string(), b.display().to_string())
}

#[test]
fn the_sense_joins_at_the_conflict_and_both_mazes_are_kept() {
    let (a, b) = aliased_pair();
    for preset in ["paper", "robust"] {
        let args = ["--maze", &a, "--changed", &b, "--preset", preset];
        let (text, report) = abstract_paper(
            &format!("added-sense-{preset}"),
            &[&args[..], &["--add-sense", "corridor_length"]].concat(),
        );
        assert!(
            text.contains(
                "the demonstrations conflict at decision 2; corridor_length added before \
                 adaptation (input 5, weights 0); 1 learned greedy path (6 decisions) \
                 unchanged to the bit"
            ),
            "{preset}: {text}"
        );
        let added = &report["added_sense"];
        assert_eq!(added["sense"], "corridor_length");
        assert_eq!(added["conflict_at"], 2);
        assert_eq!(added["added"], true);
        assert_eq!(
            (added["first_column"].clone(), added["columns"].clone()),
            (4.into(), 1.into())
        );
        assert_eq!(
            (
                added["paths_checked"].clone(),
                added["decisions_checked"].clone()
            ),
            (1.into(), 6.into())
        );
        assert_eq!(added["solvable_with_sense"], true);
        assert_eq!(added["changed_solved"], true, "{preset}");
        assert_eq!(added["original_solved"], true, "{preset}");
        assert_eq!(report["adaptation"]["solves_original"], true);
        let events = report["adaptation"]["events"].as_array().unwrap();
        assert_eq!(events.len(), 9, "{preset}: the changed maze's way");
    }
    // Without the sense the paper's preset learns the changed maze and loses the original.
    let (_, report) = abstract_paper("no-sense", &["--maze", &a, "--changed", &b]);
    assert_eq!(report["adaptation"]["solved"], true);
    assert_eq!(report["adaptation"]["solves_original"], false);
    assert!(report.get("added_sense").is_none());
}

#[test]
fn on_the_papers_mazes_nothing_is_added() {
    let (text, report) = abstract_paper("added-sense-fig", &["--add-sense", "corridor-length"]);
    assert!(text.contains("corridor_length not added"), "{text}");
    let added = &report["added_sense"];
    assert_eq!(added["added"], false);
    assert!(added["conflict_at"].is_null() && added["first_column"].is_null());
    assert_eq!(added["paths_checked"], 0);
    assert_eq!(
        (
            added["changed_solved"].clone(),
            added["original_solved"].clone()
        ),
        (true.into(), true.into())
    );
}

#[test]
fn bad_values_and_combinations_are_refused() {
    let out = tth(&["paper", "--env", "abstract", "--add-sense", "odometry"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no sense `odometry`; the senses are corridor_length"),
        "{err}"
    );
    let out = tth(&["paper", "--add-sense", "corridor_length"]);
    refused(&out, "--add-sense needs --env abstract", "simulator");
    let both = [
        "paper",
        "--env",
        "abstract",
        "--add-sense",
        "corridor_length",
    ];
    let out = tth(&[&both[..], &["--add-action", "turn-back"]].concat());
    assert_eq!(out.status.code(), Some(2));
    let dir = scratch("added-sense-task");
    let task = dir.join("task.json");
    std::fs::write(
        &task,
        serde_json::to_string(&tth_path::PathTask::fig1()).unwrap(),
    )
    .unwrap();
    let out = tth(&[&both[..], &["--maze", task.to_str().unwrap()]].concat());
    refused(&out, "", "--maze is a task file");
}
