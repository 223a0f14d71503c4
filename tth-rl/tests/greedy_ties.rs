//! A greedy path that reaches the goal only through a tie for the best utility, broken at
//! random in the right direction, is not solved in the paper's phases either: bootstrapping's
//! criterion and adaptation's check that the original task is still solved refuse it, where
//! the check before (the reward earned, now [`Rollout::rewarded`]) passed it. The network
//! here gives two actions the same utility, 1, at the task's one decision, and the task
//! rewards the one of the two the greedy path's tie-breaking stream picks: the path earns
//! its reward and every chosen utility is exactly its Q-learning target.

#[path = "support/one_decision.rs"]
mod one_decision;

use one_decision::OneDecision;
use tth_core::rng::stream;
use tth_rl::explore::argmax_random_ties;
use tth_rl::phases::{BootstrapConfig, PhasesConfig, adaptation_phase};
use tth_rl::prelude::*;
use tth_rl::rollout::TIE_STREAM;

/// A network whose utility is 1 for each of `best` at the one observation, 0 for the others.
fn network(best: &[usize]) -> Tth {
    let mut net = TthConfig::default().build().unwrap();
    for &a in best {
        let link = Link {
            to: net.output_node(a),
            from: InputId(0),
        };
        net.set_weight(link, 1.0).unwrap();
    }
    net
}

/// The task whose reward is the action a greedy path from the default episode takes when
/// actions 1 and 2 share the best utility.
fn lucky_task() -> OneDecision {
    let mut ties = stream(Episode::default().seed, TIE_STREAM);
    OneDecision {
        rewarded: argmax_random_ties(&[0.0, 1.0, 1.0, 0.0], &mut ties),
    }
}

#[test]
fn a_converged_looking_path_through_a_tie_does_not_stop_bootstrapping() {
    let mut env = lucky_task();
    let config = BootstrapConfig::default();
    let path = greedy_rollout(&network(&[1, 2]), &mut env, Episode::default(), 10).unwrap();
    assert_eq!(path.tied_decisions, 1);
    assert!(path.rewarded, "the tie is broken towards the reward");
    assert_eq!(path.td_error(config.q.gamma), 0.0);
    // The criterion before: the reward earned and every chosen utility its target.
    assert!(path.rewarded && path.td_error(config.q.gamma) < config.tolerance);
    assert!(!path.solved());
    assert!(!config.converged(&path));
    // The same path without the tie meets it.
    let untied = network(&[env.rewarded]);
    let path = greedy_rollout(&untied, &mut env, Episode::default(), 10).unwrap();
    assert!(path.solved() && config.converged(&path));
}

#[test]
fn an_original_task_solved_only_through_a_tie_is_not_still_solved() {
    let config = PhasesConfig {
        adaptation_max_trials: 0,
        ..PhasesConfig::paper()
    };
    let mut original = lucky_task();
    let mut changed = OneDecision {
        rewarded: (original.rewarded + 1) % 4,
    };
    let best = original.rewarded;
    for (net, still) in [(network(&[1, 2]), false), (network(&[best]), true)] {
        let out =
            adaptation_phase(net, &mut changed, &mut [&mut original], None, &config, 1).unwrap();
        assert_eq!(out.solves_earlier, [still]);
        assert_eq!(out.solved_at, None, "no trial, nothing solved");
    }
}

#[test]
fn a_path_written_before_the_rename_reads_its_solved_as_the_reward_earned() {
    let old = r#"{"rows":[],"solved":true,"reward":1.0,"end":"terminated","tied_decisions":1}"#;
    let path: Rollout = serde_json::from_str(old).unwrap();
    assert!(path.rewarded);
    assert!(!path.solved());
    assert_eq!(path.rewarded_ties(), 1);
}
