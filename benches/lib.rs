//! Fixtures shared by the benchmarks: networks of the sizes docs/benchmarks.md's figures quote.

use tth_core::{GrowthConfig, GrowthRule, InputId, KernelChoice, Link, NodeId, Tth, TthConfig};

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

/// A network of `inputs` inputs, as many outputs, and `units` high-level units spread over the
/// weights row by row (so they stack), with small non-zero weights; growth off so that a
/// benchmark measures a fixed structure.
pub fn large_network(inputs: usize, units: usize, kernel: KernelChoice) -> Tth {
    let config = TthConfig {
        inputs,
        outputs: inputs,
        // Small enough that millions of benchmark updates on a 13-high stack stay bounded.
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
