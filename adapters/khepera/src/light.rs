//! The light-configuration classifier: a feed-forward network on the eight ambient readings,
//! trained off-line on readings taken in generated mazes about the poses where a follower
//! perceived the light at its decision points: near the middle of a decision cell, and behind
//! the start's and the goal's middle, where it stood behind the teacher.

use super::sensors::Readings;
use super::streams::LIGHT_DRAWS;
use super::world::{SimConfig, World};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_maze::Maze;
use tth_maze::vocab::Sensation;
use tth_nets::mlp::Mlp;

/// The trained classifier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LightClassifier {
    pub net: Mlp,
}

/// The network's inputs: how much light each sensor sees, scaled to about 0..1.
pub fn light_features(r: &Readings) -> Vec<f64> {
    r.ambient.iter().map(|a| (500.0 - a) / 450.0).collect()
}

impl LightClassifier {
    pub fn classify(&self, r: &Readings) -> Sensation {
        Sensation::from_index(self.net.classify(&light_features(r))).unwrap_or(Sensation::NoLight)
    }
}

/// Where a learner stood when it perceived the light at one of its decision points, and the
/// grid's sensation there (ground truth: for training data and evaluation only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightPose {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub sensation: Sensation,
}

/// How far samples are drawn from the poses they are taken about: along and across the
/// robot's heading (mm) and in heading (degrees).
const JITTER_MM: f64 = 5.0;
const JITTER_DEG: f64 = 3.0;

/// `per_class` labelled noisy readings (features, sensation index) of each sensation, from
/// stream [`LIGHT_DRAWS`] of `seed`: each about a pose, drawn at random among those of its sensation, of the
/// mazes in `sources`. A sensation no pose has is left out.
pub fn light_samples(
    sources: &[(Maze, Vec<LightPose>)],
    per_class: usize,
    seed: u64,
    config: &SimConfig,
) -> Vec<(Vec<f64>, usize)> {
    let mut rng = tth_core::rng::stream(seed, LIGHT_DRAWS);
    let mut worlds: Vec<World> = Vec::with_capacity(sources.len());
    let mut by_class: [Vec<(usize, LightPose)>; 4] = Default::default();
    for (m, poses) in sources {
        let mut w = World::new(m.clone(), config.clone());
        w.add_robot(0.0, 0.0, 0.0, rng.random());
        for p in poses {
            by_class[p.sensation.index()].push((worlds.len(), *p));
        }
        worlds.push(w);
    }
    let radius = config.preset.radius_mm;
    let mut out = Vec::with_capacity(4 * per_class);
    for _ in 0..per_class {
        for (label, poses) in by_class.iter().enumerate() {
            if poses.is_empty() {
                continue;
            }
            let (wi, p) = poses[rng.random_range(0..poses.len())];
            let w = &mut worlds[wi];
            // A pose the robot's body fits in, the pose itself if none nearby does.
            for attempt in 0..20 {
                let k = if attempt < 19 { 1.0 } else { 0.0 };
                let along = k * rng.random_range(-JITTER_MM..JITTER_MM);
                let across = k * rng.random_range(-JITTER_MM..JITTER_MM);
                let turn = k * rng.random_range(-JITTER_DEG..JITTER_DEG).to_radians();
                let (s, c) = p.theta.sin_cos();
                let r = &mut w.robots[0];
                r.x = p.x + along * c - across * s;
                r.y = p.y + along * s + across * c;
                r.theta = p.theta + turn;
                let (x, y) = (r.x, r.y);
                let on_floor = w
                    .maze
                    .cell_at(x, y)
                    .is_some_and(|c| w.maze.cell(c).is_free());
                if on_floor && w.wall_distance(0) > radius {
                    break;
                }
            }
            out.push((light_features(&w.read(0)), label));
        }
    }
    out
}
