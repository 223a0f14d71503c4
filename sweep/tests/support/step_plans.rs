//! What the step-rule plans' tests share (`q_normalised_plan.rs`, `step_rules_plan.rs`):
//! loading a shipped plan, and running every run of it to count, per learner and pair
//! verdict, the figures docs/long-trials.md states.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{Plan, expand, load_plan};
use tth_sweep::run::{Context, run};

/// The shipped plan `plans/{file}`.
pub fn plan(file: &str) -> Plan {
    let path = format!("{}/../plans/{file}", env!("CARGO_MANIFEST_DIR"));
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

/// Per learner and pair verdict (solvable or not), over every run of `plan`: runs, runs stopped
/// by an error (each must contain `stopped_by`), runs that learned every task in its turn,
/// successes (every task learned in its turn and still solved at the end), and runs whose
/// greedy policy solves every task after the last.
pub fn tally(plan: &Plan, stopped_by: &str) -> BTreeMap<(String, bool), [usize; 5]> {
    let mut counts: BTreeMap<(String, bool), [usize; 5]> = BTreeMap::new();
    for spec in &expand(plan) {
        let record = run(spec, "test", &Context::default());
        let solvable = record.aliasing.as_ref().is_some_and(|a| a.solvable);
        let c = counts
            .entry((spec.entry.learner.name.clone(), solvable))
            .or_default();
        c[0] += 1;
        if let Some(e) = &record.error {
            assert!(e.contains(stopped_by), "{}: {e}", spec.entry.learner.name);
            c[1] += 1;
        }
        c[2] += usize::from(record.learned_all());
        c[3] += usize::from(record.success());
        c[4] += usize::from(record.solved.last().is_some_and(|s| s.iter().all(|&x| x)));
    }
    counts
}

/// `tally`'s counts summed over the verdicts: per learner.
pub fn by_learner(counts: &BTreeMap<(String, bool), [usize; 5]>) -> BTreeMap<String, [usize; 5]> {
    let mut sums: BTreeMap<String, [usize; 5]> = BTreeMap::new();
    for ((name, _), c) in counts {
        let s = sums.entry(name.clone()).or_default();
        for (s, c) in s.iter_mut().zip(c) {
            *s += c;
        }
    }
    sums
}
