//! Stable steps read the next decision's utilities again after a coupled update only, so that
//! the paper's bootstrapping on Fig. 1's taught path, where no update is coupled (no sensation
//! is learned at two decisions in a row) and no tree reaches `k = 2`, is the paper's to the
//! bit: Fig. 3 converges after trial 14 with 5 units within 0.0056 of `0.91^(T-t)`
//! (docs/long-trials.md, "Fresh errors on the taught path"; reading them again after every
//! update took 36 trials). On the grid under the paper's trial rule, run seed 1.

use tth_core::StepSize;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{GridEnv, TrialRule, parse_maze};
use tth_path::PathTask;
use tth_rl::PhasesConfig;
use tth_rl::phases::{bootstrap_phase, imitation_phase};
use tth_rl::rollout::deviation;

fn bootstrap(step: StepSize) -> (tth_core::Tth, Option<usize>, f64) {
    let config = PhasesConfig::paper().with_step_size(step);
    let maze = parse_maze(include_str!("../mazes/fig1.maze")).unwrap();
    let demo = PathTask::from_maze(&maze).unwrap().demonstration();
    let timing = grid_timing(&KheperaSetup::default().sim, maze.cell_mm);
    let mut env = GridEnv::new(maze.clone(), TrialRule::Paper, timing);
    let (mut net, _) = imitation_phase(&mut env, &demo, &config).unwrap();
    net.set_growth(config.utilities_growth.clone()).unwrap();
    let (net, outcome) = bootstrap_phase(net, &mut env, &demo, &config.bootstrap, 1).unwrap();
    let dev = deviation(&outcome.rollout.chosen_utilities(), 0.91).unwrap();
    (net, outcome.converged_at, dev)
}

#[test]
fn stable_steps_bootstrap_fig_1_as_the_papers_steps_do() {
    let (fixed, at, dev) = bootstrap(StepSize::Fixed);
    assert_eq!(at, Some(14));
    assert!(dev <= 0.0056, "{dev}");
    let (stable, stable_at, stable_dev) = bootstrap(StepSize::Stable);
    assert_eq!(stable_at, Some(14));
    assert_eq!(stable_dev, dev);
    assert_eq!(stable.high_level_units(), 2 + 3);
    assert_eq!(stable.weights(), fixed.weights());
}
