//! The plan that sets the default continual learner (the paper's fixed steps) against
//! normalised steps, with and without bootstrapping's lesson replay
//! (`plans/step_rules.toml`, docs/long-trials.md): the variants differ from the preset in
//! those fields alone, and a run of the whole plan (1,890 runs on the grid under the paper's
//! rule, seconds in a release build) gives the figures the chapter states.

use std::collections::BTreeMap;
use std::path::Path;
use tth_core::StepSize;
use tth_input::Limits;
use tth_maze::TrialRule;
use tth_rl::PhasesConfig;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::run::{Context, run};

fn plan() -> tth_sweep::plan::Plan {
    let path = format!("{}/../plans/step_rules.toml", env!("CARGO_MANIFEST_DIR"));
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

#[test]
fn each_variant_differs_from_the_default_in_its_step_rule_and_replay_alone() {
    let plan = plan();
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    let by_name: BTreeMap<&str, _> = plan.learners.iter().map(|l| (l.name.as_str(), l)).collect();
    let fixed = by_name["continual"];
    assert_eq!(fixed.phases, PhasesConfig::paper());
    let normalised = by_name["continual-normalised"];
    let lesson = by_name["continual-normalised-lesson"];
    let mut expected = fixed.clone();
    expected.phases = PhasesConfig::paper().with_step_size(StepSize::Normalised);
    expected.name = normalised.name.clone();
    assert_eq!(normalised, &expected);
    expected.phases.bootstrap.replay = PhasesConfig::robust().bootstrap.replay;
    expected.name = lesson.name.clone();
    assert_eq!(lesson, &expected);
}

#[test]
fn normalised_steps_never_run_away_and_complete_more_solvable_pairs() {
    let runs = expand(&plan());
    assert_eq!(runs.len(), 1890);
    // Per learner and pair verdict (solvable or not): runs, runs stopped by the STM's
    // utilities running away, runs that learned every task in its turn, successes (every
    // task learned in its turn and still solved at the end).
    let mut counts: BTreeMap<(String, bool), [usize; 4]> = BTreeMap::new();
    for spec in &runs {
        let record = run(spec, "test", &Context::default());
        let solvable = record.aliasing.as_ref().is_some_and(|a| a.solvable);
        let c = counts
            .entry((spec.entry.learner.name.clone(), solvable))
            .or_default();
        c[0] += 1;
        if let Some(e) = &record.error {
            assert!(e.contains("(STM, output"), "{e}");
            c[1] += 1;
        }
        c[2] += usize::from(record.learned_all());
        c[3] += usize::from(record.success());
    }
    let expected: BTreeMap<(String, bool), [usize; 4]> = [
        (("continual", false), [409, 21, 240, 93]),
        (("continual", true), [221, 14, 142, 133]),
        (("continual-normalised", false), [409, 0, 369, 121]),
        (("continual-normalised", true), [221, 0, 209, 189]),
        (("continual-normalised-lesson", false), [409, 0, 368, 122]),
        (("continual-normalised-lesson", true), [221, 0, 209, 193]),
    ]
    .into_iter()
    .map(|((n, s), c)| ((n.to_string(), s), c))
    .collect();
    assert_eq!(counts, expected);
}
