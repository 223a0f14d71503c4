//! The optimal policy of the Tiger problem, exactly, and a check of a greedy policy against it.
//!
//! After `l` hear-left and `r` hear-right the belief that the tiger is left depends on
//! `d = l - r` alone: `b(d) = a^d / (a^d + (1 - a)^d)` with `a = 0.85`. Opening left is worth
//! `-100 b + 10 (1 - b)`, opening right `10 b - 100 (1 - b)`, listening
//! `-1 + gamma (p(d) V(d + 1) + (1 - p(d)) V(d - 1))` with `p(d) = a b + (1 - a)(1 - b)` the
//! chance of hearing left. Beyond some `|d| = D` opening beats any listening, whose value is at
//! most `-1 + 10 gamma`; so `V(±D)` is the value of opening, and value iteration on the
//! beliefs in between is exact. The optimal action is a function of `d`.
//!
//! A learner does not see `d`, only its history of observations. [`check`] walks every history
//! its greedy policy can meet, up to `depth` listens: at each decision the greedy action must be
//! an optimal one for the history's belief; where it listens both observations are followed.
//! Histories deeper than `depth` are not checked; [`unchecked_probability`] is the chance that
//! an episode of the optimal policy reaches one.

use super::{
    HEAR_LEFT, HEAR_RIGHT, LISTEN, LISTEN_ACCURACY, LISTEN_REWARD, START, TIGER_REWARD,
    TREASURE_REWARD, observation,
};
use tth_rl::{GreedyPolicy, Result, RlError};

/// The optimal values and actions over the beliefs `d = -D..=D`.
#[derive(Debug, Clone, PartialEq)]
pub struct TigerOptimum {
    pub gamma: f64,
    /// The belief index beyond which opening is optimal whatever comes.
    pub bound: i32,
    values: Vec<f64>,
    /// The optimal actions of each belief (more than one where they tie).
    best: Vec<Vec<usize>>,
}

/// The probability that the tiger is left after a count difference `d`.
pub fn belief(d: i32) -> f64 {
    let a = LISTEN_ACCURACY.powi(d);
    let b = (1.0 - LISTEN_ACCURACY).powi(d);
    a / (a + b)
}

fn open_values(d: i32) -> [f64; 2] {
    let b = belief(d);
    [
        b * TIGER_REWARD + (1.0 - b) * TREASURE_REWARD,
        b * TREASURE_REWARD + (1.0 - b) * TIGER_REWARD,
    ]
}

impl TigerOptimum {
    /// Solves the problem for discount `gamma` in `[0, 1)`.
    pub fn new(gamma: f64) -> Result<TigerOptimum> {
        if !(0.0..1.0).contains(&gamma) {
            return Err(RlError::InvalidConfig {
                field: "gamma",
                reason: format!("{gamma}: the Tiger optimum needs a discount in [0, 1)"),
            });
        }
        let listen_at_most = LISTEN_REWARD + gamma * TREASURE_REWARD;
        let bound = (1..64)
            .find(|&d| open_values(d)[1] > listen_at_most)
            .expect("opening wins at a large enough belief");
        let index = |d: i32| (d + bound) as usize;
        let n = (2 * bound + 1) as usize;
        let mut values: Vec<f64> = (-bound..=bound)
            .map(|d| open_values(d).into_iter().fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let q = |values: &[f64], d: i32| -> [f64; 3] {
            let [left, right] = open_values(d);
            if d.abs() == bound {
                return [f64::NEG_INFINITY, left, right];
            }
            let b = belief(d);
            let p = LISTEN_ACCURACY * b + (1.0 - LISTEN_ACCURACY) * (1.0 - b);
            let listen = LISTEN_REWARD
                + gamma * (p * values[index(d + 1)] + (1.0 - p) * values[index(d - 1)]);
            [listen, left, right]
        };
        let mut converged = false;
        for _ in 0..1_000_000 {
            let mut change: f64 = 0.0;
            for d in -bound + 1..bound {
                let best = q(&values, d).into_iter().fold(f64::NEG_INFINITY, f64::max);
                change = change.max((best - values[index(d)]).abs());
                values[index(d)] = best;
            }
            if change < 1e-13 {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(RlError::NotConverged(
                "value iteration on the Tiger beliefs".into(),
            ));
        }
        let best = (0..n as i32)
            .map(|i| {
                let qs = q(&values, i - bound);
                let top = qs.into_iter().fold(f64::NEG_INFINITY, f64::max);
                (0..3).filter(|&a| qs[a] >= top - 1e-9).collect()
            })
            .collect();
        Ok(TigerOptimum {
            gamma,
            bound,
            values,
            best,
        })
    }

    fn index(&self, d: i32) -> usize {
        (d.clamp(-self.bound, self.bound) + self.bound) as usize
    }

    /// The optimal value of belief `d`.
    pub fn value(&self, d: i32) -> f64 {
        self.values[self.index(d)]
    }

    /// The optimal actions of belief `d` (beyond the bound: opening the door away from the
    /// side heard more often).
    pub fn best(&self, d: i32) -> &[usize] {
        &self.best[self.index(d)]
    }

    /// The smallest `|d|` at which the optimal policy opens.
    pub fn opening_difference(&self) -> i32 {
        (0..=self.bound)
            .find(|&d| !self.best(d).contains(&LISTEN))
            .unwrap_or(self.bound)
    }
}

/// The probability that an episode of the optimal policy reaches a decision after more than
/// `depth` listens.
pub fn unchecked_probability(optimum: &TigerOptimum, depth: usize) -> f64 {
    // The distribution of d over the episodes still listening, listen by listen.
    let mut still: Vec<(i32, f64)> = vec![(0, 1.0)];
    for _ in 0..=depth {
        let mut next: Vec<(i32, f64)> = Vec::new();
        for &(d, p) in &still {
            if !optimum.best(d).contains(&LISTEN) {
                continue;
            }
            let b = belief(d);
            let left = LISTEN_ACCURACY * b + (1.0 - LISTEN_ACCURACY) * (1.0 - b);
            for (nd, q) in [(d + 1, left), (d - 1, 1.0 - left)] {
                match next.iter_mut().find(|(e, _)| *e == nd) {
                    Some((_, r)) => *r += p * q,
                    None => next.push((nd, p * q)),
                }
            }
        }
        still = next;
    }
    still.iter().map(|(_, p)| p).sum()
}

/// Where a greedy policy left the optimal one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mismatch {
    /// The observations of the history, `start` first.
    pub history: Vec<usize>,
    /// The greedy action (`None`: a tie).
    pub greedy: Option<usize>,
    /// The optimal actions there.
    pub optimal: Vec<usize>,
}

/// What [`check`] found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HistoryCheck {
    /// Decisions compared.
    pub decisions: usize,
    /// The first history (depth first, hear-left before hear-right) where they differ.
    pub mismatch: Option<Mismatch>,
}

