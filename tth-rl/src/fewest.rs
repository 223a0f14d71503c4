//! The fewest high-level units a network needs for a task: the exact utilities the learner
//! should reach are fitted by supervised training with growth, and the smallest network that
//! fits them is kept.
//!
//! What is fitted: along a task's taught path of `T` decisions, the action taken at decision
//! `t` (1-based) has the utility `gamma^(T-t)` (the paper's Fig. 3: 1 at the goal, 0.91 one
//! decision before, ...). The other actions get no value to reach, only a ceiling: they must
//! stay below the taught action, so that it stays greedy. Lin's rule never trains an action
//! that is not taken (Fig. 3 shows `move_forward` at -0.43 where it is not taken), so the
//! learner's own utilities say nothing of them but that; asking them to be 0 would count
//! units no learner needs (a sensation that wants `A` at 0.6 early and `B` at 0.69 later
//! needs one unit on `B`'s weight when `A` may stay at 0.6 throughout, two when `A` must drop
//! to 0 at the later step). In training, an untaken output above `u - 2 tolerance` (where `u`
//! is the taught action's utility there) is pulled to that ceiling, and left alone below it.
//!
//! How: the engine's learning rule with growth, epoch after epoch over the tasks' sequences
//! (each from reset activations), online, as the supervised trainer presents them; the
//! trainer's own datasets hold a full target per step and cannot say "anything below this",
//! so the epochs are run here on [`Tth::learn_partial_targets`]. A fit succeeds when every
//! taught utility is within the tolerance and every taught action strictly greedy. Each
//! attempt starts from a fresh network: the first from zero weights (the paper's), the others
//! from small uniform weights drawn from the seeded stream [`FEWEST_STREAM`]. Once a count is
//! found, every attempt is run again with the network capped one unit lower, until no capped
//! attempt fits.
//!
//! The result is an upper bound on the true minimum: growth picks its units greedily, and a
//! network grown otherwise might need fewer. Several tasks (the original and the changed maze
//! of a pair, a lifelong sequence) are fitted together, as one network must hold them all;
//! tasks that alias ([`first_conflict`]) cannot be fitted by any network on the events, and
//! are reported as not fitted without training.

use crate::imitation::{Demonstration, first_conflict};
use crate::preset::robust_network;
use serde::{Deserialize, Serialize};
use tth_core::rand::RngExt;
use tth_core::{InitialWeights, Preset, Tth, TthConfig};

/// The stream the restarts' initial weights are drawn from.
pub const FEWEST_STREAM: u64 = 0xfe_0e57;

/// How the fewest units are searched for.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FewestConfig {
    /// The network every attempt grows from (its widths are the task's).
    pub network: TthConfig,
    /// The discount of the utilities (the paper's 0.91).
    pub gamma: f64,
    /// Every taught utility within this of its target.
    pub tolerance: f64,
    /// Attempts after the first (zero weights), each from seeded initial weights.
    pub restarts: usize,
    /// The largest magnitude of a restart's initial weight.
    pub init_range: f64,
    /// The seed of [`FEWEST_STREAM`].
    pub seed: u64,
    /// The most epochs of one attempt.
    pub max_epochs: u64,
    /// An attempt whose taught utilities' squared error has not fallen by 1 % for this many
    /// epochs is abandoned.
    pub patience: u64,
}

impl Default for FewestConfig {
    /// The paper's utility network (the difference test, Theta 0.01) with normalised steps
    /// and on-change statistics ([`robust_network`]: fixed steps diverge along the deep chains
    /// long paths need; the step rule changes how a network is found, not what it can hold),
    /// the paper's discount, tolerance 0.01, three restarts of weights within 0.05, seed 1,
    /// 2,000 epochs an attempt, abandoned after 100 epochs without progress.
    fn default() -> Self {
        FewestConfig {
            network: robust_network(Preset::PaperUtilities.config(4, 4)),
            gamma: 0.91,
            tolerance: 0.01,
            restarts: 3,
            init_range: 0.05,
            seed: 1,
            max_epochs: 2000,
            patience: 100,
        }
    }
}

/// The smallest network found.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FewestUnits {
    /// The fewest high-level units of a network that fitted (an upper bound on the true
    /// minimum); `None` when no attempt fitted.
    pub units: Option<usize>,
    /// Whether any attempt fitted (false for aliased tasks, which are not trained).
    pub fitted: bool,
    /// Attempts run (the search's cost).
    pub attempts: usize,
    /// Their epochs in all.
    pub epochs: u64,
}

