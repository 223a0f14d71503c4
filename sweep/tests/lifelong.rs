//! Lifelong targets on keepable sequences (`plans/lifelong.toml`, docs/continual.md,
//! "Lifelong"): a sample of the plan's held-out sequences (family seeds 11 and 12, every
//! kind, 6 and 10 events, 8 tasks, every pair solvable), learned by `continual-lifelong`,
//! the continual learner that keeps one way per task (its solved greedy path with the
//! detours cut by shortcuts tried in the task). The figures asserted are the targets the
//! docs state as met: earlier tasks kept at least 99 %, every task learned in its turn and
//! all 8 solved at the end in at least 95 % (23 of the 24 runs), and the shortcuts' cost
//! at most 15 % of the learning trials (the docs: about a tenth).

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::expand;
use tth_sweep::plan::load::parse_plan;
use tth_sweep::record::RunRecord;
use tth_sweep::run::{Context, run};

const PLAN: &str = r#"
name = "lifelong-sample"
env = "abstract"
seeds = [1]
relearn = false
keep_trials = false

[[generated]]
events = [6, 10]
seeds = [11, 12]
lifelong = 8

[[learners]]
name = "continual-lifelong"
"#;

/// Every task learned in its turn (solved by the greedy policy right after it).
fn learned_in_turn(r: &RunRecord) -> bool {
    r.stages.iter().all(|s| s.learned)
}

/// Of the earlier tasks (all but the last) solved right after they were learned, how many
/// are still solved after the last, and of how many.
fn kept(r: &RunRecord) -> (usize, usize) {
    let last = r.solved.len() - 1;
    let learned: Vec<usize> = (0..last).filter(|&j| r.solved[j][j]).collect();
    let still = learned.iter().filter(|&&j| r.solved[last][j]).count();
    (still, learned.len())
}

#[test]
fn continual_lifelong_keeps_every_earlier_task_on_held_out_keepable_sequences() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../plans");
    let plan = parse_plan(
        "lifelong-sample.toml",
        PLAN.as_bytes(),
        &folder,
        "lifelong-sample",
        &Limits::DEFAULT,
        &|_, _| {},
    )
    .unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 24, "6 kinds, 2 sizes, 2 family seeds");
    let ctx = Context::default();
    let (mut in_turn, mut all_at_end, mut still, mut earlier) = (0, 0, 0, 0);
    let (mut shortcuts, mut trials) = (0, 0);
    for spec in &runs {
        let r = run(spec, "test", &ctx);
        assert_eq!(r.error, None, "{}", spec.id);
        assert_eq!(
            r.solvability(),
            "solvable",
            "{}: a keepable sequence",
            spec.id
        );
        assert_eq!(r.stages.len(), 8);
        for stage in &r.stages {
            shortcuts += stage.shortcut_trials;
            trials += stage.trials.count;
            // A task solved at its end had its path shortened (one replay at least) before it
            // was kept; one not solved, nothing tried.
            assert_eq!(stage.learned, stage.shortcut_trials > 0, "{}", spec.id);
        }
        let (s, e) = kept(&r);
        still += s;
        earlier += e;
        if learned_in_turn(&r) {
            in_turn += 1;
            if r.solved.last().unwrap().iter().all(|&b| b) {
                all_at_end += 1;
            }
        }
    }
    println!(
        "every task learned in its turn {in_turn} of 24, all 8 solved at the end {all_at_end} \
         of 24, earlier tasks kept {still} of {earlier}, {shortcuts} shortcut episodes \
         beside {trials} learning trials"
    );
    // Kept: at least 99 %, the target (docs: every one of 804 on seeds 1-10).
    assert!(
        100 * still >= 99 * earlier,
        "earlier tasks kept {still} of {earlier}"
    );
    assert!(earlier >= 24 * 5, "most earlier tasks learned: {earlier}");
    // Learned in turn, and all 8 solved at the end: the 95 % target, 23 of 24 (docs: 120 and
    // 119 of the 120 held-out sequences).
    assert!(in_turn >= 23, "learned in turn {in_turn} of 24");
    assert!(all_at_end >= 23, "all 8 at the end {all_at_end} of 24");
    // What the ways cost: the shortcuts' episodes at most 15 % of the learning trials.
    assert!(
        100 * shortcuts <= 15 * trials,
        "{shortcuts} shortcut episodes beside {trials} learning trials"
    );
}
