//! Bootstrapping that runs its budget out without converging goes on for a second budget with
//! the retry's growth statistics (`BootstrapConfig::retry_statistics`, on-change in the
//! standard preset), and says so. Hand-made: Fig. 1 on the grid under the paper's trial rule,
//! run seed 1, with a budget of 6 trials where the utilities need 12.

use tth_core::{StatisticsMode, Tth};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{GridEnv, TrialRule, parse_maze};
use tth_path::PathTask;
use tth_rl::phases::{BootstrapOutcome, bootstrap_phase, imitation_phase, run_phases};
use tth_rl::report::PaperReport;
use tth_rl::{BootstrapConfig, PhasesConfig};

fn env(text: &str) -> GridEnv {
    let maze = parse_maze(text).unwrap();
    let timing = grid_timing(&KheperaSetup::default().sim, maze.cell_mm);
    GridEnv::new(maze, TrialRule::Paper, timing)
}

const FIG1: &str = include_str!("../mazes/fig1.maze");
const FIG5: &str = include_str!("../mazes/fig5.maze");

/// The standard preset's bootstrapping on Fig. 1 with `bootstrap` changed by `change`.
fn bootstrap(change: impl Fn(&mut BootstrapConfig)) -> (Tth, BootstrapOutcome) {
    let mut config = PhasesConfig::standard();
    change(&mut config.bootstrap);
    let demo = PathTask::from_maze(&parse_maze(FIG1).unwrap())
        .unwrap()
        .demonstration();
    let mut fig1 = env(FIG1);
    let (mut net, _) = imitation_phase(&mut fig1, &demo, &config).unwrap();
    net.set_growth(config.utilities_growth.clone()).unwrap();
    bootstrap_phase(net, &mut fig1, &demo, &config.bootstrap, 1).unwrap()
}

#[test]
fn a_budget_run_out_is_followed_by_one_with_the_retry_statistics() {
    let standard = PhasesConfig::standard();
    assert_eq!(
        standard.bootstrap.retry_statistics,
        Some(StatisticsMode::OnChange)
    );
    assert_eq!(PhasesConfig::paper().bootstrap.retry_statistics, None);
    assert_eq!(PhasesConfig::robust().bootstrap.retry_statistics, None);

    // The whole budget: converged in the first, no retry (Fig. 3 is untouched).
    let (_, whole) = bootstrap(|_| {});
    assert_eq!(whole.converged_at, Some(12));
    assert_eq!(whole.statistics_retries, 0);

    // Without a retry, 6 trials do not converge.
    let (_, none) = bootstrap(|b| {
        b.max_trials = 6;
        b.retry_statistics = None;
    });
    assert_eq!((none.converged_at, none.log.len()), (None, 6));
    assert_eq!(none.statistics_retries, 0);

    // A retry with the network's own statistics is the same run as one budget of 12: the
    // second budget goes on with the same trials' seeds and numbers.
    let (same_net, same) = bootstrap(|b| {
        b.max_trials = 6;
        b.retry_statistics = Some(StatisticsMode::EveryStep);
    });
    let (twelve_net, twelve) = bootstrap(|b| {
        b.max_trials = 12;
        b.retry_statistics = None;
    });
    assert_eq!(same.statistics_retries, 1);
    assert_eq!(same.converged_at, twelve.converged_at);
    assert_eq!(same.log, twelve.log);
    assert_eq!(same_net.weights(), twelve_net.weights());

    // The standard retry: the first 6 trials are those without one, then on-change
    // statistics for 6 more; the network leaves bootstrapping with its own statistics.
    let (net, retried) = bootstrap(|b| b.max_trials = 6);
    assert_eq!(retried.statistics_retries, 1);
    assert_eq!(retried.log.trials[..6], none.log.trials[..]);
    assert!(retried.log.len() > 6 && retried.log.len() <= 12);
    assert_eq!(
        net.config().growth.statistics,
        standard.utilities_growth.statistics
    );
    assert_ne!(
        (retried.log.clone(), net.weights()),
        (twelve.log.clone(), twelve_net.weights()),
        "on-change statistics changed nothing: the retry did not switch them"
    );
}

#[test]
fn the_report_counts_the_retry_and_the_text_says_so() {
    let mut config = PhasesConfig::standard();
    config.bootstrap.max_trials = 6;
    let demo = PathTask::from_maze(&parse_maze(FIG1).unwrap())
        .unwrap()
        .demonstration();
    let outcome = run_phases(&mut env(FIG1), &demo, &mut env(FIG5), &config, 1).unwrap();
    let report = PaperReport::new(&outcome, &demo, "abstract", &tth_path::paper::vocabulary());
    assert_eq!(report.bootstrap.statistics_retries, 1);
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["bootstrap"]["statistics_retries"], 1);
    let text = PaperReport::text(&outcome, &report);
    assert!(
        text.contains("a second one ran with the retry's growth statistics"),
        "{text}"
    );

    config.bootstrap.max_trials = 100;
    let outcome = run_phases(&mut env(FIG1), &demo, &mut env(FIG5), &config, 1).unwrap();
    let report = PaperReport::new(&outcome, &demo, "abstract", &tth_path::paper::vocabulary());
    assert_eq!(report.bootstrap.statistics_retries, 0);
    assert!(!PaperReport::text(&outcome, &report).contains("second one"));
}
