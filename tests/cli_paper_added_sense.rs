//! `tth paper --add-sense corridor_length` end to end, on the grids (`--env abstract`) and in
//! the simulator (`--env khepera`, the sense read from the wheel odometry): on an aliased pair
//! of generated mazes (corners, 6 events, family seed 24, the start moved: the same events up
//! to the second decision, turned otherwise) the sense joins before adaptation, the original's
//! learned greedy path checked unchanged to the bit, and the changed maze solved at the end (both,
//! on the standard and robust presets), where without it the default loses the original; on the paper's Fig. 1 and Fig. 5,
//! which do not conflict, nothing is added (in the simulator the run is the paper's, report
//! for report); the JSON's `added_sense` object; the errors for bad values.

mod common;

use common::{abstract_paper, refused, scratch, succeeded, tth};

/// The aliased pair, written by `tth maze generate` into the scratch directory `name` (one
/// per test: tests run at once).
fn aliased_pair(name: &str) -> (String, String) {
    let dir = scratch(name);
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

/// What `tth paper --add-sense corridor_length` prints and reports on the aliased pair, on
/// the grid and in the simulator alike: the sense joins at the conflict (decision 2) as
/// input 5, the one learned path is unchanged to the bit, and the changed maze is solved
/// after. The original is asserted solved after on the standard (the default) and robust
/// presets: the paper's preset kept it with the paper's fixed steps and no detour cut, and
/// loses it here since stable steps and the detour cut became its own (measured 2026-12-25
/// with a one-pair sweep of the four combinations: only fixed steps without the cut keep it).
/// The standard preset keeps both, on the grid and in the simulator (`tth paper --preset
/// standard --add-sense corridor_length` on the pair, 2026-12-25: changed maze in 1 trial).
fn joined_at_the_conflict_and_both_kept(text: &str, report: &serde_json::Value, preset: &str) {
    assert!(
        text.contains(
            "the demonstrations conflict at decision 2; corridor_length added before \
             adaptation (input 5, weights 0); 1 learned greedy path (6 decisions) \
             unchanged to the bit"
        ),
        "{preset}: {text}"
    );
    let added = &report["added_sense"];
    assert_eq!(added["first_column"], 4, "{preset}");
    assert_eq!(added["solvable_with_sense"], true, "{preset}");
    assert_eq!(added["changed_solved"], true, "{preset}");
    if preset != "paper" {
        assert_eq!(added["original_solved"], true, "{preset}");
    }
}

#[test]
fn the_sense_joins_at_the_conflict_and_both_mazes_are_kept() {
    let (a, b) = aliased_pair("added-sense-mazes");
    // The changed maze's way as each preset adapts to it (its events), since the continual
    // learner cuts a success's detours before replaying it (before that, 9 for both).
    for (preset, way) in [("standard", 5), ("paper", 8), ("robust", 5)] {
        let args = ["--maze", &a, "--changed", &b, "--preset", preset];
        let (text, report) = abstract_paper(
            &format!("added-sense-{preset}"),
            &[&args[..], &["--add-sense", "corridor_length"]].concat(),
        );
        joined_at_the_conflict_and_both_kept(&text, &report, preset);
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
        if preset != "paper" {
            assert_eq!(report["adaptation"]["solves_original"], true);
        }
        let events = report["adaptation"]["events"].as_array().unwrap();
        assert_eq!(events.len(), way, "{preset}: the changed maze's way");
    }
    // Without the sense the default (standard) preset learns the changed maze and loses the
    // original, as the paper's does: no network on the events keeps both.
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
    // The simulator (the default --env) takes the same values and refuses the same.
    let out = tth(&["paper", "--add-sense", "odometry"]);
    assert_eq!(out.status.code(), Some(2));
    let sim = [
        "paper",
        "--env",
        "khepera",
        "--add-sense",
        "corridor_length",
    ];
    let out = tth(&[&sim[..], &["--add-action", "turn-back"]].concat());
    assert_eq!(out.status.code(), Some(2));
    let resume = scratch("added-sense-resume");
    let out = tth(&[&sim[..], &["--resume", resume.to_str().unwrap()]].concat());
    assert_eq!(
        out.status.code(),
        Some(2),
        "a sensed run writes no checkpoints"
    );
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

/// `tth paper --env khepera ARGS --json FILE` in a fresh scratch directory `name`: its
/// standard output and its JSON report.
fn simulated_paper(name: &str, args: &[&str]) -> (String, serde_json::Value) {
    let json = scratch(name).join("report.json");
    let all = [
        &["paper", "--env", "khepera"][..],
        args,
        &["--json", json.to_str().unwrap()],
    ];
    let out = tth(&all.concat());
    succeeded(&out);
    let text = String::from_utf8(out.stdout).unwrap();
    let report = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    (text, report)
}

/// In the simulator, the same pair: the sense joins at the second decision, the original's
/// path driven in the simulator is unchanged to the bit, and the changed maze is learned, in
/// 38 trials by the paper's preset (7 before its default became stable steps with detours
/// cut; it now loses the original, see `joined_at_the_conflict_and_both_kept`) and 1 by the
/// robust preset and 1 by the standard one (the default), which keep both; without the sense
/// the default loses the original.
#[test]
fn in_the_simulator_the_sense_joins_at_the_conflict_and_both_mazes_are_kept() {
    let (a, b) = aliased_pair("sim-added-sense-mazes");
    for (preset, trials) in [("standard", 1), ("paper", 38), ("robust", 1)] {
        let args = ["--maze", &a, "--changed", &b, "--preset", preset];
        let (text, report) = simulated_paper(
            &format!("sim-added-sense-{preset}"),
            &[&args[..], &["--add-sense", "corridor_length"]].concat(),
        );
        joined_at_the_conflict_and_both_kept(&text, &report, preset);
        assert_eq!(report["env"], "khepera");
        assert_eq!(report["adaptation"]["trials"], trials, "{preset}");
    }
    let (_, report) = simulated_paper("sim-no-sense", &["--maze", &a, "--changed", &b]);
    assert_eq!(report["adaptation"]["solved"], true);
    assert_eq!(report["adaptation"]["solves_original"], false);
    assert!(report.get("added_sense").is_none());
}

/// On Fig. 1 and Fig. 5 in the simulator nothing is added and every part of the report the
/// two share is the paper's run's (`tth paper` without the flag).
#[test]
fn in_the_simulator_on_the_papers_mazes_nothing_is_added_and_the_run_is_the_papers() {
    let (text, mut sensed) =
        simulated_paper("sim-added-sense-fig", &["--add-sense", "corridor_length"]);
    assert!(text.contains("corridor_length not added"), "{text}");
    let added = sensed
        .as_object_mut()
        .unwrap()
        .remove("added_sense")
        .unwrap();
    assert_eq!(
        (added["added"].clone(), added["paths_checked"].clone()),
        (false.into(), 0.into())
    );
    let (_, paper) = simulated_paper("sim-paper-fig", &[]);
    for (key, value) in sensed.as_object().unwrap() {
        assert_eq!(Some(value), paper.get(key), "{key}");
    }
}
