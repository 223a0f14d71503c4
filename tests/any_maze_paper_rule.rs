//! Any maze under the paper's trial rule (a trial ends at `stop`, a collision or the budget;
//! wrong turns are lived through), on the maze grids (`tth paper --env abstract --preset
//! robust`): every kind, 4 to 16 events, each change, on the families of the measured table
//! (family seeds 1-5) and on held-out ones (6-10), neither used to choose the robust
//! preset's settings (generator seeds 101-200). The full tables are `cargo run --release
//! --example any_maze -- --stages abstract --preset robust [--seeds 6,7,8,9,10]`
//! (docs/mazes.md, which gives their figures).
//!
//! On each set: where one network can solve both mazes of a pair, all four stages complete
//! (imitation, bootstrapping, adaptation, the original still solved) in at least 97 % of the
//! pairs, and bootstrapping converges within 3 trials per event in at least 95 % of all runs.

use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::Maze;
use tth_maze::TrialRule;
use tth_maze::family::{Change, Kind, generate_family};
use tth_path::PathTask;
use tth_path::paper::run_paper_on_grid;
use tth_rl::{Demonstration, PhasesConfig};

/// Runs, quick bootstraps, solvable pairs, solvable pairs completed, and the failed ones.
#[derive(Debug, Default)]
struct Tally {
    runs: usize,
    quick: usize,
    solvable: usize,
    complete: usize,
    failed: Vec<String>,
}

fn demo(maze: &Maze) -> Demonstration {
    PathTask::from_maze(maze).unwrap().demonstration()
}

fn tally(seeds: &[u64]) -> Tally {
    let sim = KheperaSetup::default().sim;
    let config = PhasesConfig::robust();
    let mut t = Tally::default();
    for kind in Kind::ALL {
        for events in [4, 6, 8, 10, 12, 14, 16] {
            for &seed in seeds {
                let fam = generate_family(kind, events, seed).unwrap();
                for change in Change::ALL {
                    let changed = fam.get(Some(change));
                    let name = format!("{kind} {events} events, seed {seed}, {change:?} moved");
                    let both = demo(&fam.original).conflict_with(&demo(changed)).is_none();
                    let timing = grid_timing(&sim, fam.original.cell_mm);
                    let run = run_paper_on_grid(
                        &fam.original,
                        changed,
                        TrialRule::Paper,
                        timing,
                        &config,
                        seed,
                    );
                    // An error is a phase that failed (imitation not converged, divergence).
                    let (quick, done) = match run {
                        Ok(Some((o, _))) => {
                            let boot = o.bootstrap.converged_at.map(|_| o.bootstrap.log.len());
                            let adapt = &o.adaptation;
                            let done = boot.is_some()
                                && adapt.solved_at.is_some()
                                && adapt.solves_earlier.iter().all(|&s| s);
                            (boot.is_some_and(|n| n <= 3 * events), done)
                        }
                        Ok(None) => panic!("{name}: generated mazes are solvable"),
                        Err(_) => (false, false),
                    };
                    t.runs += 1;
                    t.quick += usize::from(quick);
                    t.solvable += usize::from(both);
                    t.complete += usize::from(both && done);
                    if both && !done {
                        t.failed.push(name);
                    }
                }
            }
        }
    }
    t
}

#[test]
fn the_robust_preset_learns_generated_mazes_under_the_papers_rule() {
    let (table, held_out) = std::thread::scope(|s| {
        let table = s.spawn(|| tally(&[1, 2, 3, 4, 5]));
        let held_out = s.spawn(|| tally(&[6, 7, 8, 9, 10]));
        (table.join().unwrap(), held_out.join().unwrap())
    });
    // The generator's property the docs state: how many pairs one network can solve.
    for (set, t, solvable) in [("seeds 1-5", &table, 221), ("seeds 6-10", &held_out, 226)] {
        eprintln!(
            "{set}: {} of {} solvable pairs complete, bootstrapping quick in {} of {} runs",
            t.complete, t.solvable, t.quick, t.runs
        );
        assert_eq!(t.runs, 630, "{set}");
        assert_eq!(t.solvable, solvable, "{set}");
        assert!(
            t.complete * 100 >= 97 * t.solvable,
            "{set}: {} of {} solvable pairs complete; failed: {:?}",
            t.complete,
            t.solvable,
            t.failed
        );
        assert!(
            t.quick * 100 >= 95 * t.runs,
            "{set}: bootstrapping quick in {} of {}",
            t.quick,
            t.runs
        );
    }
}
