//! What the hidden-state examples share (`hidden_state`, `tmaze_ablation`): their flags (the
//! first of ten seeds, the T-maze lengths) and one learner's runs over those seeds.

use tth_hidden::run::{RunRecord, run_with};
use tth_hidden::task::Oracle;
use tth_hidden::{LearnerSpec, Task};

/// Seeds a learner runs on, from the first.
pub const RUNS: u64 = 10;

/// `--seeds N` (the first of [`RUNS`] seeds; 1, the reported ones, by default) and
/// `--lengths N,M` (the T-maze corridors).
pub struct Flags {
    pub first_seed: u64,
    pub lengths: Vec<usize>,
}

/// The flags of `example`, `lengths` the corridors by default; a flag it does not know or a
/// value that is not a number is refused with exit 2, naming it.
pub fn flags(example: &str, lengths: &[usize]) -> Flags {
    let refuse = |what: String| -> ! {
        eprintln!("error: {example}: {what} (flags: --seeds N, --lengths N,M)");
        std::process::exit(2);
    };
    let mut flags = Flags {
        first_seed: 1,
        lengths: lengths.to_vec(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = match flag.as_str() {
            "--seeds" | "--lengths" => args
                .next()
                .unwrap_or_else(|| refuse(format!("{flag} needs a value"))),
            _ => refuse(format!("unknown argument `{flag}`")),
        };
        let bad = format!("{flag}: `{value}` is not a whole number (or a list of them)");
        if flag == "--seeds" {
            flags.first_seed = value.parse().unwrap_or_else(|_| refuse(bad));
        } else {
            flags.lengths = (value.split(','))
                .map(|n| n.parse().unwrap_or_else(|_| refuse(bad.clone())))
                .collect();
        }
    }
    flags
}

/// `spec`'s runs on `task` (checked against its `oracle`) for the [`RUNS`] seeds from
/// `first_seed`, each within `budget` steps.
pub fn seed_runs(
    task: &Task,
    oracle: &Oracle,
    spec: &LearnerSpec,
    first_seed: u64,
    budget: u64,
) -> Vec<RunRecord> {
    (first_seed..first_seed + RUNS)
        .map(|seed| run_with(task, oracle, spec, seed, budget).expect("a run"))
        .collect()
}
