//! `tth fit` end to end: the documented report fields on the shipped Fig. 2 data, the network
//! exported as JSON and SVG, and bad input refused with exit code 2.

mod common;

use common::tth;
use std::path::{Path, PathBuf};

const FIG2: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2.json");

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-fit-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn fig2_report_and_exports() {
    let dir = scratch("fig2");
    let (report, network, svg) = (
        dir.join("report.json"),
        dir.join("network.json"),
        dir.join("network.svg"),
    );
    let out = tth(&[
        "fit",
        "--data",
        FIG2,
        "--json",
        s(&report),
        "--export-json",
        s(&network),
        "--svg",
        s(&svg),
        "--paper-names",
    ]);
    common::succeeded(&out);
    let r = read_json(&report);
    assert_eq!(r["epochs"], 13);
    assert_eq!(r["converged"], true);
    assert_eq!(r["high_level_units"], 3);
    assert_eq!(r["max_height"], 1);
    assert_eq!(r["outputs"][0].as_array().unwrap().len(), 7);

    let n = read_json(&network);
    let units = n["units"].as_array().unwrap();
    let modifies: Vec<(u64, u64, u64)> = units
        .iter()
        .filter(|u| u["kind"] == "high_level")
        .map(|u| {
            (
                u["number"].as_u64().unwrap(),
                u["modifies"]["to"].as_u64().unwrap(),
                u["modifies"]["from"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(modifies, [(8, 4, 0), (9, 6, 0), (10, 5, 0)]);

    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg"));
    assert!(picture.trim_end().ends_with("</svg>"));
    // 4 inputs + 4 outputs + 3 high-level units, each a numbered circle.
    assert_eq!(picture.matches("<circle").count(), 11);
    for number in 0..=10 {
        assert!(
            picture.contains(&format!(">{number}</text>")),
            "unit {number}"
        );
    }
    for name in [
        "no_light",
        "light_ahead",
        "move_forward",
        "turn_right",
        "stop",
    ] {
        assert!(picture.contains(name), "{name}");
    }
    // One arrow per high-level unit onto the connection it modifies.
    assert_eq!(picture.matches("marker-end=").count(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_refused_with_exit_code_2() {
    let dir = scratch("bad");
    let data = dir.join("bad.json");
    std::fs::write(
        &data,
        "{\"inputs\": 4, \"outputs\": 4,\n \"sequences\": [[{\"input\": [1, 0]}]]}",
    )
    .unwrap();
    let out = tth(&["fit", "--data", s(&data), "--save", s(&dir.join("x.ckpt"))]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains(&format!("{}:2:", s(&data))), "{stderr}");
    assert!(!dir.join("x.ckpt").exists());
    // --paper-names on a network that is not 4x4.
    std::fs::write(
        &data,
        "{\"inputs\": 2, \"outputs\": 1, \"sequences\": [[{\"input\": [1, 0], \"target\": [1]}]]}",
    )
    .unwrap();
    let out = tth(&[
        "fit",
        "--data",
        s(&data),
        "--svg",
        s(&dir.join("x.svg")),
        "--paper-names",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.join("x.svg").exists());
    // --config with --resume: the checkpoint holds the configuration.
    let out = tth(&["fit", "--data", FIG2, "--config", FIG2, "--resume", FIG2]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Golden: the shipped noisy Fig. 2 data (six copies of the seven events, every input and
/// target value shifted uniformly within +-0.1 by Python's `random.Random(3)`, rounded to three
/// decimals) grows 9 units in 30 epochs; pruning at 0.2 keeps 5 and gets no step more wrong.
/// If the engine's learning changes, rerun the command below and update the counts.
#[test]
fn pruning_after_training_on_noisy_data() {
    let dir = scratch("prune");
    let noisy = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2-noisy.json");
    let (report, model) = (dir.join("report.json"), dir.join("pruned.ckpt"));
    let out = tth(&[
        "fit",
        "--data",
        noisy,
        "--epochs",
        "30",
        "--tolerance",
        "0.3",
        "--prune",
        "0.2",
        "--json",
        s(&report),
        "--save",
        s(&model),
    ]);
    common::succeeded(&out);
    let r = read_json(&report);
    let p = &r["pruned"];
    let (before, after) = (
        p["units_before"].as_u64().unwrap(),
        p["units_after"].as_u64().unwrap(),
    );
    assert_eq!((before, after), (9, 5), "golden counts changed: {p:#}");
    assert_eq!(r["high_level_units"], after);
    assert!(p["wrong_steps_after"].as_u64() <= p["wrong_steps_before"].as_u64());
    let removed = p["removed"].as_array().unwrap();
    let gone: u64 = removed
        .iter()
        .map(|u| 1 + u["with_units_above"].as_array().unwrap().len() as u64)
        .sum();
    assert_eq!(gone, before - after);
    for u in removed {
        let change = u["reason"]["negligible_effect"]["max_change"]
            .as_f64()
            .unwrap();
        assert!(change <= 0.2, "{u:#}");
    }
    // The saved network is the pruned one.
    let out = tth(&[
        "predict",
        "--model",
        s(&model),
        "--data",
        noisy,
        "--json",
        s(&dir.join("p.json")),
    ]);
    assert!(out.status.success());
    let predicted = read_json(&dir.join("p.json"));
    assert_eq!(predicted["high_level_units"], after);
    assert_eq!(predicted["outputs"], r["outputs"]);
    assert_eq!(predicted["wrong_steps"], p["wrong_steps_after"]);
    let _ = std::fs::remove_dir_all(&dir);
}
