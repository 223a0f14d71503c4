//! The continual learner's loop erasure (`tth_rl::loops`) measured on generated mazes on the
//! grid (`--env abstract`, the paper's trial rule, the default preset with the paper's fixed
//! steps), with it and without, and with the detours cut too (`cut_detours`):
//! every kind, 4-16 events, family seeds 1-5, each change. For each setting: runs that
//! completed all four stages (imitation, bootstrapping, adaptation, the original still
//! solved), and of the adapted runs how many learned the changed maze's shortest way (the
//! planner's decisions) rather than a detour; the same for the pairs one network can solve.
//!
//!     cargo run --release --example loop_erasure
//!
//! Nothing here was tuned on these mazes: loop erasure has no parameter (a loop is the robot
//! back at a place it decided at, by its odometry, facing the same way and seeing the same).

use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::TrialRule;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::plan;
use tth_path::PathTask;
use tth_path::paper::run_paper_on_grid;
use tth_rl::PhasesConfig;

#[derive(Default)]
struct Tally {
    runs: usize,
    complete: usize,
    adapted: usize,
    shortest: usize,
    solvable: usize,
    solvable_complete: usize,
    solvable_shortest: usize,
}

fn main() {
    let sim = KheperaSetup::default().sim;
    // Loops erased and detours cut (the default's replay), loops erased only, the whole trial;
    // all with the paper's fixed steps, the default when the table of docs/long-trials.md
    // was measured, so that the replay alone differs.
    for (erase, cut) in [(true, true), (true, false), (false, false)] {
        let mut config = PhasesConfig::default().with_step_size(tth_core::StepSize::Fixed);
        config.continual.erase_loops = erase;
        config.continual.cut_detours = cut;
        let mut t = Tally::default();
        for kind in Kind::ALL {
            for events in [4, 6, 8, 10, 12, 14, 16] {
                for seed in 1..=5u64 {
                    let Ok(fam) = generate_family(kind, events, seed) else {
                        continue;
                    };
                    for change in Change::ALL {
                        let changed = fam.get(Some(change));
                        let demo = |m| PathTask::from_maze(m).map(|p| p.demonstration());
                        let solvable = match (demo(&fam.original), demo(changed)) {
                            (Some(a), Some(b)) => a.conflict_with(&b).is_none(),
                            _ => false,
                        };
                        let shortest = plan(changed).map_or(0, |p| p.len());
                        let timing = grid_timing(&sim, fam.original.cell_mm);
                        let run = run_paper_on_grid(
                            &fam.original,
                            changed,
                            TrialRule::Paper,
                            timing,
                            &config,
                            seed,
                        );
                        t.runs += 1;
                        t.solvable += usize::from(solvable);
                        let Ok(Some((outcome, _))) = run else {
                            continue;
                        };
                        let a = &outcome.adaptation;
                        let complete = outcome.imitation.train.converged
                            && outcome.bootstrap.converged_at.is_some()
                            && a.solved_at.is_some()
                            && a.solves_earlier.iter().all(|&s| s);
                        let short = a.solved_at.is_some() && a.rollout.rows.len() == shortest;
                        t.complete += usize::from(complete);
                        t.adapted += usize::from(a.solved_at.is_some());
                        t.shortest += usize::from(short);
                        t.solvable_complete += usize::from(complete && solvable);
                        t.solvable_shortest += usize::from(short && solvable);
                    }
                }
            }
        }
        println!(
            "erase_loops {erase}, cut_detours {cut}: {} runs: all four stages {}, adapted {}, adapted to the \
             shortest way {}; pairs one network can solve {}: all four stages {}, shortest way {}",
            t.runs,
            t.complete,
            t.adapted,
            t.shortest,
            t.solvable,
            t.solvable_complete,
            t.solvable_shortest
        );
    }
}
