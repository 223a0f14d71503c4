//! What the randomised tests of the input loaders and the long campaign
//! (`examples/input_campaign.rs`) share: a counting allocator ([`counting`]), the valid files
//! each loader is fed mutated copies of ([`corpus`]), structure-aware mutation (numbers,
//! symbols, lines and special characters of the format, as well as bytes), and one call per
//! loader that runs an input and measures it.
#![allow(dead_code)]

#[path = "corpus.rs"]
mod corpus;
#[path = "counting.rs"]
mod counting;
#[path = "paper_fixture.rs"]
mod paper_fixture;

pub use corpus::corpus;
pub use counting::peak_during;

use rand::{Rng, RngExt};
use tth_core::rng::Rng as ChaCha8Rng;
use tth_core::{Checkpoint, Dataset, SupervisedTrainer, TrainState, TrainerConfig, Tth};
use tth_input::Limits;
use tth_khepera::paper::PaperRun;

/// The allocation a loader may make for an input of `len` bytes: a multiple of the input
/// (decoded numbers take 8 bytes where the text took 2; vectors double as they grow) plus a
/// constant (the decoder's first buffers; serde's cautious preallocation of a declared length,
/// at most 1 MiB; the limit-sized checks).
pub fn allocation_bound(len: usize) -> usize {
    64 * len + (4 << 20)
}

/// The loaders under test.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loader {
    Maze,
    Data,
    Config,
    Task,
    /// A training checkpoint (`tth fit --save`).
    Checkpoint,
    /// A network saved alone (`Tth::to_bytes`), as `tth predict --model` reads it.
    Model,
    /// A `tth paper` phase checkpoint.
    Paper,
    /// Trained senses (`tth perception --out`, read by `tth sim --perception`).
    Senses,
}

impl Loader {
    pub const ALL: [Loader; 8] = [
        Loader::Maze,
        Loader::Data,
        Loader::Config,
        Loader::Task,
        Loader::Checkpoint,
        Loader::Model,
        Loader::Paper,
        Loader::Senses,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Loader::Maze => "maze",
            Loader::Data => "sequence data",
            Loader::Config => "TOML config",
            Loader::Task => "task",
            Loader::Checkpoint => "checkpoint",
            Loader::Model => "network alone",
            Loader::Paper => "paper run",
            Loader::Senses => "senses",
        }
    }

    /// The loader's stream of a campaign's seed (its own, so that another loader's inputs,
    /// or a loader added, never shift its draws).
    pub fn stream_id(self) -> u64 {
        match self {
            Loader::Maze => streams::MAZE,
            Loader::Data => streams::DATA,
            Loader::Config => streams::CONFIG,
            Loader::Task => streams::TASK,
            Loader::Checkpoint => streams::CHECKPOINT,
            Loader::Model => streams::MODEL,
            Loader::Paper => streams::PAPER,
            Loader::Senses => streams::SENSES,
        }
    }

    /// Saved runs: framed, so that mutations are framed anew to pass the checksum.
    fn framed(self) -> bool {
        matches!(self, Loader::Checkpoint | Loader::Model | Loader::Paper)
    }
}

/// Numbers and characters that have broken parsers: extremes, non-finite spellings, widths
/// over the limits, a byte-order mark, escapes, control and reordering characters.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "3",
    "1e308",
    "1e309",
    "-1e309",
    "NaN",
    "nan",
    "inf",
    "30000",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "9223372036854775807",
    "-9223372036854775808",
    "0.0000001",
    "1e-320",
    "100",
    "1000",
    "1001",
    "1025",
];
const SPECIALS: &[&str] = &[
    "\u{feff}",
    "\u{1b}[2J",
    "\0",
    "\r",
    "\t",
    "\n",
    "é",
    "\u{202e}",
    "\\",
    "\"",
    "\u{ffff}",
    "#",
    ".",
    "S",
    "G",
    "L",
    "---",
    "=",
    ";",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "null",
    "true",
    "[growth]",
    "[[x]]",
    "'",
    "\"\"\"",
    "\u{10ffff}",
    "𝄞",
];

