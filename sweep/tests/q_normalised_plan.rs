//! The plan that sets plain Q-learning with normalised steps against the paper's fixed steps
//! (`plans/q_normalised.toml`, docs/long-trials.md): each `-normalised` learner differs from
//! its preset in the network's step size alone, and a run of the whole plan (1,080 runs on
//! the grid under the paper's rule, seconds in a release build) gives the figures the chapter
//! states: no run with normalised steps diverges, while most with fixed steps do.

use std::collections::BTreeMap;
use std::path::Path;
use tth_core::StepSize;
use tth_input::Limits;
use tth_maze::TrialRule;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::run::{Context, run};

fn plan() -> tth_sweep::plan::Plan {
    let path = format!("{}/../plans/q_normalised.toml", env!("CARGO_MANIFEST_DIR"));
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

#[test]
fn each_variant_differs_from_its_preset_in_the_step_size_alone() {
    let plan = plan();
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    let by_name: BTreeMap<&str, _> = plan.learners.iter().map(|l| (l.name.as_str(), l)).collect();
    for base in ["q", "scratch"] {
        let fixed = by_name[base];
        let mut normalised = by_name[format!("{base}-normalised").as_str()].clone();
        assert_eq!(fixed.phases.network.step_size, StepSize::Fixed);
        assert_eq!(normalised.phases.network.step_size, StepSize::Normalised);
        normalised.phases.network.step_size = StepSize::Fixed;
        normalised.name = base.to_string();
        assert_eq!(&normalised, fixed, "{base}");
    }
}

#[test]
fn normalised_steps_never_diverge_where_fixed_steps_mostly_do() {
    let plan = plan();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 1080);
    // Per learner: runs, runs stopped by diverging utilities, runs whose greedy policy solves
    // every task after the last.
    let mut counts: BTreeMap<String, [usize; 3]> = BTreeMap::new();
    for spec in &runs {
        let record = run(spec, "test", &Context::default());
        let c = counts.entry(spec.entry.learner.name.clone()).or_default();
        c[0] += 1;
        if let Some(e) = &record.error {
            assert!(e.contains("diverged"), "{}: {e}", spec.entry.learner.name);
            c[1] += 1;
        }
        c[2] += usize::from(record.solved.last().is_some_and(|s| s.iter().all(|&x| x)));
    }
    let expected: BTreeMap<String, [usize; 3]> = [
        ("q", [270, 141, 85]),
        ("q-normalised", [270, 0, 161]),
        ("scratch", [270, 190, 53]),
        ("scratch-normalised", [270, 0, 138]),
    ]
    .into_iter()
    .map(|(n, c)| (n.to_string(), c))
    .collect();
    assert_eq!(counts, expected);
}

#[test]
fn the_continual_learner_with_normalised_steps_has_no_runaway_stm() {
    let path = format!(
        "{}/../plans/continual_normalised.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 1260);
    // Per learner and pair verdict (solvable or not): runs, runs stopped by the STM's
    // utilities running away.
    let mut counts: BTreeMap<(String, bool), [usize; 2]> = BTreeMap::new();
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
    }
    let expected: BTreeMap<(String, bool), [usize; 2]> = [
        (("continual", false), [409, 21]),
        (("continual", true), [221, 14]),
        (("continual-normalised", false), [409, 0]),
        (("continual-normalised", true), [221, 0]),
    ]
    .into_iter()
    .map(|((n, s), c)| ((n.to_string(), s), c))
    .collect();
    assert_eq!(counts, expected);
}
