//! The engine's step: the paper's network, a large network, and a batch of streams against
//! faer's bare matrix product for the same shapes.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tth_benches::{BatchWork, large_network, paper_network};
use tth_core::KernelChoice;

fn paper_step(c: &mut Criterion) {
    let mut net = paper_network();
    let inputs = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
    let target = [0.0, 0.0, 1.0, 0.0];
    let mut t = 0;
    c.bench_function("paper network: forward", |b| {
        b.iter(|| {
            t ^= 1;
            black_box(net.step(black_box(&inputs[t])).unwrap()[0])
        })
    });
    c.bench_function("paper network: forward + learn", |b| {
        b.iter(|| {
            t ^= 1;
            net.step(black_box(&inputs[t])).unwrap();
            black_box(net.learn_targets(black_box(&target)).unwrap())
        })
    });
}

fn large_step(c: &mut Criterion) {
    for (name, kernel) in [("loop", KernelChoice::Loop), ("faer", KernelChoice::Faer)] {
        large_step_with(c, name, kernel);
    }
}

fn large_step_with(c: &mut Criterion, kernel_name: &str, kernel: KernelChoice) {
    let mut net = large_network(16, 200, kernel);
    let input: Vec<f64> = (0..16)
        .map(|i| if i % 4 == 0 { 1.0 } else { 0.0 })
        .collect();
    let dense: Vec<f64> = (0..16).map(|i| 0.1 * i as f64).collect();
    let target: Vec<f64> = (0..16).map(|i| (i % 2) as f64).collect();
    c.bench_function(
        &format!("16 inputs, 200 units, {kernel_name}: forward (sparse input)"),
        |b| b.iter(|| black_box(net.step(black_box(&input)).unwrap()[0])),
    );
    c.bench_function(
        &format!("16 inputs, 200 units, {kernel_name}: forward (dense input)"),
        |b| b.iter(|| black_box(net.step(black_box(&dense)).unwrap()[0])),
    );
    c.bench_function(
        &format!("16 inputs, 200 units, {kernel_name}: forward + learn"),
        |b| {
            b.iter(|| {
                net.step(black_box(&input)).unwrap();
                black_box(net.learn_targets(black_box(&target)).unwrap())
            })
        },
    );
}

fn batch_step(c: &mut Criterion) {
    let mut work = BatchWork::new(256);
    c.bench_function("batch of 256 streams, 16 inputs, 200 units: forward", |b| {
        b.iter(|| work.forward())
    });
    c.bench_function(
        "batch of 256 streams, 16 inputs, 200 units: forward + learn",
        |b| b.iter(|| work.forward_learn()),
    );
    // The bare product of the same shapes: what the batch path is measured against, with
    // faer's own column-major layout and with the batch's (one row per unit).
    c.bench_function("faer matmul 216x16 by 16x256", |b| {
        b.iter(|| work.product())
    });
    c.bench_function("faer matmul 216x16 by 16x256, row-major", |b| {
        b.iter(|| work.product_rows())
    });
}

criterion_group!(benches, paper_step, large_step, batch_step);
criterion_main!(benches);
