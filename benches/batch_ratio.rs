//! The batched forward pass against faer's bare product, robust to a shared machine: the two
//! are timed call by call in alternation, so that whatever else runs slows both alike, and the
//! fastest and the median call of each are reported with their ratios (criterion's means, in
//! `--bench engine`, move with the machine's load). Also the batched forward + learn step.
//!
//! `cargo bench --workspace --bench batch_ratio` (one thread; 256 streams, 16 inputs, 200 units).
//! `cargo bench --workspace --bench batch_ratio -- forward N` (or `product`, `learn`) runs only
//! N calls of that one, so that whole processes can be timed against each other from outside.

use faer::{Accum, Mat, MatMut, MatRef, Par};
use std::hint::black_box;
use std::time::Instant;
use tth_benches::large_network;
use tth_core::KernelChoice;

const ROUNDS: usize = 3_000;

fn summary(name: &str, mut ns: Vec<f64>) -> (f64, f64) {
    ns.sort_by(f64::total_cmp);
    let (min, median) = (ns[0], ns[ns.len() / 2]);
    println!(
        "{name:<58} fastest {:>8.1} us   median {:>8.1} us",
        min / 1e3,
        median / 1e3
    );
    (min, median)
}

fn time(f: &mut impl FnMut()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_nanos() as f64
}

/// `forward N`, `product N` or `learn N` among the arguments (cargo adds `--bench`).
fn only() -> Option<(String, usize)> {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    match args.as_slice() {
        [what, n] => Some((what.clone(), n.parse().expect("a number of calls"))),
        _ => None,
    }
}

fn main() {
    let mut net = large_network(16, 200, KernelChoice::Faer);
    let streams = 256;
    // The inputs as the state keeps them: each input's row of streams contiguous.
    let values: Vec<f64> = (0..16 * streams)
        .map(|v| ((v / streams + v % streams) % 5) as f64 * 0.25)
        .collect();
    let inputs = MatRef::from_row_major_slice(&values, 16, streams);
    let targets = Mat::from_fn(16, streams, |i, k| ((i + k) % 2) as f64);
    let mut state = net.batch_state(streams);
    let weights = net.weights().0.clone();
    let columns = Mat::from_fn(16, streams, |i, k| inputs[(i, k)]);
    let mut out = Mat::<f64>::zeros(net.node_count(), streams);
    let mut rows = vec![0.0; net.node_count() * streams];
    let units = net.node_count();
    if let Some((what, calls)) = only() {
        for _ in 0..calls {
            match what.as_str() {
                "forward" => {
                    black_box(net.step_batch(&mut state, inputs).unwrap()[(0, 0)]);
                }
                "product" => {
                    faer::linalg::matmul::matmul(
                        out.as_mut(),
                        Accum::Replace,
                        weights.as_ref(),
                        columns.as_ref(),
                        1.0,
                        Par::Seq,
                    );
                    black_box(out[(0, 0)]);
                }
                "learn" => {
                    net.step_batch(&mut state, inputs).unwrap();
                    black_box(
                        net.learn_batch_targets(&mut state, targets.as_ref())
                            .unwrap(),
                    );
                }
                other => panic!("forward, product or learn, not {other}"),
            }
        }
        return;
    }
    let (mut forward, mut learn, mut bare, mut bare_rows) = (vec![], vec![], vec![], vec![]);
    for round in 0..ROUNDS + 100 {
        let f = time(&mut || {
            black_box(net.step_batch(&mut state, inputs).unwrap()[(0, 0)]);
        });
        let b = time(&mut || {
            faer::linalg::matmul::matmul(
                out.as_mut(),
                Accum::Replace,
                weights.as_ref(),
                columns.as_ref(),
                1.0,
                Par::Seq,
            );
            black_box(out[(0, 0)]);
        });
        let r = time(&mut || {
            faer::linalg::matmul::matmul(
                MatMut::from_row_major_slice_mut(&mut rows, units, streams),
                Accum::Replace,
                weights.as_ref(),
                inputs,
                1.0,
                Par::Seq,
            );
            black_box(rows[0]);
        });
        let l = time(&mut || {
            net.step_batch(&mut state, inputs).unwrap();
            black_box(
                net.learn_batch_targets(&mut state, targets.as_ref())
                    .unwrap(),
            );
        });
        // The first rounds warm the caches and faer's buffers.
        if round >= 100 {
            forward.push(f);
            bare.push(b);
            bare_rows.push(r);
            learn.push(l);
        }
    }
    let f = summary("batch of 256 streams, 200 units: forward", forward);
    let b = summary("faer's product 216x16 by 16x256 (column-major)", bare);
    let r = summary("faer's product, the batch's layout (row-major)", bare_rows);
    let l = summary("batch of 256 streams, 200 units: forward + learn", learn);
    println!(
        "forward / product: fastest {:.2}x, median {:.2}x (against the row-major product: {:.2}x, {:.2}x); learn step alone about {:.1} us",
        f.0 / b.0,
        f.1 / b.1,
        f.0 / r.0,
        f.1 / r.1,
        (l.0 - f.0) / 1e3
    );
}
