//! Imitation on the shipped mazes: the learner's perceived events against the grid's, the
//! turn detector and the follower against ground truth.

use tth_khepera::SimConfig;
use tth_khepera::families::follow_families;
use tth_khepera::follower::Event;
use tth_khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::match_detections;
use tth_maze::parse_maze;
use tth_maze::vocab::{Action, Sensation};

/// The shipped senses (trained on generated mazes only, seed 1).
const SHIPPED: &str = include_str!("../../../data/perception/ksim-seed1.json");

const MAZES: [&str; 5] = ["fig1", "fig5", "fig1-start", "fig1-walls", "fig1-goal"];

fn maze(name: &str) -> tth_maze::Maze {
    let path = format!("{}/../../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn ev(s: Sensation, a: Action) -> Event {
    Event {
        sensation: s,
        action: a,
    }
}

#[test]
fn the_learner_perceives_the_grid_events_on_every_shipped_maze() {
    use Action::*;
    use Sensation::*;
    let sim = SimConfig::with_noise(true);
    let senses = SavedSenses::from_json(SHIPPED).unwrap().senses;
    // The paper's table (khepera.md) for Fig. 1; Fig. 5 has no_light/turn_left as 7th event.
    let fig1 = vec![
        ev(NoLight, MoveForward),
        ev(LightLeft, TurnRight),
        ev(NoLight, TurnRight),
        ev(LightLeft, TurnRight),
        ev(LightRight, TurnLeft),
        ev(NoLight, TurnLeft),
        ev(LightAhead, Stop),
    ];
    let mut fig5 = fig1.clone();
    fig5.insert(6, ev(NoLight, TurnLeft));
    let (mut hits, mut falses, mut departures) = (0, 0, 0);
    let mut follow = Vec::new();
    let mut failures = Vec::new();
    for name in MAZES {
        let m = maze(name);
        for seed in 0..10 {
            let run = run_imitation(
                &m,
                &sim,
                &ImitationConfig::default(),
                Sensing::Trained(&senses),
                seed,
                false,
            )
            .unwrap();
            let (h, f) = match_detections(&run.departures, &run.detections);
            hits += h;
            falses += f;
            departures += run.departures.len();
            follow.extend(run.follow_errors.iter().copied());
            let expected = match name {
                "fig1" => &fig1,
                "fig5" => &fig5,
                _ => &run.truth,
            };
            if run.truth != *expected {
                failures.push(format!("{name}: the grid plan is not the paper's"));
            }
            if run.events != *expected || !run.reached_goal {
                failures.push(format!(
                    "{name} seed {seed}: {:?}, goal {}",
                    run.events, run.reached_goal
                ));
            }
        }
    }
    let recall = hits as f64 / departures as f64;
    let mean = follow.iter().sum::<f64>() / follow.len() as f64;
    let max = follow.iter().cloned().fold(0.0, f64::max);
    println!(
        "turn recall {recall} ({hits}/{departures}), false {falses}; follow error mean {mean:.2} mm, max {max:.2} mm"
    );
    assert!(failures.is_empty(), "{failures:#?}");
    // docs/simulator.md's row for training seed 1, to its precision.
    assert_eq!((hits, departures, falses), (280, 280, 0), "turn detection");
    assert!(
        (mean - 0.5).abs() < 0.05 && (max - 1.7).abs() < 0.05,
        "follow error mean {mean}, max {max}: docs/simulator.md says 0.5 and 1.7 mm"
    );
}

/// The figure: on generated families of every kind with 4 to 16 events and their
/// changed versions, family seeds 1-5 (1,560 runs; perception never saw them), the learner
/// records the whole tour with every event the grid's in at least 98 % of runs. docs/simulator.md
/// states 99.9 % for the shipped senses (`cargo run --release --example perception_seeds`).
#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn the_learner_perceives_every_event_in_98_percent_of_generated_runs() {
    let senses = SavedSenses::from_json(SHIPPED).unwrap().senses;
    let runs = follow_families(&senses, 4..=16, &[1, 2, 3, 4, 5], 2, |run| run.perfect());
    let right = runs.iter().filter(|(_, ok)| *ok).count();
    let runs = runs.len();
    println!("{right} of {runs} generated runs with every event right");
    assert_eq!(runs, 1560);
    assert!(right as f64 >= 0.98 * runs as f64, "{right} of {runs}");
    // docs/simulator.md's figure, to its precision.
    assert!(
        (100.0 * right as f64 / runs as f64 - 99.9).abs() < 0.05,
        "{right} of {runs}: docs/simulator.md says 99.9 %"
    );
}
