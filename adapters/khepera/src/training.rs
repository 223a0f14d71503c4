//! Training the learner's senses off-line on simulated readings from generated mazes (never
//! the shipped ones, never the figures' families): the light classifier on readings about the
//! decision points, then the distance estimator and the turn detector on imitation runs where
//! an oracle learner follows with the ground truth and records what its own sensors read.

use super::detector::{TURN_CLASSES, TURN_INPUTS, TurnDetector, departure_class};
use super::imitation::{ImitationConfig, ImitationRun, LabelledSequence, Sensing, run_imitation};
use super::light::{LightClassifier, LightPose, light_samples};
use super::senses::{SavedSenses, Senses, SensesReport};
use super::streams::perception as streams;
use super::teacher::Departure;
use super::world::SimConfig;
use rand::RngExt;
use tth_core::rng::{seeds, stream};
use tth_maze::Maze;
use tth_maze::family::{Kind, generate_family};
use tth_maze::vocab::Action;
use tth_nets::elman::{Elman, Shape};
use tth_nets::{Mlp, TrainConfig};

/// What a set of generated mazes is for: perception learns from one, chooses among candidate
/// turn detectors on another, and is measured on a third.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MazeSet {
    Training,
    Validation,
    Test,
}

/// The generated mazes of `set` for training seed `seed`: families of every kind (two of each
/// for training, one for validation and test), with their changed versions (the validation
/// set: the original and the moved start). The family in kind slot `i` asks for
/// `4 + (3 i + seed) mod 9` events: one seed sees three event counts, 4 to 12 only over the
/// seeds (drawing them would change every seed's senses and the built-in ones).
/// Their family seeds are drawn from the set's own stream of the training seed, so they are
/// neither another set's nor another training seed's, and (64-bit draws) not the figures' small
/// family seeds: a generated family of seed 1-10 is drawn with odds of 10 in 2^64.
pub fn perception_mazes(set: MazeSet, seed: u64) -> Vec<Maze> {
    let (stream_id, per_kind) = match set {
        MazeSet::Training => (streams::TRAINING_MAZES, 2),
        MazeSet::Validation => (streams::VALIDATION_MAZES, 1),
        MazeSet::Test => (streams::TEST_MAZES, 1),
    };
    let mut out = Vec::new();
    let kinds = Kind::ALL
        .into_iter()
        .cycle()
        .take(per_kind * Kind::ALL.len());
    for ((i, kind), family_seed) in kinds.enumerate().zip(seeds(seed, stream_id)) {
        let events = 4 + (3 * i + seed as usize) % 9;
        let Ok(f) = generate_family(kind, events, family_seed) else {
            continue;
        };
        if set == MazeSet::Validation {
            out.extend([f.original, f.start_moved]);
        } else {
            out.extend([f.original, f.goal_moved, f.wall_moved, f.start_moved]);
        }
    }
    out
}

/// Mazes with the poses where a follower perceived the light at its decision points.
pub type LightSources = Vec<(Maze, Vec<LightPose>)>;

/// What the oracle follower collected on the training mazes.
#[derive(Debug, Clone)]
pub struct FollowData {
    /// The trained distance estimator.
    pub distance: Mlp,
    /// The turn detector's labelled sequences.
    pub sequences: Vec<LabelledSequence>,
    /// Where the follower perceived the light.
    pub light: LightSources,
}

/// Trains the light classifier on readings about the poses of `train`; returns it with its
/// accuracy on readings about the poses of `test`.
pub fn train_light(
    train: &[(Maze, Vec<LightPose>)],
    test: &[(Maze, Vec<LightPose>)],
    seed: u64,
    sim: &SimConfig,
) -> (LightClassifier, f64) {
    let train = light_samples(
        train,
        1000,
        part(seed, streams::LIGHT_TRAINING_SAMPLES),
        sim,
    );
    let test = light_samples(test, 500, part(seed, streams::LIGHT_TEST_SAMPLES), sim);
    let net_seed = part(seed, streams::LIGHT_NET);
    let mut net = Mlp::new(&[8, 12, 4], net_seed);
    net.train_classifier(
        &train,
        TrainConfig {
            epochs: 30,
            lr: 0.05,
            seed: net_seed,
        },
    );
    let accuracy = net.accuracy(&test);
    (LightClassifier { net }, accuracy)
}

