//! The randomised campaign against the sweep's inputs (issue 22): plans, and a run folder's
//! `runs.jsonl` and `plan.json`. Each surface is fed mutated copies of valid files (numbers
//! replaced by awkward ones, special characters, lines deleted, duplicated or moved, bytes
//! flipped, cuts and splices) and random bytes; whatever is accepted is used (a plan
//! expanded, records checked against the folder's plan and reported). Shared by
//! `tests/hostile_fuzz.rs` (a few hundred inputs) and `examples/hostile_campaign.rs` (10^5).
#![allow(dead_code)]

#[path = "../../../tests/support/counting.rs"]
mod counting;

pub use counting::peak_during;

use rand::{Rng, RngExt};
use std::path::{Path, PathBuf};
use tth_core::rng::Rng as ChaCha8Rng;
use tth_input::Limits;
use tth_sweep::plan::load::parse_plan;
use tth_sweep::plan::{expand, expand::plan_hash};
use tth_sweep::report::Report;
use tth_sweep::run::{Context, run};
use tth_sweep::store::{PlanMeta, check_records, parse_meta, parse_records};

/// The surfaces under test.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Surface {
    Plan,
    Runs,
    Meta,
}

impl Surface {
    pub const ALL: [Surface; 3] = [Surface::Plan, Surface::Runs, Surface::Meta];

    pub fn name(self) -> &'static str {
        match self {
            Surface::Plan => "plan",
            Surface::Runs => "runs.jsonl",
            Surface::Meta => "plan.json",
        }
    }

    /// The surface's stream of a campaign's or test's seed (its own, so that another
    /// surface's inputs never shift its draws).
    pub fn stream_id(self) -> u64 {
        match self {
            Surface::Plan => streams::PLAN,
            Surface::Runs => streams::RUNS,
            Surface::Meta => streams::META,
        }
    }
}

/// The named streams of a campaign's or test's seed (`tth_core::rng::stream`), one per
/// surface. A leaf: it imports nothing.
pub mod streams {
    pub const PLAN: u64 = 1;
    pub const RUNS: u64 = 2;
    pub const META: u64 = 3;
}

/// Where the sweep tests' plans live (their maze paths are relative to it).
pub fn plan_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/sweep")
}

/// The valid files: plans of files (generated families are left out: generating one takes
/// milliseconds, and a count mutated to thousands would make the campaign about the
/// generator's speed; their limits have tests of their own), and a folder's files made by
/// running a small plan here.
pub struct Corpus {
    pub plans: Vec<Vec<u8>>,
    pub runs: Vec<Vec<u8>>,
    pub metas: Vec<Vec<u8>>,
    /// The folder's plan, the records are checked against it.
    pub meta: PlanMeta,
}

const PLAN: &str = "name = \"hostile\"\nseeds = [1, 2]\nrelearn = true\nkeep_trials = false\n\n\
[[files]]\ntasks = [\"../../../mazes/fig1.maze\", \"../../../mazes/fig5.maze\"]\nlearners = [\"tab\"]\n\n\
[[files]]\neach = [\"../../../mazes/fig1.maze\"]\n\n\
[[learners]]\nname = \"tab\"\nlearner = \"tabular\"\nmax_trials = 40\nexploration = { epsilon_greedy = { epsilon = 0.2 } }\n\n\
[[learners]]\nname = \"w\"\nlearner = \"windowed\"\nwindow = 2\nmax_trials = 30\n\n\
[[learners]]\nname = \"q\"\nmax_trials = 5\nphases = { bootstrap = { tolerance = 0.05, max_trials = 10 }, network = { learning_rate = 0.4 } }\n";

impl Corpus {
    pub fn new() -> Corpus {
        // Parsed from its bytes, so nothing is written beside the tests' plans.
        let plan = parse_plan(
            "hostile.toml",
            PLAN.as_bytes(),
            &plan_folder(),
            "hostile",
            &Limits::DEFAULT,
            &|_, _| {},
        )
        .expect("the campaign's plan is valid");
        let runs = expand(&plan);
        let hash = plan_hash(&runs);
        let ctx = Context::default();
        let lines: Vec<Vec<u8>> = runs
            .iter()
            .map(|r| run(r, &hash, &ctx).to_line().expect("a record reads back"))
            .collect();
        let meta = PlanMeta {
            format: 1,
            plan: hash,
            name: plan.name.clone(),
            runs: runs.len(),
            shard: None,
            earlier: Vec::new(),
        };
        let small = std::fs::read(plan_folder().join("small.toml")).expect("a shipped plan");
        Corpus {
            plans: vec![PLAN.as_bytes().to_vec(), strip_generated(&small)],
            runs: vec![lines.concat(), lines[..2].concat()],
            metas: vec![
                serde_json::to_vec_pretty(&meta).unwrap(),
                serde_json::to_vec_pretty(&PlanMeta {
                    shard: Some([1, 3]),
                    earlier: vec!["0123456789abcdef".into()],
                    ..meta.clone()
                })
                .unwrap(),
            ],
            meta,
        }
    }

    pub fn of(&self, surface: Surface) -> &[Vec<u8>] {
        match surface {
            Surface::Plan => &self.plans,
            Surface::Runs => &self.runs,
            Surface::Meta => &self.metas,
        }
    }
}

impl Default for Corpus {
    fn default() -> Self {
        Corpus::new()
    }
}

