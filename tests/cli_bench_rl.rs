//! `tth bench-rl` end to end: the report's fields for the TTH learner and the three windowed
//! baselines, and bad flags (exit code 2, nothing written).

mod common;

use common::{scratch, tth};

#[test]
fn cheese_report_has_every_learner_and_its_runs() {
    let path = scratch("bench-rl-cheese").join("cheese.json");
    let out = tth(&[
        "bench-rl",
        "cheese",
        "--runs",
        "2",
        "--seed",
        "5",
        "--budget",
        "20000",
        "--json",
        path.to_str().unwrap(),
    ]);
    common::succeeded(&out);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).expect("valid JSON");
    assert_eq!(v["name"], "cheese");
    assert_eq!(v["gamma"], 0.9);
    assert_eq!(v["budget"], 20000);
    assert!(v["optimum"].as_f64().unwrap() > 0.0);
    let names: Vec<&str> = v["learners"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["learner"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["tth", "window-1", "window-2", "window-3"]);
    for l in v["learners"].as_array().unwrap() {
        let runs = l["runs"].as_array().unwrap();
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0]["seed"], 5);
        for r in runs {
            let steps = r["steps"].as_u64().unwrap();
            if r["solved"] == true {
                assert!(steps > 0);
            } else {
                assert!(steps >= 20000, "an unsolved run spent its budget");
            }
        }
        let solved = runs.iter().filter(|r| r["solved"] == true).count();
        assert_eq!(l["solved_runs"].as_u64().unwrap() as usize, solved);
        assert_eq!(l["run_count"], 2);
    }
    // The TTH learner reaches the optimum in both runs, the window of one in neither.
    assert_eq!(v["learners"][0]["solved_runs"], 2);
    assert_eq!(v["learners"][1]["solved_runs"], 0);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("window-3"), "{stdout}");
}

#[test]
fn bad_flags_exit_2_and_write_nothing() {
    let path = scratch("bench-rl-bad-flags").join("never.json");
    let json = path.to_str().unwrap();
    for args in [
        vec!["bench-rl", "tmaze", "--json", json],
        vec!["bench-rl", "tmaze", "--length", "0", "--json", json],
        vec!["bench-rl", "cheese", "--length", "4", "--json", json],
        vec!["bench-rl", "cheese", "--depth", "4", "--json", json],
        vec!["bench-rl", "tiger", "--runs", "0", "--json", json],
        vec!["bench-rl", "tiger", "--budget", "0", "--json", json],
        vec!["bench-rl", "maze", "--json", json],
    ] {
        let out = tth(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty(), "{args:?}: a message");
        assert!(!path.exists(), "{args:?}: nothing written");
    }
}
