//! Where the binary writes (issue 11, item 10): temporaries left by killed runs are cleared
//! away on the next write; an output flag naming an input of the same run is refused before
//! anything runs, however the path is spelled; and a second run into an output directory in
//! use is refused, while the lock of a killed run is taken over with a note.

mod common;

use common::{refused, scratch, tth};
use std::path::Path;
use std::process::{Command, Output, Stdio};

const FIG2: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/fig2.json");
const FIG1_MAZE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/mazes/fig1.maze");

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn temporaries_of_killed_runs_are_cleared_on_the_next_write() {
    let dir = scratch("writes-temporaries");
    // What runs killed mid-write leave: a temporary per file, named after the dead process.
    let leftovers = [
        ".report.json.tmp-4000001",
        ".tables.txt.tmp-4000002",
        ".fit.json.tmp-4000003",
    ];
    for name in leftovers {
        std::fs::write(dir.join(name), b"half a fi").unwrap();
    }
    let out = tth(&["paper", "--env", "abstract", "--out", s(&dir)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let json = dir.join("fit.json");
    let out = tth(&["fit", "--data", FIG2, "--epochs", "2", "--json", s(&json)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let mut left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["fit.json", "report.json", "tables.txt"]);
}

#[test]
fn outputs_naming_an_input_are_refused_before_anything_runs() {
    let dir = scratch("writes-inputs");
    let data = dir.join("data.json");
    std::fs::copy(FIG2, &data).unwrap();
    let original = std::fs::read(&data).unwrap();
    let maze = dir.join("fig1.maze");
    std::fs::copy(FIG1_MAZE, &maze).unwrap();
    let config = dir.join("engine.toml");
    std::fs::write(&config, "learning_rate = 0.5\n").unwrap();
    let sub = dir.join("sub");
    std::fs::create_dir(&sub).unwrap();
    // The data file by another spelling, and through a link.
    let roundabout = sub.join("../data.json");
    let link = dir.join("link.json");
    #[cfg(unix)]
    std::os::unix::fs::symlink(&data, &link).unwrap();
    #[cfg(not(unix))]
    std::fs::copy(&data, &link).unwrap();
    // A plan kept where a sweep keeps its own plan file.
    let plan = dir.join("plan.json");
    std::fs::write(&plan, b"name = \"mine\"\n").unwrap();
    let ckpt = dir.join("run.ckpt");
    let out = tth(&[
        "fit",
        "--data",
        s(&data),
        "--epochs",
        "2",
        "--save",
        s(&ckpt),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let saved = std::fs::read(&ckpt).unwrap();
    let fit = |extra: &[&str]| {
        let mut args = vec!["fit", "--data", s(&data), "--epochs", "2"];
        args.extend_from_slice(extra);
        tth(&args)
    };
    let cases: Vec<(Output, &str, &str)> = vec![
        (fit(&["--json", s(&data)]), "--json", "--data"),
        (fit(&["--save", s(&roundabout)]), "--save", "--data"),
        (fit(&["--svg", s(&link)]), "--svg", "--data"),
        (
            fit(&["--config", s(&config), "--export-json", s(&config)]),
            "--export-json",
            "--config",
        ),
        (
            fit(&["--resume", s(&ckpt), "--json", s(&ckpt)]),
            "--json",
            "--resume",
        ),
        (
            tth(&[
                "predict",
                "--model",
                s(&ckpt),
                "--data",
                s(&data),
                "--json",
                s(&ckpt),
            ]),
            "--json",
            "--model",
        ),
        (
            tth(&["sim", "--maze", s(&maze), "--svg", s(&maze)]),
            "--svg",
            "--maze",
        ),
        (
            tth(&["maze", "check", s(&maze), "--json", s(&maze)]),
            "--json",
            "FILE",
        ),
        (
            tth(&[
                "paper",
                "--env",
                "abstract",
                "--maze",
                s(&maze),
                "--json",
                s(&maze),
            ]),
            "--json",
            "--maze",
        ),
        (tth(&["sweep", s(&plan), "--out", s(&dir)]), "--out", "PLAN"),
    ];
    for (out, output, input) in &cases {
        refused(
            out,
            &format!("{output} ("),
            &format!("is the same file as {input} ("),
        );
        assert!(stderr(out).contains("never writes over its own input"));
    }
    // Files not there yet, through their canonical parent: the directory of a run against
    // the maze a run reads, a report against a checkpoint of the run it resumes.
    let run = dir.join("run");
    std::fs::create_dir(&run).unwrap();
    let inside = run.join("report.json");
    std::fs::copy(FIG1_MAZE, &inside).unwrap();
    let out = tth(&["paper", "--maze", s(&inside), "--out", s(&run)]);
    refused(&out, "--out (", "is the same file as --maze (");
    let out = tth(&[
        "paper",
        "--resume",
        s(&run),
        "--json",
        s(&sub.join("../run/checkpoint-2-bootstrap.bin")),
    ]);
    refused(&out, "--json (", "is the same file as --resume (");
    // Two outputs on one file.
    let out = fit(&["--json", s(&dir.join("x")), "--svg", s(&dir.join("x"))]);
    refused(&out, "--svg (", "one output would overwrite the other");
    // Nothing was written over.
    assert_eq!(std::fs::read(&data).unwrap(), original);
    assert_eq!(std::fs::read(&plan).unwrap(), b"name = \"mine\"\n");
    assert_eq!(std::fs::read(&ckpt).unwrap(), saved);
    assert_eq!(
        std::fs::read(&inside).unwrap(),
        std::fs::read(FIG1_MAZE).unwrap()
    );
    assert!(!dir.join("x").exists() && !run.join("tables.txt").exists());
    // A checkpoint continued in place stays allowed.
    let out = fit(&["--resume", s(&ckpt), "--save", s(&ckpt)]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_ne!(std::fs::read(&ckpt).unwrap(), saved);
}

#[test]
fn a_second_run_into_a_directory_in_use_is_refused_and_a_killed_runs_lock_taken_over() {
    let dir = scratch("writes-lock");
    let out_dir = dir.join("run");
    std::fs::create_dir(&out_dir).unwrap();
    // Another run at work: this test's process holds the directory, as a run of the binary
    // would (the lock belongs to the holding process, whatever it is).
    let held = tth_core::io::DirLock::acquire(&out_dir).unwrap();
    let paper = |seed: &str| {
        tth(&[
            "paper",
            "--env",
            "abstract",
            "--seed",
            seed,
            "--out",
            s(&out_dir),
        ])
    };
    let second = paper("2");
    refused(
        &second,
        &format!(
            "{}: another run (process {}) is writing",
            s(&out_dir),
            std::process::id()
        ),
        "tth.lock): wait for it to end, or give another directory",
    );
    assert!(
        !out_dir.join("report.json").exists(),
        "the second run wrote nothing"
    );
    drop(held);
    // What a killed run leaves: its lock file, naming a process that no longer runs and
    // holding no lock. The next run takes it over and says so.
    let mut dead = Command::new(common::binary())
        .arg("--version")
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    dead.wait().unwrap();
    std::fs::write(out_dir.join("tth.lock"), format!("{}\n", dead.id())).unwrap();
    let third = paper("2");
    assert!(third.status.success(), "{}", stderr(&third));
    assert!(
        stderr(&third).contains(&format!(
            "tth.lock: took over the lock of process {}, which is no longer running",
            dead.id()
        )),
        "{}",
        stderr(&third)
    );
    assert!(!out_dir.join("tth.lock").exists(), "released at the end");
    assert!(out_dir.join("report.json").exists());
}
