//! The runs of the subcommands as a library user calls them: a typed request, a progress
//! callback, an outcome; the outcome is the very report the command writes with `--json`.

mod common;

use common::{scratch, succeeded, tth};
use tth::Progress;
use tth::run::bench_rl::{BenchRequest, run_bench};
use tth::run::sim::{SimRequest, run_sim};
use tth_hidden::Task;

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
