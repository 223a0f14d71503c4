//! The soak test of issue 11: the continual learner on the decision-level task for a million
//! trials, its memory measured as it goes. The network is the paper's after imitation and
//! bootstrapping on the Fig. 1 task; the continual learner then lives on the Fig. 5 task (the
//! goal moved), trial after trial, keeping summary records only. At trial 1 and every power
//! of ten the example prints the bytes the program holds (a counting allocator's live bytes),
//! the resident set and its peak (`VmRSS`, `VmHWM` from `/proc/self/status`, Linux), LTM's
//! units, the replays the learner keeps and the share of solved trials since the last row;
//! at the end, how much the live bytes grew once the network had its last unit and the
//! learner's history of replays was full (it keeps the latest `KEPT_REPLAYS`).
//!
//! `cargo run --release --example continual_soak -- [--trials N] [--seed S]`

#[path = "../tests/support/counting.rs"]
mod counting;

use rand::RngExt;
use std::time::Instant;
use tth_input::Limits;
use tth_path::{PathEnv, PathTask};
use tth_rl::continual::KEPT_REPLAYS;
use tth_rl::phases::{bootstrap_phase, imitation_phase, streams};
use tth_rl::prelude::*;
use tth_rl::rng::stream;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str, default: u64| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .map_or(default, |v| v.parse().expect("a number"))
    };
    let trials = flag("--trials", 1_000_000) as usize;
    let seed = flag("--seed", 1);

    // The paper's phases 1 and 2, with the default unit cap as `tth paper` applies it.
    let limits = Limits::DEFAULT;
    let mut config = tth_rl::PhasesConfig::default();
    config.network.growth = limits.cap_growth(config.network.growth);
    config.utilities_growth = limits.cap_growth(config.utilities_growth);
    let fig1 = PathTask::fig1();
    let mut original = PathEnv::new(fig1.clone());
    let demo = fig1.demonstration();
    let (mut net, _) = imitation_phase(&mut original, &demo, &config)?;
    net.set_growth(config.utilities_growth.clone())?;
    let (net, _) = bootstrap_phase(net, &mut original, &demo, &config.bootstrap, seed)?;

    let mut changed = PathEnv::new(PathTask::fig5());
    let mut learner =
        ContinualLearner::new(net, config.continual, stream(seed, streams::ADAPTATION))?;
    let mut env_seeds = stream(seed, streams::ADAPTATION_ENV);

    println!(
        "continual learner on the Fig. 5 task, seed {seed}, {trials} trials (summary records)"
    );
    println!(
        "{:>9} {:>12} {:>10} {:>10} {:>6} {:>8} {:>8} {:>8}",
        "trial", "live bytes", "VmRSS kB", "VmHWM kB", "units", "replays", "solved", "time s"
    );
    let started = Instant::now();
    let (mut solved, mut since) = (0usize, 0usize);
    let mut last_growth = (0usize, learner.ltm().high_level_units());
    // Live bytes at the first row with the network at its last size and the replays' history
    // full, and at the end.
    let mut settled: Option<(usize, usize)> = None;
    let mut next_row = 1;
    for t in 1..=trials {
        let record = learner.trial(&mut changed, Trial::new(t).seeded(env_seeds.random()))?;
        solved += usize::from(record.solved);
        since += 1;
        let units = learner.ltm().high_level_units();
        if units != last_growth.1 {
            last_growth = (t, units);
            settled = None;
        }
        if t == next_row || t == trials {
            let live = counting::live_bytes();
            let (rss, hwm) = resident_kb();
            println!(
                "{t:>9} {live:>12} {rss:>10} {hwm:>10} {units:>6} {:>8} {:>7.1}% {:>8.1}",
                learner.replays().len(),
                100.0 * solved as f64 / since as f64,
                started.elapsed().as_secs_f64()
            );
            if learner.replays().len() == KEPT_REPLAYS {
                settled.get_or_insert((t, live));
            }
            (solved, since) = (0, 0);
            next_row = if next_row < 10 { 10 } else { next_row * 10 };
        }
    }
    let end = counting::live_bytes();
    println!(
        "LTM's last unit came at trial {} ({} units)",
        last_growth.0, last_growth.1
    );
    if let Some((t, live)) = settled {
        println!(
            "live bytes from trial {t} (network at its last size, {KEPT_REPLAYS} replays kept) \
             to the end: {live} -> {end} ({:+} bytes)",
            end as i64 - live as i64
        );
    }
    Ok(())
}

/// The resident set and its peak, in kB (0 where `/proc` is not there).
fn resident_kb() -> (u64, u64) {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
            .unwrap_or(0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}
