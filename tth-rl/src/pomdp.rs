//! Deterministic POMDPs given by their states: hidden states, an observation of each, and a
//! deterministic transition; an episode starts in one of several start states, each equally
//! likely. McCallum's cheese maze and the T-maze are of this kind.
//!
//! For such a task the best a learner can do from its observations alone is computable exactly:
//! after any history the learner knows the set of states it may be in (the start states whose
//! observations and transitions agree with the history, with multiplicity when two of them have
//! merged), and the best policy over histories is the best policy over these sets.
//! [`optimal_return`] finds it by value iteration on every set reachable from the start, and
//! [`evaluate`] measures a greedy policy from every start state, so the two can be compared
//! without sampling.

use crate::error::{Result, RlError};
use crate::policy::GreedyPolicy;
use std::collections::BTreeMap;

/// What an action does in a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PomdpStep<S> {
    /// The state after the action.
    pub next: S,
    /// The reward for the action.
    pub reward: f64,
    /// The episode ends with this action.
    pub terminal: bool,
}

/// A deterministic POMDP with a uniform distribution over its start states.
pub trait DeterministicPomdp {
    /// A hidden state.
    type State: Copy + Ord + std::fmt::Debug;
    /// The states an episode may start in, each with probability `1 / starts().len()`.
    fn starts(&self) -> Vec<Self::State>;
    /// The actions' names (their number is the number of actions).
    fn action_names(&self) -> Vec<String>;
    /// The number of actions.
    fn actions(&self) -> usize {
        self.action_names().len()
    }
    /// The number of distinct observations (the learner sees them one-hot).
    fn observations(&self) -> usize;
    /// The observation of a state, in `0..observations()`.
    fn observe(&self, state: Self::State) -> usize;
    /// What `action` does in `state`.
    fn transition(&self, state: Self::State, action: usize) -> PomdpStep<Self::State>;
}

/// Writes the one-hot vector of `observation` into `out`.
pub fn one_hot(observation: usize, out: &mut [f64]) {
    out.fill(0.0);
    out[observation] = 1.0;
}

/// The most belief sets [`optimal_return`] explores before giving up.
pub const MAX_BELIEFS: usize = 1_000_000;
/// Value-iteration sweeps at most.
const MAX_SWEEPS: usize = 1_000_000;

/// States the learner may be in, with how many start states led to each.
type Belief<S> = Vec<(S, u32)>;

struct Edge {
    /// The rewards of the action, summed over the states of the set.
    reward: f64,
    /// The sets after the action, one per observation that can follow.
    children: Vec<usize>,
}

/// The largest expected discounted return (`gamma` < 1) from a uniformly drawn start state
/// that any policy acting on the observation history alone can earn.
pub fn optimal_return<P: DeterministicPomdp>(pomdp: &P, gamma: f64) -> Result<f64> {
    if !(0.0..1.0).contains(&gamma) {
        return Err(RlError::InvalidConfig {
            field: "gamma",
            reason: format!("{gamma}: the exact optimum needs a discount in [0, 1)"),
        });
    }
    let starts = pomdp.starts();
    let mut index: BTreeMap<Belief<P::State>, usize> = BTreeMap::new();
    let mut beliefs: Vec<Belief<P::State>> = Vec::new();
    let mut intern = |b: Belief<P::State>, beliefs: &mut Vec<Belief<P::State>>| -> usize {
        *index.entry(b.clone()).or_insert_with(|| {
            beliefs.push(b);
            beliefs.len() - 1
        })
    };
    let roots: Vec<usize> = split(pomdp, starts.iter().map(|&s| (s, 1)))
        .into_iter()
        .map(|b| intern(b, &mut beliefs))
        .collect();
    let mut edges: Vec<Vec<Edge>> = Vec::new();
    while edges.len() < beliefs.len() {
        if beliefs.len() > MAX_BELIEFS {
            return Err(RlError::NotConverged(format!(
                "more than {MAX_BELIEFS} belief sets: the task is too large to solve exactly"
            )));
        }
        let belief = beliefs[edges.len()].clone();
        let mut out = Vec::with_capacity(pomdp.actions());
        for action in 0..pomdp.actions() {
            let mut reward = 0.0;
            let mut next = Vec::new();
            for &(s, count) in &belief {
                let step = pomdp.transition(s, action);
                reward += f64::from(count) * step.reward;
                if !step.terminal {
                    next.push((step.next, count));
                }
            }
            let children = split(pomdp, next)
                .into_iter()
                .map(|b| intern(b, &mut beliefs))
                .collect();
            out.push(Edge { reward, children });
        }
        edges.push(out);
    }
    let scale = edges
        .iter()
        .flatten()
        .map(|e| e.reward.abs())
        .fold(1.0, f64::max);
    let mut value = vec![0.0; beliefs.len()];
    for _ in 0..MAX_SWEEPS {
        let mut change: f64 = 0.0;
        for (b, actions) in edges.iter().enumerate() {
            let best = actions
                .iter()
                .map(|e| e.reward + gamma * e.children.iter().map(|&c| value[c]).sum::<f64>())
                .fold(f64::NEG_INFINITY, f64::max);
            change = change.max((best - value[b]).abs());
            value[b] = best;
        }
        if change <= 1e-13 * scale {
            let total: f64 = roots.iter().map(|&r| value[r]).sum();
            return Ok(total / starts.len() as f64);
        }
    }
    Err(RlError::NotConverged(
        "value iteration on the belief sets did not converge".into(),
    ))
}

