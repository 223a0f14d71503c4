//! Switching back on aliased pairs (`plans/switch_back.toml`, the held-out family seeds 21-25:
//! six kinds, 6 and 10 events, goal, wall and start changes): where no network on the events
//! can keep both mazes, the robust continual learner gets the original back on a copy after
//! the change within 3 trials (median 2) by following the way the change's success set
//! aside, against a median of 11 trials to learn the same mazes first; the original is still
//! solved after the change in 37 of the 123 aliased pairs (a path through a tie for the best
//! utility not counted as solved; 54 before the learner cut a success's detours). The figures are docs/continual.md's.

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::run::{Context, run};

fn median(mut v: Vec<usize>) -> f64 {
    v.sort_unstable();
    let n = v.len();
    (v[(n - 1) / 2] + v[n / 2]) as f64 / 2.0
}

#[test]
fn the_robust_learner_switches_back_within_three_trials_on_the_aliased_pairs() {
    let path = format!("{}/../plans/switch_back.toml", env!("CARGO_MANIFEST_DIR"));
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    let runs = expand(&plan);
    let ctx = Context::default();
    let (mut aliased, mut kept) = (0, 0);
    let (mut back, mut first) = (Vec::new(), Vec::new());
    for spec in runs
        .iter()
        .filter(|s| s.entry.learner.name == "continual-robust")
    {
        let r = run(spec, "test", &ctx);
        let name = &spec.id;
        assert_eq!(r.error, None, "{name}");
        if r.aliasing.as_ref().is_none_or(|a| a.solvable) {
            continue;
        }
        aliased += 1;
        let relearned = r.relearn.as_ref().expect("the plan relearns")[1][0];
        match relearned {
            Some(0) => kept += 1,
            Some(t) => {
                back.push(t);
                first.push(r.stages[0].trials_to_learn.expect("learned first"));
            }
            None => panic!("{name}: the original not relearned within the budget"),
        }
    }
    let (lost, back_total, first_total) = (
        back.len(),
        back.iter().sum::<usize>(),
        first.iter().sum::<usize>(),
    );
    let saving = 1.0 - back_total as f64 / first_total as f64;
    println!(
        "aliased {aliased}, original kept {kept}, lost {lost}: switched back median {} (at most \
         {:?}), {back_total} trials against {first_total} to learn them first (median {}), \
         saving {:.0} %",
        median(back.clone()),
        back.iter().max(),
        median(first.clone()),
        100.0 * saving
    );
    assert_eq!(aliased, 123);
    assert_eq!(kept, 37, "the original still solved after the change");
    assert_eq!(median(back.clone()), 2.0);
    assert!(back.iter().all(|&t| t <= 3), "{back:?}");
    assert_eq!(median(first), 11.0);
    assert_eq!(
        (100.0 * saving).round(),
        86.0,
        "{back_total} against {first_total}"
    );
}