/// The seed of one part of the training: the first draw of its stream of the training seed.
fn part(seed: u64, stream_id: u64) -> u64 {
    stream(seed, stream_id).random()
}

/// Runs the oracle follower through `mazes` (with the trained distance estimator, when
/// given), each run's seed drawn from stream `runs` of the training seed, and keeps what each
/// run recorded for training.
fn oracle_runs(
    mazes: &[Maze],
    distance: Option<&Mlp>,
    sim: &SimConfig,
    cfg: &ImitationConfig,
    (seed, runs): (u64, u64),
) -> Vec<(Maze, ImitationRun)> {
    mazes
        .iter()
        .zip(seeds(seed, runs))
        .filter_map(|(m, run_seed)| {
            let oracle = Sensing::Oracle { distance };
            run_imitation(m, sim, cfg, oracle, run_seed, true).map(|r| (m.clone(), r))
        })
        .collect()
}

/// The follower's training data from the training mazes of `seed`.
pub fn collect_follow_data(seed: u64, sim: &SimConfig, cfg: &ImitationConfig) -> FollowData {
    let mazes = perception_mazes(MazeSet::Training, seed);
    // Stage 1: an oracle follower (true distance, true actions) collects distance data.
    let dist_data: Vec<(Vec<f64>, Vec<f64>)> =
        oracle_runs(&mazes, None, sim, cfg, (seed, streams::DISTANCE_RUNS))
            .into_iter()
            .flat_map(|(_, run)| run.distance_samples)
            .map(|(x, d)| (x, vec![d / 100.0]))
            .collect();
    let net_seed = part(seed, streams::DISTANCE_NET);
    let mut distance = Mlp::new(&[8, 10, 1], net_seed);
    distance.train_regressor(
        &dist_data,
        TrainConfig {
            epochs: 60,
            lr: 0.02,
            seed: net_seed,
        },
    );
    // Stage 2: the follower keeps its distance with the trained estimator (true actions
    // still): its readings with the teacher's true departures train the turn detector, and
    // where it perceived the light at its decision points the light classifier.
    let mut sequences = Vec::new();
    let mut light = Vec::new();
    let follow = (seed, streams::FOLLOW_RUNS);
    for (m, run) in oracle_runs(&mazes, Some(&distance), sim, cfg, follow) {
        sequences.extend(run.turn_sequences);
        light.push((m, run.light_poses));
    }
    FollowData {
        distance,
        sequences,
        light,
    }
}

/// Trains the senses from `seed` on readings of `sim`'s preset, ready to save.
pub fn train_saved(seed: u64, sim: &SimConfig) -> SavedSenses {
    let (senses, report) = train_senses(seed, sim);
    SavedSenses::new(&sim.preset.name, seed, senses, report)
}

/// The senses `train_saved(1, &SimConfig::with_noise(true))` makes (what `tth perception --seed
/// 1 --out data/perception/ksim-seed1.json` writes), built in so that no run waits for their
/// training; `adapters/khepera/tests/khepera_perception.rs` checks that retraining gives them to the
/// byte.
pub const BUILT_IN_SEED_1: &str = include_str!("../../../data/perception/ksim-seed1.json");

/// The senses trained from `seed` on readings of `sim`: the built-in ones when they are those
/// (seed 1, the default noisy simulator), else trained now.
pub fn senses_for(seed: u64, sim: &SimConfig) -> (Senses, SensesReport) {
    if seed == 1 && *sim == SimConfig::with_noise(true) {
        // The file is part of the build and its tests load it; were it ever unreadable,
        // training gives the same senses, only later.
        if let Ok(saved) = SavedSenses::from_json(BUILT_IN_SEED_1) {
            return (saved.senses, saved.report);
        }
    }
    train_senses(seed, sim)
}

