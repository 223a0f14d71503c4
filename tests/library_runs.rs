//! The runs of the subcommands as a library user calls them: a typed request, a progress
//! callback, an outcome; the outcome is the very report the command writes with `--json`.

mod common;

use common::{abstract_paper, scratch, succeeded, sweep_records, tth};
use std::path::Path;
use tth::Progress;
use tth::run::bench_rl::{BenchRequest, run_bench};
use tth::run::fit::{FitRequest, run_fit};
use tth::run::paper::{EnvKind, Finished, PaperRequest, run_paper};
use tth::run::predict::{PredictRequest, run_predict};
use tth::run::sim::{SimRequest, run_sim};
use tth::run::sweep::{SweepRequest, run_sweep};
use tth_hidden::Task;
use tth_input::Limits;

/// `run_bench` on the cheese maze, two seeds of every learner: the callback hears of every
/// run from none done to all, and the outcome, encoded, is the JSON of `tth bench-rl cheese`
/// with the same seeds and budget, field for field.
#[test]
fn bench_rl_as_a_library_gives_the_commands_json() {
    let request = BenchRequest {
        task: Task::Cheese,
        budget: 2_000,
        seed: 3,
        runs: 2,
    };
    let mut heard: Vec<Progress> = Vec::new();
    let report = run_bench(&request, &mut |p| heard.push(p)).expect("the benchmark runs");
    // Four learners (the TTH, windows 1 to 3) of two runs each: before and after every run.
    assert_eq!(heard.len(), 16);
    assert_eq!((heard[0].done, heard[0].total), (0, 8));
    assert_eq!((heard[15].done, heard[15].total), (8, 8));
    assert!(heard.windows(2).all(|w| w[0].done <= w[1].done));
    assert_eq!(report.learners.len(), 4);

    let dir = scratch("library-bench");
    let json = dir.join("bench.json");
    let out = tth(&[
        "bench-rl",
        "cheese",
        "--runs",
        "2",
        "--seed",
        "3",
        "--budget",
        "2000",
        "--json",
        json.to_str().unwrap(),
    ]);
    succeeded(&out);
    let command: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let library = serde_json::to_value(&report).unwrap();
    assert_eq!(library, command);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `run_sim` on the shipped Fig. 1 maze with the built-in senses: one step of progress, and
/// the events it perceived are those `tth sim --json` reports.
#[test]
fn sim_as_a_library_gives_the_commands_events() {
    let maze = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("mazes/fig1.maze");
    let request = SimRequest {
        maze: maze.clone(),
        perception: None,
        seed: 2,
        noise: true,
        limits: tth_input::Limits::DEFAULT,
    };
    let mut heard = Vec::new();
    let outcome = run_sim(&request, &mut |p| heard.push((p.done, p.total))).expect("it runs");
    assert_eq!(heard, [(0, 1), (1, 1)]);

    let dir = scratch("library-sim");
    let json = dir.join("sim.json");
    let out = tth(&[
        "sim",
        "--maze",
        maze.to_str().unwrap(),
        "--seed",
        "2",
        "--json",
        json.to_str().unwrap(),
    ]);
    succeeded(&out);
    let command: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let events = command["events"].as_array().expect("the events");
    assert_eq!(events.len(), outcome.run.events.len());
    for (e, mine) in events.iter().zip(&outcome.run.events) {
        assert_eq!(e["sensation"], mine.sensation.name(), "{e}");
        assert_eq!(e["action"], mine.action.name(), "{e}");
    }
    assert_eq!(command["control_steps"], outcome.run.steps);
    assert_eq!(command["reached_goal"], outcome.run.reached_goal);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `run_paper` in the abstract environment with seed 2: the callback hears of the start and
/// the end, no note is given, and the report is the JSON of `tth paper --env abstract --seed
/// 2`, field for field (the preset, the rule and the fewest units included).
#[test]
fn paper_as_a_library_gives_the_commands_json() {
    let request = PaperRequest {
        seed: Some(2),
        ..PaperRequest::new(EnvKind::Abstract)
    };
    let mut heard = Vec::new();
    let outcome = run_paper(&request, &mut |p| heard.push((p.done, p.total))).expect("it runs");
    assert_eq!(heard, [(0, 1), (1, 1)]);
    assert!(outcome.notes.is_empty(), "{:?}", outcome.notes);
    let Finished::Abstract(run) = &outcome.run else {
        panic!("not the abstract run: {:?}", outcome.run)
    };
    assert_eq!(run.outcome.seed, 2);
    let (_, command) = abstract_paper("library-paper", &["--seed", "2"]);
    assert_eq!(serde_json::to_value(outcome.run.report()).unwrap(), command);
    assert_eq!(command["preset"], "standard");
    // `abstract_paper` leaves its scratch folder; emptied and removed here.
    let _ = std::fs::remove_dir_all(scratch("library-paper"));
}

/// A killed run's lock in the run's directory: the library takes it over and says so in the
/// outcome's notes (the command prints that note; the library prints nothing), and releases
/// the directory when the outcome is dropped.
#[test]
fn paper_as_a_library_returns_the_note_of_a_lock_taken_over() {
    let dir = scratch("library-paper-lock");
    let mut dead = std::process::Command::new(common::binary())
        .arg("--version")
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    dead.wait().unwrap();
    std::fs::write(dir.join("tth.lock"), format!("{}\n", dead.id())).unwrap();
    let request = PaperRequest {
        out: Some(dir.clone()),
        ..PaperRequest::new(EnvKind::Abstract)
    };
    let outcome = run_paper(&request, &mut |_| {}).expect("it runs");
    let taken = format!(
        "tth.lock: took over the lock of process {}, which is no longer running",
        dead.id()
    );
    assert_eq!(outcome.notes.len(), 1, "{:?}", outcome.notes);
    assert!(outcome.notes[0].contains(&taken), "{:?}", outcome.notes);
    assert!(
        dir.join("tth.lock").exists(),
        "held while the outcome lives"
    );
    drop(outcome);
    assert!(!dir.join("tth.lock").exists(), "released with the outcome");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `run_predict` on a network trained and saved through the library (`run_fit`, then
/// `save_checkpoint`), over the paper's seven events: the callback hears of the start and the
/// end, and the outcome is what `tth predict --json` reports on the same files, every output
/// to the bit.
#[test]
fn predict_as_a_library_gives_the_commands_json() {
    let dir = scratch("library-predict");
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/data/fig2.json");
    let fit = FitRequest {
        data: data.clone(),
        epochs: 200,
        config: None,
        resume: None,
        tolerance: None,
        stream: None,
        update: None,
        prune: None,
        paper_names: false,
        limits: Limits::DEFAULT,
    };
    let trained = run_fit(&fit, &mut |_| {}).expect("it trains");
    let model = dir.join("fig2.ckpt");
    tth::ckptfile::save_checkpoint(&model, &trained.checkpoint).unwrap();
    let request = PredictRequest {
        model: model.clone(),
        data: data.clone(),
        tolerance: None,
        limits: Limits::DEFAULT,
    };
    let mut heard = Vec::new();
    let outcome =
        run_predict(&request, &mut |p| heard.push((p.done, p.total))).expect("it predicts");
    assert_eq!(heard, [(0, 1), (1, 1)]);
    assert_eq!(outcome.targeted_steps(), 7);

    let json = dir.join("predict.json");
    succeeded(&tth(&[
        "predict",
        "--model",
        model.to_str().unwrap(),
        "--data",
        data.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]));
    let command: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(command["outputs"], serde_json::json!(outcome.eval.outputs));
    assert_eq!(command["targeted_steps"], outcome.targeted_steps());
    assert_eq!(command["wrong_steps"], outcome.eval.wrong_steps);
    assert_eq!(command["sse"], outcome.eval.sse);
    assert_eq!(command["high_level_units"], outcome.high_level_units);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `run_sweep` on the first 8 runs of the sweep tests' small plan, on 2 threads: the callback
/// hears of every run finished (from the worker threads), and the folder it fills holds the
/// records `tth sweep --limit 8` writes, run for run (wall times aside), with as many stopped
/// by an error.
#[test]
fn sweep_as_a_library_writes_the_commands_records() {
    let dir = scratch("library-sweep");
    let plan = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/sweep/small.toml");
    let request = SweepRequest {
        plan: plan.clone(),
        out: dir.join("library"),
        threads: 2,
        shard: None,
        limit: Some(8),
        limits: Limits::DEFAULT,
    };
    let heard = std::sync::Mutex::new(Vec::new());
    let outcome =
        run_sweep(&request, &|p| heard.lock().unwrap().push((p.done, p.total))).expect("it runs");
    let mut runs: Vec<(u64, u64)> = heard.into_inner().unwrap();
    runs.retain(|&(_, total)| total == 8);
    runs.sort();
    assert_eq!(runs, (1..=8).map(|k| (k, 8)).collect::<Vec<_>>());
    assert_eq!((outcome.opened.todo.len(), outcome.opened.runs), (8, 72));
    assert!(
        outcome.opened.notes.is_empty(),
        "{:?}",
        outcome.opened.notes
    );

    let command = dir.join("command");
    let out = tth(&[
        "sweep",
        plan.to_str().unwrap(),
        "--out",
        command.to_str().unwrap(),
        "--threads",
        "2",
        "--limit",
        "8",
    ]);
    succeeded(&out);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains(&format!("hash {}", outcome.opened.hash)),
        "{text}"
    );
    let library = sweep_records(&request.out);
    assert_eq!(library.len(), 8);
    let recorded = sweep_records(&command);
    assert_eq!(library, recorded);
    // The runs stopped by an error (one of these eight: scratch Q-learning diverges) count
    // alike.
    let stopped = recorded.values().filter(|r| r.error.is_some()).count();
    assert_eq!(outcome.failed, stopped);
    let _ = std::fs::remove_dir_all(&dir);
}
