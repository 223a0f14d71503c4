//! The Reber stream through a TTH grown under Ring's protocol (40 units): engine steps per
//! second, learning online (step + learn, what training costs) and predicting only, with Ring's
//! linear outputs, with the softmax output layer, and with the surprise-gated softmax (the
//! default of `tth sequences reber`).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use tth_core::OutputLayer;
use tth_sequences::benchmark::TthSetup;
use tth_sequences::reading::{GrowthTest, ReberReading};
use tth_sequences::reber;
use tth_sequences::stream::present;
use tth_sequences::{SequenceLearner, TthLearner};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

/// Symbols of the stream each benchmark iteration feeds.
const STREAM: usize = 10_000;

/// The 40-unit network of the reading that fills the cap (targets on the symbol that came,
/// Theta 0.9): the default reading grows fewer units, and a full cap is the costlier case.
fn grown_learner(output: OutputLayer) -> TthLearner {
    let reading = ReberReading {
        test: GrowthTest::Ratio { theta: 0.9 },
        ..ReberReading::ring_stated()
    };
    let mut setup = reading.setup(0);
    setup.config.output = output;
    let mut learner = TthLearner::new(setup.config.build().expect("valid preset"), setup.update);
    let mut rng = tth_core::rng::stream(1, DRAWS);
    for _ in 0..400 {
        present(&mut learner, &reber::stream_string(&mut rng), true).expect("stable");
    }
    learner
}

/// The default of `tth sequences reber`: the surprise-gated softmax (`TthSetup::reber_surprise`)
/// grown on the same stream; it fills the 40-unit cap within about 40 strings.
fn grown_surprise_learner() -> TthLearner {
    let setup = TthSetup::reber_surprise();
    let net = setup.config.build().expect("valid parameters");
    let mut learner =
        TthLearner::with_targets(net, setup.update, setup.targets).with_gate(setup.gate);
    let mut rng = tth_core::rng::stream(1, DRAWS);
    for _ in 0..400 {
        present(&mut learner, &reber::stream_string(&mut rng), true).expect("stable");
    }
    learner
}

fn stream_symbols() -> Vec<usize> {
    let mut rng = tth_core::rng::stream(2, DRAWS);
    let mut symbols = Vec::with_capacity(STREAM + 1);
    while symbols.len() <= STREAM {
        symbols.extend(reber::stream_string(&mut rng).symbols);
    }
    symbols
}

fn reber_stream(c: &mut Criterion) {
    let symbols = stream_symbols();
    let mut group = c.benchmark_group("reber_stream");
    group.throughput(Throughput::Elements(STREAM as u64));
    let learners = [
        ("linear", grown_learner(OutputLayer::Linear)),
        ("softmax", grown_learner(OutputLayer::Softmax)),
        ("softmax_surprise", grown_surprise_learner()),
    ];
    for (output, learner) in learners {
        let name = |what: &str| format!("{what}_{output}_{}_units", learner.units());
        group.bench_function(name("learn_online"), |b| {
            let mut net = learner.clone();
            b.iter(|| {
                for k in 0..STREAM {
                    black_box(net.observe(symbols[k]).expect("valid symbol"));
                    net.learn(symbols[k + 1]).expect("stable");
                }
            })
        });
        group.bench_function(name("predict"), |b| {
            let mut net = learner.clone();
            b.iter(|| {
                for &s in &symbols[..STREAM] {
                    black_box(net.observe(s).expect("valid symbol"));
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, reber_stream);
criterion_main!(benches);
