//! The learner's teacher-turn detector (the paper's "partial recurrent network"): a few Elman
//! networks read the learner's own proximity readings and wheels step by step and give the
//! probability that the teacher is moving off straight, to the left or to the right; a
//! departure counts when one class stays confident for a few steps.

use super::sensors::Readings;
use crate::nets::elman::{Elman, ElmanState, Input};
use crate::nets::mlp::argmax;
use crate::vocab::Action;
use serde::{Deserialize, Serialize};

/// Inputs of the detector's networks.
pub const TURN_INPUTS: usize = 15;
/// The detector's classes: nothing, or the teacher moving off straight, left, right.
pub const TURN_CLASSES: usize = 4;

/// A class probability at or above this is confident.
const CONFIDENT: f64 = 0.8;
/// Confident steps in a row that make a detection: single noisy readings make short spikes,
/// a teacher moving off does not.
const CONFIRM_STEPS: usize = 3;
/// Steps after a detection in which no other is taken (one departure, one detection).
const REFRACTORY_STEPS: usize = 25;

/// The detector's class of a teacher's departure.
pub fn departure_class(a: Action) -> usize {
    match a {
        Action::MoveForward => 1,
        Action::TurnLeft => 2,
        Action::TurnRight => 3,
        Action::Stop => 0,
    }
}

/// The departure a class stands for (`None` for class 0, nothing happening).
pub fn class_action(c: usize) -> Option<Action> {
    match c {
        1 => Some(Action::MoveForward),
        2 => Some(Action::TurnLeft),
        3 => Some(Action::TurnRight),
        _ => None,
    }
}

/// The detector's inputs: the eight proximity readings, how much the left and right halves of
/// the front see and how that changed since the previous step (a body leaving to one side),
/// and the learner's own wheels.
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

/// The trained detector: Elman networks from different initial weights, their class
/// probabilities averaged (one network alone varies a lot with its seed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurnDetector {
    pub nets: Vec<Elman>,
}

/// The detector's running state along one stretch of following.
#[derive(Debug, Clone)]
pub struct Watch {
    states: Vec<ElmanState>,
    probabilities: Vec<f64>,
    last_class: usize,
    run: usize,
    quiet_until: usize,
}

impl TurnDetector {
    /// A fresh watch: the networks' hidden states at zero.
    pub fn watch(&self) -> Watch {
        Watch {
            states: self.nets.iter().map(|n| n.start()).collect(),
            probabilities: vec![0.0; TURN_CLASSES],
            last_class: 0,
            run: 0,
            quiet_until: 0,
        }
    }

    /// Starts a new stretch (the learner left a decision point): the networks forget, the
    /// debouncing and the refractory time go on.
    pub fn restart(&self, watch: &mut Watch) {
        for (n, st) in self.nets.iter().zip(watch.states.iter_mut()) {
            *st = n.start();
        }
    }

    /// The averaged class probabilities after the inputs `x`.
    pub fn probabilities<'w>(&self, watch: &'w mut Watch, x: &[f64]) -> &'w [f64] {
        watch.probabilities.fill(0.0);
        let share = 1.0 / self.nets.len().max(1) as f64;
        for (n, st) in self.nets.iter().zip(watch.states.iter_mut()) {
            for (a, b) in watch
                .probabilities
                .iter_mut()
                .zip(n.step(st, Input::Dense(x)))
            {
                *a += b * share;
            }
        }
        &watch.probabilities
    }

    /// One control step `step` with inputs `x`: the teacher's departure, when one is detected.
    pub fn observe(&self, watch: &mut Watch, step: usize, x: &[f64]) -> Option<Action> {
        let p = self.probabilities(watch, x);
        let best = argmax(p);
        let class = if best != 0 && p[best] >= CONFIDENT {
            best
        } else {
            0
        };
        watch.run = if class == watch.last_class {
            watch.run + 1
        } else {
            1
        };
        watch.last_class = class;
        let detected = class != 0 && watch.run == CONFIRM_STEPS && step >= watch.quiet_until;
        if detected {
            watch.quiet_until = step + REFRACTORY_STEPS;
        }
        detected.then(|| class_action(class)).flatten()
    }
}
