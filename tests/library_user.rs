//! What a new user of the library does, written against the public API only (the preludes
//! and documented items): a delayed-recall task trained with the supervised trainer, a POMDP
//! (McCallum's cheese maze) learned by Q-learning on a TTH under a step budget and evaluated
//! from every start state, and a network saved alone and reloaded bit for bit.

use tth_rl::prelude::*;

// ---- 1. Delayed recall, supervised -------------------------------------------------------

/// Symbols, one-hot: two cues, a blank, the query.
const A: usize = 0;
const B: usize = 1;
const BLANK: usize = 2;
const QUERY: usize = 3;

fn one_hot(i: usize, n: usize) -> Vec<f64> {
    (0..n).map(|k| f64::from(u8::from(k == i))).collect()
}

/// A cue, `delay` blanks, then the query, whose target names the cue; no targets before.
fn recall(cue: usize, delay: usize) -> Vec<Step> {
    let mut seq = vec![Step {
        input: one_hot(cue, 4),
        target: None,
    }];
    seq.extend((0..delay).map(|_| Step {
        input: one_hot(BLANK, 4),
        target: None,
    }));
    seq.push(Step {
        input: one_hot(QUERY, 4),
        target: Some(one_hot(cue, 2)),
    });
    seq
}

fn recall_data(delays: &[usize]) -> Dataset {
    let sequences = delays
        .iter()
        .flat_map(|&d| [recall(A, d), recall(B, d)])
        .collect();
    Dataset {
        inputs: 4,
        outputs: 2,
        sequences,
    }
}

#[test]
fn delayed_recall_is_learned_by_the_supervised_trainer() {
    let data = recall_data(&[1, 2, 3]);
    // The paper's parameters for this shape, with the learning rate the documentation gives
    // for a delay of 3: a chain of 4 units each adds eta to the step, so eta = 0.5 / 4.
    let config = Preset::PaperImitation
        .config(4, 2)
        .with_learning_rate(0.125);
    let mut net = config.build().unwrap();
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: 200,
        ..Preset::PaperImitation.trainer()
    });
    let report = trainer
        .train(&mut net, &data, &mut TrainState::default(), |_| {})
        .unwrap();
    assert!(report.converged, "not learned in {} epochs", report.epochs);
    // Remembering the cue over 3 blanks needs units stacked to reach back that far.
    assert!(report.max_height >= 2, "height {}", report.max_height);
    for (seq, outputs) in data.sequences.iter().zip(&report.final_evaluation.outputs) {
        let (target, out) = (
            seq.last().unwrap().target.as_ref().unwrap(),
            outputs.last().unwrap(),
        );
        assert!(
            tth_core::step_correct(out, target, trainer.config.tolerance),
            "{out:?} for {target:?}"
        );
    }
    for event in net.growth_log() {
        assert!(event.node.unit_number(net.input_width()) >= 6); // after 4 inputs, 2 outputs
    }

    // Training that diverges says where, and keeps the report of the epochs before.
    let mut wild = TthConfig::new(4, 2)
        .with_learning_rate(1e155)
        .build()
        .unwrap();
    let online = SupervisedTrainer::new(TrainerConfig::default());
    let failure = online
        .train(&mut wild, &data, &mut TrainState::default(), |_| {})
        .unwrap_err();
    assert!(
        matches!(failure.error, TthError::Divergence { .. }),
        "{failure}"
    );
    assert!(failure.epoch >= 1 && failure.sequence < data.sequences.len());
    assert_eq!(failure.report.epochs, failure.epoch - 1);
    // The message counts from 1; the fields index the data.
    let place = format!(
        "epoch {}, sequence {}, step {}",
        failure.epoch,
        failure.sequence + 1,
        failure.step + 1
    );
    assert!(failure.to_string().contains(&place), "{failure} at {place}");
}

// ---- 2. A POMDP: McCallum's cheese maze, Q-learning on a TTH -----------------------------

/// The maze (`#` wall, `$` cheese): a corridor over three dead-end shafts. The agent senses
/// only the walls around it, so the shafts' cells look alike, and so do the corridor's second
/// and fourth cells.
const MAZE: [&[u8; 5]; 3] = [b".....", b".#.#.", b".#$#."];
/// The moves north, east, south, west; the wall patterns (bits 3..0 in that order) by class.
const MOVES: [(i32, i32); 4] = [(0, -1), (1, 0), (0, 1), (-1, 0)];
const PATTERNS: [u8; 6] = [0b1001, 0b1010, 0b1000, 0b1100, 0b0101, 0b0111];

/// What is at `(x, y)`: `None` for a wall or outside (a negative index wraps far outside).
fn cell((x, y): (i32, i32)) -> Option<u8> {
    let row = MAZE.get(y as usize)?;
    row.get(x as usize).copied().filter(|&c| c != b'#')
}

