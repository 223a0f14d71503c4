//! The long randomised campaign against plans and run folders (issue 22): the inputs of
//! `tests/hostile_fuzz.rs`, 10^5 per surface by default, from a seed. Prints, per surface, the
//! inputs run, how many were accepted, panics, the slowest input and the most bytes one input
//! allocated.
//!
//! `cargo run --release -p tth-sweep --example hostile_campaign -- [--seed S] [--inputs N]
//! [--surface plan|runs.jsonl|plan.json]`
//!
//! The slowest input of each surface and the one that allocated most are written to the
//! temporary folder (their paths printed), so that a figure in the table can be looked at.

#[path = "../tests/support/hostile.rs"]
mod hostile;

use hostile::{Corpus, Surface, feed, generator, next_input};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str, default: u64| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .map_or(default, |v| v.parse().expect("a number"))
    };
    let seed = flag("--seed", 1);
    let only = args
        .iter()
        .position(|a| a == "--surface")
        .and_then(|i| args.get(i + 1))
        .cloned();
    let inputs = flag("--inputs", 100_000);
    let corpus = Corpus::new();
    std::panic::set_hook(Box::new(|_| {}));
    println!("seed {seed}, {inputs} inputs per surface");
    println!(
        "{:<11} {:>8} {:>8} {:>6} {:>12} {:>22} {:>8}",
        "surface", "inputs", "accepted", "panics", "slowest (ms)", "largest alloc", "time (s)"
    );
    let mut panics_all = 0;
    for surface in Surface::ALL {
        if only.as_deref().is_some_and(|name| name != surface.name()) {
            continue;
        }
        let mut rng = generator(seed, surface);
        let started = Instant::now();
        let (mut accepted, mut panics) = (0u64, 0u64);
        let mut slowest = Duration::ZERO;
        let mut largest = (0usize, 0usize);
        let (mut slowest_input, mut largest_input) = (Vec::new(), Vec::new());
        for _ in 0..inputs {
            let input = next_input(&mut rng, corpus.of(surface));
            let t = Instant::now();
            let outcome = catch_unwind(AssertUnwindSafe(|| feed(surface, &input, &corpus)));
            if t.elapsed() > slowest {
                slowest = t.elapsed();
                slowest_input.clone_from(&input);
            }
            match outcome {
                Ok((ok, peak)) => {
                    accepted += u64::from(ok);
                    if peak > largest.0 {
                        largest = (peak, input.len());
                        largest_input.clone_from(&input);
                    }
                }
                Err(_) => {
                    panics += 1;
                    if panics <= 3 {
                        let path = std::env::temp_dir()
                            .join(format!("tth-hostile-{}-{panics}.bin", surface.name()));
                        let _ = std::fs::write(&path, &input);
                        eprintln!("panic on input saved to {}", path.display());
                    }
                }
            }
        }
        panics_all += panics;
        println!(
            "{:<11} {:>8} {:>8} {:>6} {:>12.2} {:>22} {:>8.1}",
            surface.name(),
            inputs,
            accepted,
            panics,
            slowest.as_secs_f64() * 1e3,
            format!("{} B for {} B", largest.0, largest.1),
            started.elapsed().as_secs_f64()
        );
        for (what, bytes) in [("slowest", &slowest_input), ("largest", &largest_input)] {
            let path =
                std::env::temp_dir().join(format!("tth-hostile-{}-{what}.bin", surface.name()));
            if std::fs::write(&path, bytes).is_ok() {
                println!("  {what} input: {}", path.display());
            }
        }
    }
    println!("panics: {panics_all}");
}
