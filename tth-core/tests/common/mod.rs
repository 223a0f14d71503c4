//! The paper's Fig. 2 data, shared by the engine's integration tests.
// Each test crate uses its own subset of these.
#![allow(dead_code)]

use tth_core::{Dataset, Step};

/// The seven significant events of the Fig. 1 maze as (sensation, teacher's action) unit
/// indices. Inputs: no_light, light_right, light_left, light_ahead. Outputs: move_forward,
/// turn_left, turn_right, stop.
pub const EVENTS: [(usize, usize); 7] = [(0, 0), (2, 2), (0, 2), (2, 2), (1, 1), (0, 1), (3, 3)];

/// A one-hot vector of four components.
pub fn one_hot(i: usize) -> Vec<f64> {
    let mut v = vec![0.0; 4];
    v[i] = 1.0;
    v
}

/// The events as one sequence with one-hot inputs and targets.
pub fn fig2_data() -> Dataset {
    Dataset {
        inputs: 4,
        outputs: 4,
        sequences: vec![
            EVENTS
                .iter()
                .map(|&(s, a)| Step {
                    input: one_hot(s),
                    target: Some(one_hot(a)),
                })
                .collect(),
        ],
    }
}
