//! The robust preset on generated maze families (the decision-level task of their grids):
//! every kind, 4 to 16 events, every change, family seeds 1 and 2 (docs/mazes.md's figures are
//! `cargo run --release --example any_maze -- --stages abstract --preset robust`, seeds 1-5;
//! the preset's settings were chosen on generator seeds 101-200). Imitation converges within
//! its budget, bootstrapping within 3 trials per event, adaptation within the preset's 100
//! trials, and the original maze is still solved wherever one network can solve both.

use tth_maze::family::{Change, Kind, generate_family};
use tth_path::{PathEnv, PathTask};
use tth_rl::{PhasedRun, Preset};

#[test]
fn the_robust_preset_learns_every_kind_of_generated_maze() {
    let mut runs = 0;
    let mut both_solvable = 0;
    for kind in Kind::ALL {
        for events in [4, 8, 12, 16] {
            for seed in [1, 2] {
                let fam = generate_family(kind, events, seed).unwrap();
                let original = PathTask::from_maze(&fam.original).unwrap();
                for change in Change::ALL {
                    let changed = PathTask::from_maze(fam.get(Some(change))).unwrap();
                    let name = format!("{kind} {events} events, seed {seed}, {change:?} moved");
                    let demo = original.demonstration();
                    let solvable = demo.conflict_with(&changed.demonstration()).is_none();
                    let mut run = PhasedRun::new(demo, Preset::Robust.config(), seed);
                    let (mut a, mut b) = (PathEnv::new(original.clone()), PathEnv::new(changed));
                    while run.next_phase().is_some() {
                        run.advance(&mut a, &mut b)
                            .unwrap_or_else(|e| panic!("{name}: {e}"));
                    }
                    let outcome = run.outcome().unwrap();
                    let boot = outcome.bootstrap.converged_at;
                    assert!(
                        boot.is_some_and(|t| t <= 3 * events),
                        "{name}: bootstrapping {boot:?}"
                    );
                    let adapt = &outcome.adaptation;
                    assert!(adapt.solved_at.is_some(), "{name}: not adapted");
                    if solvable {
                        assert_eq!(adapt.solves_earlier, [true], "{name}: forgot the original");
                    }
                    runs += 1;
                    both_solvable += usize::from(solvable);
                }
            }
        }
    }
    assert_eq!(runs, 144);
    // Most changed versions cannot be solved by the same network as the original (the paths
    // part where the learner has seen the same observations and must act otherwise).
    assert!(both_solvable > 20, "{both_solvable}");
}
