//! The learner's perception for several training seeds: what each seed's senses do on held-out
//! generated mazes, on the shipped mazes, and following the teacher through the generated
//! families (every kind, 4 to 16 events, the original and its three changed versions, family
//! seeds 1-5; perception is trained on other families, seeds from a million up):
//!
//!     cargo run --release --example perception_seeds -- --training-seeds 1,2,3,4,5,6,7,8,9,10
//!
//! A run is right when the learner recorded the whole tour (its `stop` behind the teacher
//! stopped at the goal) and every event equals the grid's. Prints one row per training seed,
//! then, for the first seed, the families by kind and event count and the failures by cause.

use clap::Parser;
use std::collections::BTreeMap;
use tth_khepera::SimConfig;
use tth_khepera::families::follow_families;
use tth_khepera::imitation::{ImitationConfig, ImitationRun, Sensing, run_imitation};
use tth_khepera::senses::{SavedSenses, Senses};
use tth_khepera::training::{match_detections, train_saved};
use tth_maze::family::Kind;
use tth_maze::{Maze, parse_maze};

#[derive(Debug, Parser)]
struct Args {
    /// The seeds perception is trained with, one row each.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10])]
    training_seeds: Vec<u64>,
    /// Family seeds of the generated mazes.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4, 5])]
    family_seeds: Vec<u64>,
    /// Threads.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
}

const SHIPPED: [&str; 5] = ["fig1", "fig5", "fig1-start", "fig1-walls", "fig1-goal"];

/// What went wrong in a run, for the failure counts.
fn cause(run: &ImitationRun) -> &'static str {
    let (hits, falses) = match_detections(&run.departures, &run.detections);
    if hits < run.departures.len() {
        "a departure of the teacher missed"
    } else if falses > 0 {
        "a departure detected that the teacher did not make"
    } else if run
        .events
        .iter()
        .zip(&run.truth)
        .any(|(a, b)| a.action == b.action && a.sensation != b.sensation)
    {
        "a light configuration misread"
    } else {
        "the tour not recorded to its end"
    }
}

/// One generated maze's run: (kind, events, right, cause).
type FamilyRun = (Kind, usize, bool, &'static str);

/// Every family run with `senses`, on `jobs` threads.
fn family_runs(senses: &Senses, seeds: &[u64], jobs: usize) -> Vec<FamilyRun> {
    follow_families(senses, 4..=16, seeds, jobs, |run| {
        (run.perfect(), if run.perfect() { "" } else { cause(run) })
    })
    .into_iter()
    .map(|(at, (right, why))| (at.kind, at.events, right, why))
    .collect()
}

fn shipped(name: &str) -> Maze {
    let path = format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).expect("shipped maze")).expect("valid maze")
}

fn percent(k: usize, n: usize) -> f64 {
    100.0 * k as f64 / n.max(1) as f64
}

fn main() {
    let args = Args::parse();
    let sim = SimConfig::with_noise(true);
    let cfg = ImitationConfig::default();
    let mazes: Vec<Maze> = SHIPPED.iter().map(|n| shipped(n)).collect();
    println!(
        "| training seed | light, held-out | distance error, held-out (mean / max) | turns, held-out | shipped mazes x 10 seeds: events right | turns on shipped | following error (mean / max) | generated: every event right |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut first_runs = None;
    for &seed in &args.training_seeds {
        let SavedSenses {
            senses, report: r, ..
        } = train_saved(seed, &sim);
        let (mut right, mut runs, mut hits, mut deps, mut falses) = (0, 0, 0, 0, 0);
        let mut follow = Vec::new();
        for m in &mazes {
            for run_seed in 0..10 {
                let run = run_imitation(m, &sim, &cfg, Sensing::Trained(&senses), run_seed, false)
                    .expect("shipped mazes are solvable");
                runs += 1;
                right += usize::from(run.perfect());
                let (h, f) = match_detections(&run.departures, &run.detections);
                hits += h;
                falses += f;
                deps += run.departures.len();
                follow.extend(run.follow_errors);
            }
        }
        let fam = family_runs(&senses, &args.family_seeds, args.jobs);
        let fam_right = fam.iter().filter(|r| r.2).count();
        println!(
            "| {seed} | {:.1} % | {:.1} / {:.1} mm | {} of {}, {} false | {right} of {runs} | {hits} of {deps}, {falses} false | {:.1} / {:.1} mm | {fam_right} of {} ({:.1} %) |",
            100.0 * r.light_accuracy,
            r.distance_mean_error_mm,
            r.distance_max_error_mm,
            (r.turn_recall * r.departures as f64).round(),
            r.departures,
            r.false_detections,
            follow.iter().sum::<f64>() / follow.len().max(1) as f64,
            follow.iter().copied().fold(0.0, f64::max),
            fam.len(),
            percent(fam_right, fam.len()),
        );
        first_runs.get_or_insert((seed, fam));
    }
    let Some((seed, fam)) = first_runs else {
        return;
    };
    println!(
        "\nGenerated families, training seed {seed}: runs with every event right, by kind and event count\n"
    );
    println!(
        "| kind | {} | all |",
        (4..=16)
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---|{}---|", "---|".repeat(13));
    for kind in Kind::ALL.into_iter().map(Some).chain([None]) {
        let of = |r: &&FamilyRun| kind.is_none_or(|k| r.0 == k);
        let cells: Vec<String> = (4..=16)
            .map(|e| {
                let cell: Vec<&FamilyRun> = fam.iter().filter(of).filter(|r| r.1 == e).collect();
                format!("{}/{}", cell.iter().filter(|r| r.2).count(), cell.len())
            })
            .collect();
        let all: Vec<&FamilyRun> = fam.iter().filter(of).collect();
        let k = all.iter().filter(|r| r.2).count();
        println!(
            "| {} | {} | {k}/{} ({:.1} %) |",
            kind.map_or("every kind".to_string(), |k| k.to_string()),
            cells.join(" | "),
            all.len(),
            percent(k, all.len())
        );
    }
    let mut causes: BTreeMap<&str, usize> = BTreeMap::new();
    for r in fam.iter().filter(|r| !r.2) {
        *causes.entry(r.3).or_default() += 1;
    }
    println!("\nFailures by cause: {causes:?}");
}
