//! The recurrent baseline: an Elman network (Elman 1990), one tanh hidden layer fed back to
//! itself, softmax outputs read as the probabilities of the next symbol, trained on the cross
//! entropy by back-propagation through time.
//!
//! The gradient runs back over the steps since the last [`end_sequence`]: a whole string in a
//! reset protocol, the current string in Ring's continuous stream (there the hidden state flows
//! on from string to string, the gradient stops at the string's start). One update per string,
//! plain gradient descent. This is a stronger learner than the copy-back Elman net of the
//! published Reber figures (Cleeremans et al. 1989), which propagated errors one step only.
//!
//! [`end_sequence`]: SequenceLearner::end_sequence

use super::error::SequenceError;
use super::learner::SequenceLearner;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The Elman network's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElmanConfig {
    /// Input and output units: one per symbol.
    pub symbols: usize,
    /// Hidden (and context) units: 15 in the published Reber and embedded Reber figures.
    pub hidden: usize,
    pub learning_rate: f64,
    /// Initial weights uniform in `[-range, range]`.
    pub init_range: f64,
    /// Back-propagate through the recurrent weights to earlier steps of the string. Off, each
    /// step's error stops at the context units, which hold a constant copy of the previous
    /// hidden state: Elman's (1990) original copy-back training.
    pub through_time: bool,
}

impl ElmanConfig {
    /// 15 hidden units as in the published baselines. The learning rate is the largest of
    /// 0.1, 0.05, 0.02 that stays stable on the Reber stream: at 0.1 and 0.05 the net learns
    /// the grammar within 1,000 strings, then the summed string gradients blow it apart.
    pub fn reber(symbols: usize) -> ElmanConfig {
        ElmanConfig {
            symbols,
            hidden: 15,
            learning_rate: 0.02,
            init_range: 0.3,
            through_time: true,
        }
    }

    /// Elman's original training: errors stop at the context units (no gradient through time),
    /// as in the copy-back networks of the published Reber figures.
    pub fn copy_back(symbols: usize) -> ElmanConfig {
        ElmanConfig {
            through_time: false,
            ..ElmanConfig::reber(symbols)
        }
    }

    fn validate(&self) -> Result<(), SequenceError> {
        let bad = |name, reason: &str| {
            Err(SequenceError::InvalidParameter {
                name,
                reason: reason.into(),
            })
        };
        if self.symbols == 0 || self.hidden == 0 {
            return bad("elman.symbols/hidden", "must be at least 1");
        }
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return bad("elman.learning_rate", "must be a positive number");
        }
        if !(self.init_range.is_finite() && self.init_range >= 0.0) {
            return bad("elman.init_range", "must be a non-negative number");
        }
        Ok(())
    }
}

/// Where each parameter block lives in the flat parameter vector (row-major matrices).
#[derive(Debug, Clone, Copy)]
struct Layout {
    n: usize,
    h: usize,
}

impl Layout {
    fn w_xh(&self, i: usize, j: usize) -> usize {
        i * self.n + j
    }
    fn w_hh(&self, i: usize, k: usize) -> usize {
        self.h * self.n + i * self.h + k
    }
    fn b_h(&self, i: usize) -> usize {
        self.h * (self.n + self.h) + i
    }
    fn w_hy(&self, o: usize, i: usize) -> usize {
        self.h * (self.n + self.h + 1) + o * self.h + i
    }
    fn b_y(&self, o: usize) -> usize {
        self.h * (self.n + self.h + 1) + self.n * self.h + o
    }
    fn len(&self) -> usize {
        self.b_y(self.n)
    }
}

/// One learned step, kept for the backward pass.
#[derive(Debug, Clone)]
struct Record {
    symbol: usize,
    target: usize,
    /// The step before was recorded too (no reset, no unlearned step in between): the gradient
    /// flows back into it.
    continues: bool,
}

/// An Elman network with its recent trajectory.
#[derive(Debug, Clone)]
pub struct ElmanNet {
    config: ElmanConfig,
    layout: Layout,
    params: Vec<f64>,
    /// Hidden state before the current step and after it; output probabilities.
    h_prev: Vec<f64>,
    h: Vec<f64>,
    y: Vec<f64>,
    last_symbol: usize,
    /// The last observed step was learned (so the next one continues the recorded chain).
    last_recorded: bool,
    /// The current step continues the recorded chain, once learned.
    step_continues: bool,
    records: Vec<Record>,
    /// Per record: hidden state before, hidden state after, output probabilities.
    trace_prev: Vec<f64>,
    trace_h: Vec<f64>,
    trace_y: Vec<f64>,
    grad: Vec<f64>,
    updates: u64,
}