/// One decision of a task: what is seen, the action taught and its utility.
#[derive(Debug, Clone, PartialEq)]
pub struct UtilityStep {
    /// What is seen.
    pub observation: Vec<f64>,
    /// The action taught.
    pub action: usize,
    /// Its utility.
    pub utility: f64,
}

/// The exact utilities of a taught path: `gamma^(T-t)` for the action taken at decision `t`
/// of `T`.
pub fn exact_utilities(demo: &Demonstration, gamma: f64) -> Vec<UtilityStep> {
    let n = demo.steps.len();
    demo.steps
        .iter()
        .enumerate()
        .map(|(t, s)| UtilityStep {
            observation: s.observation.clone(),
            action: s.action,
            utility: gamma.powi((n - 1 - t) as i32),
        })
        .collect()
}

/// The utilities of several tasks learned in turn: each task's own ([`exact_utilities`]),
/// except that a decision whose history (the observations and actions before it, and its
/// observation) a later task shares takes the latest such task's utility. The learner
/// relearns a shared stretch for the task it is on (the paper's Fig. 6 shows Fig. 5's
/// utilities along the corridors Fig. 1 shares), and no network can give one history two
/// values.
pub fn sequence_utilities(demos: &[Demonstration], gamma: f64) -> Vec<Vec<UtilityStep>> {
    let mut tasks: Vec<Vec<UtilityStep>> =
        demos.iter().map(|d| exact_utilities(d, gamma)).collect();
    for i in 0..tasks.len() {
        let (earlier, later) = tasks.split_at_mut(i + 1);
        let task = &mut earlier[i];
        for other in later.iter() {
            let shared = shared_prefix(task, other);
            for (step, theirs) in task.iter_mut().zip(other).take(shared) {
                step.utility = theirs.utility;
            }
        }
    }
    tasks
}

/// How many first decisions two tasks share: the same observation and action at each.
fn shared_prefix(a: &[UtilityStep], b: &[UtilityStep]) -> usize {
    a.iter()
        .zip(b)
        .take_while(|(x, y)| x.observation == y.observation && x.action == y.action)
        .count()
}

/// The training targets of one step given the outputs: the taught utility, and the ceiling
/// for an untaken action above it (none below).
fn targets(step: &UtilityStep, out: &[f64], margin: f64, into: &mut [Option<f64>]) {
    let ceiling = step.utility - margin;
    for (k, (t, &o)) in into.iter_mut().zip(out).enumerate() {
        *t = if k == step.action {
            Some(step.utility)
        } else if o > ceiling {
            Some(ceiling)
        } else {
            None
        };
    }
}

/// Whether `net` fits every task: each taught utility within `tolerance`, each taught action
/// strictly greedy. A network whose outputs cannot be computed does not fit.
pub fn fits(net: &Tth, tasks: &[Vec<UtilityStep>], tolerance: f64) -> bool {
    let mut run = net.forward_state();
    tasks.iter().all(|task| {
        run.reset();
        task.iter().all(|step| {
            let Ok(out) = net.step_forward(&mut run, &step.observation) else {
                return false;
            };
            let taught = out[step.action];
            (taught - step.utility).abs() <= tolerance
                && out
                    .iter()
                    .enumerate()
                    .all(|(k, &o)| k == step.action || o < taught)
        })
    })
}

/// One attempt: a fresh network (capped at `cap` units) trained until it fits or the epochs
/// run out. The units of the fitted network, or `None`; and the epochs run.
fn attempt(
    config: &FewestConfig,
    tasks: &[Vec<UtilityStep>],
    init: InitialWeights,
    cap: Option<usize>,
) -> (Option<usize>, u64) {
    let mut network = config.network.clone().with_initial_weights(init);
    network.growth.max_units = cap;
    let Ok(mut net) = network.build() else {
        return (None, 0);
    };
    let margin = 2.0 * config.tolerance;
    let mut wanted = vec![None; net.outputs()];
    let mut best = (f64::INFINITY, 0);
    for epoch in 1..=config.max_epochs {
        let mut sse = 0.0;
        for task in tasks {
            net.reset();
            for step in task {
                let Ok(out) = net.step(&step.observation) else {
                    return (None, epoch);
                };
                sse += (out[step.action] - step.utility).powi(2);
                targets(step, out, margin, &mut wanted);
                if net.learn_partial_targets(&wanted).is_err() {
                    return (None, epoch);
                }
            }
        }
        if fits(&net, tasks, config.tolerance) {
            return (Some(net.high_level_units()), epoch);
        }
        // An attempt that has stopped getting better (a capped network that cannot hold the
        // contexts, mostly) is abandoned: most of a search's cost is its last, failing round.
        if sse < 0.99 * best.0 {
            best = (sse, epoch);
        } else if epoch - best.1 > config.patience {
            return (None, epoch);
        }
    }
    (None, config.max_epochs)
}

