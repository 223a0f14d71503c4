//! The batched forward pass against faer's bare product, robust to a shared machine: the two
//! are timed call by call in alternation, so that whatever else runs slows both alike, and the
//! fastest and the median call of each are reported with their ratios (criterion's means, in
//! `--bench engine`, move with the machine's load). Also the batched forward + learn step.
//!
//! `cargo bench --workspace --bench batch_ratio` (one thread; 256 streams, 16 inputs, 200 units).
//! `cargo bench --workspace --bench batch_ratio -- forward N` (or `product`, `learn`) runs only
//! N calls of that one, so that whole processes can be timed against each other from outside;
//! `plain N` is the batch's sweep without the corrections (the same 216 rows as outputs of a
//! network with no high-level unit), for the breakdown of the forward pass.

use std::time::Instant;
use tth_benches::BatchWork;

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
    let mut work = BatchWork::new(256);
    if let Some((what, calls)) = only() {
        let call = match what.as_str() {
            "forward" => BatchWork::forward,
            "product" => BatchWork::product,
            "learn" => BatchWork::forward_learn,
            "plain" => BatchWork::forward_plain,
            other => panic!("forward, product, learn or plain, not {other}"),
        };
        // Each call timed too: its fastest and median call beside the process's own time.
        let ns = (0..calls).map(|_| time(&mut || call(&mut work))).collect();
        summary(&format!("{what} alone, {calls} calls"), ns);
        return;
    }
    let (mut forward, mut learn, mut bare, mut bare_rows) = (vec![], vec![], vec![], vec![]);
    for round in 0..ROUNDS + 100 {
        let f = time(&mut || work.forward());
        let b = time(&mut || work.product());
        let r = time(&mut || work.product_rows());
        let l = time(&mut || work.forward_learn());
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
