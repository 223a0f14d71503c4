//! The tables the measuring stick prints: passed of total by kind and event count for each
//! stage, by version, and the failures by stage with their messages counted together.

use crate::runs::Run;
use std::collections::BTreeMap;
use tth_maze::family::{Change, Kind};

/// details in parentheses, the event's number), so that alike failures count together.
fn gist(message: &str) -> String {
    let mut out = String::new();
    let mut depth = 0usize;
    let mut quoted = false;
    for ch in message.chars() {
        match ch {
            '`' => {
                quoted = !quoted;
                if quoted {
                    out.push_str("<maze>");
                }
            }
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            _ if quoted || depth > 0 => {}
            _ => out.push(ch),
        }
    }
    let out = out
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace(" :", ":");
    match out.strip_prefix("event ") {
        Some(rest) => format!(
            "an event{}",
            rest.trim_start_matches(|c: char| c.is_ascii_digit())
        ),
        None => out,
    }
}

/// `passed/total`, with the percentage when `percent`.
fn share(passed: usize, total: usize, percent: bool) -> String {
    match total {
        0 => "-".into(),
        _ if percent => format!("{passed}/{total} ({} %)", percentage(passed, total)),
        _ => format!("{passed}/{total}"),
    }
}

/// Whole percent, except where rounding would claim all or none of a share that is neither:
/// 836 of 840 is 99.5 %, not 100 %.
fn percentage(passed: usize, total: usize) -> String {
    let p = 100.0 * passed as f64 / total as f64;
    if (passed < total && p >= 99.5) || (passed > 0 && p < 0.5) {
        format!("{p:.1}")
    } else {
        format!("{p:.0}")
    }
}

/// What each stage's table says a run passed.
fn stage_title(stage: &str) -> &'static str {
    match stage {
        "sim" => {
            "`tth sim`: every perceived event equal to the grid's (original and three changed versions)"
        }
        "abstract" => {
            "`tth paper --env abstract`: imitation, bootstrap, adaptation, original still solved (one run per change)"
        }
        _ => "`tth paper` in the simulator: the same four (one run per change)",
    }
}

/// Passed of total for the runs `pick` takes.
fn tally(runs: &[&Run], percent: bool, pick: impl Fn(&Run) -> bool) -> String {
    let of: Vec<&&Run> = runs.iter().filter(|r| pick(r)).collect();
    share(of.iter().filter(|r| r.passed).count(), of.len(), percent)
}

/// Whether bootstrapping converged within 3 trials per event of the original's path.
fn quick_bootstrap(r: &Run) -> bool {
    let converged = !matches!(r.failed_at, Some("following" | "imitation" | "bootstrap"));
    converged && r.bootstrap_trials.is_some_and(|t| t <= 3 * r.events)
}

/// Kinds down, event counts across (and all of them together): `cell` of the runs in each,
/// with a percentage in the last column.
fn table(of: &[&Run], kinds: &[Kind], events: &[usize], cell: &dyn Fn(&[&Run], bool) -> String) {
    let head: Vec<String> = events.iter().map(|e| format!("{e} events")).collect();
    println!("| kind | {} | all |", head.join(" | "));
    println!("|---|{}---|", "---|".repeat(events.len()));
    for kind in kinds.iter().map(Some).chain([None]) {
        let of_kind: Vec<&Run> = (of.iter().copied())
            .filter(|r| kind.is_none_or(|k| r.kind == *k))
            .collect();
        let cells: Vec<String> = events
            .iter()
            .map(|e| {
                let these: Vec<&Run> = of_kind.iter().copied().filter(|r| r.events == *e).collect();
                cell(&these, false)
            })
            .collect();
        let label = kind.map_or("**every kind**".to_string(), |k| k.to_string());
        println!(
            "| {label} | {} | {} |",
            cells.join(" | "),
            cell(&of_kind, true)
        );
    }
    println!();
}

