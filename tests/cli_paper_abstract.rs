//! `tth paper --env abstract` end to end: the tables, the JSON report of docs/reference/reports.md, the
//! errors for bad task files, and `--out`.

mod common;

use common::{abstract_paper, scratch, tth};

/// The default (standard) preset on the task files under `no-progress`, seed 1: Fig. 2 in 15
/// epochs with 3 units, Fig. 3's first utility 0.56 (0.91^6 = 0.568), as
/// `tth paper --env abstract --trial-rule no-progress --seed 1` prints them.
#[test]
fn abstract_run_prints_the_tables_and_writes_the_report() {
    let (text, report) = abstract_paper("report", &["--trial-rule", "no-progress", "--seed", "1"]);
    check_report(&text, &report, 15, "0.56");
    assert_eq!(report["preset"], "standard");
    assert!(
        text.contains("\n\nParameters: the standard preset (the default;"),
        "{text}"
    );
}

/// The paper's preset, labelled as such: Fig. 2 in 13 epochs, Fig. 3's first utility 0.57.
#[test]
fn the_papers_preset_prints_its_own_tables_labelled() {
    let (text, report) = abstract_paper(
        "report-paper",
        &[
            "--trial-rule",
            "no-progress",
            "--seed",
            "1",
            "--preset",
            "paper",
        ],
    );
    check_report(&text, &report, 13, "0.57");
    assert_eq!(report["preset"], "paper");
    assert!(
        text.contains("\n\nParameters: the paper's (--preset paper)\n\n"),
        "{text}"
    );
}

/// What both presets' runs share: the tables, the report's fields and every trial's end;
/// imitation in `epochs`, Fig. 3's first utility printed `first`.
fn check_report(text: &str, report: &serde_json::Value, epochs: u64, first: &str) {
    assert!(
        text.contains(&format!(
            "t=1:\tIn\t 1.00  0.00  0.00  0.00\nr=0\tOut\t {first}"
        )),
        "{text}"
    );
    assert!(
        text.contains("t=8:\tIn\t 0.00  0.00  0.00  1.00\nr=1\tOut\t"),
        "{text}"
    );
    assert_eq!(report["seed"], 1);
    assert_eq!(report["env"], "abstract");
    assert_eq!(report["imitation"]["epochs"], epochs);
    assert_eq!(report["imitation"]["high_level_units"], 3);
    assert_eq!(report["imitation"]["events"][1]["sensation"], "light_left");
    assert_eq!(report["imitation"]["events"][1]["action"], "turn_right");
    assert_eq!(report["imitation"]["outputs"].as_array().unwrap().len(), 7);
    assert_eq!(report["bootstrap"]["high_level_units"], 5);
    // "in less than 15 trials".
    assert!(report["bootstrap"]["trials"].as_u64().unwrap() < 15);
    assert_eq!(report["bootstrap"]["outputs"].as_array().unwrap().len(), 7);
    let adaptation = &report["adaptation"];
    assert_eq!(adaptation["solves_original"], true);
    assert_eq!(adaptation["events"][6]["sensation"], "no_light");
    assert_eq!(adaptation["events"][6]["action"], "turn_left");
    assert_eq!(adaptation["outputs"].as_array().unwrap().len(), 8);
    assert!(adaptation["trials"].as_u64().unwrap() >= 1);
    assert!(adaptation["high_level_units"].as_u64().is_some());
    assert_eq!(report["trial_rule"], "no-progress");
    assert!(
        text.starts_with("Trial rule: no-progress (not the paper's"),
        "{text}"
    );
    // Every trial listed, ended as the decision-level task ends them.
    for phase in ["bootstrap", "adaptation"] {
        let list = report[phase]["trial_list"].as_array().unwrap();
        assert_eq!(
            list.len(),
            report[phase]["rewards"].as_array().unwrap().len()
        );
        for t in list {
            let end = t["end"].as_str().unwrap();
            assert!(
                ["stop_rewarded", "stop_outside_goal", "off_path"].contains(&end),
                "{phase}: {t}"
            );
            assert_eq!(t["reward"] == 1.0, end == "stop_rewarded", "{phase}: {t}");
        }
    }
}

/// Every trial of a report's phases: ends among the paper's rule's, decisions within its
/// budget, reward exactly when `stop` was chosen in the goal.
fn check_trial_list(report: &serde_json::Value) -> usize {
    let mut trials = 0;
    for phase in ["bootstrap", "adaptation"] {
        let list = report[phase]["trial_list"].as_array().unwrap();
        assert!(!list.is_empty(), "{phase}");
        for t in list {
            let end = t["end"].as_str().unwrap();
            assert!(
                [
                    "stop_rewarded",
                    "stop_outside_goal",
                    "collision",
                    "decision_budget",
                    "time_budget"
                ]
                .contains(&end),
                "{phase}: {t}"
            );
            let decisions = t["decisions"].as_u64().unwrap();
            assert!((1..=100).contains(&decisions), "{phase}: {t}");
            // The budget truncates only what `stop` did not end at the last decision.
            assert!(end != "decision_budget" || decisions == 100, "{phase}: {t}");
            assert_eq!(t["reward"] == 1.0, end == "stop_rewarded", "{phase}: {t}");
            trials += 1;
        }
    }
    trials
}

