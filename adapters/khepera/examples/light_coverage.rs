//! Why a training seed's light classifier misses its held-out criterion (at least 99 % of the
//! held-out readings): per training seed, the held-out accuracy `train_light` reports, then
//! every held-out pose whose readings it misreads, with the lamps near it in the robot's frame
//! (mm ahead, mm to the left), and the training poses with a lamp to one side by how far ahead
//! of them it is. Also a variant, labelled as one and not the protocol: every training pose
//! sampled too from the follower's set distance behind it (where a follower stands behind the
//! teacher at the start and the goal), trained the same way.
//!
//! `cargo run --release -p tth-khepera --example light_coverage -- 1 2 3 4 5 6 7 8 9 10`
//! (seeds 1-5 to choose a change of the protocol on, 6-10 to report it on).

use tth_core::rng::seeds;
use tth_khepera::SimConfig;
use tth_khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_khepera::light::{LightClassifier, LightPose, light_samples};
use tth_khepera::streams::perception as streams;
use tth_khepera::training::{FollowData, train_light};
use tth_khepera::training::{LightSources, MazeSet, collect_follow_data, perception_mazes};
use tth_khepera::world::lamps;
use tth_maze::Maze;

/// Readings drawn about each held-out pose to judge it alone.
const PER_POSE: usize = 40;

/// The lamps within 300 mm of `p`: (ahead, to the left) in the robot's frame.
fn lamps_near(m: &Maze, p: &LightPose) -> Vec<(f64, f64)> {
    let (s, c) = p.theta.sin_cos();
    lamps(m)
        .iter()
        .map(|l| {
            (
                (l.x - p.x) * c + (l.y - p.y) * s,
                (l.y - p.y) * c - (l.x - p.x) * s,
            )
        })
        .filter(|(a, b)| a.hypot(*b) < 300.0)
        .collect()
}

/// The held-out poses as `train_senses` collects them: the oracle follower on the test mazes.
fn test_poses(
    seed: u64,
    data: &FollowData,
    sim: &SimConfig,
    cfg: &ImitationConfig,
) -> LightSources {
    let oracle = Sensing::Oracle {
        distance: Some(&data.distance),
    };
    perception_mazes(MazeSet::Test, seed)
        .iter()
        .zip(seeds(seed, streams::TEST_POSE_RUNS))
        .filter_map(|(m, s)| {
            run_imitation(m, sim, cfg, oracle, s, true).map(|r| (m.clone(), r.light_poses))
        })
        .collect()
}

/// Every pose of `sources`, and the same pose `back` mm behind it.
fn with_behind(sources: &LightSources, back: f64) -> LightSources {
    let shifted = |p: &LightPose| LightPose {
        x: p.x - back * p.theta.cos(),
        y: p.y - back * p.theta.sin(),
        ..*p
    };
    let both = |ps: &Vec<LightPose>| ps.iter().flat_map(|p| [*p, shifted(p)]).collect();
    sources
        .iter()
        .map(|(m, ps)| (m.clone(), both(ps)))
        .collect()
}

/// The held-out poses `light` misreads: (maze, pose, readings wrong of [`PER_POSE`]).
fn misread(
    light: &LightClassifier,
    test: &LightSources,
    seed: u64,
    sim: &SimConfig,
) -> Vec<String> {
    let mut out = Vec::new();
    let poses = test
        .iter()
        .flat_map(|(m, ps)| ps.iter().map(move |p| (m, p)));
    for ((m, p), s) in poses.zip(seeds(seed, streams::LIGHT_TEST_SAMPLES)) {
        let one = [(m.clone(), vec![*p])];
        let wrong = light_samples(&one, PER_POSE, s, sim)
            .iter()
            .filter(|(x, label)| light.net.classify(x) != *label)
            .count();
        if wrong > 0 {
            let near: Vec<String> = lamps_near(m, p)
                .iter()
                .map(|(a, b)| format!("({a:.0}, {b:.0})"))
                .collect();
            out.push(format!(
                "{} {:?}: {wrong} of {PER_POSE} misread; lamps {}",
                m.name,
                p.sensation,
                near.join(" ")
            ));
        }
    }
    out
}

fn main() {
    let seeds_asked: Vec<u64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a training seed"))
        .collect();
    let sim = SimConfig::with_noise(true);
    let cfg = ImitationConfig::default();
    for seed in seeds_asked {
        let data = collect_follow_data(seed, &sim, &cfg);
        let test = test_poses(seed, &data, &sim, &cfg);
        let (light, held_out) = train_light(&data.light, &test, seed, &sim);
        let behind = with_behind(&data.light, cfg.follow.set_distance);
        let (_, variant) = train_light(&behind, &test, seed, &sim);
        println!(
            "training seed {seed}: held-out light {:.2} % (variant with the poses behind: {:.2} %)",
            100.0 * held_out,
            100.0 * variant
        );
        for line in misread(&light, &test, seed, &sim) {
            println!("  {line}");
        }
        let mut ahead = [0usize; 3];
        for (m, ps) in &data.light {
            for p in ps.iter().filter(|p| [1, 2].contains(&p.sensation.index())) {
                // The nearest lamp's distance ahead of the pose.
                let near = lamps_near(m, p);
                let nearest = near
                    .iter()
                    .min_by(|a, b| a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1)));
                let a = nearest.map_or(f64::MAX, |l| l.0.abs());
                ahead[if a < 30.0 {
                    0
                } else if a < 60.0 {
                    1
                } else {
                    2
                }] += 1;
            }
        }
        println!(
            "  training poses with a lamp to one side, the nearest lamp under 30 / 30-60 / over 60 mm ahead or behind: {ahead:?}"
        );
    }
}
