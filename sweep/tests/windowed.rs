//! A plan naming the windowed tabular baseline runs it: tth-rl's `WindowedQ` with the window
//! the plan gives and the sweep's random streams, each maze learned trial for trial as the
//! table learns it outside the sweep. (On these mazes every window learns in the same trials:
//! a decision-level trial ends at the first wrong turn, so the table only ever sees the one
//! path, whose sensations do not repeat.) The decision-level task is the `no-progress` rule's,
//! which the plan names.

use rand::RngExt;
use std::path::Path;
use tth_core::rng::stream;
use tth_input::Limits;
use tth_maze::parse_maze;
use tth_path::{PathEnv, PathTask};
use tth_rl::phases::streams;
use tth_rl::windowed::{WindowedConfig, WindowedQ};
use tth_rl::{Environment, Episode, Learner, Trial};
use tth_sweep::learner::LearnerSpec;
use tth_sweep::plan::{RunSpec, expand, load_plan};
use tth_sweep::run::{Context, run};

/// Trials `WindowedQ` needs on each of the run's mazes in turn until its greedy path solves
/// it, drawing from the streams the sweep documents (exploration `BOOTSTRAP`, trial seeds
/// `ADAPTATION_ENV`, both running on from task to task).
fn trials_outside_the_sweep(spec: &RunSpec) -> Vec<Option<usize>> {
    let learner: &LearnerSpec = &spec.entry.learner;
    let p = &learner.phases;
    let windowed = WindowedConfig {
        window: learner.window.unwrap(),
        learning_rate: p.network.learning_rate,
    };
    let seed = spec.entry.seed;
    let rng = stream(seed, streams::BOOTSTRAP);
    let outputs = p.network.outputs;
    let mut q = WindowedQ::new(outputs, windowed, p.bootstrap.q, learner.exploration, rng).unwrap();
    let mut env_seeds = stream(seed, streams::ADAPTATION_ENV);
    let mut trials = Vec::new();
    for file in spec.mazes.iter() {
        let maze = parse_maze(&file.text).unwrap();
        let mut env = PathEnv::new(PathTask::from_maze(&maze).unwrap());
        let env: &mut dyn Environment = &mut env;
        trials.push((0..=learner.max_trials).find(|&trial| {
            if trial > 0 {
                q.trial(env, Trial::new(trial).seeded(env_seeds.random()))
                    .unwrap();
            }
            // The sweep's check: the reward earned with no tie broken on the way.
            q.greedy(env, Episode::default(), p.bootstrap.q.max_steps)
                .unwrap()
                .solved()
        }));
    }
    trials
}

#[test]
fn a_plan_naming_windowed_runs_tth_rls_windowed_table() {
    let dir = std::env::temp_dir().join(format!("tth-sweep-windowed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan_file = dir.join("windowed.toml");
    std::fs::write(
        &plan_file,
        "name = \"windowed\"\nseeds = 2\ntrial_rule = \"no-progress\"\n\
         [[generated]]\nkinds = [\"corners\", \"side-lamps\"]\nevents = [4]\nseeds = 1\nchanges = [\"goal\"]\n\
         [[learners]]\nname = \"windowed\"\nmax_trials = 3000\n\
         [[learners]]\nname = \"window-3\"\nlearner = \"windowed\"\nwindow = 3\nmax_trials = 3000\n",
    )
    .unwrap();
    let plan = load_plan(Path::new(&plan_file), &Limits::DEFAULT).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 8, "two mazes, two learners, two seeds");
    let ctx = Context::default();
    for spec in &runs {
        let learner = &spec.entry.learner;
        let window = if learner.name == "windowed" { 1 } else { 3 };
        assert_eq!(learner.window, Some(window));
        let record = run(spec, "test", &ctx);
        assert_eq!(record.error, None);
        let sweep: Vec<Option<usize>> = record.stages.iter().map(|s| s.trials_to_learn).collect();
        let outside = trials_outside_the_sweep(spec);
        assert_eq!(sweep, outside, "{}", learner.name);
        for stage in &record.stages {
            assert_eq!(stage.learned, stage.trials_to_learn.is_some());
            assert_eq!(stage.units, 0, "a table grows no units");
        }
    }
}