#[test]
fn the_papers_rule_runs_on_the_maze_grids_and_lists_every_trial() {
    // The robust preset (the paper's preset under this rule is tests/paper_khepera.rs's and
    // docs/long-trials.md's matter); this test is about the trials.
    let (_, report) = abstract_paper(
        "paper-rule",
        &["--trial-rule", "paper", "--preset", "robust"],
    );
    assert_eq!(report["trial_rule"], "paper");
    assert_eq!(report["env"], "abstract");
    assert!(check_trial_list(&report) >= 2);
    // A task file has no corridors for a wrong turn to lead into: refused, named.
    let task = format!("{}/data/tasks/fig1.json", env!("CARGO_MANIFEST_DIR"));
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--trial-rule",
        "paper",
        "--maze",
        &task,
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("fig1.json: --maze is a task file"), "{err}");
    let out = tth(&["paper", "--env", "abstract", "--trial-rule", "physical"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn same_seed_same_report() {
    for rule in ["paper", "no-progress"] {
        let run = || {
            tth(&[
                "paper",
                "--env",
                "abstract",
                "--trial-rule",
                rule,
                "--seed",
                "4",
            ])
        };
        let (a, b) = (run(), run());
        common::succeeded(&a);
        assert_eq!(a.stdout, b.stdout, "{rule}");
    }
    let a = tth(&["paper", "--env", "abstract", "--seed", "4"]);
    let b = tth(&["paper", "--env", "abstract", "--seed", "4"]);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn a_bad_task_file_is_bad_input_naming_file_and_place() {
    let dir = scratch("bad-task");
    let bad = dir.join("bad-task.json");
    std::fs::write(
        &bad,
        "{\"name\": \"x\",\n \"events\": [{\"sensation\": \"dusk\", \"action\": \"stop\"}]}",
    )
    .unwrap();
    let json = dir.join("never-written.json");
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--maze",
        bad.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("{}:2:", bad.display())), "{err}");
    assert!(err.contains("dusk"), "{err}");
    assert!(!json.exists(), "nothing written on bad input");
    let missing = tth(&[
        "paper",
        "--env",
        "abstract",
        "--changed",
        "/nonexistent/t.json",
    ]);
    assert_eq!(missing.status.code(), Some(2));
}

#[test]
fn out_dir_gets_the_report_and_the_tables() {
    let dir = scratch("out").join("run");
    let out = tth(&["paper", "--env", "abstract", "--out", dir.to_str().unwrap()]);
    common::succeeded(&out);
    let tables = std::fs::read_to_string(dir.join("tables.txt")).unwrap();
    assert_eq!(tables, String::from_utf8(out.stdout).unwrap());
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(report["seed"], 1);
    let resume = tth(&[
        "paper",
        "--env",
        "abstract",
        "--resume",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(resume.status.code(), Some(2));
}

/// `tth paper --env abstract` with nothing else: the paper's trial rule (the default) on the
/// shipped Fig. 1 and Fig. 5 grids, the default preset, seed 1: Fig. 3's and Fig. 6's
/// utilities within 0.01 of 0.91^(T-t), no unit grown in adaptation, Fig. 1 still solved.
#[test]
fn the_default_abstract_run_is_the_papers_rule_on_the_shipped_grids() {
    let (text, report) = abstract_paper("default-rule", &[]);
    // Only a rule that is not the paper's is announced above the tables.
    assert!(!text.contains("Trial rule:"), "{text}");
    assert_eq!(report["trial_rule"], "paper");
    assert_eq!(report["env"], "abstract");
    assert!(check_trial_list(&report) >= 2);
    let off_geometric = |phase: &str| {
        let got: Vec<f64> = report[phase]["chosen_utilities"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let t = got.len();
        let off = got
            .iter()
            .enumerate()
            .map(|(i, g)| (g - 0.91f64.powi((t - 1 - i) as i32)).abs())
            .fold(0.0, f64::max);
        (t, off)
    };
    let (boot_len, boot_off) = off_geometric("bootstrap");
    assert!(boot_len == 7 && boot_off <= 0.01, "{boot_len} {boot_off}");
    let (adapt_len, adapt_off) = off_geometric("adaptation");
    assert!(
        adapt_len == 8 && adapt_off <= 0.01,
        "{adapt_len} {adapt_off}"
    );
    assert_eq!(report["bootstrap"]["high_level_units"], 5);
    // "in less than 15 trials", every trial counted a learning trial.
    let boot_trials = report["bootstrap"]["trials"].as_u64().unwrap();
    assert!(boot_trials < 15, "{boot_trials} bootstrapping trials");
    assert_eq!(
        report["bootstrap"]["trial_list"].as_array().unwrap().len() as u64,
        boot_trials
    );
    assert_eq!(report["adaptation"]["high_level_units"], 5);
    assert_eq!(report["adaptation"]["solves_original"], true);
}
