//! The light-configuration classifier: a feed-forward network on the eight ambient readings,
//! trained off-line on simulated readings taken in typical decision-point configurations
//! (a junction cell with random openings, one lamp or none, distractor lamps, pose noise).

use super::sensors::Readings;
use super::world::{SimConfig, World};
use crate::maze::{Cell, Heading, Maze};
use crate::nets::mlp::{Mlp, TrainConfig};
use crate::vocab::Sensation;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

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

/// A 7 x 7 training cell: the robot in the middle facing north; openings at random, a lamp
/// for `label` (none for `no_light`) and, sometimes, a lamp that must not count (behind, two
/// cells ahead, diagonal).
fn training_maze(label: Sensation, rng: &mut ChaCha8Rng) -> Maze {
    let n = 7;
    let mut cells = vec![Cell::Wall; n * n];
    let set = |cells: &mut Vec<Cell>, (r, c): (usize, usize), v: Cell| cells[r * n + c] = v;
    let centre = (3, 3);
    set(&mut cells, centre, Cell::Free);
    // (neighbour, the cell beyond it) for north, west, east, south.
    let arms = [
        ((2, 3), (1, 3)),
        ((3, 2), (3, 1)),
        ((3, 4), (3, 5)),
        ((4, 3), (5, 3)),
    ];
    let lamp_arm = match label {
        Sensation::LightAhead => Some(0),
        Sensation::LightLeft => Some(1),
        Sensation::LightRight => Some(2),
        Sensation::NoLight => None,
    };
    let mut open = [false; 4];
    for (k, &(near, far)) in arms.iter().enumerate() {
        let p = if k == 3 { 0.8 } else { 0.5 };
        open[k] = Some(k) != lamp_arm && rng.random_bool(p);
        if open[k] {
            set(&mut cells, near, Cell::Free);
            if rng.random_bool(0.7) {
                set(&mut cells, far, Cell::Free);
            }
        }
    }
    if let Some(k) = lamp_arm {
        set(&mut cells, arms[k].0, Cell::Lamp);
    }
    // Distractors the grid does not count as this cell's sensation.
    if rng.random_bool(0.3) {
        let choice = rng.random_range(0..3);
        match choice {
            0 if !open[3] => set(&mut cells, arms[3].0, Cell::Lamp),
            1 if open[0] && cells[3 + n] == Cell::Wall => set(&mut cells, (1, 3), Cell::Lamp),
            _ => {
                let diag = [(2, 2), (2, 4)][rng.random_range(0..2)];
                if open[0] || open[1] || open[2] {
                    set(&mut cells, diag, Cell::Lamp);
                }
            }
        }
    }
    Maze {
        name: "light-training".into(),
        cell_mm: 150.0,
        heading: Heading::North,
        rows: n,
        cols: n,
        cells,
        start: centre,
        goals: vec![centre],
    }
}

/// `n` labelled noisy readings (features, sensation index) from stream `seed`.
pub fn light_samples(n: usize, seed: u64, config: &SimConfig) -> Vec<(Vec<f64>, usize)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let label = Sensation::ALL[i % 4];
        let m = training_maze(label, &mut rng);
        let (x, y) = m.centre(m.start);
        // The follower perceives at the start from behind the teacher, and at the goal it
        // stops behind the teacher: lamps ahead (and none) are seen from up to 105 mm back.
        let back = match label {
            Sensation::LightAhead | Sensation::NoLight => -105.0,
            _ => -45.0,
        };
        let along = rng.random_range(back..12.0);
        let across = rng.random_range(-8.0..8.0);
        let turn: f64 = rng.random_range(-6.0f64..6.0).to_radians();
        let mut w = World::new(m, config.clone());
        let id = w.add_robot(
            x + across,
            y + along,
            Heading::North.angle() + turn,
            rng.random(),
        );
        out.push((light_features(&w.read(id)), label.index()));
    }
    out
}

/// Trains the classifier; returns it with its accuracy on held-out noisy readings.
pub fn train_light(seed: u64, config: &SimConfig) -> (LightClassifier, f64) {
    let train = light_samples(4000, seed.wrapping_mul(3).wrapping_add(11), config);
    let test = light_samples(2000, seed.wrapping_mul(3).wrapping_add(12), config);
    let mut net = Mlp::new(&[8, 12, 4], seed.wrapping_add(13));
    net.train_classifier(
        &train,
        TrainConfig {
            epochs: 30,
            lr: 0.05,
            seed: seed.wrapping_add(14),
        },
    );
    let acc = net.accuracy(&test);
    (LightClassifier { net }, acc)
}