impl HistoryCheck {
    pub fn is_optimal(&self) -> bool {
        self.mismatch.is_none()
    }
}

/// Compares `policy`'s greedy decisions with the optimal ones over every history it meets of
/// at most `depth` listens.
pub fn check<G: GreedyPolicy + Clone>(
    policy: &G,
    optimum: &TigerOptimum,
    depth: usize,
) -> Result<HistoryCheck> {
    let mut policy = policy.clone();
    policy.reset();
    let mut found = HistoryCheck {
        decisions: 0,
        mismatch: None,
    };
    walk(&mut policy, optimum, depth, &mut vec![START], 0, &mut found)?;
    Ok(found)
}

fn walk<G: GreedyPolicy + Clone>(
    policy: &mut G,
    optimum: &TigerOptimum,
    depth: usize,
    history: &mut Vec<usize>,
    d: i32,
    found: &mut HistoryCheck,
) -> Result<()> {
    let last = *history.last().expect("a history starts with start");
    let greedy = policy.act(&observation(last))?;
    found.decisions += 1;
    let optimal = optimum.best(d);
    if !greedy.is_some_and(|a| optimal.contains(&a)) {
        found.mismatch = Some(Mismatch {
            history: history.clone(),
            greedy,
            optimal: optimal.to_vec(),
        });
        return Ok(());
    }
    if greedy != Some(LISTEN) || history.len() > depth {
        return Ok(());
    }
    for (heard, step) in [(HEAR_LEFT, 1), (HEAR_RIGHT, -1)] {
        let mut branch = policy.clone();
        history.push(heard);
        walk(&mut branch, optimum, depth, history, d + step, found)?;
        history.pop();
        if found.mismatch.is_some() {
            return Ok(());
        }
    }
    Ok(())
}

/// The actions' names of a mismatch, for messages.
pub fn describe(m: &Mismatch) -> String {
    let names = |a: &usize| super::ACTIONS[*a];
    let history: Vec<&str> = m.history.iter().map(|&o| super::OBSERVATIONS[o]).collect();
    format!(
        "after {}: greedy {}, optimal {}",
        history.join(" "),
        m.greedy.map_or("a tie", |a| names(&a)),
        m.optimal.iter().map(names).collect::<Vec<_>>().join(" or ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tiger::{OPEN_LEFT, OPEN_RIGHT};

    #[test]
    fn the_known_policy_listen_until_two_more_on_one_side() {
        let o = TigerOptimum::new(0.9).unwrap();
        assert_eq!(o.best(0), [LISTEN]);
        assert_eq!(o.best(1), [LISTEN]);
        assert_eq!(o.best(-1), [LISTEN]);
        assert_eq!(o.best(2), [OPEN_RIGHT], "tiger heard left twice more");
        assert_eq!(o.best(-2), [OPEN_LEFT]);
        assert_eq!(o.opening_difference(), 2);
        assert!((belief(2) - 0.7225 / 0.745).abs() < 1e-12);
        // Opening at once: -45; the optimum is better than listening once and opening.
        assert!(o.value(0) > -1.0 + 0.9 * (0.85 * 10.0 - 0.15 * 100.0));
        // Without a next episode to hurry to, a discount near 1 makes a third listen worth it.
        assert_eq!(TigerOptimum::new(0.95).unwrap().opening_difference(), 3);
        // Decisions after more than 2 listens: only after hearing both sides once (0.255).
        assert!((unchecked_probability(&o, 2) - 0.255).abs() < 1e-12);
        assert!((unchecked_probability(&o, 4) - 0.255 * 0.255).abs() < 1e-12);
    }
}
