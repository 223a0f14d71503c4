//! `tth fit --save/--resume` and `tth predict` end to end: training N epochs straight and
//! training k, saving, resuming in a new process and training N-k more give bit-identical
//! networks and identical reports; damaged or foreign checkpoints are refused with exit code 2
//! and left untouched.

mod common;

use common::tth;
use std::path::{Path, PathBuf};
use std::process::Output;
use tth_core::{Checkpoint, TrainState, TrainerConfig, Tth};

const FIG2: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2.json");

fn ok(args: &[&str]) -> Output {
    let out = tth(args);
    assert!(
        out.status.success(),
        "tth {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("tth-cli-checkpoint-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The network alone as checkpoint bytes: every bit of every weight, statistic and activation.
fn network_bytes(net: &Tth) -> Vec<u8> {
    Checkpoint {
        network: net.clone(),
        trainer: TrainerConfig::default(),
        train_state: TrainState::default(),
        rngs: Vec::new(),
    }
    .encode()
    .unwrap()
}

fn load(path: &Path) -> Checkpoint {
    Checkpoint::decode(&std::fs::read(path).unwrap()).unwrap()
}

#[test]
fn resume_in_a_new_process_equals_training_straight_through() {
    let dir = scratch("resume");
    let (straight, straight_json) = (dir.join("straight.ckpt"), dir.join("straight.json"));
    let (first, second, resumed_json) = (
        dir.join("first.ckpt"),
        dir.join("second.ckpt"),
        dir.join("resumed.json"),
    );
    // Fig. 2 converges after 13 epochs: 10 stops mid-learning, after the units have grown.
    ok(&[
        "fit",
        "--data",
        FIG2,
        "--epochs",
        "10",
        "--save",
        s(&straight),
        "--json",
        s(&straight_json),
    ]);
    ok(&["fit", "--data", FIG2, "--epochs", "4", "--save", s(&first)]);
    ok(&[
        "fit",
        "--data",
        FIG2,
        "--resume",
        s(&first),
        "--epochs",
        "6",
        "--save",
        s(&second),
        "--json",
        s(&resumed_json),
    ]);

    let report = std::fs::read_to_string(&straight_json).unwrap();
    assert_eq!(report, std::fs::read_to_string(&resumed_json).unwrap());
    let json: serde_json::Value = serde_json::from_str(&report).unwrap();
    assert_eq!(json["epochs"], 10);
    assert_eq!(json["converged"], false, "the task must not be learned yet");
    assert!(json["high_level_units"].as_u64().unwrap() >= 1);

    let (a, b) = (load(&straight), load(&second));
    assert_eq!(network_bytes(&a.network), network_bytes(&b.network));
    assert_eq!(a.train_state, b.train_state);
    assert_eq!(a.train_state.epochs, 10);
    assert_eq!(load(&first).train_state.epochs, 4);

    // Continuing both to convergence still agrees, and ends as the uninterrupted run does.
    let (x, y) = (dir.join("x.json"), dir.join("y.json"));
    ok(&[
        "fit",
        "--data",
        FIG2,
        "--resume",
        s(&straight),
        "--json",
        s(&x),
    ]);
    ok(&[
        "fit",
        "--data",
        FIG2,
        "--resume",
        s(&second),
        "--json",
        s(&y),
    ]);
    let x_text = std::fs::read_to_string(&x).unwrap();
    assert_eq!(x_text, std::fs::read_to_string(&y).unwrap());
    let x_json: serde_json::Value = serde_json::from_str(&x_text).unwrap();
    assert_eq!(x_json["epochs"], 13);
    assert_eq!(x_json["converged"], true);
    assert_eq!(x_json["high_level_units"], 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn predict_reproduces_the_outputs_fit_reported() {
    let dir = scratch("predict");
    let (model, fit_json, predict_json) = (
        dir.join("fig2.ckpt"),
        dir.join("fit.json"),
        dir.join("predict.json"),
    );
    ok(&[
        "fit",
        "--data",
        FIG2,
        "--save",
        s(&model),
        "--json",
        s(&fit_json),
    ]);
    let out = ok(&[
        "predict",
        "--model",
        s(&model),
        "--data",
        FIG2,
        "--json",
        s(&predict_json),
    ]);
    let fit: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fit_json).unwrap()).unwrap();
    let predicted: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&predict_json).unwrap()).unwrap();
    assert_eq!(fit["outputs"], predicted["outputs"]);
    assert_eq!(predicted["targeted_steps"], 7);
    assert_eq!(predicted["wrong_steps"], 0);
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("t=7"), "{stdout}");
    assert!(stdout.contains("wrong steps 0 of 7"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn damaged_future_and_foreign_checkpoints_are_refused_and_untouched() {
    let dir = scratch("refuse");
    let good = dir.join("good.ckpt");
    ok(&["fit", "--data", FIG2, "--epochs", "5", "--save", s(&good)]);
    let bytes = std::fs::read(&good).unwrap();

    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x04;
    let truncated = bytes[..bytes.len() * 2 / 3].to_vec();
    let mut future = bytes.clone();
    future[8..12].copy_from_slice(&(Checkpoint::FORMAT_VERSION + 1).to_le_bytes());
    let end = future.len() - 8;
    let sum = tth_core::envelope::fnv1a64(&future[..end]);
    future[end..].copy_from_slice(&sum.to_le_bytes());
    // A checkpoint of an older format (before bootstrapping's configuration carried
    // `retry_statistics` and its outcome the second budgets run) is refused by its version.
    let mut older = bytes.clone();
    older[8..12].copy_from_slice(&(Checkpoint::FORMAT_VERSION - 1).to_le_bytes());
    let end = older.len() - 8;
    let sum = tth_core::envelope::fnv1a64(&older[..end]);
    older[end..].copy_from_slice(&sum.to_le_bytes());
    let foreign = std::fs::read(FIG2).unwrap();

    for (name, content, expected) in [
        ("flipped.ckpt", flipped, "checksum"),
        ("truncated.ckpt", truncated, "truncated"),
        ("future.ckpt", future, "newer than this program reads"),
        ("older.ckpt", older, "format version 10 is not supported"),
        ("foreign.ckpt", foreign, "not a tth checkpoint"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, &content).unwrap();
        let saved = dir.join(format!("{name}.out"));
        for args in [
            vec!["predict", "--model", s(&path), "--data", FIG2],
            vec![
                "fit",
                "--data",
                FIG2,
                "--resume",
                s(&path),
                "--save",
                s(&saved),
            ],
            // Saving over the refused checkpoint itself must not happen either.
            vec![
                "fit",
                "--data",
                FIG2,
                "--resume",
                s(&path),
                "--save",
                s(&path),
            ],
        ] {
            let out = tth(&args);
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{name} {args:?}: {stderr}");
            assert!(
                stderr.contains(s(&path)),
                "{name}: the message names the file: {stderr}"
            );
            assert!(stderr.contains(expected), "{name}: {stderr}");
            assert!(!stderr.contains("panicked"), "{stderr}");
            assert_eq!(std::fs::read(&path).unwrap(), content, "{name} was changed");
            assert!(!saved.exists(), "{name}: a checkpoint was written");
        }
    }
    // A missing checkpoint is bad input too.
    let out = tth(&[
        "predict",
        "--model",
        s(&dir.join("missing.ckpt")),
        "--data",
        FIG2,
    ]);
    assert_eq!(out.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn resuming_or_predicting_on_data_of_another_shape_is_bad_input() {
    let dir = scratch("shape");
    let (model, data) = (dir.join("fig2.ckpt"), dir.join("three.json"));
    ok(&["fit", "--data", FIG2, "--epochs", "2", "--save", s(&model)]);
    std::fs::write(
        &data,
        r#"{"inputs": 3, "outputs": 4, "sequences": [[{"input": [1, 0, 0], "target": null}]]}"#,
    )
    .unwrap();
    for args in [
        vec!["fit", "--data", s(&data), "--resume", s(&model)],
        vec!["predict", "--model", s(&model), "--data", s(&data)],
    ] {
        let out = tth(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains("3 inputs"), "{stderr}");
        assert!(
            stderr.contains(s(&data)) && stderr.contains(s(&model)),
            "{stderr}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_network_saved_alone_by_the_library_predicts() {
    let dir = scratch("network-only");
    let (run, alone, from_run, from_alone) = (
        dir.join("run.ckpt"),
        dir.join("alone.tth"),
        dir.join("run.json"),
        dir.join("alone.json"),
    );
    ok(&["fit", "--data", FIG2, "--save", s(&run)]);
    let network = Checkpoint::decode(&std::fs::read(&run).unwrap())
        .unwrap()
        .network;
    network.save(&alone).unwrap();
    for (model, json) in [(&run, &from_run), (&alone, &from_alone)] {
        ok(&[
            "predict",
            "--model",
            s(model),
            "--data",
            FIG2,
            "--json",
            s(json),
        ]);
    }
    let read = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let (a, b) = (read(&from_run), read(&from_alone));
    assert_eq!(a["outputs"], b["outputs"]);
    assert_eq!(b["wrong_steps"], 0);
    let _ = std::fs::remove_dir_all(&dir);
}
