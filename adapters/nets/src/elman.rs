//! The project's one Elman network (Elman 1990): a tanh hidden layer fed back to itself as
//! context, softmax outputs, trained on the cross entropy by back-propagation through time.
//!
//! Two users share it: the robot's turn detector (real-valued readings in, a class per step
//! out, trained here by [`Elman::train_classifier`]) and Ring's sequence baseline (one-hot
//! symbols in, the next symbol out, `sequences::elman`). A one-hot input is given as its
//! index ([`Input::Symbol`]) so that a step costs one weight per hidden unit, not a column.

use super::mlp::{TrainConfig, argmax, shuffle};
use crate::streams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;

/// The sizes of a network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shape {
    pub inputs: usize,
    /// Hidden (and context) units.
    pub hidden: usize,
    pub outputs: usize,
}

impl Shape {
    /// Where each parameter block lives in the flat parameter vector (row-major matrices):
    /// input weights, context weights, hidden biases, output weights, output biases.
    fn w_xh(&self, i: usize, j: usize) -> usize {
        i * self.inputs + j
    }
    fn w_hh(&self, i: usize, k: usize) -> usize {
        self.hidden * self.inputs + i * self.hidden + k
    }
    fn b_h(&self, i: usize) -> usize {
        self.hidden * (self.inputs + self.hidden) + i
    }
    fn w_hy(&self, o: usize, i: usize) -> usize {
        self.hidden * (self.inputs + self.hidden + 1) + o * self.hidden + i
    }
    fn b_y(&self, o: usize) -> usize {
        self.hidden * (self.inputs + self.hidden + 1) + self.outputs * self.hidden + o
    }
    /// The number of parameters.
    pub fn parameters(&self) -> usize {
        self.b_y(self.outputs)
    }
}

/// One step's input: a one-hot symbol by its index, or a real vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Input<'a> {
    Symbol(usize),
    Dense(&'a [f64]),
}

/// An Elman network's weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Elman {
    pub shape: Shape,
    pub params: Vec<f64>,
}

/// The running state of one sequence: the hidden layer before and after the current step, and
/// the output probabilities.
#[derive(Debug, Clone, PartialEq)]
pub struct ElmanState {
    pub h_prev: Vec<f64>,
    pub h: Vec<f64>,
    pub y: Vec<f64>,
}

/// What one recorded step's input was: a symbol, or where its vector starts in the trace.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Recorded {
    Symbol(usize),
    Dense(usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Record {
    input: Recorded,
    target: usize,
    /// The step's error counts this much (rare classes may need more than their share).
    weight: f64,
    /// The step before was recorded too: the gradient flows back into it.
    continues: bool,
}

/// The recorded steps of a stretch of sequence, for the backward pass.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    records: Vec<Record>,
    dense: Vec<f64>,
    /// Per record: hidden state before, hidden state after, output probabilities.
    prev: Vec<f64>,
    h: Vec<f64>,
    y: Vec<f64>,
}

impl Trace {
    /// Records the step just taken from `state`, with its target class.
    pub fn push(
        &mut self,
        input: Input<'_>,
        target: usize,
        weight: f64,
        continues: bool,
        state: &ElmanState,
    ) {
        let input = match input {
            Input::Symbol(s) => Recorded::Symbol(s),
            Input::Dense(x) => {
                self.dense.extend_from_slice(x);
                Recorded::Dense(self.dense.len() - x.len())
            }
        };
        self.records.push(Record {
            input,
            target,
            weight,
            continues,
        });
        self.prev.extend_from_slice(&state.h_prev);
        self.h.extend_from_slice(&state.h);
        self.y.extend_from_slice(&state.y);
    }

    pub fn clear(&mut self) {
        self.records.clear();
        self.dense.clear();
        self.prev.clear();
        self.h.clear();
        self.y.clear();
    }

    pub fn is_empty(&self) -> bool {
        self.records.is_empty()
    }

    /// Whether each recorded step continues the one before (the gradient flows into it).
    pub fn continuations(&self) -> Vec<bool> {
        self.records.iter().map(|r| r.continues).collect()
    }
}

/// Steps per truncated-BPTT chunk in [`Elman::train_classifier`].
const CHUNK: usize = 20;

impl Elman {
    /// A network with every weight uniform in `[-init_range, init_range]`, drawn from `rng`.
    pub fn new(shape: Shape, init_range: f64, rng: &mut ChaCha8Rng) -> Elman {
        let r = init_range;
        let params = (0..shape.parameters())
            .map(|_| {
                if r > 0.0 {
                    rng.random_range(-r..=r)
                } else {
                    0.0
                }
            })
            .collect();
        Elman { shape, params }
    }

