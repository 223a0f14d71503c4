//! How the TTH learner breaks ties between equally good actions: afresh at every step (the
//! engine's exploration), or by an order drawn once per trial (a variant).
//!
//! Why the variant: before any reward has been seen, the utilities of moving one way or the
//! other along an aliased corridor are exactly equal (both zero), and a tie broken afresh at
//! every step makes the learner an unbiased random walk. Across a corridor of `N` cells that
//! needs about `N^2` steps to reach its end, so with the T-maze's trials of `4 (N + 1)` steps the
//! junction, and the only reward that can break the tie, is almost never reached past
//! `N = 40` (at `N = 70` no run of ten reached it within 500,000 steps). An order drawn once per
//! trial keeps a preference for the whole trial, as a network with random initial weights
//! would, but redrawn every trial, so no trial's preference is kept for ever: a tie between
//! east and west sends about half the trials straight down the corridor. Once the utilities
//! differ, the order changes nothing.

use serde::{Deserialize, Serialize};
use tth_rl::{Exploration, ExplorationConfig, Result, RlError, Rng};

/// When ties are broken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Ties {
    /// At random at every step (the engine's exploration, unchanged).
    #[default]
    EachStep,
    /// By an order of the actions drawn at random once per trial (epsilon-greedy or greedy
    /// exploration only).
    EachTrial,
}

/// An exploration with its ties broken as [`Ties`] says. Its own seeded stream draws the
/// orders, so the exploration's stream is drawn exactly as without it.
#[derive(Debug, Clone)]
pub struct TieOrder {
    inner: ExplorationConfig,
    ties: Ties,
    /// The rank of each action in this trial's order (lowest wins a tie).
    rank: Vec<u32>,
    orders: Rng,
}

impl TieOrder {
    /// `inner` for `actions` actions, with ties as `ties` says, orders drawn from `orders`.
    pub fn new(inner: ExplorationConfig, ties: Ties, actions: usize, orders: Rng) -> Result<Self> {
        inner.validate(actions)?;
        if ties == Ties::EachTrial
            && !matches!(
                inner,
                ExplorationConfig::EpsilonGreedy { .. } | ExplorationConfig::Greedy
            )
        {
            return Err(RlError::InvalidConfig {
                field: "ties",
                reason: "each_trial needs epsilon-greedy or greedy exploration".into(),
            });
        }
        Ok(TieOrder {
            inner,
            ties,
            rank: (0..actions as u32).collect(),
            orders,
        })
    }

    /// A new trial: draws this trial's order (nothing when ties are broken at every step).
    pub fn start_trial(&mut self) {
        if self.ties == Ties::EachTrial {
            use rand::seq::SliceRandom;
            self.rank.shuffle(&mut self.orders);
        }
    }

    /// The best action, ties to the lowest rank.
    fn ranked_best(&self, utilities: &[f64]) -> usize {
        let mut best = 0;
        for (i, &u) in utilities.iter().enumerate() {
            let b = utilities[best];
            if u > b || (u == b && self.rank[i] < self.rank[best]) {
                best = i;
            }
        }
        best
    }
}

impl Exploration for TieOrder {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        use rand::RngExt;
        match (self.ties, self.inner) {
            (Ties::EachTrial, ExplorationConfig::EpsilonGreedy { epsilon }) => {
                if rng.random_bool(epsilon.clamp(0.0, 1.0)) {
                    rng.random_range(0..utilities.len())
                } else {
                    self.ranked_best(utilities)
                }
            }
            (Ties::EachTrial, ExplorationConfig::Greedy) => self.ranked_best(utilities),
            (_, inner) => inner.choose(utilities, rng),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tth_rl::rng::stream;

    #[test]
    fn one_order_per_trial() {
        let greedy = ExplorationConfig::Greedy;
        let mut t = TieOrder::new(greedy, Ties::EachTrial, 4, stream(1, 3)).unwrap();
        let tied = [0.0, 1.0, 0.0, 1.0];
        let mut seen = [0; 4];
        for _ in 0..200 {
            t.start_trial();
            let mut rng = stream(9, 9);
            let first = t.choose(&tied, &mut rng);
            assert!(first == 1 || first == 3);
            // The same choice all trial long, and a strict best always wins.
            for _ in 0..10 {
                assert_eq!(t.choose(&tied, &mut rng), first);
                assert_eq!(t.choose(&[0.0, 0.0, 2.0, 1.0], &mut rng), 2);
            }
            seen[first] += 1;
        }
        // Both tied actions win about half the trials.
        assert!(seen[1] > 70 && seen[3] > 70, "{seen:?}");
        // Breaking ties at every step is the engine's exploration, draw for draw.
        let each = TieOrder::new(greedy, Ties::EachStep, 4, stream(1, 3)).unwrap();
        let (mut a, mut b) = (stream(5, 1), stream(5, 1));
        for _ in 0..50 {
            assert_eq!(each.choose(&tied, &mut a), greedy.choose(&tied, &mut b));
        }
        let boltzmann = ExplorationConfig::Boltzmann { temperature: 1.0 };
        assert!(TieOrder::new(boltzmann, Ties::EachTrial, 4, stream(1, 3)).is_err());
    }
}
