//! The episodes the continual learner ran to cut its successes' detours before replaying them
//! into LTM ([`DetourTrials`]), per learner: trials of the task beside the trials to learn it,
//! so a learner's cost in trials is both, and the report says how many the cut took.

use crate::record::RunRecord;
use serde::{Deserialize, Serialize};

/// A learner's detour trials, every stage of every run together.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct DetourTrials {
    pub learner: String,
    /// The learner's runs.
    pub runs: usize,
    /// Of those, the runs that ran any.
    pub cut_in: usize,
    /// Stages over the learner's runs, and the detour trials over them.
    pub stages: usize,
    pub trials: usize,
}

/// The detour trials per learner in the records' order; learners that ran none are left
/// out (as are the records from before the count was kept).
pub(super) fn detour_trials(records: &[RunRecord]) -> Vec<DetourTrials> {
    let mut out: Vec<DetourTrials> = Vec::new();
    for r in records {
        let learner = &r.entry.learner.name;
        let trials: usize = r.stages.iter().map(|s| s.detour_trials).sum();
        let at = match out.iter().position(|g| g.learner == *learner) {
            Some(at) => at,
            None => {
                out.push(DetourTrials {
                    learner: learner.clone(),
                    runs: 0,
                    cut_in: 0,
                    stages: 0,
                    trials: 0,
                });
                out.len() - 1
            }
        };
        let g = &mut out[at];
        g.runs += 1;
        g.cut_in += usize::from(trials > 0);
        g.stages += r.stages.len();
        g.trials += trials;
    }
    out.retain(|g| g.trials > 0);
    out
}
