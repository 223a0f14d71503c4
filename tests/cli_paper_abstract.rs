//! `tth paper --env abstract` end to end: the tables, the JSON report of docs/reference/reports.md, the
//! errors for bad task files, and `--out`.

mod common;

use common::tth;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-paper-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn abstract_run_prints_the_tables_and_writes_the_report() {
    let json = scratch("report.json");
    let out = tth(&[
        "paper",
        "--env",
        "abstract",
        "--seed",
        "1",
        "--json",
        json.to_str().unwrap(),
    ]);
    common::succeeded(&out);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("t=1:\tIn\t 1.00  0.00  0.00  0.00\nr=0\tOut\t 0.57"),
        "{text}"
    );
    assert!(
        text.contains("t=8:\tIn\t 0.00  0.00  0.00  1.00\nr=1\tOut\t"),
        "{text}"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(report["seed"], 1);
    assert_eq!(report["env"], "abstract");
    assert_eq!(report["imitation"]["epochs"], 13);
    assert_eq!(report["imitation"]["high_level_units"], 3);
    assert_eq!(report["imitation"]["events"][1]["sensation"], "light_left");
    assert_eq!(report["imitation"]["events"][1]["action"], "turn_right");
    assert_eq!(report["imitation"]["outputs"].as_array().unwrap().len(), 7);
    assert_eq!(report["bootstrap"]["high_level_units"], 5);
    assert!(report["bootstrap"]["trials"].as_u64().unwrap() <= 15);
    assert_eq!(report["bootstrap"]["outputs"].as_array().unwrap().len(), 7);
    let adaptation = &report["adaptation"];
    assert_eq!(adaptation["solves_original"], true);
    assert_eq!(adaptation["events"][6]["sensation"], "no_light");
    assert_eq!(adaptation["events"][6]["action"], "turn_left");
    assert_eq!(adaptation["outputs"].as_array().unwrap().len(), 8);
    assert!(adaptation["trials"].as_u64().unwrap() >= 1);
    assert!(adaptation["high_level_units"].as_u64().is_some());
}

#[test]
fn same_seed_same_report() {
    let a = tth(&["paper", "--env", "abstract", "--seed", "4"]);
    let b = tth(&["paper", "--env", "abstract", "--seed", "4"]);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn a_bad_task_file_is_bad_input_naming_file_and_place() {
    let bad = scratch("bad-task.json");
    std::fs::write(
        &bad,
        "{\"name\": \"x\",\n \"events\": [{\"sensation\": \"dusk\", \"action\": \"stop\"}]}",
    )
    .unwrap();
    let json = scratch("never-written.json");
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
    let dir = scratch("out");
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