/// The initial weights of attempt `k`: zero for the first, then seeded uniform draws.
fn initial_weights(config: &FewestConfig) -> Vec<InitialWeights> {
    let mut rng = tth_core::rng::stream(config.seed, FEWEST_STREAM);
    let mut all = vec![InitialWeights::Zero];
    all.extend((0..config.restarts).map(|_| InitialWeights::Uniform {
        range: config.init_range,
        seed: rng.random::<u64>(),
    }));
    all
}

/// The fewest units a network needs to fit the exact utilities of every task at once (see the
/// module's documentation): the smallest count found over the attempts, then over attempts
/// capped one unit lower, until none fits. Aliased tasks are not trained.
pub fn fewest_units(demos: &[Demonstration], config: &FewestConfig) -> FewestUnits {
    let mut found = FewestUnits {
        units: None,
        fitted: false,
        attempts: 0,
        epochs: 0,
    };
    let aliased = demos.iter().enumerate().any(|(i, a)| {
        demos[i + 1..]
            .iter()
            .any(|b| first_conflict(a.decisions(), b.decisions()).is_some())
    });
    if aliased || demos.iter().all(|d| d.steps.is_empty()) {
        return found;
    }
    let tasks = sequence_utilities(demos, config.gamma);
    let inits = initial_weights(config);
    let mut cap = None;
    loop {
        let mut best: Option<usize> = None;
        for init in &inits {
            let (units, epochs) = attempt(config, &tasks, *init, cap);
            found.attempts += 1;
            found.epochs += epochs;
            best = match (best, units) {
                (Some(b), Some(u)) => Some(b.min(u)),
                (b, u) => b.or(u),
            };
        }
        let Some(units) = best else { break };
        found.units = Some(units);
        found.fitted = true;
        if units == 0 {
            break;
        }
        cap = Some(units - 1);
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imitation::DemoStep;

    fn demo(events: &[(usize, usize)]) -> Demonstration {
        Demonstration {
            steps: events
                .iter()
                .map(|&(o, a)| {
                    let mut observation = vec![0.0; 4];
                    observation[o] = 1.0;
                    DemoStep {
                        observation,
                        action: a,
                    }
                })
                .collect(),
        }
    }

    #[test]
    fn the_utilities_are_the_discounted_reward_of_the_goal() {
        let u = exact_utilities(&demo(&[(0, 1), (1, 2), (2, 3)]), 0.91);
        let values: Vec<f64> = u.iter().map(|s| s.utility).collect();
        assert_eq!(values, vec![0.91 * 0.91, 0.91, 1.0]);
    }

    #[test]
    fn a_path_of_distinct_sensations_needs_no_unit() {
        let found = fewest_units(&[demo(&[(0, 1), (1, 2), (2, 3)])], &FewestConfig::default());
        assert_eq!((found.units, found.fitted), (Some(0), true));
    }

    #[test]
    fn a_sensation_seen_twice_with_two_utilities_needs_a_context_unit() {
        // Sensation 0 at decisions 1 and 3 of 3: the same action, utilities 0.83 and 1; no
        // network without a unit gives one input two outputs.
        let found = fewest_units(&[demo(&[(0, 1), (1, 2), (0, 1)])], &FewestConfig::default());
        assert!(found.fitted);
        assert!(found.units.unwrap() >= 1, "{found:?}");
    }

    #[test]
    fn aliased_tasks_are_not_fitted() {
        let found = fewest_units(
            &[demo(&[(0, 1), (1, 2)]), demo(&[(0, 1), (1, 3)])],
            &FewestConfig::default(),
        );
        assert_eq!(
            (found.units, found.fitted, found.attempts),
            (None, false, 0)
        );
    }

    #[test]
    fn the_search_is_deterministic() {
        let d = [demo(&[(0, 1), (1, 2), (0, 3), (3, 0), (0, 1)])];
        let config = FewestConfig::default();
        assert_eq!(fewest_units(&d, &config), fewest_units(&d, &config));
    }
}
