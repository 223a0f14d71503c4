//! The three hidden-state tasks of `tth bench-rl`, each with its discount, its environment and
//! the exact test of a greedy policy: for the cheese maze and the T-maze the mean discounted
//! return from every start state against the optimum over observation histories
//! ([`tth_rl::pomdp`]); for the Tiger problem every decision of every history up to a depth
//! against the belief-optimal policy ([`crate::tiger::optimal`]).

use crate::cheese::CheeseMaze;
use crate::tiger::Tiger;
use crate::tiger::optimal::{self, TigerOptimum};
use crate::tmaze::TMaze;
use serde::{Deserialize, Serialize};
use tth_rl::pomdp::{self, DeterministicPomdp};
use tth_rl::{Environment, GreedyPolicy, Result};

/// A hidden-state benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// McCallum's cheese maze.
    Cheese,
    /// Bakker's T-maze, the junction `length` moves from the start.
    TMaze { length: usize },
    /// The Tiger problem, checked over the histories of at most `depth` listens.
    Tiger { depth: usize },
}

/// The Tiger check's default depth: twice the optimal policy's opening difference (2), so
/// that every belief the optimal policy visits is met both before and after one return to
/// even odds; an episode of the optimal policy goes deeper with probability 0.255^2 = 6.5 %.
pub const TIGER_DEPTH: usize = 4;

/// The exact test of a task, solved once: the optimal mean discounted return from the start
/// states (the two mazes), or the optimal policy and the depth to check it to (Tiger).
#[derive(Debug, Clone)]
pub enum Oracle {
    Cheese(CheeseMaze, f64),
    TMaze(TMaze, f64),
    Tiger(TigerOptimum, usize),
}

impl Task {
    /// The name in reports and on the command line.
    pub fn name(&self) -> String {
        match self {
            Task::Cheese => "cheese".into(),
            Task::TMaze { length } => format!("tmaze-{length}"),
            Task::Tiger { depth } => format!("tiger-depth-{depth}"),
        }
    }

    /// The discount, part of the task: the optimum is defined with it. 0.9 for the cheese
    /// maze and the Tiger problem (for the Tiger problem with episodes ending at the opening,
    /// 0.9 keeps the classic optimal policy: listen until one side was heard twice more), 0.98
    /// for the T-maze as Bakker.
    pub fn gamma(&self) -> f64 {
        match self {
            Task::TMaze { .. } => 0.98,
            _ => 0.9,
        }
    }

    /// Environment steps a run may spend by default.
    pub fn budget(&self) -> u64 {
        match self {
            Task::Cheese => 100_000,
            Task::TMaze { .. } => 500_000,
            Task::Tiger { .. } => 200_000,
        }
    }

    /// Decisions at most per trial, learning or evaluating.
    pub fn trial_steps(&self) -> usize {
        match self {
            Task::Cheese => 100,
            Task::TMaze { length } => 4 * (length + 1),
            Task::Tiger { .. } => 50,
        }
    }

    /// The number of observations and actions.
    pub fn shape(&self) -> (usize, usize) {
        match self {
            Task::Cheese => {
                let m = CheeseMaze::new();
                (m.observations(), m.actions())
            }
            Task::TMaze { length } => {
                let m = TMaze::new(*length).expect("a valid length");
                (m.observations(), m.actions())
            }
            Task::Tiger { .. } => (
                crate::tiger::OBSERVATIONS.len(),
                crate::tiger::ACTIONS.len(),
            ),
        }
    }

    /// A fresh environment.
    pub fn env(&self) -> Box<dyn Environment> {
        match *self {
            Task::Cheese => Box::new(CheeseMaze::env(self.trial_steps())),
            Task::TMaze { length } => Box::new(
                TMaze::new(length)
                    .expect("a valid length")
                    .env(self.trial_steps()),
            ),
            Task::Tiger { .. } => Box::new(Tiger::new(self.trial_steps())),
        }
    }

    /// The exact test, solved once.
    pub fn oracle(&self) -> Result<Oracle> {
        Ok(match *self {
            Task::Cheese => {
                let m = CheeseMaze::new();
                let best = pomdp::optimal_return(&m, self.gamma())?;
                Oracle::Cheese(m, best)
            }
            Task::TMaze { length } => {
                let m = TMaze::new(length).expect("a valid length");
                Oracle::TMaze(m, pomdp::optimal_return(&m, self.gamma())?)
            }
            Task::Tiger { depth } => Oracle::Tiger(TigerOptimum::new(self.gamma())?, depth),
        })
    }
}

impl Oracle {
    /// The optimum: the best mean discounted return from the start states, or the Tiger
    /// problem's optimal value at its first decision.
    pub fn value(&self) -> f64 {
        match self {
            Oracle::Cheese(_, best) | Oracle::TMaze(_, best) => *best,
            Oracle::Tiger(optimum, _) => optimum.value(0),
        }
    }

    /// Whether `policy` is optimal (exactly, from every start or over every history).
    pub fn is_optimal<G: GreedyPolicy + Clone>(&self, policy: &mut G, task: &Task) -> Result<bool> {
        let (gamma, steps) = (task.gamma(), task.trial_steps());
        Ok(match self {
            Oracle::Cheese(maze, best) => {
                pomdp::evaluate(maze, policy, gamma, steps)?.is_optimal(*best)
            }
            Oracle::TMaze(maze, best) => {
                pomdp::evaluate(maze, policy, gamma, steps)?.is_optimal(*best)
            }
            Oracle::Tiger(optimum, depth) => optimal::check(policy, optimum, *depth)?.is_optimal(),
        })
    }
}
