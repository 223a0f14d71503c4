//! The long randomised campaign against every loader of the user's files (issue 11): the
//! same inputs as `tests/input_fuzz.rs` (mutated valid files and random bytes), a million per
//! loader by default, from a seed. Prints, per loader, the inputs run, how many were accepted,
//! panics, the slowest input and the most bytes one load allocated against its size.
//!
//! `cargo run --release --example input_campaign -- [--seed S] [--inputs N]`

#[path = "../tests/support/fuzz.rs"]
mod fuzz;

use fuzz::{Loader, allocation_bound, corpus, exercise, load, next_input};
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
    let inputs = flag("--inputs", 1_000_000);
    // Panics are counted, not printed one by one.
    std::panic::set_hook(Box::new(|_| {}));
    println!("seed {seed}, {inputs} inputs per loader");
    println!(
        "{:<14} {:>9} {:>9} {:>7} {:>12} {:>20} {:>10} {:>9}",
        "loader",
        "inputs",
        "accepted",
        "panics",
        "slowest (ms)",
        "largest alloc",
        "over bound",
        "time (s)"
    );
    let mut findings = 0;
    for loader in Loader::ALL {
        let files = corpus(loader);
        let mut rng = fuzz::loader_generator(seed, loader);
        let started = Instant::now();
        let (mut accepted, mut panics, mut over) = (0u64, 0u64, 0u64);
        let mut slowest = Duration::ZERO;
        let mut largest = (0usize, 0usize);
        for _ in 0..inputs {
            let input = next_input(&mut rng, loader, &files);
            let t = Instant::now();
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                let (loaded, peak) = load(loader, &input);
                let ok = loaded.is_some();
                if let Some(loaded) = loaded {
                    exercise(loaded);
                }
                (ok, peak)
            }));
            slowest = slowest.max(t.elapsed());
            match outcome {
                Ok((ok, peak)) => {
                    accepted += u64::from(ok);
                    if peak > largest.0 {
                        largest = (peak, input.len());
                    }
                    if peak > allocation_bound(input.len()) {
                        over += 1;
                    }
                }
                Err(_) => {
                    panics += 1;
                    if panics <= 3 {
                        let name = loader.name().replace(' ', "-");
                        let path =
                            std::env::temp_dir().join(format!("tth-campaign-{name}-{panics}.bin"));
                        let _ = std::fs::write(&path, &input);
                        eprintln!("panic on input saved to {}", path.display());
                    }
                }
            }
        }
        findings += panics + over;
        let alloc = format!("{} B for {} B", largest.0, largest.1);
        println!(
            "{:<14} {:>9} {:>9} {:>7} {:>12.2} {:>20} {:>10} {:>9.1}",
            loader.name(),
            inputs,
            accepted,
            panics,
            slowest.as_secs_f64() * 1e3,
            alloc,
            over,
            started.elapsed().as_secs_f64()
        );
    }
    println!("findings: {findings}");
}
