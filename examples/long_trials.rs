//! Probe: the paper on the default mazes under the paper's trial rule.
//!
//!     cargo run --release --example long_trials

use tth::khepera_run::{FIG1_MAZE, FIG5_MAZE};
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperError, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::BUILT_IN_SEED_1;
use tth_rl::PhasesConfig;
use tth_rl::rollout::deviation;

fn main() {
    let setup = KheperaSetup {
        env: EnvConfig::physical(),
        ..KheperaSetup::default()
    };
    for seed in 1..=10 {
        let saved = SavedSenses::from_json(BUILT_IN_SEED_1).unwrap();
        let mut run = PaperRun::with_senses(
            MazeText::new("fig1", FIG1_MAZE),
            MazeText::new("fig5", FIG5_MAZE),
            &setup,
            PhasesConfig::default(),
            saved,
            seed,
        )
        .unwrap();
        let mut worlds = run.worlds(&setup).unwrap();
        let mut failure = None;
        loop {
            match run.advance(&mut worlds) {
                Ok(Some(_)) => {}
                Ok(None) => break,
                Err(e @ PaperError::Phase { .. }) => {
                    failure = Some(e.to_string());
                    break;
                }
                Err(e) => panic!("{e}"),
            }
        }
        let r = &run.run;
        print!("seed {seed}:");
        if let Some((net, b)) = &r.bootstrap {
            let u = b.rollout.chosen_utilities();
            print!(
                " boot at {:?} units {} dev {:.4} decisions {:?};",
                b.converged_at,
                net.high_level_units(),
                deviation(&u, 0.91).unwrap_or(0.0),
                b.log
                    .trials
                    .iter()
                    .map(|t| t.step_count)
                    .collect::<Vec<_>>()
            );
            print!(
                " boot largest errors {:?};",
                b.log
                    .trials
                    .iter()
                    .map(|t| format!("{:.4}", t.largest_error))
                    .collect::<Vec<_>>()
            );
        }
        if let Some(a) = &r.adaptation {
            let u = a.rollout.chosen_utilities();
            print!(
                " adapt at {:?} units {} dev {:.4} len {} earlier {:?};",
                a.solved_at,
                a.learner.ltm().high_level_units(),
                deviation(&u, 0.91).unwrap_or(0.0),
                u.len(),
                a.solves_earlier
            );
            for rep in a.learner.replays() {
                print!(
                    "\n   replay trial {} {:?} erased {} decisions {} repeats {} sweeps {} restarts {} rate {} err {:.3e} peak {:.3e} grown {} units {}",
                    rep.trial,
                    rep.end,
                    rep.erased,
                    rep.decisions,
                    rep.most_repeats,
                    rep.sweeps,
                    rep.restarts,
                    rep.learning_rate,
                    rep.largest_error,
                    rep.peak_error,
                    rep.units_grown,
                    rep.high_level_units
                );
            }
        }
        if let Some(f) = failure {
            print!(" FAILED {f}");
        }
        println!();
    }
}
