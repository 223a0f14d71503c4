//! The learner following the teacher through generated families: every kind, a range of event
//! counts, each original maze with its three changed versions. The measure of
//! perception: mazes nobody tuned anything on (perception trains on other families).

use super::imitation::{ImitationConfig, ImitationRun, Sensing, run_imitation};
use super::senses::Senses;
use super::world::SimConfig;
use std::ops::RangeInclusive;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use tth_maze::family::{Change, Kind, generate_family};

/// Which generated maze a run was on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct FamilyMaze {
    pub kind: Kind,
    pub events: usize,
    pub seed: u64,
    /// The original (`None`) or a changed version.
    pub change: Option<Change>,
}

/// The original and the three changed versions.
pub const VERSIONS: [Option<Change>; 4] = [
    None,
    Some(Change::Goal),
    Some(Change::Wall),
    Some(Change::Start),
];

/// Imitation with `senses` (noise on, the run seeded with the family's seed) on every family of
/// every kind with `events` events and a seed of `seeds`, each version; `judge` keeps what is
/// wanted of each run. `jobs` threads share the families; the result is in the order of kind,
/// events, seed and version whatever the threads did.
pub fn follow_families<R: Send>(
    senses: &Senses,
    events: RangeInclusive<usize>,
    seeds: &[u64],
    jobs: usize,
    judge: impl Fn(&ImitationRun) -> R + Sync,
) -> Vec<(FamilyMaze, R)> {
    let sim = SimConfig::with_noise(true);
    let cfg = ImitationConfig::default();
    let specs: Vec<(Kind, usize, u64)> = Kind::ALL
        .into_iter()
        .flat_map(|k| {
            events
                .clone()
                .flat_map(move |e| seeds.iter().map(move |s| (k, e, *s)))
        })
        .collect();
    let next = AtomicUsize::new(0);
    let out = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1) {
            scope.spawn(|| {
                while let Some(&(kind, events, seed)) =
                    specs.get(next.fetch_add(1, Ordering::Relaxed))
                {
                    let Ok(family) = generate_family(kind, events, seed) else {
                        continue;
                    };
                    for change in VERSIONS {
                        let m = family.get(change);
                        let Some(run) =
                            run_imitation(m, &sim, &cfg, Sensing::Trained(senses), seed, false)
                        else {
                            continue;
                        };
                        let at = FamilyMaze {
                            kind,
                            events,
                            seed,
                            change,
                        };
                        let kept = judge(&run);
                        out.lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .push((at, kept));
                    }
                }
            });
        }
    });
    let mut runs = out.into_inner().unwrap_or_else(|e| e.into_inner());
    runs.sort_by_key(|(at, _)| *at);
    runs
}
