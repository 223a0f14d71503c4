//! The paper in the simulator for seeds 1-10 (and the variant mazes), as the markdown tables
//! of the README:
//!
//!     cargo run --release --example paper_seeds
//!
//! Each run trains its own perception networks, follows the teacher, and carries out the three
//! phases; the columns give what the paper's Figs. 2, 3 and 6 show. "max dev" is the largest
//! distance of the greedy path's chosen utilities from `0.91^(T-t)`.

use tth_adapters::khepera::paper::{KheperaSetup, MazeText, PaperRun, run_paper};

fn maze(name: &str) -> MazeText {
    let path = format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    MazeText::new(name, std::fs::read_to_string(path).expect("shipped maze"))
}

/// The largest distance of a path's utilities from `gamma^(T-t)`, what Q-learning converges
/// to on a path of `T` decisions (the paper's Figs. 3 and 6 print these for T = 7 and 8).
fn deviation(got: &[f64]) -> f64 {
    let n = got.len();
    got.iter()
        .enumerate()
        .map(|(t, g)| (g - 0.91f64.powi((n - 1 - t) as i32)).abs())
        .fold(0.0, f64::max)
}

fn row(label: &str, run: &Result<PaperRun, tth_adapters::khepera::paper::PaperError>) -> String {
    let run = match run {
        Ok(run) => run,
        Err(e) => return format!("| {label} | failed: {e} | | | | | | |"),
    };
    let outcome = run.run.outcome().expect("all phases ran");
    let imit = &outcome.imitation.train;
    let boot_units = run
        .run
        .bootstrap
        .as_ref()
        .map_or(0, |(n, _)| n.high_level_units());
    let boot = &outcome.bootstrap;
    let adapt = &outcome.adaptation;
    format!(
        "| {label} | {} | {} epochs, {} units | {} trials, {} units, {} steps, max dev {:.3} | {} trials, {} units, {} steps, max dev {:.3} | {} |",
        if run.apprenticeship.events_match_truth() {
            "yes"
        } else {
            "no"
        },
        imit.epochs,
        imit.high_level_units,
        boot.converged_at.unwrap_or(boot.log.len()),
        boot_units,
        boot.rollout.rows.len(),
        deviation(&boot.rollout.chosen_utilities()),
        adapt.solved_at.map_or_else(
            || format!("{} (unsolved)", adapt.log.len()),
            |t| t.to_string()
        ),
        adapt.learner.ltm().high_level_units(),
        adapt.rollout.rows.len(),
        deviation(&adapt.rollout.chosen_utilities()),
        if adapt.solves_earlier.iter().all(|&s| s) {
            "yes"
        } else {
            "no"
        },
    )
}

fn main() {
    let setup = KheperaSetup::default();
    println!(
        "| seed | events = teacher's | imitation | bootstrapping (Fig. 3) | adaptation to fig5 (Fig. 6) | fig1 still solved |"
    );
    println!("|---|---|---|---|---|---|");
    for seed in 1..=10 {
        let run = run_paper(maze("fig1"), maze("fig5"), &setup, seed);
        println!("{}", row(&seed.to_string(), &run));
    }
    println!();
    println!(
        "| original -> changed (seed 1) | events = teacher's | imitation | bootstrapping | adaptation | original still solved |"
    );
    println!("|---|---|---|---|---|---|");
    for variant in ["fig1-walls", "fig1-start", "fig1-goal"] {
        for (a, b) in [("fig1", variant), (variant, "fig1")] {
            let run = run_paper(maze(a), maze(b), &setup, 1);
            println!("{}", row(&format!("{a} -> {b}"), &run));
        }
    }
}
