//! Probe: the paper on the default mazes under the paper's trial rule.
//!
//!     cargo run --release --example long_trials

use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperError, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_rl::PhasesConfig;
use tth_rl::rollout::deviation;

const SENSES: &str = include_str!("../data/perception/ksim-seed1.json");

fn shipped(name: &str) -> MazeText {
    let path = format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    MazeText::new(name, std::fs::read_to_string(path).expect("shipped maze"))
}

fn main() {
    let setup = KheperaSetup {
        env: EnvConfig::physical(),
        ..KheperaSetup::default()
    };
    for seed in 1..=10 {
        let saved = SavedSenses::from_json(SENSES).unwrap();
        let mut run = PaperRun::with_senses(
            shipped("fig1"),
            shipped("fig5"),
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
