//! A partial recurrent (Elman) network: the hidden layer's previous activations are fed back
//! as context inputs. Trained by backpropagation through time over whole sequences, as a
//! per-step softmax classifier.

use super::mlp::{TrainConfig, argmax, shuffle, softmax};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Steps per truncated-BPTT chunk.
const CHUNK: usize = 20;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Elman {
    pub inputs: usize,
    pub hidden: usize,
    pub outputs: usize,
    /// `hidden x (inputs + hidden + 1)`: input, context and bias weights.
    pub w_h: Vec<f64>,
    /// `outputs x (hidden + 1)`.
    pub w_o: Vec<f64>,
}

/// The running state of one sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct ElmanState {
    pub h: Vec<f64>,
}

impl Elman {
    pub fn new(inputs: usize, hidden: usize, outputs: usize, seed: u64) -> Elman {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let s1 = 1.0 / ((inputs + hidden) as f64).sqrt();
        let s2 = 1.0 / (hidden as f64).sqrt();
        Elman {
            inputs,
            hidden,
            outputs,
            w_h: (0..hidden * (inputs + hidden + 1))
                .map(|_| rng.random_range(-s1..s1))
                .collect(),
            w_o: (0..outputs * (hidden + 1))
                .map(|_| rng.random_range(-s2..s2))
                .collect(),
        }
    }

    pub fn start(&self) -> ElmanState {
        ElmanState {
            h: vec![0.0; self.hidden],
        }
    }

    fn hidden_step(&self, x: &[f64], prev: &[f64]) -> Vec<f64> {
        let n = self.inputs + self.hidden + 1;
        (0..self.hidden)
            .map(|j| {
                let row = &self.w_h[j * n..(j + 1) * n];
                let mut s = row[n - 1];
                for (w, v) in row.iter().zip(x.iter().chain(prev)) {
                    s += w * v;
                }
                s.tanh()
            })
            .collect()
    }

    fn output(&self, h: &[f64]) -> Vec<f64> {
        let n = self.hidden + 1;
        (0..self.outputs)
            .map(|o| {
                let row = &self.w_o[o * n..(o + 1) * n];
                row[..self.hidden]
                    .iter()
                    .zip(h)
                    .map(|(w, v)| w * v)
                    .sum::<f64>()
                    + row[n - 1]
            })
            .collect()
    }

    /// One time step: the class probabilities after input `x`.
    pub fn step(&self, state: &mut ElmanState, x: &[f64]) -> Vec<f64> {
        state.h = self.hidden_step(x, &state.h);
        softmax(&self.output(&state.h))
    }

    // Index loops read best in this gradient arithmetic.
    #[allow(clippy::needless_range_loop)]
    /// Trains on sequences of `(input, class)` steps by full backpropagation through time;
    /// steps of class `c` weigh `weights[c]` (rare events need more than their share).
    pub fn train(&mut self, data: &[Vec<(Vec<f64>, usize)>], weights: &[f64], cfg: TrainConfig) {
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let mut order: Vec<usize> = (0..data.len()).collect();
        let (ni, nh) = (self.inputs, self.hidden);
        let n = ni + nh + 1;
        for epoch in 0..cfg.epochs {
            shuffle(&mut order, &mut rng);
            let lr = cfg.lr / (1.0 + epoch as f64 * 0.05);
            for &s in &order {
                // Truncated BPTT: chunks of `CHUNK` steps, the hidden state carried over from
                // one chunk to the next without gradient, one update per chunk.
                let mut h0 = vec![0.0; nh];
                for seq in data[s].chunks(CHUNK) {
                    let mut hs = vec![h0.clone()];
                    for (x, _) in seq {
                        let h = self.hidden_step(x, hs.last().map(|v| v.as_slice()).unwrap_or(&[]));
                        hs.push(h);
                    }
                    h0 = hs.last().cloned().unwrap_or_default();
                    let mut g_wh = vec![0.0; self.w_h.len()];
                    let mut g_wo = vec![0.0; self.w_o.len()];
                    let mut carry = vec![0.0; nh];
                    for t in (0..seq.len()).rev() {
                        let (x, c) = &seq[t];
                        let h = &hs[t + 1];
                        let mut gy = softmax(&self.output(h));
                        gy[*c] -= 1.0;
                        let wt = weights.get(*c).copied().unwrap_or(1.0);
                        gy.iter_mut().for_each(|g| *g *= wt);
                        let mut gh = carry.clone();
                        for o in 0..self.outputs {
                            let row = o * (nh + 1);
                            for j in 0..nh {
                                gh[j] += self.w_o[row + j] * gy[o];
                                g_wo[row + j] += gy[o] * h[j];
                            }
                            g_wo[row + nh] += gy[o];
                        }
                        let prev = &hs[t];
                        carry = vec![0.0; nh];
                        for j in 0..nh {
                            let gz = gh[j] * (1.0 - h[j] * h[j]);
                            let row = j * n;
                            for (i, v) in x.iter().chain(prev.iter()).enumerate() {
                                g_wh[row + i] += gz * v;
                            }
                            g_wh[row + n - 1] += gz;
                            for k in 0..nh {
                                carry[k] += self.w_h[row + ni + k] * gz;
                            }
                        }
                    }
                    // Gradients clipped so that bursts of rare classes stay stable.
                    let norm = g_wh.iter().chain(&g_wo).map(|g| g * g).sum::<f64>().sqrt();
                    let k = lr * if norm > 5.0 { 5.0 / norm } else { 1.0 };
                    self.w_h
                        .iter_mut()
                        .zip(&g_wh)
                        .for_each(|(w, g)| *w -= k * g);
                    self.w_o
                        .iter_mut()
                        .zip(&g_wo)
                        .for_each(|(w, g)| *w -= k * g);
                }
            }
        }
    }

    /// The most probable class at every step of `seq`.
    pub fn classify_sequence(&self, seq: &[Vec<f64>]) -> Vec<usize> {
        let mut st = self.start();
        seq.iter().map(|x| argmax(&self.step(&mut st, x))).collect()
    }
}