/// One random change of `input`, aware of the text formats' numbers, symbols and lines.
pub fn mutate(rng: &mut impl Rng, input: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
    let mut out = input.to_vec();
    let len = out.len();
    let at = |rng: &mut dyn rand::Rng, n: usize| if n == 0 { 0 } else { rng.random_range(0..=n) };
    match rng.random_range(0..10) {
        // A number replaced by an awkward one.
        0 | 1 => {
            let starts: Vec<usize> = (0..len)
                .filter(|&i| out[i].is_ascii_digit() && (i == 0 || !out[i - 1].is_ascii_digit()))
                .collect();
            if let Some(&start) = starts.get(at(rng, starts.len().saturating_sub(1))) {
                let end = (start..len)
                    .find(|&i| !(out[i].is_ascii_digit() || matches!(out[i], b'.' | b'e' | b'-')))
                    .unwrap_or(len);
                let with = NUMBERS[rng.random_range(0..NUMBERS.len())].as_bytes();
                out.splice(start..end, with.iter().copied());
            }
        }
        // A special character or symbol inserted or put in place of one.
        2 | 3 => {
            let with = SPECIALS[rng.random_range(0..SPECIALS.len())].as_bytes();
            let i = at(rng, len);
            let end = if rng.random_bool(0.5) {
                (i + 1).min(len)
            } else {
                i
            };
            out.splice(i..end, with.iter().copied());
        }
        // A line deleted, duplicated or moved.
        4 => {
            let lines: Vec<&[u8]> = input.split_inclusive(|&b| b == b'\n').collect();
            if !lines.is_empty() {
                let mut lines = lines;
                let i = rng.random_range(0..lines.len());
                match rng.random_range(0..3) {
                    0 => {
                        lines.remove(i);
                    }
                    1 => lines.insert(i, lines[i]),
                    _ => {
                        let line = lines.remove(i);
                        let j = rng.random_range(0..=lines.len());
                        lines.insert(j, line);
                    }
                }
                out = lines.concat();
            }
        }
        // Bytes: flipped, set, removed, duplicated.
        5 => {
            for _ in 0..rng.random_range(1..=4) {
                if !out.is_empty() {
                    let i = rng.random_range(0..out.len());
                    out[i] ^= 1 << rng.random_range(0..8);
                }
            }
        }
        6 => {
            if !out.is_empty() {
                let i = rng.random_range(0..out.len());
                out[i] = [0x00, 0xff, 0xfb, 0xfc, 0xfd, 0x80, 0x7f, rng.random()]
                    [rng.random_range(0..8)];
            }
        }
        7 => {
            let (a, b) = (at(rng, len), at(rng, len));
            let (a, b) = (a.min(b), a.max(b));
            if rng.random_bool(0.5) {
                out.drain(a..b);
            } else {
                let piece = out[a..b].to_vec();
                out.splice(b..b, piece);
            }
        }
        // Cut short, or spliced with another valid file.
        8 => out.truncate(at(rng, len)),
        _ => {
            let other = &others[rng.random_range(0..others.len())];
            let (a, b) = (at(rng, len), at(rng, other.len()));
            out.truncate(a);
            out.extend_from_slice(&other[b..]);
        }
    }
    out
}

