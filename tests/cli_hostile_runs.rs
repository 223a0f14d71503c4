//! Hostile runs through the release binary (issue 11): a closed pipe, growth and divergence
//! that once ran away with exit code 0, a seed range that wrapped, a resume that ignored what
//! it was told, and a maze whose start faces a wall.

mod common;

use common::{reframed, refused, scratch, tth};
use std::io::Read;
use std::path::Path;
use std::process::{Command, Output, Stdio};

const NOISY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2-noisy.json");

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn no_panic(out: &Output) {
    assert!(!stderr(out).contains("panicked"), "{}", stderr(out));
}

#[test]
fn a_closed_standard_output_is_not_a_panic() {
    let dir = scratch("hostile-pipe");
    let json = dir.join("report.json");
    let mut child = Command::new(common::binary())
        .args(["fit", "--data", NOISY, "--epochs", "30", "--json", s(&json)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // As `| head -1` does: read one line, then close the pipe.
    let mut first = [0u8; 1];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(status.code(), Some(0), "{err}");
    // The command still finished its work.
    assert!(json.exists());
}

/// Random one-hot data: every step a new input and target, so the network keeps building
/// units in search of context that is not there.
fn random_one_hot(steps: usize, width: usize) -> String {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut one_hot = || {
        // xorshift64: deterministic without a random crate.
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let hot = (state % width as u64) as usize;
        let v: Vec<&str> = (0..width)
            .map(|i| if i == hot { "1" } else { "0" })
            .collect();
        format!("[{}]", v.join(","))
    };
    let seq: Vec<String> = (0..steps)
        .map(|_| format!("{{\"input\": {}, \"target\": {}}}", one_hot(), one_hot()))
        .collect();
    format!(
        "{{\"inputs\": {width}, \"outputs\": {width}, \"sequences\": [[{}]]}}",
        seq.join(",\n")
    )
}

#[test]
fn growth_stops_at_the_default_unit_cap_and_says_so() {
    let dir = scratch("hostile-growth");
    let data = dir.join("random.json");
    std::fs::write(&data, random_one_hot(30_000, 8)).unwrap();
    let json = dir.join("report.json");
    let out = tth(&[
        "fit",
        "--data",
        s(&data),
        "--epochs",
        "1",
        "--json",
        s(&json),
    ]);
    no_panic(&out);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(report["unit_cap"], 1000);
    assert_eq!(report["unit_cap_reached"], true);
    assert_eq!(report["high_level_units"], 1000);
    assert!(report["refused_growth"].as_u64().unwrap() > 0);
    assert!(
        stderr(&out).contains("the unit cap of 1000 units was reached"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn divergence_is_a_failure_that_says_where() {
    let dir = scratch("hostile-diverge");
    let text = std::fs::read_to_string(NOISY).unwrap();
    // One value far outside the others (once 61,739 units in 10 epochs, and exit code 0).
    let outlier = dir.join("outlier.json");
    std::fs::write(&outlier, text.replacen("-0.017, 0.088,", "-0.017, 3,", 1)).unwrap();
    for args in [
        vec![
            "fit",
            "--data",
            NOISY,
            "--update",
            "per-sequence",
            "--epochs",
            "30",
        ],
        vec!["fit", "--data", s(&outlier), "--epochs", "10"],
    ] {
        let out = tth(&args);
        no_panic(&out);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{err}");
        assert!(
            err.starts_with(&format!("tth: {}: diverged at epoch ", args[2])),
            "{err}"
        );
        assert!(
            err.contains(", sequence ") && err.contains(", step "),
            "{err}"
        );
        assert!(err.contains("from its target"), "{err}");
    }
}

#[test]
fn a_seed_range_past_the_largest_seed_is_refused() {
    let largest = u64::MAX.to_string();
    let reber = |runs: &str| {
        tth(&[
            "sequences",
            "reber",
            "--seed",
            &largest,
            "--runs",
            runs,
            "--no-baseline",
        ])
    };
    refused(
        &reber("2"),
        "--seed 18446744073709551615 with --runs 2",
        "the last run's seed would pass",
    );
    // The largest seed alone is a run like any other.
    let out = reber("1");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("/1 solved"));
}

#[test]
fn a_start_facing_a_wall_is_refused_at_its_heading() {
    let dir = scratch("hostile-wall");
    let maze = dir.join("wall.maze");
    std::fs::write(
        &maze,
        "name = walled\nheading = east\n---\n#######\n#G...S#\n#######\n",
    )
    .unwrap();
    for args in [
        vec!["sim", "--maze", s(&maze)],
        vec!["paper", "--maze", s(&maze)],
    ] {
        let out = tth(&args);
        let at = format!("{}:2:11: ", s(&maze));
        refused(
            &out,
            &at,
            "the start `S` (line 5, column 6) faces a wall to the east",
        );
    }
}

/// bincode's varint of small numbers is the byte itself: the first output row of every
/// network in a paper checkpoint made to point at row 200.
fn first_output_row_at_200(bytes: &[u8]) -> Vec<u8> {
    let mut payload = bytes[20..bytes.len() - 8].to_vec();
    let pattern = [4u8, 0, 1, 2, 3];
    let mut i = 0;
    let mut changed = 0;
    while i + pattern.len() <= payload.len() {
        if payload[i..i + pattern.len()] == pattern {
            payload[i + 1] = 200;
            changed += 1;
        }
        i += 1;
    }
    assert!(changed > 0);
    reframed(bytes, &payload)
}

#[test]
fn a_resume_refuses_another_seed_another_directory_and_damaged_networks() {
    let dir = scratch("hostile-resume");
    let run = dir.join("seed2");
    let out = tth(&["paper", "--seed", "2", "--out", s(&run)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = tth(&["paper", "--resume", s(&run), "--seed", "1"]);
    refused(
        &out,
        &format!("{}: ", s(&run)),
        "the run there has seed 2, not 1",
    );
    let out = tth(&[
        "paper",
        "--resume",
        s(&run),
        "--out",
        s(&dir.join("elsewhere")),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--out"), "{}", stderr(&out));
    assert!(!dir.join("elsewhere").exists());
    // Only the first phase done, with its network's output table damaged.
    let damaged = dir.join("damaged");
    std::fs::create_dir_all(&damaged).unwrap();
    let first = std::fs::read(run.join("checkpoint-1-imitation.bin")).unwrap();
    let path = damaged.join("checkpoint-1-imitation.bin");
    std::fs::write(&path, first_output_row_at_200(&first)).unwrap();
    let out = tth(&["paper", "--resume", s(&damaged)]);
    refused(
        &out,
        &format!("{}: damaged: ", s(&path)),
        "output 0 points at row 200",
    );
}
