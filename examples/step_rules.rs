//! Probe: the paper on the default mazes in the simulator under the paper's trial rule, run
//! seeds 1-10, the built-in senses, the default preset with the paper's fixed steps (the
//! default), with normalised steps (`StepSize::Normalised`, a variant) or with bounded steps
//! (`StepSize::Bounded`, a variant), optionally at another learning rate. Per seed: Fig. 2's epochs and units, Fig. 3's trials, units and
//! distance from `0.91^(T-t)`, Fig. 6's trials, decisions, units and distance.
//!
//!     cargo run --release --example step_rules -- fixed
//!     cargo run --release --example step_rules -- normalised
//!     cargo run --release --example step_rules -- normalised 0.5 lesson
//!     cargo run --release --example step_rules -- bounded
//!     cargo run --release --example step_rules -- normalised 0.75   # another learning rate
//!     cargo run --release --example step_rules -- stable --no-cut    # detours not cut
//!     cargo run --release --example step_rules -- stable --seeds 11-60

use tth::khepera_run::{FIG1_MAZE, FIG5_MAZE};
use tth_core::StepSize;
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::BUILT_IN_SEED_1;
use tth_rl::PhasesConfig;
use tth_rl::rollout::deviation;

const FIG6: [f64; 8] = [0.52, 0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];

fn main() {
    let step = match std::env::args().nth(1).as_deref() {
        Some("normalised") => StepSize::Normalised,
        Some("bounded") => StepSize::Bounded,
        Some("stable") => StepSize::Stable,
        None | Some("fixed") => StepSize::Fixed,
        Some(other) => {
            eprintln!("step rule `{other}`: expected `fixed`, `normalised`, `bounded` or `stable`");
            std::process::exit(2);
        }
    };
    let setup = KheperaSetup {
        env: EnvConfig::physical(),
        ..KheperaSetup::default()
    };
    let mut config = PhasesConfig::default().with_step_size(step);
    if let Some(eta) = std::env::args().nth(2).filter(|a| !a.starts_with("--")) {
        let Ok(eta) = eta.parse() else {
            eprintln!("learning rate `{eta}`: expected a number");
            std::process::exit(2);
        };
        config.network.learning_rate = eta;
    }
    if std::env::args().nth(3).as_deref() == Some("lesson") {
        // The robust preset's bootstrapping: the imitation lesson replayed once, backwards,
        // after every trial.
        config.bootstrap.replay = PhasesConfig::robust().bootstrap.replay;
    }
    // `--no-cut`: successes replayed with their loops erased only, their detours kept (as
    // until the cut was made the default).
    if std::env::args().any(|a| a == "--no-cut") {
        config.continual.cut_detours = false;
    }
    // `--seeds a-b` (last): other run seeds than the paper's 1-10, to see a rule on seeds
    // nobody looked at.
    let args: Vec<String> = std::env::args().collect();
    let seeds = match args.iter().position(|a| a == "--seeds") {
        Some(i) => {
            let range = args
                .get(i + 1)
                .and_then(|s| s.split_once('-'))
                .and_then(|(a, b)| Some((a.parse::<u64>().ok()?, b.parse::<u64>().ok()?)));
            let Some((a, b)) = range else {
                eprintln!("--seeds: expected `a-b`");
                std::process::exit(2);
            };
            a..=b
        }
        None => 1..=10,
    };
    let (mut runs, mut fig6_runs) = (0, 0);
    for seed in seeds {
        let saved = SavedSenses::from_json(BUILT_IN_SEED_1).expect("built-in senses");
        let run = PaperRun::with_senses(
            MazeText::new("fig1", FIG1_MAZE),
            MazeText::new("fig5", FIG5_MAZE),
            &setup,
            config.clone(),
            saved,
            seed,
        )
        .and_then(|r| r.finish(&setup));
        let run = match run {
            Ok(run) => run,
            Err(e) => {
                println!("seed {seed}: {e}");
                continue;
            }
        };
        let Some(o) = run.run.outcome() else {
            println!("seed {seed}: unfinished");
            continue;
        };
        let boot = o.bootstrap.rollout.chosen_utilities();
        let adapt = o.adaptation.rollout.chosen_utilities();
        let fig6 = adapt.len() == 8 && adapt.iter().zip(FIG6).all(|(g, w)| (g - w).abs() <= 0.01);
        runs += 1;
        fig6_runs += usize::from(fig6);
        println!(
            "seed {seed}: imitation {} epochs {} units; bootstrap at {:?}, {} units, off {:.4}; \
             adaptation at {:?}, {} decisions, {} units, off {:.4}, Fig. 6 at 0.01 {fig6}, \
             original solved {:?}",
            o.imitation.train.epochs,
            o.imitation.train.high_level_units,
            o.bootstrap.converged_at,
            run.run
                .bootstrap
                .as_ref()
                .map_or(0, |(n, _)| n.high_level_units()),
            deviation(&boot, 0.91).unwrap_or(0.0),
            o.adaptation.solved_at,
            adapt.len(),
            o.adaptation.learner.ltm().high_level_units(),
            deviation(&adapt, 0.91).unwrap_or(0.0),
            o.adaptation.solves_earlier,
        );
        for rep in o.adaptation.learner.replays() {
            println!(
                "   replay of trial {}: {} decisions kept, {} erased as loops, {} cut as detours \
                 ({} episodes, {} decisions to find the cuts)",
                rep.trial,
                rep.decisions,
                rep.erased,
                rep.cut,
                rep.shortcut_trials,
                rep.shortcut_decisions
            );
        }
        if !fig6 {
            // The way learned instead, in the paper's layout.
            print!("{}", o.adaptation.rollout.paper_table());
        }
    }
    println!("{fig6_runs} of {runs} runs: Fig. 6 at 0.01");
}