/// A checkpoint whose payload was changed and framed anew (checksum right), so the changes
/// reach the decoder and the checks after it.
pub fn mutate_checkpoint(rng: &mut impl Rng, input: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
    if input.len() < 28 || rng.random_bool(0.1) {
        return mutate(rng, input, others);
    }
    let payload = &input[20..input.len() - 8];
    let mut changed = payload.to_vec();
    for _ in 0..rng.random_range(1..=3) {
        changed = mutate(rng, &changed, &[payload.to_vec()]);
    }
    let mut bytes = input[..12].to_vec();
    bytes.extend_from_slice(&(changed.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&changed);
    let sum = tth_core::envelope::fnv1a64(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    bytes
}

/// The next input of a campaign or test: a mutated valid file (several changes stacked now and
/// then), or a tenth of the time random bytes.
pub fn next_input(rng: &mut ChaCha8Rng, loader: Loader, corpus: &[Vec<u8>]) -> Vec<u8> {
    if rng.random_bool(0.1) {
        let n = rng.random_range(0..512);
        return (0..n).map(|_| rng.random()).collect();
    }
    let mut input = corpus[rng.random_range(0..corpus.len())].clone();
    for _ in 0..rng.random_range(1..=3) {
        input = if loader.framed() {
            mutate_checkpoint(rng, &input, corpus)
        } else {
            mutate(rng, &input, corpus)
        };
    }
    input
}

/// What a loader accepted.
pub enum Loaded {
    Maze,
    Data(Dataset),
    Config(tth_core::TthConfig),
    Task(tth_path::PathTask),
    Checkpoint(Box<Checkpoint>),
    Model(Box<Tth>),
    Paper(Box<PaperRun>),
    Senses,
}

/// Runs `loader` on `input`: what it accepted, and the most bytes it had allocated at once.
pub fn load(loader: Loader, input: &[u8]) -> (Option<Loaded>, usize) {
    let limits = Limits::DEFAULT;
    peak_during(|| match loader {
        Loader::Maze => tth_maze::input::load("m.maze", input, &limits)
            .ok()
            .map(|_| Loaded::Maze),
        Loader::Data => tth_core::input::data::load("d.json", input, &limits)
            .ok()
            .map(Loaded::Data),
        Loader::Config => tth_core::input::config::load(Some(("c.toml", input)), &limits, (4, 4))
            .ok()
            .map(Loaded::Config),
        Loader::Task => tth_path::input::load("t.json", input, &limits)
            .ok()
            .map(Loaded::Task),
        Loader::Checkpoint => tth_core::input::checkpoint::load_training("c.ckpt", input, &limits)
            .ok()
            .map(|c| Loaded::Checkpoint(Box::new(c))),
        Loader::Model => tth_core::input::checkpoint::load_model("n.bin", input, &limits)
            .ok()
            .map(|(net, _)| Loaded::Model(Box::new(net))),
        Loader::Paper => {
            tth_khepera::input::paper_run::load("checkpoint-2-bootstrap.bin", input, &limits)
                .ok()
                .map(|run| Loaded::Paper(Box::new(run)))
        }
        Loader::Senses => tth_khepera::input::senses::load("s.json", input, &limits)
            .ok()
            .map(|_| Loaded::Senses),
    })
}

/// Uses what a loader accepted (a network steps and learns; data is trained on for an
/// epoch), so that an inconsistent value that slipped through the checks fails here rather
/// than in a user's run.
pub fn exercise(loaded: Loaded) {
    let capped = |mut config: tth_core::TthConfig| {
        config.growth.max_units = Some(config.growth.max_units.map_or(50, |m| m.min(50)));
        config
    };
    match loaded {
        Loaded::Maze | Loaded::Senses => {}
        Loaded::Data(data) => {
            if data.steps() > 2_000 || data.inputs * data.outputs > 4_096 {
                return;
            }
            let config = capped(tth_core::TthConfig {
                inputs: data.inputs,
                outputs: data.outputs,
                ..Default::default()
            });
            let mut net = config.build().expect("accepted widths build");
            let trainer = SupervisedTrainer::new(TrainerConfig {
                max_epochs: 1,
                ..Default::default()
            });
            let _ = trainer.train(&mut net, &data, &mut TrainState::default(), |_| {});
        }
        Loaded::Config(config) => {
            let mut net = capped(config)
                .build()
                .expect("a loaded configuration builds");
            for _ in 0..3 {
                let _ = net.step(&[1.0, 0.0, 0.0, 0.0]);
                let _ = net.learn_targets(&[0.0, 1.0, 0.0, 0.0]);
            }
        }
        Loaded::Task(task) => {
            let _ = task.demonstration();
        }
        Loaded::Checkpoint(ckpt) => exercise_network(ckpt.network),
        Loaded::Model(net) => exercise_network(*net),
        Loaded::Paper(run) => {
            // Whatever a resumed run starts from: the phases' networks, the learner's
            // memories, the report of a finished run.
            let phases = &run.run;
            let networks = phases.imitation.iter().map(|(n, _)| n.clone());
            let networks = networks.chain(phases.bootstrap.iter().map(|(n, _)| n.clone()));
            let networks = networks.chain(
                phases
                    .adaptation
                    .iter()
                    .flat_map(|a| [a.learner.ltm().clone(), a.learner.stm().clone()]),
            );
            networks.for_each(exercise_network);
            let _ = run.apprenticeship.demonstration();
            if let Some(outcome) = phases.outcome() {
                let names = tth_path::paper::vocabulary();
                let report =
                    tth_rl::report::PaperReport::new(&outcome, &phases.demo, "khepera", &names);
                let _ = tth_rl::report::PaperReport::text(&outcome, &report);
            }
            for maze in [&run.maze, &run.changed] {
                maze.parse().expect("a checked maze parses");
            }
        }
    }
}

/// A network steps, learns and is exported.
fn exercise_network(mut net: Tth) {
    let x: Vec<f64> = (0..net.inputs()).map(|i| (i % 2) as f64).collect();
    let t: Vec<f64> = (0..net.outputs()).map(|i| (i % 3) as f64 * 0.5).collect();
    for _ in 0..3 {
        let _ = net.step(&x);
        let _ = net.learn_targets(&t);
    }
    let _ = net.export();
}

/// The named streams of the fuzzing seeds (`tth_core::rng::stream`): one for a test case's
/// seed, one per loader of a campaign's seed. A leaf: it imports nothing.
pub mod streams {
    /// Of a test case's seed (proptest draws a seed per case): the case's input.
    pub const CASE: u64 = 0;
    /// Of a campaign's seed, each loader's inputs.
    pub const MAZE: u64 = 1;
    pub const DATA: u64 = 2;
    pub const CONFIG: u64 = 3;
    pub const TASK: u64 = 4;
    pub const CHECKPOINT: u64 = 5;
    pub const MODEL: u64 = 6;
    pub const PAPER: u64 = 7;
    pub const SENSES: u64 = 8;
}

/// The generator of a test case's seed.
pub fn generator(seed: u64) -> ChaCha8Rng {
    tth_core::rng::stream(seed, streams::CASE)
}

/// The generator of one loader's inputs in a campaign of seed `seed` (its own stream of the
/// seed: never another seed's by arithmetic, as `4 * seed + loader` once made seed 1's
/// checkpoint inputs seed 2's maze inputs).
pub fn loader_generator(seed: u64, loader: Loader) -> ChaCha8Rng {
    tth_core::rng::stream(seed, loader.stream_id())
}
