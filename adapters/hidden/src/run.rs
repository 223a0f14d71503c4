//! One seeded run of a learner on a task: trials until its greedy policy is optimal (checked
//! exactly after every trial) or a budget of environment steps is spent.

use super::agent::{Agent, LearnerSpec};
use super::task::{Oracle, Task};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_rl::rng::stream;
use tth_rl::{Episode, QConfig, Result, RlError, Trial};

/// The random streams of a run: exploration, and the episodes (start states, the environment's
/// own noise).
const EXPLORATION_STREAM: u64 = 1;
const EPISODE_STREAM: u64 = 2;
/// The TTH learner's per-trial tie orders, when it breaks ties so.
const TIE_STREAM: u64 = 3;

/// What one run gave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub seed: u64,
    /// The greedy policy became optimal within the budget.
    pub solved: bool,
    /// Environment steps, summed over the trials, until then (or all spent).
    pub steps: u64,
    pub trials: u64,
    /// High-level units of the TTH, or entries of the table, at the end.
    pub units: usize,
    /// The TTH's greatest unit height (the window, for the table).
    pub height: usize,
    /// Numerical trouble that ended the run (learning diverged), with where.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
}

/// Whether an error is numerical trouble of the learner (which ends a run as failed and is
/// reported), rather than a fault of the program or the task: tth-rl's own test, so that a
/// utility beyond the Q-learner's bound counts as well as a diverged network.
fn numerical(e: &RlError) -> bool {
    tth_rl::replay::is_divergence(e)
}

/// Runs `learner` on `task` with `seed` until its greedy policy is optimal or `budget`
/// environment steps are spent.
pub fn run(task: &Task, learner: &LearnerSpec, seed: u64, budget: u64) -> Result<RunRecord> {
    let oracle = task.oracle()?;
    run_with(task, &oracle, learner, seed, budget)
}

/// As [`run`], with the task's exact test solved already.
pub fn run_with(
    task: &Task,
    oracle: &Oracle,
    learner: &LearnerSpec,
    seed: u64,
    budget: u64,
) -> Result<RunRecord> {
    train(task, oracle, learner, seed, budget).map(|(record, _)| record)
}

/// As [`run_with`], giving back the learner as it ended too.
pub fn train(
    task: &Task,
    oracle: &Oracle,
    learner: &LearnerSpec,
    seed: u64,
    budget: u64,
) -> Result<(RunRecord, Agent)> {
    let (observations, actions) = task.shape();
    let config = QConfig {
        gamma: task.gamma(),
        max_steps: task.trial_steps(),
    };
    let mut agent = learner.build(
        observations,
        actions,
        config,
        stream(seed, EXPLORATION_STREAM),
        stream(seed, TIE_STREAM),
    )?;
    let mut env = task.env();
    let mut episodes = stream(seed, EPISODE_STREAM);
    let starts = env.start_states();
    let mut record = RunRecord {
        seed,
        solved: false,
        steps: 0,
        trials: 0,
        units: 0,
        height: 0,
        failure: None,
    };
    while record.steps < budget {
        record.trials += 1;
        let episode = Episode {
            seed: episodes.random::<u64>(),
            start: episodes.random_range(0..starts),
        };
        let trial = agent
            .trial(
                env.as_mut(),
                Trial::new(record.trials as usize).in_episode(episode),
            )
            .and_then(|steps| {
                record.steps += steps as u64;
                oracle.is_optimal(&mut agent.policy(), task)
            });
        match trial {
            Ok(true) => {
                record.solved = true;
                break;
            }
            Ok(false) => {}
            Err(e) if numerical(&e) => {
                record.failure = Some(format!("trial {}: {e}", record.trials));
                break;
            }
            Err(e) => return Err(e),
        }
    }
    record.units = agent.units();
    record.height = agent.height();
    Ok((record, agent))
}
