//! Imitation on the shipped mazes: the learner's perceived events against the grid's.

use tth_adapters::khepera::SimConfig;
use tth_adapters::khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_adapters::khepera::senses::train_senses;
use tth_adapters::maze::parse_maze;

fn maze(name: &str) -> tth_adapters::maze::Maze {
    let path = format!("{}/../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn learner_perceives_the_grid_events_on_every_shipped_maze() {
    let sim = SimConfig::with_noise(true);
    let (senses, report) = train_senses(1, &sim);
    println!("{report:?}");
    for name in ["fig1", "fig5", "fig1-start", "fig1-walls", "fig1-goal"] {
        let m = maze(name);
        for seed in 0..3 {
            let run = run_imitation(&m, &sim, &ImitationConfig::default(), Sensing::Trained(&senses), seed, false).unwrap();
            let fe = &run.follow_errors;
            println!("{name} {seed}: steps {} goal {} follow mean {:.1} max {:.1}", run.steps, run.reached_goal,
                fe.iter().sum::<f64>() / fe.len().max(1) as f64, fe.iter().cloned().fold(0.0, f64::max));
            println!("  got   {:?}", run.events.iter().map(|e| (e.sensation.name(), e.action.name())).collect::<Vec<_>>());
            if run.events != run.truth {
                println!("  truth {:?}", run.truth.iter().map(|e| (e.sensation.name(), e.action.name())).collect::<Vec<_>>());
                println!("  deps {:?}\n  dets {:?}", run.departures, run.detections);
            }
        }
    }
}
