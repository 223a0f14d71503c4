//! Training the learner's senses off-line on simulated readings from generated mazes (never
//! the shipped ones): the light classifier on readings in typical configurations, then the
//! distance estimator and the turn detector on imitation runs where an oracle learner follows
//! with the ground truth and records what its own sensors read.

use super::detector::{TURN_CLASSES, TURN_INPUTS, TurnDetector};
use super::imitation::{ImitationConfig, LabelledSequence, Sensing, run_imitation};
use super::light::train_light;
use super::senses::{SavedSenses, Senses, SensesReport};
use super::teacher::Departure;
use super::world::SimConfig;
use crate::maze::generate_maze;
use crate::nets::elman::{Elman, Shape};
use crate::nets::{Mlp, TrainConfig};
use crate::vocab::Action;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Mazes the perception data come from: generated, so never the shipped ones.
fn data_mazes(seed: u64, n: usize) -> Vec<crate::maze::Maze> {
    (0..n as u64)
        .map(|k| generate_maze(4, 3, 0.5, seed.wrapping_mul(1000).wrapping_add(k)))
        .collect()
}

/// The follower's training data from generated mazes: the trained distance estimator and the
/// turn detector's labelled sequences.
pub fn collect_follow_data(
    seed: u64,
    sim: &SimConfig,
    cfg: &ImitationConfig,
) -> (Mlp, Vec<LabelledSequence>) {
    // Stage 1: an oracle follower (true distance, true actions) collects distance data.
    let mazes = data_mazes(seed.wrapping_add(1), 12);
    let mut dist_data = Vec::new();
    for (k, m) in mazes.iter().enumerate() {
        let oracle = Sensing::Oracle { distance: None };
        if let Some(run) = run_imitation(m, sim, cfg, oracle, seed ^ (k as u64 + 77), true) {
            dist_data.extend(
                run.distance_samples
                    .into_iter()
                    .map(|(x, d)| (x, vec![d / 100.0])),
            );
        }
    }
    let mut distance = Mlp::new(&[8, 10, 1], seed.wrapping_add(21));
    distance.train_regressor(
        &dist_data,
        TrainConfig {
            epochs: 60,
            lr: 0.02,
            seed: seed + 22,
        },
    );
    // Stage 2: the follower keeps its distance with the trained estimator (true actions
    // still), and its readings with the teacher's true departures train the turn detector.
    let mut seqs = Vec::new();
    for (k, m) in mazes.iter().enumerate() {
        let oracle = Sensing::Oracle {
            distance: Some(&distance),
        };
        if let Some(run) = run_imitation(m, sim, cfg, oracle, seed ^ (k as u64 + 177), true) {
            seqs.extend(run.turn_sequences);
        }
    }
    (distance, seqs)
}

/// Trains the senses from `seed` on readings of `sim`'s preset, ready to save.
pub fn train_saved(seed: u64, sim: &SimConfig) -> SavedSenses {
    let (senses, report) = train_senses(seed, sim);
    SavedSenses::new(&sim.preset.name, seed, senses, report)
}

/// Trains all three networks from `seed` and measures them on held-out data.
pub fn train_senses(seed: u64, sim: &SimConfig) -> (Senses, SensesReport) {
    let cfg = ImitationConfig::default();
    let (light, light_accuracy) = train_light(seed, sim);
    let (distance, seqs) = collect_follow_data(seed, sim, &cfg);
    // A few candidate detectors from different initial weights (one training run varies a
    // lot with its seed); the one that does best on validation mazes (generated, neither
    // training nor test) is kept.
    let light_ref = &light;
    let candidates: Vec<TurnDetector> = (0..4u64)
        .map(|c| TurnDetector {
            nets: (0..3u64)
                .map(|k| {
                    let off = 10 * k + 100 * c;
                    let shape = Shape {
                        inputs: TURN_INPUTS,
                        hidden: 12,
                        outputs: TURN_CLASSES,
                    };
                    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(23 + off));
                    let mut net = Elman::new(shape, 0.2, &mut rng);
                    let cfg = TrainConfig {
                        epochs: 40,
                        lr: 0.02,
                        seed: seed + 24 + off,
                    };
                    net.train_classifier(&seqs, &[1.0, 4.0, 4.0, 4.0], cfg);
                    net
                })
                .collect(),
        })
        .collect();
    let validation = data_mazes(seed.wrapping_add(5), 3);
    let score = |turns: &TurnDetector| {
        let trial = Senses {
            light: light_ref.clone(),
            distance: distance.clone(),
            turns: turns.clone(),
        };
        let (mut solved, mut hits, mut falses) = (0i64, 0i64, 0i64);
        for (k, m) in validation.iter().enumerate() {
            let sensing = Sensing::Trained(&trial);
            if let Some(run) = run_imitation(m, sim, &cfg, sensing, seed ^ (k as u64 + 55), false) {
                let (h, f) = match_detections(&run.departures, &run.detections);
                solved += i64::from(run.reached_goal && run.events.len() == run.truth.len());
                hits += h as i64;
                falses += f as i64;
            }
        }
        (solved, hits - 2 * falses)
    };
    let scores: Vec<(i64, i64)> = candidates.iter().map(score).collect();
    let best = (0..candidates.len())
        .max_by_key(|&i| (scores[i], std::cmp::Reverse(i)))
        .unwrap_or(0);
    let turns = candidates
        .into_iter()
        .nth(best)
        .unwrap_or(TurnDetector { nets: vec![] });
    let senses = Senses {
        light,
        distance,
        turns,
    };
    let mut report = SensesReport {
        light_accuracy,
        ..SensesReport::default()
    };
    // Held-out: other generated mazes, the trained learner following.
    let (mut errs, mut hits, mut falses, mut deps) = (Vec::new(), 0usize, 0usize, 0usize);
    for (k, m) in data_mazes(seed.wrapping_add(2), 3).iter().enumerate() {
        let Some(run) = run_imitation(
            m,
            sim,
            &cfg,
            Sensing::Trained(&senses),
            seed ^ (k as u64 + 99),
            false,
        ) else {
            continue;
        };
        errs.extend(
            run.distance_pairs
                .iter()
                .filter(|(_, t)| *t < 110.0)
                .map(|(e, t)| (e - t).abs()),
        );
        let (h, f) = match_detections(&run.departures, &run.detections);
        hits += h;
        falses += f;
        deps += run.departures.len();
    }
    report.distance_mean_error_mm = errs.iter().sum::<f64>() / errs.len().max(1) as f64;
    report.distance_max_error_mm = errs.iter().cloned().fold(0.0, f64::max);
    report.turn_recall = hits as f64 / deps.max(1) as f64;
    report.false_detections = falses;
    report.departures = deps;
    (senses, report)
}

/// (departures detected with the right action within 30 steps of moving off, detections
/// matching no departure). `stop` detections are not departures and are not counted.
pub fn match_detections(
    departures: &[Departure],
    detections: &[(usize, Action)],
) -> (usize, usize) {
    let mut used = vec![false; detections.len()];
    let mut hits = 0;
    for d in departures {
        let Some(v) = d.visible else { continue };
        if let Some(j) = detections
            .iter()
            .enumerate()
            .position(|(j, (s, a))| !used[j] && *a == d.action && *s >= v && *s <= v + 30)
        {
            used[j] = true;
            hits += 1;
        }
    }
    let falses = detections
        .iter()
        .zip(&used)
        .filter(|((_, a), u)| !**u && *a != Action::Stop)
        .count();
    (hits, falses)
}