    /// A zero hidden state.
    pub fn start(&self) -> ElmanState {
        ElmanState {
            h_prev: vec![0.0; self.shape.hidden],
            h: vec![0.0; self.shape.hidden],
            y: vec![0.0; self.shape.outputs],
        }
    }

    /// One step from `state`: the hidden state moves on and the output probabilities are
    /// returned.
    pub fn step<'s>(&self, state: &'s mut ElmanState, input: Input<'_>) -> &'s [f64] {
        std::mem::swap(&mut state.h_prev, &mut state.h);
        self.forward(input, &state.h_prev, &mut state.h, &mut state.y);
        &state.y
    }

    /// One forward step from `h_prev` on `input`, into `h` and `y`.
    pub fn forward(&self, input: Input<'_>, h_prev: &[f64], h: &mut [f64], y: &mut [f64]) {
        let (l, p) = (self.shape, &self.params);
        for (i, hi) in h.iter_mut().enumerate() {
            let mut z = p[l.b_h(i)];
            match input {
                Input::Symbol(s) => z += p[l.w_xh(i, s)],
                Input::Dense(x) => {
                    for (j, &xj) in x.iter().enumerate() {
                        z += p[l.w_xh(i, j)] * xj;
                    }
                }
            }
            for (k, &hk) in h_prev.iter().enumerate() {
                z += p[l.w_hh(i, k)] * hk;
            }
            *hi = z.tanh();
        }
        let mut max = f64::NEG_INFINITY;
        for (o, yo) in y.iter_mut().enumerate() {
            let mut z = p[l.b_y(o)];
            for (i, &hi) in h.iter().enumerate() {
                z += p[l.w_hy(o, i)] * hi;
            }
            *yo = z;
            max = max.max(z);
        }
        let mut sum = 0.0;
        for yo in y.iter_mut() {
            *yo = (*yo - max).exp();
            sum += *yo;
        }
        for yo in y.iter_mut() {
            *yo /= sum;
        }
    }

    /// The gradient of the weighted cross entropy of the recorded steps, into `grad`. With
    /// `through_time` off each step's error stops at the context units, which then hold a
    /// constant copy of the previous hidden state: Elman's (1990) original copy-back training.
    // Index loops: the same index runs over several blocks of the flat parameter vector.
    #[allow(clippy::needless_range_loop)]
    pub fn backward(&self, trace: &Trace, through_time: bool, grad: &mut [f64]) {
        let l = self.shape;
        let (n, h) = (l.outputs, l.hidden);
        let p = &self.params;
        grad.fill(0.0);
        let mut dh_next = vec![0.0; h];
        let mut dz = vec![0.0; h];
        for t in (0..trace.records.len()).rev() {
            let rec = &trace.records[t];
            let ht = &trace.h[t * h..(t + 1) * h];
            let hp = &trace.prev[t * h..(t + 1) * h];
            let yt = &trace.y[t * n..(t + 1) * n];
            let mut dh = dh_next.clone();
            for o in 0..n {
                let dy = (yt[o] - f64::from(u8::from(o == rec.target))) * rec.weight;
                grad[l.b_y(o)] += dy;
                for i in 0..h {
                    grad[l.w_hy(o, i)] += dy * ht[i];
                    dh[i] += p[l.w_hy(o, i)] * dy;
                }
            }
            for i in 0..h {
                dz[i] = dh[i] * (1.0 - ht[i] * ht[i]);
                grad[l.b_h(i)] += dz[i];
                match rec.input {
                    Recorded::Symbol(s) => grad[l.w_xh(i, s)] += dz[i],
                    Recorded::Dense(at) => {
                        for (j, xj) in trace.dense[at..at + l.inputs].iter().enumerate() {
                            grad[l.w_xh(i, j)] += dz[i] * xj;
                        }
                    }
                }
                for k in 0..h {
                    grad[l.w_hh(i, k)] += dz[i] * hp[k];
                }
            }
            dh_next.fill(0.0);
            if rec.continues && through_time {
                for i in 0..h {
                    for k in 0..h {
                        dh_next[k] += p[l.w_hh(i, k)] * dz[i];
                    }
                }
            }
        }
    }

    /// `params -= rate * grad`; whether every weight is still finite.
    pub fn descend(&mut self, grad: &[f64], rate: f64) -> bool {
        let mut finite = true;
        for (p, g) in self.params.iter_mut().zip(grad) {
            *p -= rate * g;
            finite &= p.is_finite();
        }
        finite
    }

