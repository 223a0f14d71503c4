//! The learner's teacher-turn detector (the paper's "partial recurrent network"): a few Elman
//! networks read the learner's own proximity readings and wheels step by step and give the
//! probability that the teacher is moving off straight, to the left or to the right; a
//! departure counts when one class stays confident for a few steps.

use super::sensors::{Readings, log_proximity};
use serde::{Deserialize, Serialize};
use tth_maze::vocab::Action;
use tth_nets::elman::{Elman, ElmanState, Input};

/// Inputs of the detector's networks.
pub const TURN_INPUTS: usize = 12;
/// The detector's classes: nothing, or the teacher moving off straight, left, right.
pub const TURN_CLASSES: usize = 4;

/// A departure is detected when its class's probability, averaged over the last
/// `CONFIRM_STEPS` steps, reaches `CONFIDENT`: single noisy readings make short spikes, a
/// teacher moving off does not.
const CONFIDENT: f64 = 0.8;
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

/// The front sensors (45 degrees left to 45 right): the only ones that see a teacher ahead.
/// The side and rear sensors see walls only, and what is beside or behind the learner says
/// nothing about what the teacher does.
const FRONT: [usize; 4] = [1, 2, 3, 4];
/// The longer of the two intervals over which the readings' change is seen, control steps.
const SPAN: usize = 5;

/// The detector's inputs, step by step: the four front readings on a log scale (a body's
/// distance is about linear in them), how they changed over the last step and over the last
/// `SPAN` steps (a body moving away, or off to one side), and the learner's own wheels.
#[derive(Debug, Clone, Default)]
pub struct TurnFeatures {
    /// The last `SPAN` steps' log readings, the newest last.
    history: std::collections::VecDeque<[f64; 4]>,
}

impl TurnFeatures {
    /// The inputs for readings `r` with the learner's wheel commands `left`, `right`.
    pub fn next(&mut self, r: &Readings) -> Vec<f64> {
        let now = FRONT.map(|k| log_proximity(r.proximity[k]));
        let last = self.history.back().copied().unwrap_or(now);
        let first = self.history.front().copied().unwrap_or(now);
        let mut f = Vec::with_capacity(TURN_INPUTS);
        f.extend(now);
        f.extend((0..4).map(|k| 4.0 * (now[k] - last[k])));
        f.extend((0..4).map(|k| now[k] - first[k]));
        if self.history.len() == SPAN {
            self.history.pop_front();
        }
        self.history.push_back(now);
        f
    }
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
    /// The last `CONFIRM_STEPS` steps' probabilities, the newest last.
    recent: std::collections::VecDeque<Vec<f64>>,
    /// A class was confident at the last step (a detection takes a fresh crossing).
    confident: bool,
    quiet_until: usize,
}

impl TurnDetector {
    /// A fresh watch: the networks' hidden states at zero.
    pub fn watch(&self) -> Watch {
        Watch {
            states: self.nets.iter().map(|n| n.start()).collect(),
            probabilities: vec![0.0; TURN_CLASSES],
            recent: std::collections::VecDeque::with_capacity(CONFIRM_STEPS),
            confident: false,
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
        self.probabilities(watch, x);
        if watch.recent.len() == CONFIRM_STEPS {
            watch.recent.pop_front();
        }
        watch.recent.push_back(watch.probabilities.clone());
        let n = watch.recent.len() as f64;
        let mean = |c: usize| watch.recent.iter().map(|p| p[c]).sum::<f64>() / n;
        let class = (1..TURN_CLASSES).find(|&c| mean(c) >= CONFIDENT);
        let fresh = !watch.confident;
        watch.confident = class.is_some();
        let class = class?;
        if !fresh || step < watch.quiet_until {
            return None;
        }
        watch.quiet_until = step + REFRACTORY_STEPS;
        class_action(class)
    }
}