/// Groups weighted states by their observation into belief sets (sorted, merged).
fn split<P: DeterministicPomdp>(
    pomdp: &P,
    states: impl IntoIterator<Item = (P::State, u32)>,
) -> Vec<Belief<P::State>> {
    let mut by_observation: BTreeMap<usize, BTreeMap<P::State, u32>> = BTreeMap::new();
    for (s, count) in states {
        *by_observation
            .entry(pomdp.observe(s))
            .or_default()
            .entry(s)
            .or_default() += count;
    }
    by_observation
        .into_values()
        .map(|m| m.into_iter().collect())
        .collect()
}

/// A greedy policy's episode from one start state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartOutcome {
    /// The discounted return.
    pub discounted: f64,
    /// Decisions taken.
    pub steps: usize,
    /// The episode ended by itself (not cut by the step limit, not stopped by a tie).
    pub ended: bool,
    /// The policy met a tie for the best action (and the episode was stopped there).
    pub tied: bool,
}

/// A greedy policy measured from every start state.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// One outcome per start state, in the order of `starts()`.
    pub starts: Vec<StartOutcome>,
}

impl Evaluation {
    /// The mean discounted return over the start states.
    pub fn mean_return(&self) -> f64 {
        self.starts.iter().map(|s| s.discounted).sum::<f64>() / self.starts.len().max(1) as f64
    }

    /// Whether the policy is optimal: no tie anywhere, and its mean return equals `optimum`
    /// (to rounding; nothing can exceed it).
    pub fn is_optimal(&self, optimum: f64) -> bool {
        let tolerance = 1e-9 * optimum.abs().max(1.0);
        self.starts.iter().all(|s| !s.tied) && self.mean_return() >= optimum - tolerance
    }
}

/// Runs `policy` greedily from every start state of `pomdp` for at most `max_steps` decisions
/// each. A tie for the best action stops that episode (a policy that needs luck has not
/// learned the task).
pub fn evaluate<P: DeterministicPomdp, G: GreedyPolicy + ?Sized>(
    pomdp: &P,
    policy: &mut G,
    gamma: f64,
    max_steps: usize,
) -> Result<Evaluation> {
    let mut observation = vec![0.0; pomdp.observations()];
    let mut starts = Vec::new();
    for start in pomdp.starts() {
        policy.reset();
        let mut state = start;
        let mut outcome = StartOutcome {
            discounted: 0.0,
            steps: 0,
            ended: false,
            tied: false,
        };
        let mut discount = 1.0;
        while outcome.steps < max_steps {
            one_hot(pomdp.observe(state), &mut observation);
            let Some(action) = policy.act(&observation)? else {
                outcome.tied = true;
                break;
            };
            let step = pomdp.transition(state, action);
            outcome.discounted += discount * step.reward;
            outcome.steps += 1;
            discount *= gamma;
            if step.terminal {
                outcome.ended = true;
                break;
            }
            state = step.next;
        }
        starts.push(outcome);
    }
    Ok(Evaluation { starts })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A corridor of 3 cells (0, 1, 2), all looking alike; action 1 moves right, action 0
    /// left (a wall at 0); moving right from 2 earns 1 and ends. Starts in 0 or 2.
    #[derive(Debug)]
    struct Corridor;

    impl DeterministicPomdp for Corridor {
        type State = u8;
        fn starts(&self) -> Vec<u8> {
            vec![0, 2]
        }
        fn action_names(&self) -> Vec<String> {
            vec!["left".into(), "right".into()]
        }
        fn observations(&self) -> usize {
            1
        }
        fn observe(&self, _: u8) -> usize {
            0
        }
        fn transition(&self, s: u8, a: usize) -> PomdpStep<u8> {
            match (s, a) {
                (2, 1) => PomdpStep {
                    next: 2,
                    reward: 1.0,
                    terminal: true,
                },
                (s, 1) => PomdpStep {
                    next: s + 1,
                    reward: 0.0,
                    terminal: false,
                },
                (s, _) => PomdpStep {
                    next: s.saturating_sub(1),
                    reward: 0.0,
                    terminal: false,
                },
            }
        }
    }

    /// Always the same action.
    struct Constant(usize);
    impl GreedyPolicy for Constant {
        fn reset(&mut self) {}
        fn act(&mut self, _: &[f64]) -> Result<Option<usize>> {
            Ok(Some(self.0))
        }
    }

    #[test]
    fn the_optimum_over_histories_and_a_policy_that_meets_it() {
        // Going right always is optimal: 1 step from 2, 3 from 0.
        let g = 0.9;
        let best = optimal_return(&Corridor, g).unwrap();
        assert!((best - (1.0 + g * g) / 2.0).abs() < 1e-12, "{best}");
        let right = evaluate(&Corridor, &mut Constant(1), g, 10).unwrap();
        assert!(right.is_optimal(best));
        assert_eq!(right.starts[1].steps, 1);
        let left = evaluate(&Corridor, &mut Constant(0), g, 10).unwrap();
        assert!(!left.is_optimal(best));
        assert!(!left.starts[0].ended, "cut by the step limit");
    }
}
