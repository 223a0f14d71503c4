//! Hostile sweep plans, flags and damaged run folders (issue 22): each refused with exit code
//! 2 and `FILE:LINE:COL: what is wrong` (plans) or a message naming the file (folders),
//! never a panic, a hang or a folder poisoned for later reads. Every case here failed on the
//! binary before the fix (run them against an older build with `TTH_TEST_BIN=PATH`).

mod common;

use common::{refused, scratch, succeeded, tth, tth_within};
use std::path::{Path, PathBuf};
use std::time::Duration;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The paper's first maze, where the plans of these tests find it.
fn fig1() -> String {
    format!("{}/mazes/fig1.maze", env!("CARGO_MANIFEST_DIR"))
}

/// `text` as `DIR/NAME.toml`.
fn write_plan(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

/// A one-maze plan of one `q` learner with `extra` lines in its learner table.
fn plan_text(learner_extra: &str) -> String {
    format!(
        "seeds = 1\n[[files]]\neach = [\"{}\"]\n[[learners]]\nname = \"q\"\n{learner_extra}\n",
        fig1()
    )
}

fn sweep(plan: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["sweep", s(plan), "--out", s(out)];
    args.extend_from_slice(extra);
    tth_within(&args, Duration::from_secs(60))
}

#[test]
fn every_learner_setting_out_of_range_is_refused_at_its_place() {
    let dir = scratch("plans-settings");
    // Each was accepted before (exit 0, and a NaN written as `null` poisoned the folder).
    let cases = [
        "phases = { bootstrap = { exploration = { epsilon_greedy = { epsilon = nan } } } }",
        "phases = { bootstrap = { tolerance = nan } }",
        "phases = { bootstrap = { tolerance = -1.0 } }",
        "phases = { continual = { stm_learning_rate = nan } }",
        "phases = { continual = { stm_learning_rate = inf } }",
        "phases = { utilities_growth = { sigma = nan } }",
        "phases = { imitation = { trainer = { tolerance = nan } } }",
        "phases = { bootstrap = { max_trials = 100000000000 } }",
        "phases = { network = { inputs = 1048576, outputs = 1048576 } }",
        "phases = { network = { inputs = 5 } }",
    ];
    for (i, extra) in cases.iter().enumerate() {
        let plan = write_plan(&dir, &format!("p{i}"), &plan_text(extra));
        let out = sweep(&plan, &dir.join(format!("out{i}")), &[]);
        // The learner table's `phases` value, line 6 (after the five lines of the plan).
        refused(&out, &format!("{}:6:10: learner `q`: phases", s(&plan)), "");
        assert!(
            !dir.join(format!("out{i}")).join("runs.jsonl").exists(),
            "{extra}: nothing written"
        );
    }
    // The network's size is checked as a product and against the task's four inputs.
    let plan = write_plan(&dir, "wide", &plan_text(cases[8]));
    let err = stderr(&sweep(&plan, &dir.join("wide-out"), &[]));
    assert!(err.contains("the task 4"), "{err}");
    let plan = write_plan(&dir, "five", &plan_text(cases[9]));
    let err = stderr(&sweep(&plan, &dir.join("five-out"), &[]));
    assert!(
        err.contains("the network has 5 inputs, the task 4"),
        "{err}"
    );
}

#[test]
fn thread_counts_past_the_limit_are_refused_not_a_panic_or_a_hang() {
    let dir = scratch("plans-threads");
    let plan = write_plan(&dir, "p", &plan_text(""));
    for n in ["3000", "100000", "0"] {
        let out = sweep(&plan, &dir.join("out"), &["--threads", n]);
        assert_eq!(out.status.code(), Some(2), "{n}: {}", stderr(&out));
        assert!(stderr(&out).contains("--threads"), "{}", stderr(&out));
        assert!(!stderr(&out).contains("panicked"));
    }
}

#[cfg(unix)]
#[test]
fn devices_fifos_and_directories_are_refused_by_name_as_plans_and_mazes() {
    let dir = scratch("plans-special");
    let fifo = dir.join("maze.fifo");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    // As a plan: `tth sweep /dev/zero` read until memory ran out.
    let out = sweep(Path::new("/dev/zero"), &dir.join("out"), &[]);
    refused(&out, "/dev/zero: is a device", "not a regular file");
    // As the mazes of a plan, placed where the plan names them.
    let mut specials = vec![("/dev/zero".to_string(), "is a device")];
    specials.push((s(&dir).to_string(), "is a directory"));
    if made {
        specials.push((s(&fifo).to_string(), "is a named pipe (FIFO)"));
    }
    for (i, (path, what)) in specials.iter().enumerate() {
        for key in ["tasks", "each"] {
            let plan = write_plan(
                &dir,
                &format!("p{i}{key}"),
                &format!(
                    "seeds = 1\n[[files]]\n{key} = [\"{path}\"]\n[[learners]]\nname = \"q\"\n"
                ),
            );
            let out = sweep(&plan, &dir.join("out"), &[]);
            let col = key.len() + 5;
            refused(&out, &format!("{}:3:{col}: {path}: {what}", s(&plan)), "");
        }
    }
    // `tth sim --maze FIFO` waited forever for a writer.
    if made {
        let out = tth_within(&["sim", "--maze", s(&fifo)], Duration::from_secs(30));
        refused(
            &out,
            &format!("{}: is a named pipe (FIFO)", s(&fifo)),
            "not a regular file",
        );
    }
}

#[test]
fn large_seed_lists_and_generated_plans_are_checked_quickly() {
    let dir = scratch("plans-large");
    // 100,000 seeds with the last a repeat: the check was quadratic (about 4 s here, 14.5 s
    // at 200,000).
    let mut seeds: Vec<String> = (1..=100_000u64).map(|i| i.to_string()).collect();
    seeds.push("7".into());
    let text = format!(
        "seeds = [{}]\n[[files]]\neach = [\"{}\"]\n[[learners]]\nname = \"q\"\n",
        seeds.join(", "),
        fig1()
    );
    let plan = write_plan(&dir, "dup", &text);
    let started = std::time::Instant::now();
    let out = sweep(&plan, &dir.join("out"), &[]);
    refused(
        &out,
        &format!("{}:1:9: seed 7 is listed twice", s(&plan)),
        "",
    );
    assert!(started.elapsed() < Duration::from_secs(10));
    // More than the most seeds a list may hold.
    let seeds: Vec<String> = (1..=100_001u64).map(|i| i.to_string()).collect();
    let text = text.replacen(&text[9..text.find(']').unwrap()], &seeds.join(", "), 1);
    let plan = write_plan(&dir, "many", &text);
    refused(
        &sweep(&plan, &dir.join("out"), &[]),
        &format!("{}:1:9: ", s(&plan)),
        "at most 100000 seeds",
    );
    // Within the run limit, but millions of mazes to generate (about 39 s and 315 MB per
    // 2,000 seeds before the first run): refused before generating any.
    let text = "seeds = 1\n[[generated]]\nkinds = [\"mixed\"]\nevents = [24]\nseeds = 100000\n\
                lifelong = 64\n[[learners]]\nname = \"q\"\n";
    let plan = write_plan(&dir, "generated", text);
    let started = std::time::Instant::now();
    refused(
        &sweep(&plan, &dir.join("out"), &[]),
        &format!(
            "{}:2:1: the plan's generated families hold 6400000 mazes",
            s(&plan)
        ),
        "over the limit of 200000",
    );
    assert!(started.elapsed() < Duration::from_secs(10));
}

#[test]
fn plan_mistakes_without_a_place_now_have_one() {
    let dir = scratch("plans-placed");
    let learner = "[[learners]]\nname = \"q\"\n";
    let cases = [
        (
            format!("seeds = 1\n[[files]]\ntasks = []\n{learner}"),
            "2:1: each [[files]] table needs",
        ),
        (
            format!(
                "seeds = 1\n[[files]]\ntasks = [\"{0}\"]\neach = [\"{0}\"]\n{learner}",
                fig1()
            ),
            "2:1: each [[files]] table needs",
        ),
        (
            format!("seeds = 1\n[[files]]\n{learner}"),
            "2:1: each [[files]] table needs",
        ),
        (
            format!("seeds = 1\n{learner}"),
            "1:1: the plan names no mazes",
        ),
        (
            format!("seeds = 1\n[[files]]\neach = [\"no-such.maze\"]\n{learner}"),
            "3:9: ",
        ),
    ];
    for (i, (text, place)) in cases.iter().enumerate() {
        let plan = write_plan(&dir, &format!("p{i}"), text);
        refused(
            &sweep(&plan, &dir.join("out"), &[]),
            &format!("{}:{place}", s(&plan)),
            "",
        );
    }
    let plan = write_plan(&dir, "p4", &cases[4].0);
    let err = stderr(&sweep(&plan, &dir.join("out"), &[]));
    assert!(err.contains("no-such.maze: cannot read"), "{err}");
}

/// A small folder of `plan`'s records, and the path of its runs file.
fn swept(plan: &Path, out: &Path) -> PathBuf {
    succeeded(&sweep(plan, out, &["--threads", "1"]));
    out.join("runs.jsonl")
}

#[test]
fn records_are_checked_against_the_folders_plan_and_a_damaged_line_costs_that_line() {
    let dir = scratch("plans-folders");
    let one = write_plan(&dir, "one", &plan_text("max_trials = 5"));
    let two = write_plan(
        &dir,
        "two",
        &plan_text("max_trials = 5").replace("seeds = 1", "seeds = [2, 3]"),
    );
    let a = dir.join("a");
    let b = dir.join("b");
    swept(&one, &a);
    swept(&two, &b);
    // Another plan's plan.json copied in: resuming that plan there took the records as its
    // own (exit 0, 3 records for a 2-run plan); its report reported them as its.
    std::fs::copy(b.join("plan.json"), a.join("plan.json")).unwrap();
    let out = sweep(&two, &a, &[]);
    refused(
        &out,
        &format!("{}: run ", s(&a.join("runs.jsonl"))),
        "the folder holds records of another plan",
    );
    let out = tth(&["sweep", "report", s(&a), "--out", s(&dir.join("report"))]);
    refused(
        &out,
        &format!("{}: run ", s(&a.join("runs.jsonl"))),
        "was made under plan hash",
    );
    let out = tth(&[
        "sweep",
        "merge",
        s(&a),
        s(&b),
        "--out",
        s(&dir.join("merged")),
    ]);
    refused(
        &out,
        &format!("{}: run ", s(&a.join("runs.jsonl"))),
        "was made under plan hash",
    );
    // A damaged line in the middle: that line is skipped and named, the others read, and
    // its run runs again.
    let runs = b.join("runs.jsonl");
    let text = std::fs::read_to_string(&runs).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2);
    let damaged = format!(
        "{}\n{}\n",
        lines[0].replace("\"seconds\":", "\"seconds\":null,\"x\":"),
        lines[1]
    );
    std::fs::write(&runs, damaged).unwrap();
    let out = sweep(&two, &b, &[]);
    succeeded(&out);
    let err = stderr(&out);
    assert!(
        err.contains(&format!("{}:1:", s(&runs))) && err.contains("line skipped"),
        "{err}"
    );
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("1 runs done now, 1 recorded before"),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let out = tth(&["sweep", "report", s(&b), "--out", s(&dir.join("report-b"))]);
    succeeded(&out);
    assert!(stderr(&out).contains("line skipped"), "{}", stderr(&out));
}

#[test]
fn a_seed_range_past_the_largest_seed_is_refused_by_bench_rl() {
    let largest = u64::MAX.to_string();
    // It printed "0/0 optimal" and exited 0.
    refused(
        &tth(&["bench-rl", "cheese", "--runs", "2", "--seed", &largest]),
        "--seed 18446744073709551615 with --runs 2",
        "the last run's seed would pass",
    );
    refused(
        &tth(&["bench-rl", "cheese", "--runs", &largest]),
        "--runs: must be from 1 to 1000000",
        "",
    );
}
