//! A small feed-forward network: tanh hidden layers, linear outputs; trained by stochastic
//! backpropagation, as a softmax classifier (cross-entropy) or a regressor (squared error).

use crate::streams;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;

/// One dense layer: `out x (inp + 1)` weights, the last column the bias.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Layer {
    pub inp: usize,
    pub out: usize,
    pub w: Vec<f64>,
}

impl Layer {
    pub fn new(inp: usize, out: usize, rng: &mut ChaCha8Rng) -> Layer {
        let scale = 1.0 / (inp as f64).sqrt();
        Layer {
            inp,
            out,
            w: (0..out * (inp + 1))
                .map(|_| rng.random_range(-scale..scale))
                .collect(),
        }
    }

    pub fn forward(&self, x: &[f64], y: &mut Vec<f64>) {
        y.clear();
        for o in 0..self.out {
            let row = &self.w[o * (self.inp + 1)..(o + 1) * (self.inp + 1)];
            let s: f64 = row[..self.inp].iter().zip(x).map(|(w, v)| w * v).sum();
            y.push(s + row[self.inp]);
        }
    }

    // Index loops read best in this gradient arithmetic.
    #[allow(clippy::needless_range_loop)]
    /// Adds `-lr * grad` for output gradient `g` and input `x`; returns the input gradient.
    pub fn backward(&mut self, x: &[f64], g: &[f64], lr: f64) -> Vec<f64> {
        let mut gx = vec![0.0; self.inp];
        for o in 0..self.out {
            let row = &mut self.w[o * (self.inp + 1)..(o + 1) * (self.inp + 1)];
            for i in 0..self.inp {
                gx[i] += row[i] * g[o];
                row[i] -= lr * g[o] * x[i];
            }
            row[self.inp] -= lr * g[o];
        }
        gx
    }
}

/// A feed-forward network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mlp {
    pub layers: Vec<Layer>,
}

/// How to train.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainConfig {
    pub epochs: usize,
    pub lr: f64,
    /// The network's seed: the samples' order is drawn from its stream [`streams::SHUFFLE`].
    pub seed: u64,
}

impl Mlp {
    /// Layer sizes `[inputs, hidden..., outputs]`, weights from stream [`streams::INIT`] of
    /// `seed`.
    pub fn new(sizes: &[usize], seed: u64) -> Mlp {
        let mut rng = stream(seed, streams::INIT);
        Mlp {
            layers: sizes
                .windows(2)
                .map(|s| Layer::new(s[0], s[1], &mut rng))
                .collect(),
        }
    }

    /// Every layer's activations, the input first, the (linear) output last.
    fn activations(&self, x: &[f64]) -> Vec<Vec<f64>> {
        let mut acts = vec![x.to_vec()];
        for (k, layer) in self.layers.iter().enumerate() {
            let mut y = Vec::with_capacity(layer.out);
            layer.forward(acts.last().map(|v| v.as_slice()).unwrap_or(&[]), &mut y);
            if k + 1 < self.layers.len() {
                y.iter_mut().for_each(|v| *v = v.tanh());
            }
            acts.push(y);
        }
        acts
    }

    /// The network's (linear) outputs.
    pub fn forward(&self, x: &[f64]) -> Vec<f64> {
        self.activations(x).pop().unwrap_or_default()
    }

    /// The class with the largest output.
    pub fn classify(&self, x: &[f64]) -> usize {
        argmax(&self.forward(x))
    }

    /// One backpropagation step from the output gradient `g`.
    fn learn(&mut self, x: &[f64], grad: impl Fn(&[f64]) -> Vec<f64>, lr: f64) {
        let acts = self.activations(x);
        let mut g = grad(&acts[acts.len() - 1]);
        for k in (0..self.layers.len()).rev() {
            let gx = self.layers[k].backward(&acts[k], &g, lr);
            if k > 0 {
                g = gx
                    .iter()
                    .zip(&acts[k])
                    .map(|(g, a)| g * (1.0 - a * a))
                    .collect();
            }
        }
    }

    /// Stochastic gradient descent over `data` in a shuffled order each epoch, the rate
    /// decaying as `lr / (1 + 0.1 epoch)`; `grad` gives the output gradient of a sample.
    fn fit<T>(
        &mut self,
        data: &[(Vec<f64>, T)],
        cfg: TrainConfig,
        grad: impl Fn(&[f64], &T) -> Vec<f64>,
    ) {
        let mut rng = stream(cfg.seed, streams::SHUFFLE);
        let mut order: Vec<usize> = (0..data.len()).collect();
        for epoch in 0..cfg.epochs {
            shuffle(&mut order, &mut rng);
            let lr = cfg.lr / (1.0 + epoch as f64 * 0.1);
            for &i in &order {
                let (x, target) = &data[i];
                self.learn(x, |y| grad(y, target), lr);
            }
        }
    }

    /// Trains a softmax classifier on `(input, class)` pairs (cross entropy).
    pub fn train_classifier(&mut self, data: &[(Vec<f64>, usize)], cfg: TrainConfig) {
        self.fit(data, cfg, |y, c| {
            let mut p = softmax(y);
            p[*c] -= 1.0;
            p
        });
    }

    /// Trains a regressor on `(input, target)` pairs by squared error.
    pub fn train_regressor(&mut self, data: &[(Vec<f64>, Vec<f64>)], cfg: TrainConfig) {
        self.fit(data, cfg, |y, t| {
            y.iter().zip(t).map(|(y, t)| y - t).collect()
        });
    }

    /// The fraction of `data` classified correctly.
    pub fn accuracy(&self, data: &[(Vec<f64>, usize)]) -> f64 {
        let right = data.iter().filter(|(x, c)| self.classify(x) == *c).count();
        right as f64 / data.len().max(1) as f64
    }
}

pub fn softmax(y: &[f64]) -> Vec<f64> {
    let m = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let e: Vec<f64> = y.iter().map(|v| (v - m).exp()).collect();
    let s: f64 = e.iter().sum();
    e.into_iter().map(|v| v / s).collect()
}

pub fn argmax(y: &[f64]) -> usize {
    let mut best = 0;
    for (i, v) in y.iter().enumerate() {
        if *v > y[best] {
            best = i;
        }
    }
    best
}

/// Fisher-Yates with the given stream.
pub fn shuffle(v: &mut [usize], rng: &mut ChaCha8Rng) {
    for i in (1..v.len()).rev() {
        let j = rng.random_range(0..=i);
        v.swap(i, j);
    }
}
