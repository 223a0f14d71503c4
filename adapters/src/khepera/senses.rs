//! The learner's trained senses: light classifier, distance-to-teacher estimator (a pattern
//! associator on the proximity readings) and teacher-turn detector (an Elman network on the
//! sequence of readings). All trained off-line on simulated readings; the distance and turn
//! data come from imitation runs on generated mazes, where an oracle learner follows using
//! the ground truth and records what its own sensors read.

use super::imitation::{ImitationConfig, Sensing, run_imitation};
use super::light::{LightClassifier, train_light};
use super::sensors::Readings;
use super::world::SimConfig;
use crate::maze::generate_maze;
use crate::nets::{Elman, Mlp, TrainConfig};
use crate::vocab::Action;
use serde::{Deserialize, Serialize};

/// A sequence of (turn-detector inputs, the teacher's true departure class) steps.
pub type LabelledSequence = Vec<(Vec<f64>, usize)>;

/// The three trained networks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Senses {
    pub light: LightClassifier,
    pub distance: Mlp,
    pub turns: TurnDetector,
}

/// The teacher-turn detector: a few Elman networks trained from different initial weights,
/// their class probabilities averaged (one network alone varies a lot with its seed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurnDetector {
    pub nets: Vec<Elman>,
}

impl TurnDetector {
    pub fn start(&self) -> Vec<crate::nets::elman::ElmanState> {
        self.nets.iter().map(|n| n.start()).collect()
    }

    /// The averaged class probabilities after input `x`.
    pub fn step(&self, states: &mut [crate::nets::elman::ElmanState], x: &[f64]) -> Vec<f64> {
        let mut p = vec![0.0; 4];
        for (n, st) in self.nets.iter().zip(states.iter_mut()) {
            for (a, b) in p
                .iter_mut()
                .zip(n.step(st, crate::nets::elman::Input::Dense(x)))
            {
                *a += b / self.nets.len() as f64;
            }
        }
        p
    }
}

/// How well each network did on held-out data (never seen in training).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensesReport {
    pub light_accuracy: f64,
    /// Mean and max |estimate - truth| of the distance, mm, teacher within 110 mm in sight.
    pub distance_mean_error_mm: f64,
    pub distance_max_error_mm: f64,
    /// Share of the teacher's departures detected with the right action, within 30 steps.
    pub turn_recall: f64,
    /// Detections with no matching departure.
    pub false_detections: usize,
    pub departures: usize,
}

/// Inputs of the turn detector.
pub const TURN_INPUTS: usize = 15;

/// The turn detector's inputs: the eight proximity readings, how much the left and right
/// halves of the front see and how that changed since the previous step (a body leaving to
/// one side), and the learner's own wheels.
pub fn turn_features(r: &Readings, prev: &Readings, left: f64, right: f64) -> Vec<f64> {
    let p = &r.proximity;
    let q = &prev.proximity;
    let halves = |p: &[f64; 8]| ((p[0] + p[1] + p[2]) / 1023.0, (p[3] + p[4] + p[5]) / 1023.0);
    let (l, rr) = halves(p);
    let (l0, r0) = halves(q);
    let mut f: Vec<f64> = p.iter().map(|v| v / 1023.0).collect();
    f.extend([l, rr, 4.0 * (l - l0), 4.0 * (rr - r0), l - rr]);
    f.push(left / 10.0);
    f.push(right / 10.0);
    f
}

/// The distance the estimator is trained to answer when the teacher is out of sight, mm.
pub const FAR_MM: f64 = 130.0;

/// The distance estimator's answer, mm. When no front sensor reads above its noise floor
/// nothing is in range ahead, so the answer is "far" without asking the network.
pub fn estimate_distance(net: &Mlp, r: &Readings) -> f64 {
    if r.proximity[1..5].iter().all(|p| *p < 7.0) {
        return FAR_MM;
    }
    let x: Vec<f64> = r.proximity.iter().map(|p| p / 1023.0).collect();
    net.forward(&x)[0] * 100.0
}

impl Senses {
    /// The estimated centre distance to the teacher, mm (`far` when out of sight).
    pub fn distance_mm(&self, r: &Readings) -> f64 {
        estimate_distance(&self.distance, r)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    pub fn from_json(text: &str) -> Result<Senses, serde_json::Error> {
        serde_json::from_str(text)
    }
}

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
            epochs: 20,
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
                    let shape = crate::nets::elman::Shape {
                        inputs: TURN_INPUTS,
                        hidden: 12,
                        outputs: 4,
                    };
                    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(
                        seed.wrapping_add(23 + off),
                    );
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
    departures: &[super::imitation::Departure],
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
