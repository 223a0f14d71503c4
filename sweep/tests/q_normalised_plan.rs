//! The plan that sets plain Q-learning's default steps (the paper preset's stable steps)
//! against the paper's own fixed steps and normalised and bounded ones
//! (`plans/q_normalised.toml`, docs/long-trials.md): each variant differs from its preset in
//! the network's step size alone, and a run of the whole plan (2,160 runs on the grid under
//! the paper's rule, a minute or two in a release build) gives the figures the chapter
//! states: no run with stable or normalised steps diverges, most with fixed steps do, and
//! with bounded steps about half as many as with fixed ones.

#[path = "support/step_plans.rs"]
mod step_plans;

use std::collections::BTreeMap;
use step_plans::{by_learner, plan, tally};
use tth_core::StepSize;
use tth_maze::TrialRule;
use tth_sweep::plan::expand;

#[test]
fn each_variant_differs_from_its_preset_in_the_step_size_alone() {
    let plan = plan("q_normalised.toml");
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    let by_name: BTreeMap<&str, _> = plan.learners.iter().map(|l| (l.name.as_str(), l)).collect();
    for base in ["q", "scratch"] {
        let default = by_name[base];
        assert_eq!(default.phases.network.step_size, StepSize::Stable);
        for (suffix, step) in [
            ("normalised", StepSize::Normalised),
            ("bounded", StepSize::Bounded),
            ("fixed", StepSize::Fixed),
        ] {
            let mut variant = by_name[format!("{base}-{suffix}").as_str()].clone();
            assert_eq!(variant.phases.network.step_size, step);
            variant.phases.network.step_size = StepSize::Stable;
            variant.name = base.to_string();
            assert_eq!(&variant, default, "{base}-{suffix}");
        }
    }
}

#[test]
fn the_defaults_stable_steps_and_normalised_ones_never_diverge_fixed_steps_mostly_do() {
    let plan = plan("q_normalised.toml");
    assert_eq!(expand(&plan).len(), 2160);
    // Per learner: runs, runs stopped by diverging utilities, runs that learned every task in
    // its turn, successes, runs whose greedy policy solves every task after the last.
    let counts = by_learner(&tally(&plan, "diverged"));
    let expected: BTreeMap<String, [usize; 5]> = [
        ("q", [270, 0, 254, 150, 153]),
        ("q-bounded", [270, 81, 182, 120, 120]),
        ("q-normalised", [270, 0, 265, 162, 162]),
        ("scratch", [270, 0, 224, 143, 148]),
        ("scratch-bounded", [270, 99, 134, 99, 102]),
        ("scratch-normalised", [270, 0, 211, 132, 138]),
        ("q-fixed", [270, 146, 113, 79, 81]),
        ("scratch-fixed", [270, 197, 54, 48, 50]),
    ]
    .into_iter()
    .map(|(n, c)| (n.to_string(), c))
    .collect();
    assert_eq!(counts, expected);
}

#[test]
fn the_default_continual_learner_and_its_normalised_variant_have_no_runaway_stm() {
    // With the paper's fixed steps (the default until stable steps), the STM ran away in 35
    // of these 630 runs (14 of the 221 solvable pairs); `plans/step_rules.toml`'s
    // `continual-fixed` still does.
    let plan = plan("continual_normalised.toml");
    assert_eq!(expand(&plan).len(), 1260);
    // Per learner and pair verdict (solvable or not): runs, runs stopped by the STM's
    // utilities running away.
    let counts: BTreeMap<(String, bool), [usize; 2]> = tally(&plan, "(STM, output")
        .into_iter()
        .map(|(k, c)| (k, [c[0], c[1]]))
        .collect();
    let expected: BTreeMap<(String, bool), [usize; 2]> = [
        (("continual-paper", false), [409, 0]),
        (("continual-paper", true), [221, 0]),
        (("continual-normalised", false), [409, 0]),
        (("continual-normalised", true), [221, 0]),
    ]
    .into_iter()
    .map(|((n, s), c)| ((n.to_string(), s), c))
    .collect();
    assert_eq!(counts, expected);
}