/// The start states: every open cell but the cheese, in reading order.
fn starts() -> Vec<(i32, i32)> {
    let cells = (0..3).flat_map(|y| (0..5).map(move |x| (x, y)));
    cells.filter(|&c| cell(c) == Some(b'.')).collect()
}

#[derive(Debug, Clone, Default)]
struct CheeseMaze(Option<(i32, i32)>);

fn observe((x, y): (i32, i32), observation: &mut [f64]) {
    let walls = MOVES.iter().fold(0u8, |bits, &(dx, dy)| {
        (bits << 1) | u8::from(cell((x + dx, y + dy)).is_none())
    });
    let class = PATTERNS.iter().position(|&p| p == walls).unwrap();
    observation.copy_from_slice(&one_hot(class, 6));
}

impl Environment for CheeseMaze {
    fn observation_space(&self) -> Space {
        Space::unit_box(6)
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 4 }
    }
    fn start_states(&self) -> usize {
        starts().len()
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, self.start_states())?;
        self.0 = Some(starts()[episode.start]);
        observe(starts()[episode.start], observation);
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        let bad = EnvError::InvalidAction { action, actions: 4 };
        let (dx, dy) = *MOVES.get(action).ok_or(bad)?;
        let (x, y) = self.0.ok_or(EnvError::EpisodeOver)?;
        let next = cell((x + dx, y + dy)).map_or((x, y), |_| (x + dx, y + dy));
        let done = cell(next) == Some(b'$');
        self.0 = (!done).then_some(next);
        observe(next, observation);
        Ok(Outcome::new(if done { 1.0 } else { 0.0 }, done))
    }
}

#[test]
fn q_learning_solves_the_cheese_maze_from_every_start_under_a_step_budget() {
    tth_rl::env_suite::check_environment(CheeseMaze::default, &[1, 2]);
    let starts = CheeseMaze::default().start_states();
    let solved_from_every_start = |net: &Tth| {
        let mut env = CheeseMaze::default();
        (0..starts).all(|s| {
            greedy_rollout(net, &mut env, Episode::default().from_start(s), 12)
                .unwrap()
                .solved()
        })
    };
    let config = Preset::PaperUtilities.config(6, 4).with_learning_rate(0.1);
    let explore = ExplorationConfig::EpsilonGreedy { epsilon: 0.1 };
    let (net, q) = (config.build().unwrap(), QConfig::default());
    let mut learner = QLearner::new(net, q, explore, stream(7, 1)).unwrap();
    let (mut budget, mut trials, mut solved_at) = (40_000usize, 0, None);
    while budget > 0 && solved_at.is_none() {
        trials += 1;
        let trial = Trial::new(trials).from_start(trials % starts);
        let record = learner.trial_with(&mut CheeseMaze::default(), trial, &mut |view| {
            budget -= 1;
            // Evaluate mid-trial, every 2000 decisions, without disturbing the trial.
            if budget % 2000 == 0 && solved_from_every_start(view.network.unwrap()) {
                solved_at = Some(40_000 - budget);
            }
            let stop = budget == 0 || solved_at.is_some();
            if stop { Flow::Stop } else { Flow::Continue }
        });
        assert!(record.unwrap().steps.is_empty()); // a summary: no record of every step
    }
    let at = solved_at.expect("solved from every start within 40,000 decisions");
    assert!(at <= 40_000 && solved_from_every_start(learner.network()));
    // The aliased cells need context: the network grew high-level units for it.
    assert!(learner.network().high_level_units() >= 1);
}

// ---- 3. A network saved alone, reloaded bit for bit --------------------------------------

#[test]
fn a_network_saved_alone_reloads_bit_identically() {
    let data = recall_data(&[1, 2]);
    let mut net = TthConfig::new(4, 2).build().unwrap();
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: 5,
        ..TrainerConfig::default()
    });
    trainer
        .train(&mut net, &data, &mut TrainState::default(), |_| {})
        .unwrap();
    net.step(&one_hot(A, 4)).unwrap(); // mid-sequence: activations and history matter too
    let from_bytes = Tth::from_bytes(&net.to_bytes().unwrap()).unwrap();
    let dir = std::env::temp_dir().join(format!("tth-library-user-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("recall.tth");
    net.save(&path).unwrap();
    let from_file = Tth::load(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(matches!(
        Checkpoint::decode(&net.to_bytes().unwrap()),
        Err(CheckpointError::Frame(_))
    ));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for mut copy in [from_bytes, from_file] {
        let mut original = net.clone();
        // Continue both: the same outputs to the bit, learning included.
        for symbol in [BLANK, QUERY, A, BLANK, QUERY] {
            let a = bits(original.step(&one_hot(symbol, 4)).unwrap());
            assert_eq!(a, bits(copy.step(&one_hot(symbol, 4)).unwrap()));
            original.learn_targets(&one_hot(A, 2)).unwrap();
            copy.learn_targets(&one_hot(A, 2)).unwrap();
        }
        assert_eq!(copy, original);
    }
}
