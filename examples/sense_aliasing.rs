//! How many aliased pairs a sensation added in mid-life makes solvable: generated families
//! (six kinds, 6 and 10 events, goal, wall and start changes, as `plans/switch_back.toml`
//! draws them), each original against each changed version, checked on the optimal paths'
//! events with and without the corridor-length sense (`tth_maze::sense`).
//!
//!     cargo run --release --example sense_aliasing -- --select
//!     cargo run --release --example sense_aliasing -- --seeds 21-25
//!
//! `--select` prints, for family seeds 1-5 (the selection seeds), the pairs made solvable by
//! each threshold of a long corridor; the shipped threshold is the one with the most. The
//! default prints the shipped threshold's counts by change on `--seeds` (held out: 21-25).

use clap::Parser;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::sense::{AddedSense, LONG_CORRIDOR_CELLS, sensed_conflict};

#[derive(Parser)]
struct Args {
    /// Family seeds, `A-B` or one seed.
    #[arg(long, default_value = "21-25")]
    seeds: String,
    /// Select the threshold on seeds 1-5 instead.
    #[arg(long)]
    select: bool,
}

fn seeds(text: &str) -> Vec<u64> {
    match text.split_once('-') {
        Some((a, b)) => (a.parse().expect("seed")..=b.parse().expect("seed")).collect(),
        None => vec![text.parse().expect("seed")],
    }
}

/// Per change: (aliased pairs, of those solvable with the sense at `long_from`).
fn count(seeds: &[u64], long_from: usize) -> Vec<(Change, usize, usize)> {
    let sense = [AddedSense::CorridorLength];
    Change::ALL
        .iter()
        .map(|&c| {
            let (mut aliased, mut parted) = (0, 0);
            for kind in Kind::ALL {
                for events in [6, 10] {
                    for &seed in seeds {
                        let f = generate_family(kind, events, seed).expect("generated");
                        let b = f.get(Some(c));
                        let plain = sensed_conflict(&f.original, b, &[], long_from);
                        if plain.expect("a way to the goal").is_none() {
                            continue;
                        }
                        aliased += 1;
                        let with = sensed_conflict(&f.original, b, &sense, long_from);
                        parted += usize::from(with.expect("a way").is_none());
                    }
                }
            }
            (c, aliased, parted)
        })
        .collect()
}

fn main() {
    let args = Args::parse();
    if args.select {
        println!("family seeds 1-5: aliased pairs made solvable, by threshold");
        for long_from in 2..=7 {
            let total: usize = count(&seeds("1-5"), long_from).iter().map(|c| c.2).sum();
            println!("long from {long_from} cells: {total}");
        }
        return;
    }
    println!(
        "family seeds {}, long from {LONG_CORRIDOR_CELLS} cells",
        args.seeds
    );
    println!("| change | aliased pairs | solvable with corridor_length |");
    println!("|---|---|---|");
    let rows = count(&seeds(&args.seeds), LONG_CORRIDOR_CELLS);
    for (c, aliased, parted) in &rows {
        println!("| {} | {aliased} | {parted} |", c.name());
    }
    let (a, p) = rows.iter().fold((0, 0), |(a, p), r| (a + r.1, p + r.2));
    println!("| all | {a} | {p} |");
}