impl ElmanNet {
    /// A network with weights drawn from `rng`.
    pub fn new(config: &ElmanConfig, rng: &mut ChaCha8Rng) -> Result<ElmanNet, SequenceError> {
        config.validate()?;
        let layout = Layout {
            n: config.symbols,
            h: config.hidden,
        };
        let r = config.init_range;
        let params = (0..layout.len())
            .map(|_| {
                if r > 0.0 {
                    rng.random_range(-r..=r)
                } else {
                    0.0
                }
            })
            .collect();
        Ok(ElmanNet {
            config: *config,
            layout,
            params,
            h_prev: vec![0.0; config.hidden],
            h: vec![0.0; config.hidden],
            y: vec![0.0; config.symbols],
            last_symbol: 0,
            last_recorded: false,
            step_continues: false,
            records: Vec::new(),
            trace_prev: Vec::new(),
            trace_h: Vec::new(),
            trace_y: Vec::new(),
            grad: vec![0.0; layout.len()],
            updates: 0,
        })
    }

    /// One forward step from `h_prev` on `symbol`, into `h` and `y`.
    fn forward(
        params: &[f64],
        l: Layout,
        symbol: usize,
        h_prev: &[f64],
        h: &mut [f64],
        y: &mut [f64],
    ) {
        for (i, hi) in h.iter_mut().enumerate() {
            let mut z = params[l.b_h(i)] + params[l.w_xh(i, symbol)];
            for (k, &hk) in h_prev.iter().enumerate() {
                z += params[l.w_hh(i, k)] * hk;
            }
            *hi = z.tanh();
        }
        let mut max = f64::NEG_INFINITY;
        for (o, yo) in y.iter_mut().enumerate() {
            let mut z = params[l.b_y(o)];
            for (i, &hi) in h.iter().enumerate() {
                z += params[l.w_hy(o, i)] * hi;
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

    /// The cross entropy of the recorded steps' gradient, summed, into `self.grad`.
    // Index loops: the same index runs over several blocks of the flat parameter vector.
    #[allow(clippy::needless_range_loop)]
    fn backward(&mut self) {
        let l = self.layout;
        let (n, h) = (l.n, l.h);
        self.grad.fill(0.0);
        let mut dh_next = vec![0.0; h];
        let mut dz = vec![0.0; h];
        for t in (0..self.records.len()).rev() {
            let rec = &self.records[t];
            let ht = &self.trace_h[t * h..(t + 1) * h];
            let hp = &self.trace_prev[t * h..(t + 1) * h];
            let yt = &self.trace_y[t * n..(t + 1) * n];
            let mut dh = dh_next.clone();
            for o in 0..n {
                let dy = yt[o] - f64::from(u8::from(o == rec.target));
                self.grad[l.b_y(o)] += dy;
                for i in 0..h {
                    self.grad[l.w_hy(o, i)] += dy * ht[i];
                    dh[i] += self.params[l.w_hy(o, i)] * dy;
                }
            }
            for i in 0..h {
                dz[i] = dh[i] * (1.0 - ht[i] * ht[i]);
                self.grad[l.b_h(i)] += dz[i];
                self.grad[l.w_xh(i, rec.symbol)] += dz[i];
                for k in 0..h {
                    self.grad[l.w_hh(i, k)] += dz[i] * hp[k];
                }
            }
            dh_next.fill(0.0);
            if rec.continues && self.config.through_time {
                for i in 0..h {
                    for k in 0..h {
                        dh_next[k] += self.params[l.w_hh(i, k)] * dz[i];
                    }
                }
            }
        }
    }

    fn clear_trace(&mut self) {
        self.records.clear();
        self.trace_prev.clear();
        self.trace_h.clear();
        self.trace_y.clear();
    }

    /// Weight updates applied so far (one per learned sequence).
    pub fn updates(&self) -> u64 {
        self.updates
    }
}

impl SequenceLearner for ElmanNet {
    fn reset(&mut self) {
        self.h.fill(0.0);
        self.last_recorded = false;
    }

    fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError> {
        if symbol >= self.config.symbols {
            return Err(SequenceError::InvalidParameter {
                name: "symbol",
                reason: format!("{symbol} is beyond the {} symbols", self.config.symbols),
            });
        }
        std::mem::swap(&mut self.h_prev, &mut self.h);
        Self::forward(
            &self.params,
            self.layout,
            symbol,
            &self.h_prev,
            &mut self.h,
            &mut self.y,
        );
        self.last_symbol = symbol;
        // Until this step is learned, the chain of recorded steps is broken here.
        self.step_continues = self.last_recorded;
        self.last_recorded = false;
        Ok(&self.y)
    }

    fn learn(&mut self, next: usize) -> Result<(), SequenceError> {
        if next >= self.config.symbols {
            return Err(SequenceError::InvalidParameter {
                name: "next",
                reason: format!("{next} is beyond the {} symbols", self.config.symbols),
            });
        }
        self.records.push(Record {
            symbol: self.last_symbol,
            target: next,
            continues: self.step_continues,
        });
        self.trace_prev.extend_from_slice(&self.h_prev);
        self.trace_h.extend_from_slice(&self.h);
        self.trace_y.extend_from_slice(&self.y);
        self.last_recorded = true;
        Ok(())
    }

    fn end_sequence(&mut self) -> Result<(), SequenceError> {
        if self.records.is_empty() {
            return Ok(());
        }
        self.backward();
        let eta = self.config.learning_rate;
        let mut finite = true;
        for (p, g) in self.params.iter_mut().zip(&self.grad) {
            *p -= eta * g;
            finite &= p.is_finite();
        }
        self.clear_trace();
        self.last_recorded = false;
        self.updates += 1;
        if finite {
            Ok(())
        } else {
            Err(SequenceError::Diverged {
                model: "elman",
                presentations: self.updates,
            })
        }
    }

    fn units(&self) -> usize {
        self.config.hidden
    }

    fn height(&self) -> usize {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The summed cross entropy of `steps` (symbol, next) from a zero hidden state.
    fn loss(params: &[f64], l: Layout, steps: &[(usize, usize)]) -> f64 {
        let mut h_prev = vec![0.0; l.h];
        let mut h = vec![0.0; l.h];
        let mut y = vec![0.0; l.n];
        let mut total = 0.0;
        for &(s, next) in steps {
            ElmanNet::forward(params, l, s, &h_prev, &mut h, &mut y);
            total -= y[next].ln();
            std::mem::swap(&mut h_prev, &mut h);
        }
        total
    }

    #[test]
    fn bptt_matches_finite_differences() {
        let config = ElmanConfig {
            symbols: 5,
            hidden: 4,
            learning_rate: 0.1,
            init_range: 0.8,
            through_time: true,
        };
        let mut net = ElmanNet::new(&config, &mut ChaCha8Rng::seed_from_u64(9)).unwrap();
        let steps = [(0, 3), (3, 1), (1, 1), (1, 4), (4, 2), (2, 0)];
        net.reset();
        for &(s, next) in &steps {
            net.observe(s).unwrap();
            net.learn(next).unwrap();
        }
        net.backward();
        let mut params = net.params.clone();
        let eps = 1e-6;
        let mut worst: f64 = 0.0;
        for p in 0..params.len() {
            let keep = params[p];
            params[p] = keep + eps;
            let up = loss(&params, net.layout, &steps);
            params[p] = keep - eps;
            let down = loss(&params, net.layout, &steps);
            params[p] = keep;
            let numeric = (up - down) / (2.0 * eps);
            worst = worst.max((numeric - net.grad[p]).abs());
        }
        assert!(worst < 1e-7, "largest gradient error {worst}");
        assert!(net.grad.iter().any(|g| g.abs() > 1e-3), "a real gradient");
    }

    #[test]
    fn an_unlearned_step_breaks_the_chain() {
        let config = ElmanConfig::reber(7);
        let mut net = ElmanNet::new(&config, &mut ChaCha8Rng::seed_from_u64(1)).unwrap();
        net.observe(0).unwrap();
        net.learn(1).unwrap();
        net.observe(1).unwrap();
        net.observe(2).unwrap();
        net.learn(3).unwrap();
        assert_eq!(
            net.records.iter().map(|r| r.continues).collect::<Vec<_>>(),
            [false, false]
        );
        net.end_sequence().unwrap();
        assert_eq!(net.updates(), 1);
        assert!(net.records.is_empty());
    }
}