/// A plan's text without its `[[generated]]` tables.
fn strip_generated(plan: &[u8]) -> Vec<u8> {
    let text = String::from_utf8_lossy(plan);
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if line.starts_with("[[") {
            skipping = line.starts_with("[[generated]]");
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    out.into_bytes()
}

/// Numbers and characters that have broken parsers.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "3",
    "1e308",
    "1e309",
    "-1e309",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "30000",
    "100001",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "9223372036854775807",
    "-9223372036854775808",
    "1e-320",
    "1048576",
    "0.5",
];
const SPECIALS: &[&str] = &[
    "\u{feff}",
    "\u{1b}[2J",
    "\0",
    "\r",
    "\t",
    "\n",
    "é",
    "\u{202e}",
    "\\",
    "\"",
    "#",
    "=",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "null",
    "true",
    "[[files]]",
    "[[learners]]",
    "[[generated]]",
    "'",
    "\"\"\"",
    "𝄞",
    "nan",
    "\"/dev/zero\"",
    "\"*\"",
    "\"..\"",
];

/// One random change of `input`, aware of numbers, symbols and lines.
pub fn mutate(rng: &mut impl Rng, input: &[u8], others: &[Vec<u8>]) -> Vec<u8> {
    let mut out = input.to_vec();
    let len = out.len();
    let at = |rng: &mut dyn rand::Rng, n: usize| if n == 0 { 0 } else { rng.random_range(0..=n) };
    match rng.random_range(0..9) {
        0 | 1 => {
            let starts: Vec<usize> = (0..len)
                .filter(|&i| out[i].is_ascii_digit() && (i == 0 || !out[i - 1].is_ascii_digit()))
                .collect();
            if !starts.is_empty() {
                let start = starts[rng.random_range(0..starts.len())];
                let end = (start..len)
                    .find(|&i| !(out[i].is_ascii_digit() || matches!(out[i], b'.' | b'e' | b'-')))
                    .unwrap_or(len);
                let with = NUMBERS[rng.random_range(0..NUMBERS.len())].as_bytes();
                out.splice(start..end, with.iter().copied());
            }
        }
        2 | 3 => {
            let with = SPECIALS[rng.random_range(0..SPECIALS.len())].as_bytes();
            let i = at(rng, len);
            let end = if rng.random_bool(0.5) {
                (i + 1).min(len)
            } else {
                i
            };
            out.splice(i..end, with.iter().copied());
        }
        4 => {
            let mut lines: Vec<&[u8]> = input.split_inclusive(|&b| b == b'\n').collect();
            if !lines.is_empty() {
                let i = rng.random_range(0..lines.len());
                match rng.random_range(0..3) {
                    0 => {
                        lines.remove(i);
                    }
                    1 => lines.insert(i, lines[i]),
                    _ => {
                        let line = lines.remove(i);
                        let j = rng.random_range(0..=lines.len());
                        lines.insert(j, line);
                    }
                }
                out = lines.concat();
            }
        }
        5 => {
            for _ in 0..rng.random_range(1..=4) {
                if !out.is_empty() {
                    let i = rng.random_range(0..out.len());
                    out[i] ^= 1 << rng.random_range(0..8);
                }
            }
        }
        6 => {
            let (a, b) = (at(rng, len), at(rng, len));
            let (a, b) = (a.min(b), a.max(b));
            if rng.random_bool(0.5) {
                out.drain(a..b);
            } else {
                let piece = out[a..b].to_vec();
                out.splice(b..b, piece);
            }
        }
        7 => out.truncate(at(rng, len)),
        _ => {
            let other = &others[rng.random_range(0..others.len())];
            let (a, b) = (at(rng, len), at(rng, other.len()));
            out.truncate(a);
            out.extend_from_slice(&other[b..]);
        }
    }
    out
}

/// The next input: a mutated valid file (up to three changes), or a tenth of the time
/// random bytes.
pub fn next_input(rng: &mut ChaCha8Rng, corpus: &[Vec<u8>]) -> Vec<u8> {
    if rng.random_bool(0.1) {
        let n = rng.random_range(0..512);
        return (0..n).map(|_| rng.random()).collect();
    }
    let mut input = corpus[rng.random_range(0..corpus.len())].clone();
    for _ in 0..rng.random_range(1..=3) {
        input = mutate(rng, &input, corpus);
    }
    input
}

/// The generator of one surface's inputs for seed `seed` (its own stream of the seed: never
/// another seed's by arithmetic, as `8 * seed + surface` once was).
pub fn generator(seed: u64, surface: Surface) -> ChaCha8Rng {
    tth_core::rng::stream(seed, surface.stream_id())
}

/// Feeds `input` to `surface` and uses what is accepted: whether it was, and the most bytes
/// allocated at once.
pub fn feed(surface: Surface, input: &[u8], corpus: &Corpus) -> (bool, usize) {
    peak_during(|| match surface {
        Surface::Plan => {
            let plan = parse_plan(
                "p.toml",
                input,
                &plan_folder(),
                "p",
                &Limits::DEFAULT,
                &|_, _| {},
            );
            match plan {
                Ok(plan) => {
                    let runs = expand(&plan);
                    let _ = plan_hash(&runs);
                    true
                }
                Err(e) => {
                    // Every plan error is placed or names its file.
                    let shown = e.to_string();
                    assert!(shown.contains(": "), "{shown}");
                    false
                }
            }
        }
        Surface::Runs => match parse_records(Path::new("runs.jsonl"), input) {
            Ok(found) => {
                let ok = check_records(Path::new("."), &corpus.meta, &found, None).is_ok();
                if ok {
                    let report = Report::new(&corpus.meta.name, &corpus.meta.plan, &found.records);
                    let _ = report.markdown();
                }
                ok
            }
            Err(_) => false,
        },
        Surface::Meta => parse_meta(Path::new("plan.json"), input).is_ok(),
    })
}
