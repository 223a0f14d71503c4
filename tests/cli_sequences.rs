//! `tth sequences` end to end: the report's fields, the published figures beside the measured
//! ones, and bad flags (exit code 2, nothing written).

mod common;

use common::tth;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-seq-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn reber_report_has_the_published_shape() {
    let path = scratch("reber.json");
    let out = tth(&[
        "sequences",
        "reber",
        "--runs",
        "2",
        "--seed",
        "3",
        "--json",
        path.to_str().unwrap(),
    ]);
    common::succeeded(&out);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("206.3"),
        "the published figure is printed: {stdout}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).expect("valid JSON");
    assert_eq!(v["task"], "reber");
    assert_eq!(v["protocol"], "ring1993");
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0]["seed"], 3);
    for r in runs {
        assert_eq!(r["solved"], true);
        assert_eq!(r["test_accuracy"], 1.0);
        assert!(r["high_level_units"].as_u64().unwrap() <= 40);
        assert!(r["presentations"].as_u64().unwrap() >= 100);
        assert!(r["max_height"].as_u64().unwrap() >= 1);
        assert!(r["seconds"].as_f64().unwrap() >= 0.0);
        assert!(
            r["refused_units"].as_u64().is_some(),
            "cap refusals are reported"
        );
    }
    let p: Vec<f64> = runs
        .iter()
        .map(|r| r["presentations"].as_f64().unwrap())
        .collect();
    let mean = v["mean_presentations"].as_f64().unwrap();
    assert!((mean - (p[0] + p[1]) / 2.0).abs() < 1e-9);
    assert!(v["sd_presentations"].as_f64().is_some());
    assert_eq!(v["best_presentations"].as_f64().unwrap(), p[0].min(p[1]));
    let elman = &v["baselines"][0];
    assert_eq!(elman["model"], "elman");
    assert_eq!(elman["runs"].as_array().unwrap().len(), 2);
    assert_eq!(elman["budget"], 50_000);
}

#[test]
fn gap_report_counts_epochs() {
    let path = scratch("gap.json");
    let out = tth(&[
        "sequences",
        "gap",
        "--gap",
        "2",
        "--runs",
        "1",
        "--no-baseline",
        "--json",
        path.to_str().unwrap(),
    ]);
    common::succeeded(&out);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["task"], "gap");
    assert_eq!(v["gap"], 2);
    let epochs = v["runs"][0]["presentations"].as_u64().unwrap();
    assert!((2..=8).contains(&epochs), "{epochs} epochs (Ring: 4)");
    assert_eq!(v["baselines"].as_array().unwrap().len(), 0);
}

/// Ring's stated reading by name, and by the older flag: the same runs, the reading in the
/// report's parameters.
#[test]
fn a_reading_is_chosen_by_name() {
    let report = |flags: &[&str], name: &str| {
        let path = scratch(name);
        let mut args = vec![
            "sequences",
            "reber",
            "--runs",
            "1",
            "--no-baseline",
            "--json",
        ];
        args.push(path.to_str().unwrap());
        args.extend(flags);
        let out = tth(&args);
        common::succeeded(&out);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        v
    };
    let legal = report(&["--reading", "legal-set"], "legal.json");
    let old_flag = report(&["--published-parameters"], "old-flag.json");
    let default = report(&[], "default.json");
    let linear = report(&["--output", "linear"], "linear.json");
    let softmax = report(&["--output", "softmax"], "softmax.json");
    let surprise = report(&["--output", "softmax-surprise"], "surprise.json");
    let parameters = |v: &serde_json::Value| v["parameters"].as_str().unwrap().to_string();
    // Ring's stated reading is the default, with the surprise-gated softmax (chosen on seeds
    // 101-140); the other readings keep Ring's linear outputs unless told.
    assert!(parameters(&default).contains("reading ring-stated"));
    assert!(parameters(&default).contains("softmax outputs"));
    assert!(parameters(&default).contains("growth only when the symbol that came"));
    assert_eq!(parameters(&default), parameters(&surprise));
    assert!(parameters(&linear).contains("linear outputs"));
    assert!(parameters(&legal).contains("reading legal-set"));
    assert!(parameters(&legal).contains("linear outputs"));
    assert!(parameters(&softmax).contains("reading ring-stated"));
    assert!(parameters(&softmax).contains("softmax outputs"));
    assert!(!parameters(&softmax).contains("growth only when"));
    assert_eq!(
        default["runs"][0]["presentations"],
        old_flag["runs"][0]["presentations"]
    );
    let strings = |v: &serde_json::Value| v["runs"][0]["presentations"].as_u64().unwrap();
    assert_eq!(strings(&default), strings(&surprise));
    // The easier task, the softmax and the surprise-gated softmax on the stated one all take
    // fewer strings than Ring's linear outputs on the stated one (seed 1: 173, 212 and 212
    // against 335).
    assert!(strings(&legal) < strings(&linear));
    assert!(strings(&softmax) < strings(&linear));
    assert!(strings(&surprise) < strings(&linear));
}

#[test]
fn bad_flags_exit_2_and_write_nothing() {
    let path = scratch("never.json");
    let json = path.to_str().unwrap();
    for args in [
        vec!["sequences", "gap", "--json", json],
        vec!["sequences", "gap", "--gap", "0", "--json", json],
        vec!["sequences", "gap", "--gap", "99", "--json", json],
        vec!["sequences", "reber", "--runs", "0", "--json", json],
        vec!["sequences", "reber", "--gap", "3", "--json", json],
        vec!["sequences", "reber", "--seed", "minus", "--json", json],
        vec!["sequences", "grammar", "--json", json],
        vec![
            "sequences",
            "embedded-reber",
            "--published-parameters",
            "--json",
            json,
        ],
        vec![
            "sequences",
            "gap",
            "--gap",
            "2",
            "--reading",
            "ring-stated",
            "--json",
            json,
        ],
        vec![
            "sequences",
            "reber",
            "--reading",
            "set/top-k",
            "--json",
            json,
        ],
        vec!["sequences", "reber", "--output", "sigmoid", "--json", json],
        vec![
            "sequences",
            "gap",
            "--gap",
            "2",
            "--output",
            "softmax",
            "--json",
            json,
        ],
    ] {
        let out = tth(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty(), "{args:?}: a message");
        assert!(!path.exists(), "{args:?}: nothing written");
    }
}
