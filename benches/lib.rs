//! Fixtures shared by the benchmarks: networks of the sizes docs/benchmarks.md's figures quote.

use faer::{Accum, Mat, MatMut, MatRef, Par};
use std::hint::black_box;
use tth_core::{
    BatchState, GrowthConfig, GrowthRule, InputId, KernelChoice, Link, NodeId, Tth, TthConfig,
};

/// The paper's imitation network after learning Fig. 2 (4 inputs, 4 outputs, 3 units).
pub fn paper_network() -> Tth {
    let events = [(0, 0), (2, 2), (0, 2), (2, 2), (1, 1), (0, 1), (3, 3)];
    let one_hot = |i: usize| {
        let mut v = [0.0; 4];
        v[i] = 1.0;
        v
    };
    let mut net = TthConfig::default()
        .build()
        .expect("default config is valid");
    for _ in 0..20 {
        net.reset();
        for &(s, a) in &events {
            net.step(&one_hot(s)).expect("valid input");
            net.learn_targets(&one_hot(a)).expect("valid target");
        }
    }
    // Benchmarks repeat one input pattern forever; with growth on, the conflicting targets
    // would keep adding units and the benchmark would measure an ever larger network.
    net.set_growth(GrowthConfig {
        rule: GrowthRule::Never,
        ..GrowthConfig::default()
    })
    .expect("valid growth config");
    net
}

/// A network of `inputs` inputs, as many outputs, and `units` high-level units placed on the
/// weights row by row (every weight of the first unit, then of the next), with small non-zero
/// weights; growth off so that a benchmark measures a fixed structure. Units sit on units made
/// before them only past `inputs * inputs` units (the outputs' weights): the benchmarks' 200
/// units on 16 inputs are all at height 1, 16 on each of the first 12 outputs and 8 on the 13th.
pub fn large_network(inputs: usize, units: usize, kernel: KernelChoice) -> Tth {
    let config = TthConfig {
        inputs,
        outputs: inputs,
        // Small enough that millions of benchmark updates of the same input and targets keep
        // the weights bounded (13 outputs, each corrected by up to 16 units).
        learning_rate: 1e-3,
        growth: GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        },
        kernel,
        ..TthConfig::default()
    };
    let mut net = config.build().expect("valid config");
    let mut made = 0;
    let mut to = 0;
    while made < units {
        for from in 0..inputs as u32 {
            if made == units {
                break;
            }
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            net.add_unit(link).expect("free weight");
            made += 1;
        }
        to += 1;
    }
    // What the doc says of the heights (the batch's figures are quoted for that structure).
    assert!(units > inputs * inputs || net.max_height() == usize::from(units > 0));
    for to in 0..net.node_count() as u32 {
        for from in 0..inputs as u32 {
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            let w = 0.01 * (((to * 7 + from * 3) % 11) as f64 - 5.0);
            net.set_weight(link, w).expect("valid link");
        }
    }
    net
}

/// The batched benchmarks' work, one call each, shared by `--bench engine` (criterion) and
/// `--bench batch_ratio` (alternating calls): the 200-unit network of 16 inputs on a batch of
/// streams, and faer's bare product of the same shapes it is measured against, in faer's own
/// column-major layout and in the batch's (one row per unit).
#[derive(Debug)]
pub struct BatchWork {
    pub net: Tth,
    pub streams: usize,
    state: BatchState,
    /// The inputs as the state keeps them: each input's row of streams contiguous.
    values: Vec<f64>,
    targets: Mat<f64>,
    weights: Mat<f64>,
    columns: Mat<f64>,
    out: Mat<f64>,
    rows: Vec<f64>,
    /// The same 216 rows as outputs with no high-level unit: the batch's sweep without the
    /// corrections, for the breakdown of docs/benchmarks.md.
    plain: Tth,
    plain_state: BatchState,
}

impl BatchWork {
    pub fn new(streams: usize) -> BatchWork {
        let net = large_network(16, 200, KernelChoice::Faer);
        let values: Vec<f64> = (0..16 * streams)
            .map(|v| ((v / streams + v % streams) % 5) as f64 * 0.25)
            .collect();
        let columns = Mat::from_fn(16, streams, |i, k| values[i * streams + k]);
        let plain = plain_network(&net);
        BatchWork {
            plain_state: plain.batch_state(streams),
            plain,
            state: net.batch_state(streams),
            targets: Mat::from_fn(16, streams, |i, k| ((i + k) % 2) as f64),
            weights: net.weights().0.clone(),
            out: Mat::zeros(net.node_count(), streams),
            rows: vec![0.0; net.node_count() * streams],
            net,
            streams,
            values,
            columns,
        }
    }

    /// The batched forward pass.
    pub fn forward(&mut self) {
        let inputs = MatRef::from_row_major_slice(&self.values, 16, self.streams);
        black_box(self.net.step_batch(&mut self.state, inputs).unwrap()[(0, 0)]);
    }

    /// The batched forward pass of the network without corrections (see `plain`).
    pub fn forward_plain(&mut self) {
        let inputs = MatRef::from_row_major_slice(&self.values, 16, self.streams);
        black_box(
            self.plain
                .step_batch(&mut self.plain_state, inputs)
                .unwrap()[(0, 0)],
        );
    }

    /// The batched forward pass and learning step.
    pub fn forward_learn(&mut self) {
        self.forward();
        black_box(
            self.net
                .learn_batch_targets(&mut self.state, self.targets.as_ref())
                .unwrap(),
        );
    }

    /// faer's product of the weights by the inputs, column-major.
    pub fn product(&mut self) {
        faer::linalg::matmul::matmul(
            self.out.as_mut(),
            Accum::Replace,
            self.weights.as_ref(),
            self.columns.as_ref(),
            1.0,
            Par::Seq,
        );
        black_box(self.out[(0, 0)]);
    }

    /// The same product in the batch's layout (row-major).
    pub fn product_rows(&mut self) {
        let units = self.net.node_count();
        let inputs = MatRef::from_row_major_slice(&self.values, 16, self.streams);
        faer::linalg::matmul::matmul(
            MatMut::from_row_major_slice_mut(&mut self.rows, units, self.streams),
            Accum::Replace,
            self.weights.as_ref(),
            inputs,
            1.0,
            Par::Seq,
        );
        black_box(self.rows[0]);
    }
}

/// A network of `net`'s inputs and as many outputs as it has rows, with its weights and no
/// high-level unit: its batched forward pass is the product alone, in the batch's sweep.
fn plain_network(net: &Tth) -> Tth {
    let inputs = net.inputs();
    let config = TthConfig {
        inputs,
        outputs: net.node_count(),
        growth: GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        },
        ..net.config().clone()
    };
    let mut plain = config.build().expect("valid config");
    for to in 0..net.node_count() as u32 {
        for from in 0..net.input_width() as u32 {
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            plain
                .set_weight(link, net.weight(link))
                .expect("valid link");
        }
    }
    plain
}
