//! One Q-learning trial on the decision-level Fig. 1 task (the paper's imitated network,
//! utility-proportional exploration with floor 0.02, gamma 0.91), and one replay pass of the
//! seven-event Fig. 1 lesson into the same network, backwards (Lin's order: every decision
//! re-run from the start) and forwards (the online updates again).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tth_benches::paper_network;
use tth_core::rng::stream;
use tth_path::{PathEnv, PathTask};
use tth_rl::replay::{PassRule, ReplayOrder, replay_pass};
use tth_rl::{ExplorationConfig, Learner, QConfig, QLearner, StoredTrial, Trial};

fn q_trial(c: &mut Criterion) {
    let exploration = ExplorationConfig::UtilityProportional {
        min_probability: 0.02,
    };
    let mut learner = QLearner::new(
        paper_network(),
        QConfig::default(),
        exploration,
        stream(1, 1),
    )
    .expect("a valid learner");
    let mut env = PathEnv::new(PathTask::fig1());
    let mut k = 0;
    c.bench_function(
        "Q-learning trial, Fig. 1 decision task, paper network",
        |bench| {
            bench.iter(|| {
                k += 1;
                black_box(
                    learner
                        .trial(&mut env, Trial::new(k))
                        .expect("the trial runs"),
                )
            })
        },
    );
}

fn replay(c: &mut Criterion) {
    let lesson = StoredTrial::from_demonstration(&PathTask::fig1().demonstration(), 1.0);
    let rule = PassRule {
        gamma: QConfig::default().gamma,
        dominance_margin: None,
    };
    for (order, name) in [
        (
            ReplayOrder::Backward,
            "replay pass, 7-event lesson, backward",
        ),
        (ReplayOrder::Forward, "replay pass, 7-event lesson, forward"),
    ] {
        let mut net = paper_network();
        c.bench_function(name, |bench| {
            bench.iter(|| {
                black_box(replay_pass(&mut net, &lesson, order, &rule, 0, "bench").expect("finite"))
            })
        });
    }
}

criterion_group!(benches, q_trial, replay);
criterion_main!(benches);
