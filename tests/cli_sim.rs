//! `tth sim` through the binary: the paper's events on the shipped mazes, the JSON and SVG
//! outputs, and bad maze files rejected with exit code 2 and a line and column.

mod common;

use common::tth;
use std::path::{Path, PathBuf};

fn shipped(name: &str) -> String {
    format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-cli-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn rows(stdout: &str) -> Vec<(String, String)> {
    stdout
        .lines()
        .filter_map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w.len() == 3 && w[0].parse::<usize>().is_ok())
                .then(|| (w[1].to_string(), w[2].to_string()))
        })
        .collect()
}

fn paper_fig1() -> Vec<(String, String)> {
    [
        ("no_light", "move_forward"),
        ("light_left", "turn_right"),
        ("no_light", "turn_right"),
        ("light_left", "turn_right"),
        ("light_right", "turn_left"),
        ("no_light", "turn_left"),
        ("light_ahead", "stop"),
    ]
    .iter()
    .map(|(s, a)| (s.to_string(), a.to_string()))
    .collect()
}

#[test]
fn fig1_prints_the_papers_seven_events_and_writes_json_and_svg() {
    let json = scratch("fig1.json");
    let svg = scratch("fig1.svg");
    let out = tth(&[
        "sim",
        "--maze",
        &shipped("fig1"),
        "--json",
        json.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(rows(&stdout), paper_fig1(), "{stdout}");
    assert!(stdout.contains("reached goal: yes"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["reached_goal"], true);
    let events: Vec<(String, String)> = v["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["sensation"].as_str().unwrap().to_string(),
                e["action"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    assert_eq!(events, paper_fig1());
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg") && picture.contains("<path"));
    assert!(picture.trim_end().ends_with("</svg>"));
}

#[test]
fn fig5_prints_eight_events_the_seventh_no_light_turn_left() {
    let out = tth(&["sim", "--maze", &shipped("fig5"), "--noise", "off"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    let mut expected = paper_fig1();
    expected.insert(6, ("no_light".into(), "turn_left".into()));
    assert_eq!(rows(&stdout), expected, "{stdout}");
    assert!(stdout.contains("reached goal: yes"));
}

fn bad(name: &str, text: &str) -> (i32, String) {
    let path = scratch(name);
    std::fs::write(&path, text).unwrap();
    let out = tth(&["sim", "--maze", path.to_str().unwrap()]);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

#[test]
fn bad_maze_files_exit_2_with_line_and_column() {
    for (name, text, place, what) in [
        (
            "nostart.maze",
            "---\n#####\n#..G#\n#####\n",
            ":2:1:",
            "no start",
        ),
        (
            "open.maze",
            "name = x\n---\n#####\n#S.G.\n#####\n",
            ":4:5:",
            "open border",
        ),
        (
            "symbol.maze",
            "---\n#####\n#S?G#\n#####\n",
            ":3:3:",
            "unknown symbol",
        ),
        (
            "key.maze",
            "colour = red\n---\n#####\n#S.G#\n#####\n",
            ":1:1:",
            "unknown header key",
        ),
        (
            "twostarts.maze",
            "---\n#####\n#SSG#\n#####\n",
            ":3:3:",
            "more than one",
        ),
        (
            "nogoal.maze",
            "---\n#####\n#S..#\n#####\n",
            ":2:1:",
            "no goal",
        ),
    ] {
        let (code, stderr) = bad(name, text);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{name}: one message: {stderr}");
        assert!(
            stderr.contains(&format!("{name}{place}")),
            "{name}: {stderr}"
        );
        assert!(stderr.contains(what), "{name}: {stderr}");
    }
    // A goal walled off from the start, and a file that does not exist.
    let (code, stderr) = bad("walled.maze", "---\n#######\n#S.#.G#\n#######\n");
    assert_eq!(code, 2, "{stderr}");
    let missing = Path::new(env!("CARGO_MANIFEST_DIR")).join("no-such.maze");
    let out = tth(&["sim", "--maze", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn senses_that_are_not_trained_senses_exit_2_with_the_file_and_place() {
    let path = scratch("senses.json");
    for (text, place) in [
        ("{\"format\": \"tth-senses\",\n  \"version\": 1,", ":2:16:"),
        ("{\"a\": 1}", ":1:"),
    ] {
        std::fs::write(&path, text).unwrap();
        let out = tth(&[
            "sim",
            "--maze",
            &shipped("fig1"),
            "--perception",
            path.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "one message: {stderr}");
        assert!(stderr.contains(&format!("senses.json{place}")), "{stderr}");
    }
    // The built-in senses, saved and named, are the same as not naming any.
    let builtin = format!(
        "{}/data/perception/ksim-seed1.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let named = tth(&["sim", "--maze", &shipped("fig1"), "--perception", &builtin]);
    let default = tth(&["sim", "--maze", &shipped("fig1")]);
    assert!(named.status.success());
    assert_eq!(named.stdout, default.stdout);
}
