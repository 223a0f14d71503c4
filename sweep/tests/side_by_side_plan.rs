//! The plan of the side-by-side comparison with the recurrent Q-network peers
//! (`plans/peers_side_by_side.toml`, run by `examples/python/peers/drqn.py side-by-side`):
//! it says the paper's trial rule in so many words, runs the four trial learners from a zero
//! network with one budget, Fig. 1 then Fig. 5; and a run of it counts the decisions of its
//! trials, the environment steps the comparison charges tth's learners with.

use std::path::Path;
use tth_input::Limits;
use tth_maze::TrialRule;
use tth_sweep::learner::Start;
use tth_sweep::plan::{EnvKind, expand, load_plan};
use tth_sweep::run::{Context, run};

fn plan() -> tth_sweep::plan::Plan {
    let path = format!(
        "{}/../plans/peers_side_by_side.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

#[test]
fn the_plan_is_four_learners_from_scratch_under_the_papers_rule() {
    let plan = plan();
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    assert_eq!(plan.env, EnvKind::Abstract);
    assert_eq!(plan.seeds, (1..=20).collect::<Vec<u64>>());
    let names: Vec<&str> = plan.learners.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["continual", "continual-robust", "q", "q-replay"]);
    for l in &plan.learners {
        assert_eq!(l.start, Start::Scratch, "{}", l.name);
        assert!(!l.bootstrap, "{}", l.name);
        assert_eq!(
            l.max_trials, 5_000,
            "{}: one budget for every learner",
            l.name
        );
    }
    assert_eq!(plan.sequences.len(), 1);
    let tasks: Vec<&str> = plan.sequences[0]
        .tasks
        .iter()
        .map(|m| m.name.as_str())
        .collect();
    assert_eq!(tasks, ["fig1", "fig5"]);
    let runs = expand(&plan);
    assert_eq!(runs.len(), 80);
    assert!(runs.iter().all(|r| r.entry.rule() == TrialRule::Paper));
}

#[test]
fn a_run_counts_the_decisions_of_its_trials() {
    let plan = plan();
    let runs = expand(&plan);
    // The robust continual learner, seed 1: the cheapest of the four to run to its end.
    let spec = runs
        .iter()
        .find(|r| r.entry.learner.name == "continual-robust" && r.entry.seed == 1)
        .unwrap();
    let record = run(spec, "test", &Context::default());
    assert_eq!(record.error, None);
    assert_eq!(record.trial_rule, TrialRule::Paper);
    assert_eq!(record.stages.len(), 2);
    for stage in &record.stages {
        let t = &stage.trials;
        if let Some(solved_at) = stage.solved_at {
            assert_eq!(
                t.count, solved_at,
                "the trials stop when the task is solved"
            );
        }
        // Every trial takes at least one decision; each ending is counted once.
        assert!(
            t.decisions >= t.count,
            "{} decisions, {} trials",
            t.decisions,
            t.count
        );
        assert_eq!(t.endings.values().sum::<usize>(), t.count);
    }
}

fn shipped(name: &str) -> tth_sweep::plan::Plan {
    let path = format!("{}/../plans/{name}", env!("CARGO_MANIFEST_DIR"));
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

/// The four learners from a zero network with one budget, under the paper's rule.
fn four_from_scratch(plan: &tth_sweep::plan::Plan) {
    assert_eq!(plan.trial_rule, TrialRule::Paper);
    let names: Vec<&str> = plan.learners.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["continual", "continual-robust", "q", "q-replay"]);
    for l in &plan.learners {
        assert_eq!(l.start, Start::Scratch, "{}", l.name);
        assert!(!l.bootstrap, "{}", l.name);
        assert_eq!(l.max_trials, 5_000, "{}", l.name);
    }
}

#[test]
fn the_relearning_plan_is_the_generated_pair_its_rule_picked() {
    // `examples/python/peers/relearning_pair.py` picks corners, 4 events, family seed 1, the
    // wall moved: the peers run on the same pair from `tth maze generate`.
    let plan = shipped("peers_relearning.toml");
    four_from_scratch(&plan);
    assert_eq!(plan.env, EnvKind::Abstract);
    assert_eq!(plan.seeds, (1..=20).collect::<Vec<u64>>());
    assert_eq!(plan.sequences.len(), 1);
    let tasks: Vec<&str> = plan.sequences[0]
        .tasks
        .iter()
        .map(|m| m.name.as_str())
        .collect();
    assert_eq!(tasks, ["corners-4e-s1", "corners-4e-s1-wall-moved"]);
    assert_eq!(expand(&plan).len(), 80);
}

#[test]
fn the_simulator_plan_is_fig1_from_scratch_with_the_gymnasium_senses() {
    let plan = shipped("peers_khepera.toml");
    four_from_scratch(&plan);
    assert_eq!(plan.env, EnvKind::Khepera);
    // The senses `tth.gym.KheperaMaze-v0` perceives with by default: perception seed 1's.
    assert_eq!(plan.perception_seed, 1);
    assert_eq!(plan.seeds, (1..=10).collect::<Vec<u64>>());
    let tasks: Vec<&str> = plan.sequences[0]
        .tasks
        .iter()
        .map(|m| m.name.as_str())
        .collect();
    assert_eq!(tasks, ["fig1"]);
}
