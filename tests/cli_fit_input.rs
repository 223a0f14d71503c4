//! `tth fit` through the binary: the paper's Fig. 2 from the shipped data file, and bad input
//! refused with exit code 2 and one message naming the file and position.

use std::path::PathBuf;
use std::process::Command;

fn tth() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tth"))
}

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

#[test]
fn fit_learns_fig2_from_the_shipped_file() {
    let json = std::env::temp_dir().join(format!("tth-fig2-{}.json", std::process::id()));
    let out = tth()
        .args(["fit", "--data"])
        .arg(repo("examples/data/fig2.json"))
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).ok();
    assert_eq!(report["converged"], true);
    assert!(report["epochs"].as_u64().unwrap() < 30);
    assert_eq!(report["high_level_units"], 3);
    assert_eq!(report["max_height"], 1);
    // Every step's largest output is the teacher's action.
    let actions = [0, 2, 2, 2, 1, 1, 3];
    let outputs = report["outputs"][0].as_array().unwrap();
    assert_eq!(outputs.len(), 7);
    for (t, (row, &action)) in outputs.iter().zip(&actions).enumerate() {
        let row: Vec<f64> = row
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let best = (0..4).max_by(|&a, &b| row[a].total_cmp(&row[b])).unwrap();
        assert_eq!(best, action, "step {}: {row:?}", t + 1);
    }
}

/// Runs `tth fit` and returns its stderr, asserting exit code 2 and a single message line.
fn refused(args: &[&str], data: &PathBuf) -> String {
    let out = tth()
        .args(["fit", "--data"])
        .arg(data)
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "one message: {stderr}");
    stderr
}

#[test]
fn malformed_json_names_file_line_and_column() {
    let data = scratch(
        "malformed.json",
        "{\"inputs\": 1, \"outputs\": 1,\n \"sequences\": [[\n  {\"input\": [1,], \"target\": [0]}\n]]}\n",
    );
    let msg = refused(&[], &data);
    assert!(msg.contains("malformed.json:3:"), "{msg}");
}

#[test]
fn wrong_vector_length_names_the_step() {
    let data = scratch(
        "short.json",
        "{\"inputs\": 2, \"outputs\": 1,\n \"sequences\": [[\n  {\"input\": [1, 0], \"target\": [0]},\n  {\"input\": [1], \"target\": [1]}\n]]}\n",
    );
    let msg = refused(&[], &data);
    assert!(msg.contains("short.json:4:3:"), "{msg}");
    assert!(msg.contains("sequence 0, step 1"), "{msg}");
    assert!(msg.contains("input has 1 values"), "{msg}");
}

#[test]
fn nan_in_data_is_refused_with_position() {
    // JSON has no NaN literal: a file holding one is a syntax error at that place.
    let data = scratch(
        "nan.json",
        "{\"inputs\": 1, \"outputs\": 1, \"sequences\": [[{\"input\": [NaN], \"target\": [0]}]]}",
    );
    let msg = refused(&[], &data);
    assert!(msg.contains("nan.json:1:"), "{msg}");
    // A number too large for a double is infinite after parsing: refused too.
    let data = scratch(
        "inf.json",
        "{\"inputs\": 1, \"outputs\": 1,\n \"sequences\": [[{\"input\": [1e999], \"target\": [0]}]]}",
    );
    let msg = refused(&[], &data);
    assert!(msg.contains("inf.json:2:"), "{msg}");
}

#[test]
fn invalid_config_is_refused() {
    let data = repo("examples/data/fig2.json");
    let config = scratch("bad.toml", "learning_rate = 0.5\n[growth]\nsigma = 3.0\n");
    let msg = refused(&["--config", config.to_str().unwrap()], &data);
    assert!(
        msg.contains("bad.toml") && msg.contains("growth.sigma"),
        "{msg}"
    );
    let config = scratch("typo.toml", "learning_rate = 0.5\nlerning = 1\n");
    let msg = refused(&["--config", config.to_str().unwrap()], &data);
    assert!(msg.contains("typo.toml:2:1:"), "{msg}");
    let config = scratch("widths.toml", "inputs = 3\n");
    let msg = refused(&["--config", config.to_str().unwrap()], &data);
    assert!(msg.contains("`inputs` is 3 but the data has 4"), "{msg}");
}

#[test]
fn missing_file_and_bad_flag_are_bad_input() {
    let msg = refused(&[], &PathBuf::from("no/such/file.json"));
    assert!(msg.contains("no/such/file.json"), "{msg}");
    let out = tth()
        .args(["fit", "--data", "x.json", "--epochs", "many"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