/// One table per stage: kinds down, event counts across; for the paper's stages also the
/// pairs one network can solve, and the bootstrapping and adaptation budgets.
pub fn print_tables(runs: &[Run], stages: &[&'static str], adaptation_budget: usize) {
    let mut kinds: Vec<Kind> = runs.iter().map(|r| r.kind).collect();
    kinds.dedup();
    let mut events: Vec<usize> = runs.iter().map(|r| r.events).collect();
    events.sort_unstable();
    events.dedup();
    for stage in stages {
        let of: Vec<&Run> = runs.iter().filter(|r| r.stage == *stage).collect();
        let show = |cell: &dyn Fn(&[&Run], bool) -> String| table(&of, &kinds, &events, cell);
        println!("{}\n", stage_title(stage));
        show(&|these, pct| tally(these, pct, |_| true));
        if *stage == "sim" {
            continue;
        }
        let impossible = of.iter().filter(|r| r.both_solvable == Some(false)).count();
        println!(
            "{stage}, the same four where one network can solve both mazes of the pair \
             (`Demonstration::conflict_with`: no two decisions after the same observations ask \
             for different actions; none can in {impossible} of {} pairs), passed of such pairs:\n",
            of.len()
        );
        show(&|these, pct| tally(these, pct, |r| r.both_solvable == Some(true)));
        println!(
            "{stage}: bootstrapping converged within 3 trials per event of the original (mazes, \
             counted once per change), and the most adaptation trials of a run (budget \
             {adaptation_budget}):\n"
        );
        show(&|these, pct| {
            let quick = these.iter().filter(|r| quick_bootstrap(r)).count();
            let most = these.iter().filter_map(|r| r.adaptation_trials).max();
            format!("{}, {}", share(quick, these.len(), pct), most.unwrap_or(0))
        });
        println!(
            "{stage}: adaptation trials of the completed runs where one network can solve both \
             mazes (median, 90th percentile, most), and high-level units grown in bootstrapping \
             and in adaptation (means):\n"
        );
        show(&|these, _| {
            let done: Vec<&&Run> = these
                .iter()
                .filter(|r| r.passed && r.both_solvable == Some(true))
                .collect();
            let mut trials: Vec<usize> = done.iter().filter_map(|r| r.adaptation_trials).collect();
            trials.sort_unstable();
            let grown = |i: usize| {
                let d: Vec<f64> = done
                    .iter()
                    .filter_map(|r| Some(r.units[i + 1]? as f64 - r.units[i]? as f64))
                    .collect();
                if d.is_empty() {
                    0.0
                } else {
                    d.iter().sum::<f64>() / d.len() as f64
                }
            };
            match trials.len() {
                0 => "-".into(),
                n => format!(
                    "{}/{}/{}; +{:.1} +{:.1}",
                    trials[(n - 1) / 2],
                    trials[((n as f64 * 0.9).ceil() as usize).clamp(1, n) - 1],
                    trials[n - 1],
                    grown(0),
                    grown(1)
                ),
            }
        });
    }
    let all: Vec<&Run> = runs.iter().collect();
    for s in stages {
        let versions: Vec<String> = [
            None,
            Some(Change::Goal),
            Some(Change::Wall),
            Some(Change::Start),
        ]
        .into_iter()
        .filter(|c| s == &"sim" || c.is_some())
        .map(|c| {
            let name = c.map_or("original".to_string(), |c| format!("{} moved", c.name()));
            format!(
                "{name} {}",
                tally(&all, true, |r| r.stage == *s && r.change == c)
            )
        })
        .collect();
        println!("{s} by version: {}", versions.join(", "));
    }
    println!("\nFailures by stage (count, then the messages, most frequent first):");
    for s in stages {
        let mut by_stage: BTreeMap<&str, BTreeMap<String, usize>> = BTreeMap::new();
        for r in runs.iter().filter(|r| r.stage == *s && !r.passed) {
            let stage = r.failed_at.unwrap_or("?");
            *by_stage
                .entry(stage)
                .or_default()
                .entry(gist(&r.message))
                .or_default() += 1;
        }
        for (stage, messages) in by_stage {
            let n: usize = messages.values().sum();
            let mut m: Vec<(String, usize)> = messages.into_iter().collect();
            m.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
            let shown: Vec<String> = m
                .iter()
                .take(4)
                .map(|(msg, k)| format!("{k} x \"{msg}\""))
                .collect();
            let more = if m.len() > 4 {
                format!("; {} other messages", m.len() - 4)
            } else {
                String::new()
            };
            println!("- {s}, {stage}: {n} runs: {}{more}", shown.join("; "));
        }
    }
}