    /// Trains a per-step classifier on sequences of `(input, class)` steps; steps of class `c`
    /// weigh `weights[c]`. Truncated back-propagation through time: chunks of 20 steps, the
    /// hidden state carried from one chunk to the next without gradient, one update per
    /// chunk, the gradient's norm clipped to 5 so that bursts of rare classes stay stable,
    /// and the rate decaying as `lr / (1 + 0.05 epoch)`.
    pub fn train_classifier(
        &mut self,
        data: &[Vec<(Vec<f64>, usize)>],
        weights: &[f64],
        cfg: TrainConfig,
    ) {
        let mut rng = stream(cfg.seed, streams::SHUFFLE);
        let mut order: Vec<usize> = (0..data.len()).collect();
        let mut trace = Trace::default();
        let mut grad = vec![0.0; self.params.len()];
        for epoch in 0..cfg.epochs {
            shuffle(&mut order, &mut rng);
            let lr = cfg.lr / (1.0 + epoch as f64 * 0.05);
            for &s in &order {
                let mut state = self.start();
                for chunk in data[s].chunks(CHUNK) {
                    trace.clear();
                    for (t, (x, c)) in chunk.iter().enumerate() {
                        self.step(&mut state, Input::Dense(x));
                        let w = weights.get(*c).copied().unwrap_or(1.0);
                        trace.push(Input::Dense(x), *c, w, t > 0, &state);
                    }
                    self.backward(&trace, true, &mut grad);
                    let norm = grad.iter().map(|g| g * g).sum::<f64>().sqrt();
                    let k = lr * if norm > 5.0 { 5.0 / norm } else { 1.0 };
                    self.descend(&grad, k);
                }
            }
        }
    }

    /// The most probable class at every step of `seq`.
    pub fn classify_sequence(&self, seq: &[Vec<f64>]) -> Vec<usize> {
        let mut st = self.start();
        seq.iter()
            .map(|x| argmax(self.step(&mut st, Input::Dense(x))))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The summed weighted cross entropy of `steps` from a zero hidden state.
    fn loss(net: &Elman, steps: &[(Input<'_>, usize, f64)]) -> f64 {
        let mut st = net.start();
        steps
            .iter()
            .map(|(x, target, w)| -w * net.step(&mut st, *x)[*target].ln())
            .sum()
    }

    /// The backward pass against central finite differences, every weight, for one-hot and
    /// real-valued inputs.
    #[test]
    // The weight index runs over the parameters and the gradient alike.
    #[allow(clippy::needless_range_loop)]
    fn bptt_matches_finite_differences() {
        let shape = Shape {
            inputs: 5,
            hidden: 4,
            outputs: 5,
        };
        let xs: Vec<Vec<f64>> = (0..6)
            .map(|t| (0..5).map(|j| ((t * 5 + j) as f64 * 0.7).sin()).collect())
            .collect();
        let symbols = [0, 3, 1, 1, 4, 2];
        let targets = [3, 1, 1, 4, 2, 0];
        let dense: Vec<(Input, usize, f64)> = xs
            .iter()
            .zip(targets)
            .enumerate()
            .map(|(t, (x, c))| (Input::Dense(x), c, 1.0 + t as f64 * 0.5))
            .collect();
        let onehot: Vec<(Input, usize, f64)> = symbols
            .iter()
            .zip(targets)
            .map(|(s, c)| (Input::Symbol(*s), c, 1.0))
            .collect();
        for steps in [dense, onehot] {
            let mut net = Elman::new(shape, 0.8, &mut stream(9, streams::INIT));
            let mut st = net.start();
            let mut trace = Trace::default();
            for (t, (x, c, w)) in steps.iter().enumerate() {
                net.step(&mut st, *x);
                trace.push(*x, *c, *w, t > 0, &st);
            }
            let mut grad = vec![0.0; net.params.len()];
            net.backward(&trace, true, &mut grad);
            let eps = 1e-6;
            let mut worst: f64 = 0.0;
            for p in 0..net.params.len() {
                let keep = net.params[p];
                net.params[p] = keep + eps;
                let up = loss(&net, &steps);
                net.params[p] = keep - eps;
                let down = loss(&net, &steps);
                net.params[p] = keep;
                worst = worst.max(((up - down) / (2.0 * eps) - grad[p]).abs());
            }
            assert!(worst < 1e-7, "largest gradient error {worst}");
            assert!(grad.iter().any(|g| g.abs() > 1e-3), "a real gradient");
        }
    }
}