/// Trains all three networks from `seed` and measures them on held-out data.
pub fn train_senses(seed: u64, sim: &SimConfig) -> (Senses, SensesReport) {
    let cfg = ImitationConfig::default();
    let FollowData {
        distance,
        sequences: seqs,
        light: light_poses,
    } = collect_follow_data(seed, sim, &cfg);
    let test_mazes = perception_mazes(MazeSet::Test, seed);
    let test_poses: LightSources = oracle_runs(
        &test_mazes,
        Some(&distance),
        sim,
        &cfg,
        (seed, streams::TEST_POSE_RUNS),
    )
    .into_iter()
    .map(|(m, run)| (m, run.light_poses))
    .collect();
    let (light, light_accuracy) = train_light(&light_poses, &test_poses, seed, sim);
    let turns = train_detector(&seqs, &distance, sim, &cfg, seed);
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
    for (m, run_seed) in test_mazes.iter().zip(seeds(seed, streams::HELD_OUT_RUNS)) {
        let Some(run) = run_imitation(m, sim, &cfg, Sensing::Trained(&senses), run_seed, false)
        else {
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

/// Candidate networks trained for the turn detector, and how many of them it keeps.
const DETECTOR_CANDIDATES: usize = 5;
const DETECTOR_NETS: usize = 3;

/// The network seeds of the turn detector's candidates of training seed `seed`.
pub fn detector_seeds(seed: u64) -> Vec<u64> {
    seeds(seed, streams::DETECTOR_CANDIDATES)
        .take(DETECTOR_CANDIDATES)
        .collect()
}

/// The turn detector: a few Elman networks trained from different initial weights (one
/// training run varies a lot with its seed), in parallel; the ones that detect best on the
/// validation mazes' sequences (generated, neither training nor test) are kept and averaged.
fn train_detector(
    train: &[LabelledSequence],
    distance: &Mlp,
    sim: &SimConfig,
    cfg: &ImitationConfig,
    seed: u64,
) -> TurnDetector {
    let shape = Shape {
        inputs: TURN_INPUTS,
        hidden: 12,
        outputs: TURN_CLASSES,
    };
    // Each candidate its own network seed: its weights and its training order are that seed's
    // streams, so no candidate of one training seed is another's of a nearby seed.
    let train_one = |net_seed: u64| {
        let mut rng = stream(net_seed, tth_nets::streams::INIT);
        let mut net = Elman::new(shape, 0.2, &mut rng);
        let tc = TrainConfig {
            epochs: 40,
            lr: 0.02,
            seed: net_seed,
        };
        net.train_classifier(train, &[1.0, 4.0, 4.0, 4.0], tc);
        net
    };
    let nets: Vec<Elman> = std::thread::scope(|scope| {
        let handles: Vec<_> = detector_seeds(seed)
            .into_iter()
            .map(|c| scope.spawn(move || train_one(c)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    let validation: Vec<LabelledSequence> = oracle_runs(
        &perception_mazes(MazeSet::Validation, seed),
        Some(distance),
        sim,
        cfg,
        (seed, streams::VALIDATION_RUNS),
    )
    .into_iter()
    .flat_map(|(_, run)| run.turn_sequences)
    .collect();
    let mut ranked: Vec<(i64, usize)> = nets
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let one = TurnDetector {
                nets: vec![n.clone()],
            };
            let (hits, departures, falses) = replay_detections(&one, &validation);
            let misses = departures - hits;
            (-((misses + 2 * falses) as i64), i)
        })
        .collect();
    ranked.sort_by_key(|&(score, i)| (std::cmp::Reverse(score), i));
    TurnDetector {
        nets: ranked
            .iter()
            .take(DETECTOR_NETS)
            .map(|&(_, i)| nets[i].clone())
            .collect(),
    }
}

/// The detector over recorded sequences: (departures detected with the right class within
/// 20 steps of the label's start, departures, detections matching none). A label running on
/// from the sequence before (the learner left its decision point meanwhile) is not counted
/// again.
pub fn replay_detections(det: &TurnDetector, seqs: &[LabelledSequence]) -> (usize, usize, usize) {
    let (mut hits, mut departures, mut falses) = (0, 0, 0);
    for seq in seqs {
        let mut watch = det.watch();
        let detections: Vec<(usize, usize)> = seq
            .iter()
            .enumerate()
            .filter_map(|(t, (x, _))| {
                det.observe(&mut watch, t, x)
                    .map(|a| (t, departure_class(a)))
            })
            .collect();
        let starts = (1..seq.len()).filter(|&t| seq[t].1 != 0 && seq[t - 1].1 != seq[t].1);
        let mut used = vec![false; detections.len()];
        for t0 in starts {
            departures += 1;
            let class = seq[t0].1;
            if let Some(j) = (0..detections.len()).find(|&j| {
                let (t, c) = detections[j];
                !used[j] && c == class && t + 2 >= t0 && t <= t0 + 20
            }) {
                used[j] = true;
                hits += 1;
            }
        }
        falses += used.iter().filter(|u| !**u).count();
    }
    (hits, departures, falses)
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
