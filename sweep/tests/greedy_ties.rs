//! A greedy path that reaches the goal only through a tie for the best utility, broken at
//! random in the right direction, is not solved: the sweep judges "solved", "learned" and
//! "kept" as the Python peers do (`drqn.py`'s `lucky_checks`), and its records say how many
//! decisions were tied. The network here is the scratch learner's zero network, whose four
//! utilities are equal at every decision; the task rewards exactly the action the greedy
//! path's tie-breaking stream picks, so the check before this rule (`Rollout::rewarded`)
//! passes it.

#[path = "../../tth-rl/tests/support/one_decision.rs"]
mod one_decision;

use one_decision::OneDecision;
use tth_core::rng::stream;
use tth_rl::Episode;
use tth_rl::explore::argmax_random_ties;
use tth_rl::rollout::TIE_STREAM;
use tth_sweep::learner::{LearnerSpec, LearnerState};

/// The action a greedy path from the sweep's episode takes on four equal utilities.
fn tie_pick() -> usize {
    let mut ties = stream(Episode::default().seed, TIE_STREAM);
    argmax_random_ties(&[0.0; 4], &mut ties)
}

fn scratch(max_trials: usize) -> LearnerState {
    let mut spec = LearnerSpec::preset("scratch", "scratch").unwrap();
    spec.max_trials = max_trials;
    LearnerState::new(&spec, 1, true).unwrap()
}

fn no_demo() -> Result<tth_rl::Demonstration, String> {
    Err("a scratch learner asks for no demonstration".into())
}

#[test]
fn a_goal_reached_only_through_a_tie_is_not_solved_and_the_record_counts_the_tie() {
    let mut lucky = OneDecision {
        rewarded: tie_pick(),
    };
    let learner = scratch(0);
    let path = learner.path(&mut lucky).unwrap();
    // What the check before this rule saw: the reward earned.
    assert!(path.rewarded, "the tie is broken towards the reward");
    assert_eq!(path.tied_decisions, 1);
    assert!(!learner.solves(&mut lucky).unwrap());
    assert_eq!(learner.check(&mut lucky).unwrap(), (false, 1));
    // A stage with no trials: its one greedy check and its end both went through the tie.
    let stage = scratch(0).learn(0, &mut lucky, &no_demo).unwrap();
    assert!(!stage.learned);
    assert_eq!(stage.solved_at, None);
    assert_eq!(stage.tied_decisions, 1);
    assert_eq!(stage.lucky_checks, 1);
}

#[test]
fn a_tie_broken_the_wrong_way_is_no_lucky_check_and_a_learned_path_has_no_tie() {
    let mut unlucky = OneDecision {
        rewarded: (tie_pick() + 1) % 4,
    };
    let learner = scratch(0);
    assert_eq!(learner.check(&mut unlucky).unwrap(), (false, 0));
    let mut learner = scratch(200);
    let stage = learner.learn(0, &mut unlucky, &no_demo).unwrap();
    assert!(stage.learned, "Q-learning finds the one rewarded action");
    assert_eq!(stage.tied_decisions, 0);
    assert!(stage.solved_at.is_some_and(|t| t > 0));
    assert_eq!(learner.check(&mut unlucky).unwrap(), (true, 0));
}
