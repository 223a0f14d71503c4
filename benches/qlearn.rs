//! One Q-learning trial, and the exact optimality test, on McCallum's cheese maze: the TTH
//! learner of `tth bench-rl cheese` after it has learned the maze (seed 1), growth then off so
//! that every iteration measures the same network.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tth_core::{GrowthConfig, GrowthRule};
use tth_hidden::agent::Agent;
use tth_hidden::run::train;
use tth_hidden::{LearnerSpec, Task};
use tth_rl::{Episode, Trial};

fn learned() -> (Task, tth_hidden::task::Oracle, Agent) {
    let task = Task::Cheese;
    let oracle = task.oracle().expect("the exact optimum");
    let (record, mut agent) = train(&task, &oracle, &LearnerSpec::tth_for(&task), 1, 100_000)
        .expect("the cheese maze is learned");
    assert!(record.solved);
    if let Agent::Tth(q) = &mut agent {
        let growth = GrowthConfig {
            rule: GrowthRule::Never,
            ..q.network().config().growth.clone()
        };
        q.network_mut().set_growth(growth).expect("valid growth");
    }
    (task, oracle, agent)
}

fn cheese(c: &mut Criterion) {
    let (task, oracle, mut agent) = learned();
    let mut env = task.env();
    let mut start = 0;
    c.bench_function(
        &format!("cheese maze: one Q-learning trial, {} units", agent.units()),
        |b| {
            b.iter(|| {
                // Every start cell in turn, exploring as it learned (epsilon 0.2).
                start = (start + 1) % 10;
                let trial = Trial::new(1).in_episode(Episode { seed: 1, start });
                black_box(agent.trial(env.as_mut(), trial).expect("a trial"))
            })
        },
    );
    c.bench_function("cheese maze: the exact test from all 10 start cells", |b| {
        b.iter(|| {
            black_box(
                oracle
                    .is_optimal(&mut agent.policy(), &task)
                    .expect("a test"),
            )
        })
    });
}

criterion_group!(benches, cheese);
criterion_main!(benches);
