//! The runs a unit cap refused growth ([`RefusedGrowth`]), per learner: their units are the
//! cap's, not what the task asked for, so the report says which they are.

use crate::record::RunRecord;
use serde::{Deserialize, Serialize};

/// A learner's runs that a unit cap refused growth.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RefusedGrowth {
    pub learner: String,
    /// Runs refused at least one unit.
    pub runs: usize,
    /// Refusals over those runs.
    pub refusals: u64,
}

/// The runs refused growth by their cap, per learner in the records' order.
pub(super) fn refused_growth(records: &[RunRecord]) -> Vec<RefusedGrowth> {
    let mut out: Vec<RefusedGrowth> = Vec::new();
    for r in records {
        let refusals = r.stages.last().map_or(0, |s| s.refused_growth);
        if refusals == 0 {
            continue;
        }
        let learner = &r.entry.learner.name;
        match out.iter_mut().find(|g| g.learner == *learner) {
            Some(g) => {
                g.runs += 1;
                g.refusals += refusals;
            }
            None => out.push(RefusedGrowth {
                learner: learner.clone(),
                runs: 1,
                refusals,
            }),
        }
    }
    out
}
