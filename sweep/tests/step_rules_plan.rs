//! The plan that sets the default continual learner (the paper preset's stable steps) against
//! the paper's own fixed steps, normalised steps, with and without bootstrapping's lesson
//! replay, and bounded steps (`plans/step_rules.toml`, docs/long-trials.md): the variants
//! differ from the preset in those fields alone, and a run of the whole plan (3,150 runs on
//! the grid under the paper's rule, a few minutes in a release build) gives the figures the
//! chapter states.

#[path = "support/step_plans.rs"]
mod step_plans;

use std::collections::BTreeMap;
use step_plans::{by_learner, plan, tally};
use tth_core::StepSize;
use tth_maze::TrialRule;
use tth_rl::PhasesConfig;
use tth_sweep::plan::{Plan, expand};
use tth_sweep::run::{Context, run};

#[test]
fn each_variant_differs_from_the_default_in_its_step_rule_and_replay_alone() {
    let plan = plan("step_rules.toml");
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    let by_name: BTreeMap<&str, _> = plan.learners.iter().map(|l| (l.name.as_str(), l)).collect();
    let default = by_name["continual-paper"];
    assert_eq!(default.phases, PhasesConfig::paper());
    assert_eq!(default.phases.network.step_size, StepSize::Stable);
    let fixed = default;
    let normalised = by_name["continual-normalised"];
    let lesson = by_name["continual-normalised-lesson"];
    let mut expected = fixed.clone();
    expected.phases = PhasesConfig::paper().with_step_size(StepSize::Normalised);
    expected.name = normalised.name.clone();
    assert_eq!(normalised, &expected);
    expected.phases.bootstrap.replay = PhasesConfig::robust().bootstrap.replay;
    expected.name = lesson.name.clone();
    assert_eq!(lesson, &expected);
    let bounded = by_name["continual-bounded"];
    expected = fixed.clone();
    expected.phases = PhasesConfig::paper().with_step_size(StepSize::Bounded);
    expected.name = bounded.name.clone();
    assert_eq!(bounded, &expected);
    let papers = by_name["continual-fixed"];
    expected = fixed.clone();
    expected.phases = PhasesConfig::paper().with_step_size(StepSize::Fixed);
    expected.name = papers.name.clone();
    assert_eq!(papers, &expected);
}

#[test]
fn the_defaults_stable_steps_normalised_and_bounded_never_run_away_where_fixed_steps_do() {
    let plan = plan("step_rules.toml");
    assert_eq!(expand(&plan).len(), 3150);
    // Per learner and pair verdict (solvable or not): runs, runs stopped by the STM's
    // utilities running away, runs that learned every task in its turn, successes (every
    // task learned in its turn and still solved at the end).
    let counts: BTreeMap<(String, bool), [usize; 4]> = tally(&plan, "(STM, output")
        .into_iter()
        .map(|(k, c)| (k, [c[0], c[1], c[2], c[3]]))
        .collect();
    let expected: BTreeMap<(String, bool), [usize; 4]> = [
        (("continual-paper", false), [409, 0, 288, 64]),
        (("continual-paper", true), [221, 0, 172, 153]),
        (("continual-bounded", false), [409, 0, 345, 75]),
        (("continual-bounded", true), [221, 0, 202, 182]),
        (("continual-fixed", false), [409, 20, 225, 52]),
        (("continual-fixed", true), [221, 14, 138, 127]),
        (("continual-normalised", false), [409, 0, 353, 74]),
        (("continual-normalised", true), [221, 0, 204, 186]),
        (("continual-normalised-lesson", false), [409, 0, 354, 75]),
        (("continual-normalised-lesson", true), [221, 0, 205, 188]),
    ]
    .into_iter()
    .map(|((n, s), c)| ((n.to_string(), s), c))
    .collect();
    assert_eq!(counts, expected);
}

/// `plans/side_by_side_bounded.toml`: the from-scratch side by side's default learners (Fig.
/// 1, then Fig. 5 after Fig. 1, seeds 1-20) beside their bounded and fixed-step variants:
/// the default `q` diverged in 17 of the 20 runs with the paper's fixed steps (its default
/// until stable steps) and in none now.
#[test]
fn from_scratch_the_default_q_learns_fig_1_in_20_of_20_where_fixed_q_diverges_in_17() {
    let plan = plan("side_by_side_bounded.toml");
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    assert_eq!(expand(&plan).len(), 120);
    // Per learner: runs, runs stopped by diverging utilities, runs that learned both tasks in
    // their turn, successes, runs whose greedy policy solves both at the end.
    let counts = by_learner(&tally(&plan, "diverged"));
    let expected: BTreeMap<String, [usize; 5]> = [
        ("continual", [20, 0, 20, 20, 20]),
        ("continual-bounded", [20, 0, 20, 20, 20]),
        ("q", [20, 0, 20, 20, 20]),
        ("q-bounded", [20, 0, 20, 19, 19]),
        ("continual-fixed", [20, 0, 20, 20, 20]),
        ("q-fixed", [20, 17, 3, 3, 3]),
    ]
    .into_iter()
    .map(|(n, c)| (n.to_string(), c))
    .collect();
    assert_eq!(counts, expected);
    // The median of the trials `q-bounded` took to learn Fig. 1 (docs/long-trials.md: 583.5).
    let trials = trials_to_learn_fig1(&plan, "q-bounded");
    assert_eq!(trials[9] + trials[10], 2 * 583 + 1, "{trials:?}");
}

/// The trials each run of `learner` in `plan` took to learn its first task, sorted.
fn trials_to_learn_fig1(plan: &Plan, learner: &str) -> Vec<usize> {
    let mut trials: Vec<usize> = expand(plan)
        .iter()
        .filter(|r| r.entry.learner.name == learner)
        .map(|r| {
            run(r, "test", &Context::default()).stages[0]
                .trials_to_learn
                .unwrap()
        })
        .collect();
    trials.sort_unstable();
    trials
}

/// The median of the trials the default `q` (stable steps) took to learn Fig. 1 from scratch
/// in the same plan (docs/long-trials.md: 615, none of its 20 runs diverging).
#[test]
fn from_scratch_the_default_q_learns_fig_1_with_a_median_of_615_trials() {
    let trials = trials_to_learn_fig1(&plan("side_by_side_bounded.toml"), "q");
    assert_eq!(trials.len(), 20);
    assert_eq!(trials[9] + trials[10], 2 * 615, "{trials:?}");
}
