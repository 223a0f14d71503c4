//! The valid files each loader is fed mutated copies of: the shipped ones, and saved runs made
//! here (a trained network's checkpoint, networks saved alone, and a `tth paper` run saved
//! after each phase, [`super::paper_fixture`]).

use super::Loader;
use tth_core::{Checkpoint, SupervisedTrainer, TrainState, TrainerConfig};
use tth_input::Limits;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn read(path: &str) -> Vec<u8> {
    std::fs::read(format!("{ROOT}/{path}")).expect("a shipped file")
}

/// Valid files of a loader's kind.
pub fn corpus(loader: Loader) -> Vec<Vec<u8>> {
    match loader {
        Loader::Maze => ["mazes/fig1.maze", "mazes/fig5.maze", "mazes/fig1-walls.maze"]
            .iter()
            .map(|p| read(p))
            .chain([b"name = t\nheading = east\n---\n#####\n#S.G#\n#L###\n".to_vec()])
            .collect(),
        Loader::Data => vec![
            read("examples/data/fig2.json"),
            br#"{"inputs": 2, "outputs": 1, "sequences": [[{"input": [1, 0], "target": [0.5]}, {"input": [0, 1], "target": null}]]}"#.to_vec(),
        ],
        Loader::Config => vec![
            b"learning_rate = 0.04\n[growth]\nrule = { ratio = { theta = 1.0, epsilon = 0.1 } }\nsigma = 0.08\nmax_units = 40\n".to_vec(),
            b"bias = 1.0\nmax_lag = 2\ninitial_weights = { uniform = { range = 0.5, seed = 3 } }\n[growth]\nrule = { difference = { theta = 0.05 } }\nstatistics = \"active_only\"\n".to_vec(),
            b"kernel = \"loop\"\n[growth]\nrule = \"never\"\n".to_vec(),
        ],
        Loader::Task => vec![
            read("data/tasks/fig1.json"),
            read("data/tasks/fig5.json"),
            read("mazes/fig5.maze"),
        ],
        Loader::Checkpoint => vec![
            trained_checkpoint().encode().unwrap(),
            Checkpoint {
                network: tth_core::TthConfig::default().build().unwrap(),
                trainer: TrainerConfig::default(),
                train_state: TrainState::default(),
                rngs: Vec::new(),
            }
            .encode()
            .unwrap(),
        ],
        Loader::Model => vec![
            trained_checkpoint().network.to_bytes().unwrap(),
            tth_core::Preset::PaperUtilities
                .config(3, 2)
                .build()
                .unwrap()
                .to_bytes()
                .unwrap(),
        ],
        Loader::Paper => super::paper_fixture::paper_runs()
            .iter()
            .map(|run| run.to_bytes().unwrap())
            .collect(),
        Loader::Senses => vec![read("data/perception/ksim-seed1.json")],
    }
}

/// The Fig. 2 network after 5 epochs, with its trainer.
fn trained_checkpoint() -> Checkpoint {
    let data = tth_core::input::data::load(
        "fig2.json",
        &read("examples/data/fig2.json"),
        &Limits::DEFAULT,
    )
    .unwrap();
    let mut network = tth_core::TthConfig::default().build().unwrap();
    let mut train_state = TrainState::default();
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: 5,
        ..TrainerConfig::default()
    });
    trainer
        .train(&mut network, &data, &mut train_state, |_| {})
        .unwrap();
    Checkpoint {
        network,
        trainer: trainer.config,
        train_state,
        rngs: Vec::new(),
    }
}
