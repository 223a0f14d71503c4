//! A plan as a list of runs. A run is one task sequence, one learner, one seed; its id is a
//! hash of exactly that (the mazes by content, the learner with every parameter resolved), so
//! it does not depend on where the run stands in the plan, on the order of expansion or on
//! sharding, and a record stays attached to the run that made it. The plan's hash is the hash
//! of its sorted run ids: two plans with the same runs are the same plan.

use super::midlife::MidlifeAction;
use super::spec::{EnvKind, MazeFile, Plan, SourceInfo};
use crate::learner::LearnerSpec;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use tth_core::envelope::fnv1a64;
use tth_maze::{AddedSense, TrialRule};

/// A task of a run: the maze's name and a hash of its text.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TaskRef {
    pub name: String,
    /// FNV-1a 64 of the maze file's text, in hex.
    pub hash: String,
}

/// Everything that decides what a run does: what its id is the hash of.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunEntry {
    pub env: EnvKind,
    /// The seed the simulator's perception was trained with (the simulator only).
    pub perception_seed: Option<u64>,
    pub source: SourceInfo,
    pub tasks: Vec<TaskRef>,
    pub learner: LearnerSpec,
    pub seed: u64,
    /// Earlier tasks no longer solved are relearned on a copy after each task.
    pub relearn: bool,
    /// The record keeps every trial's row (else a summary of each stage's trials).
    pub keep_trials: bool,
    /// How trials end. Every entry made now spells it; an entry without it was recorded
    /// before plans had the field, when every run was `no-progress`'s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial_rule: Option<TrialRule>,
    /// A behaviour gained in mid-life (absent from entries without one, whose ids it leaves
    /// as they were).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub add_action: Option<MidlifeAction>,
    /// A sensation gained in mid-life at the first conflict (absent from entries without
    /// one, whose ids it leaves as they were).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub add_sense: Option<AddedSense>,
}

impl RunEntry {
    /// How this run's trials end (`no-progress` for an entry recorded before the field).
    pub fn rule(&self) -> TrialRule {
        self.trial_rule.unwrap_or(TrialRule::NoProgress)
    }
}

/// A run ready to go: its id, its place in the plan and the mazes it needs.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    pub id: String,
    /// The run's position in the plan (sequences, then seeds, then learners).
    pub index: usize,
    pub entry: RunEntry,
    pub mazes: Arc<Vec<MazeFile>>,
}

fn hex(bytes: &[u8]) -> String {
    format!("{:016x}", fnv1a64(bytes))
}

impl RunEntry {
    /// The run's stable id: the hash of the entry with a `no-progress` rule left out, as the
    /// entries recorded before the field were (so that an old folder's runs keep their ids and
    /// a plan naming `no-progress` resumes them, while a plan without the field, now the
    /// paper's rule, has other ids and is refused there as another plan).
    ///
    /// Learner settings added since ids were first made print `null` when off
    /// ([`ADDED_OFF`]); they are left out of the hash then, so that a run which does not use
    /// them keeps the id it had before they existed.
    pub fn id(&self) -> String {
        let mut canonical = self.clone();
        if canonical.rule() == TrialRule::NoProgress {
            canonical.trial_rule = None;
        }
        let mut text = serde_json::to_string(&canonical).expect("a run entry serialises");
        for field in ADDED_OFF {
            // Never a struct's first field, so always after a comma; inside a string a quote
            // is escaped (`\"`), so the pattern cannot match a name's text.
            text = text.replace(&format!(",\"{field}\":null"), "");
        }
        hex(text.as_bytes())
    }
}

/// Settings of the learners' configurations (`tth-rl`'s phases) that came after the first
/// run ids and are `null` when off: `retry_statistics` of imitation, of bootstrapping and of
/// the continual learner's replay.
pub const ADDED_OFF: [&str; 1] = ["retry_statistics"];

/// Every run of the plan, in plan order: each sequence, each seed, each learner (learners
/// innermost, so the plan's first runs try every learner). A run the plan names twice (the
/// same mazes, learner and seed) is kept once.
pub fn expand(plan: &Plan) -> Vec<RunSpec> {
    let mut runs: Vec<RunSpec> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for sequence in &plan.sequences {
        let mazes = Arc::new(sequence.tasks.clone());
        let tasks: Vec<TaskRef> = sequence
            .tasks
            .iter()
            .map(|m| TaskRef {
                name: m.name.clone(),
                hash: hex(m.text.as_bytes()),
            })
            .collect();
        for &seed in &plan.seeds {
            let named = |l: &&LearnerSpec| {
                sequence
                    .learners
                    .as_ref()
                    .is_none_or(|names| names.contains(&l.name))
            };
            for learner in plan.learners.iter().filter(named) {
                let entry = RunEntry {
                    env: plan.env,
                    perception_seed: (plan.env == EnvKind::Khepera).then_some(plan.perception_seed),
                    source: sequence.info.clone(),
                    tasks: tasks.clone(),
                    learner: learner.clone(),
                    seed,
                    relearn: plan.relearn,
                    keep_trials: plan.keep_trials,
                    trial_rule: Some(plan.trial_rule),
                    add_action: sequence.add_action,
                    add_sense: plan.add_sense,
                };
                let id = entry.id();
                if !seen.insert(id.clone()) {
                    continue;
                }
                runs.push(RunSpec {
                    id,
                    index: runs.len(),
                    entry,
                    mazes: Arc::clone(&mazes),
                });
            }
        }
    }
    runs
}

/// The plan's hash: of its run ids, sorted.
pub fn plan_hash(runs: &[RunSpec]) -> String {
    let mut ids: Vec<&str> = runs.iter().map(|r| r.id.as_str()).collect();
    ids.sort_unstable();
    ids.dedup();
    hex(ids.join("\n").as_bytes())
}

/// Slice `shard` of `shards` (0-based): the runs at every `shards`-th place of the runs sorted
/// by id, starting at `shard`. Slices are disjoint, cover the plan, differ in size by at most
/// one, and do not depend on the plan's order. Returned in plan order.
pub fn shard(runs: &[RunSpec], shard: usize, shards: usize) -> Vec<RunSpec> {
    let mut by_id: Vec<&RunSpec> = runs.iter().collect();
    by_id.sort_by(|a, b| a.id.cmp(&b.id));
    let mut mine: Vec<RunSpec> = by_id
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i % shards == shard)
        .map(|(_, r)| r.clone())
        .collect();
    mine.sort_by_key(|r| r.index);
    mine
}
