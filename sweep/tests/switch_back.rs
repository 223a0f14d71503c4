//! Switching back on aliased pairs (`plans/switch_back.toml`, the held-out family seeds 21-25:
//! six kinds, 6 and 10 events, goal, wall and start changes): where no network on the events
//! can keep both mazes, the robust continual learner and the default (`continual`, the
//! standard preset) get the original back on a copy after the change within 3 trials (median
//! 2) by following the way the change's success set aside, against a median of 11 and 12
//! trials to learn the same mazes first; the original is still solved after the change in 37
//! and 38 of the 123 aliased pairs (a path through a tie for the best utility not counted as
//! solved; 54 for the robust learner before it cut a success's detours). The figures are
//! docs/continual.md's.

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::run::{Context, run};

fn median(mut v: Vec<usize>) -> f64 {
    v.sort_unstable();
    let n = v.len();
    (v[(n - 1) / 2] + v[n / 2]) as f64 / 2.0
}

/// What `learner` does on the plan's aliased pairs: (aliased, originals kept, trials to switch
/// back of each original lost, trials of those originals' first learning).
fn switch_back(learner: &str) -> (usize, usize, Vec<usize>, Vec<usize>) {
    let path = format!("{}/../plans/switch_back.toml", env!("CARGO_MANIFEST_DIR"));
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    let runs = expand(&plan);
    let ctx = Context::default();
    let (mut aliased, mut kept) = (0, 0);
    let (mut back, mut first) = (Vec::new(), Vec::new());
    for spec in runs.iter().filter(|s| s.entry.learner.name == learner) {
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
    (aliased, kept, back, first)
}

#[test]
fn the_robust_learner_and_the_default_switch_back_within_three_trials_on_the_aliased_pairs() {
    // learner, originals kept, most trials to switch back, first learning's median, saving.
    for (learner, want_kept, most, want_first, want_saving) in [
        ("continual-robust", 37, 3, 11.0, 86.0),
        ("continual", 38, 2, 12.0, 87.0),
    ] {
        let (aliased, kept, back, first) = switch_back(learner);
        let (lost, back_total, first_total) = (
            back.len(),
            back.iter().sum::<usize>(),
            first.iter().sum::<usize>(),
        );
        let saving = 1.0 - back_total as f64 / first_total as f64;
        println!(
            "{learner}: aliased {aliased}, original kept {kept}, lost {lost}: switched back \
             median {} (at most {:?}), {back_total} trials against {first_total} to learn them \
             first (median {}), saving {:.0} %",
            median(back.clone()),
            back.iter().max(),
            median(first.clone()),
            100.0 * saving
        );
        assert_eq!(aliased, 123, "{learner}");
        assert_eq!(
            kept, want_kept,
            "{learner}: the original still solved after the change"
        );
        assert_eq!(median(back.clone()), 2.0, "{learner}");
        assert!(back.iter().all(|&t| t <= most), "{learner}: {back:?}");
        assert_eq!(median(first), want_first, "{learner}");
        assert_eq!(
            (100.0 * saving).round(),
            want_saving,
            "{learner}: {back_total} against {first_total}"
        );
    }
}
