//! The greedy path: what a learner does when it always takes its best action, without learning.
//! This is what the paper's tables print (inputs, reward, all outputs at each decision) and how
//! "the task is solved" is judged.
//!
//! [`greedy_rollout`] runs a network on a [`ForwardState`](tth_core::ForwardState) of its
//! own, so the network is not cloned and not touched: it can be evaluated between trials or in
//! the middle of one (from a hook) without disturbing the trial. Ties for the best utility are
//! broken at random from a stream seeded by the episode ([`TIE_STREAM`]), so a rollout is a
//! function of the network and the episode; [`Rollout::tied_decisions`] counts them, since a
//! path that reaches the goal only through lucky ties has not learned the task: a path is
//! [`Rollout::solved`] when it earns the reward ([`Rollout::rewarded`]) with no tie broken on
//! the way, the one meaning of "solved" every caller (the phases, mid-life additions, the
//! sweep, the Python peers) judges by.

use crate::env::{Environment, Episode};
use crate::error::{Result, check_utilities};
use crate::explore::argmax_random_ties;
use crate::record::TrialEnd;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// The stream number, under the episode's seed, that breaks ties on a greedy path.
pub const TIE_STREAM: u64 = 0x7e5;

/// One row of a paper table: `t=k: In ... / r=.. Out ...`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// The observation decided on.
    pub input: Vec<f64>,
    /// The utilities of every action.
    pub outputs: Vec<f64>,
    /// The action taken.
    pub action: usize,
    /// Its reward.
    pub reward: f64,
}

/// A greedy run through the task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rollout {
    /// Every decision.
    pub rows: Vec<TableRow>,
    /// Positive reward was earned (the goal reached, through ties or not: [`Rollout::solved`]
    /// is the judgement). Written `solved` before this meaning had its own name: a path saved
    /// then reads the same here.
    #[serde(alias = "solved")]
    pub rewarded: bool,
    /// The sum of the rewards.
    pub reward: f64,
    /// How the path ended ([`TrialEnd::StepLimit`] if `max_steps` cut it).
    pub end: TrialEnd,
    /// Decisions where the best utility was shared by several actions.
    pub tied_decisions: usize,
}

impl Rollout {
    /// The task solved: the reward earned without a tie broken on the way. A path that
    /// reaches the goal through a tie for the best utility broken at random in the right
    /// direction has not learned the task (the Python peers judge the same).
    pub fn solved(&self) -> bool {
        self.walk().solved()
    }

    /// The tied decisions of a path that earned the reward, 0 for one that did not (a path
    /// that fails is not solved whatever its ties): more than 0 is a path that reached the
    /// goal only through ties.
    pub fn rewarded_ties(&self) -> usize {
        self.walk().rewarded_ties()
    }

    /// The path without its rows: what its judgement reads.
    pub fn walk(&self) -> Walk {
        Walk {
            rewarded: self.rewarded,
            tied_decisions: self.tied_decisions,
        }
    }

    /// The utility of the action taken at each decision (the paper's figures' numbers).
    pub fn chosen_utilities(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r.outputs[r.action]).collect()
    }

    /// The largest temporal-difference error of the actions taken, each against its reward
    /// plus `gamma` times the best utility of the next decision (its reward alone at the last):
    /// how far the path's utilities are from being their own Q-learning targets, judged
    /// without learning. A path cut short before its end is judged as if it ended there.
    pub fn td_error(&self, gamma: f64) -> f64 {
        let rows = &self.rows;
        rows.iter()
            .enumerate()
            .map(|(t, r)| {
                let next = rows.get(t + 1).map_or(0.0, |n| {
                    n.outputs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                });
                (r.reward + gamma * next - r.outputs[r.action]).abs()
            })
            .fold(0.0, f64::max)
    }

    /// The outputs at each decision.
    pub fn outputs(&self) -> Vec<Vec<f64>> {
        self.rows.iter().map(|r| r.outputs.clone()).collect()
    }

    /// Prints the rows in the paper's layout (Figs. 3 and 6), two decimals.
    pub fn paper_table(&self) -> String {
        let fmt = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:5.2}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let mut text = String::new();
        for (t, row) in self.rows.iter().enumerate() {
            text.push_str(&format!("t={}:\tIn\t{}\n", t + 1, fmt(&row.input)));
            text.push_str(&format!("r={}\tOut\t{}\n", row.reward, fmt(&row.outputs)));
        }
        text
    }
}

/// A count of the changes a learner made that may alter its greedy path: while it reads the
/// same, a greedy path from the same episode in the same deterministic task takes the same
/// decisions as one computed then (actions, ties, rewards, ending; the utilities along it too
/// where the learner says so), so a caller that judges the path after every trial can keep
/// its last judgement. Not part of the learner's state: it is not saved (a learner read back
/// starts at 0), two counts are always equal and it prints without its count, so learners
/// compare and print as they did without it.
#[derive(Clone, Copy, Default)]
pub struct GreedyChanges(u64);

/// Printed without its count, which is not the learner's state: a learner's text is what it
/// was before it had one, but for this field's name.
impl std::fmt::Debug for GreedyChanges {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("GreedyChanges")
    }
}

impl GreedyChanges {
    /// One more change.
    pub fn bump(&mut self) {
        self.0 = self.0.wrapping_add(1);
    }

    /// The changes so far.
    pub fn count(self) -> u64 {
        self.0
    }
}

impl PartialEq for GreedyChanges {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// The actions a greedy step on `utilities` may take, as [`rollout_with`] judges them (the
/// ones equal to the largest) as bits; `None` if that cannot be told from bits (a value not
/// finite, or more than 64 actions), which a caller must count as a change.
pub fn best_actions(utilities: &[f64]) -> Option<u64> {
    if utilities.len() > 64 || utilities.iter().any(|u| !u.is_finite()) {
        return None;
    }
    let top = utilities.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(
        utilities
            .iter()
            .enumerate()
            .filter(|&(_, &u)| u == top)
            .fold(0, |bits, (i, _)| bits | 1 << i),
    )
}

/// The largest distance of a path's chosen utilities from `gamma^(T-t)`, what Q-learning
/// converges to on a path of `T` decisions ending in reward 1 (the paper's Figs. 3 and 6);
/// `None` for an empty path.
pub fn deviation(utilities: &[f64], gamma: f64) -> Option<f64> {
    let n = utilities.len();
    (n > 0).then(|| {
        utilities
            .iter()
            .enumerate()
            .map(|(t, u)| (u - gamma.powi((n - 1 - t) as i32)).abs())
            .fold(0.0, f64::max)
    })
}

/// Runs any policy greedily through `env`: `utilities` maps an observation, and the action
/// taken before it (`None` at the first decision), to one utility per action (it is called
/// once per decision, in order, from the episode's start).
pub fn rollout_with(
    env: &mut dyn Environment,
    episode: Episode,
    max_steps: usize,
    mut utilities: impl FnMut(&[f64], Option<usize>) -> Result<Vec<f64>>,
) -> Result<Rollout> {
    let mut rows = Table(Vec::new());
    let path = greedy_path(
        env,
        episode,
        max_steps,
        |observation, last, outputs| {
            *outputs = utilities(observation, last)?;
            Ok(())
        },
        &mut rows,
    )?;
    Ok(Rollout {
        rows: rows.0,
        rewarded: path.reward > 0.0,
        reward: path.reward,
        end: path.end,
        tied_decisions: path.tied_decisions,
    })
}

/// What a greedy path's decisions are told to, one by one: a [`Rollout`]'s rows
/// ([`Table`]), or nothing (`()`, a [`Walk`]'s: nothing is copied per decision).
trait Rows {
    /// Decision taken: the observation decided on, the utilities (which the rows may take:
    /// the buffer is refilled at the next decision) and the action.
    fn decided(&mut self, observation: &[f64], outputs: &mut Vec<f64>, action: usize);
    /// The reward of the decision just taken.
    fn rewarded(&mut self, reward: f64);
}

impl Rows for () {
    fn decided(&mut self, _: &[f64], _: &mut Vec<f64>, _: usize) {}
    fn rewarded(&mut self, _: f64) {}
}

/// A rollout's rows, as the path makes them.
struct Table(Vec<TableRow>);

impl Rows for Table {
    fn decided(&mut self, observation: &[f64], outputs: &mut Vec<f64>, action: usize) {
        self.0.push(TableRow {
            input: observation.to_vec(),
            outputs: std::mem::take(outputs),
            action,
            reward: 0.0,
        });
    }

    fn rewarded(&mut self, reward: f64) {
        if let Some(row) = self.0.last_mut() {
            row.reward = reward;
        }
    }
}

/// A greedy path without its rows: its rewards' sum, ties and ending.
struct Path {
    reward: f64,
    tied_decisions: usize,
    end: TrialEnd,
}

/// The one decision loop of a greedy path ([`rollout_with`], [`walk_with`]): from the
/// episode's start, at most `max_steps` decisions, each the best of the utilities
/// `utilities` writes into its buffer, ties broken from the episode's [`TIE_STREAM`];
/// `rows` hears of every decision.
fn greedy_path<R: Rows>(
    env: &mut dyn Environment,
    episode: Episode,
    max_steps: usize,
    mut utilities: impl FnMut(&[f64], Option<usize>, &mut Vec<f64>) -> Result<()>,
    rows: &mut R,
) -> Result<Path> {
    let mut ties = tth_core::rng::stream(episode.seed, TIE_STREAM);
    let mut observation = vec![0.0; env.observation_space().size()];
    env.reset(episode, &mut observation)?;
    let mut path = Path {
        reward: 0.0,
        tied_decisions: 0,
        end: TrialEnd::StepLimit,
    };
    let (mut outputs, mut last) = (Vec::new(), None);
    for _ in 0..max_steps {
        utilities(&observation, last, &mut outputs)?;
        let top = outputs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        path.tied_decisions += usize::from(outputs.iter().filter(|&&u| u == top).count() > 1);
        let action = argmax_random_ties(&outputs, &mut ties);
        last = Some(action);
        rows.decided(&observation, &mut outputs, action);
        let outcome = env.step(action, &mut observation)?;
        path.reward += outcome.reward;
        rows.rewarded(outcome.reward);
        if outcome.ended() {
            path.end = if outcome.terminated {
                TrialEnd::Terminated
            } else {
                TrialEnd::Truncated
            };
            break;
        }
    }
    Ok(path)
}

/// What a greedy path earned and how many ties it broke, without its rows: what judging it
/// needs of a learner whose judgement takes no utilities (a table's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Walk {
    /// [`Rollout::rewarded`] of the same path.
    pub rewarded: bool,
    /// [`Rollout::tied_decisions`] of the same path.
    pub tied_decisions: usize,
}

impl Walk {
    /// [`Rollout::solved`] of the same path: the reward earned without a tie broken on the
    /// way.
    pub fn solved(&self) -> bool {
        self.rewarded && self.tied_decisions == 0
    }

    /// [`Rollout::rewarded_ties`] of the same path: its ties if it earned the reward, else 0.
    pub fn rewarded_ties(&self) -> usize {
        if self.rewarded {
            self.tied_decisions
        } else {
            0
        }
    }
}

/// [`rollout_with`]'s path, the same decisions and ties from the same stream (the same
/// loop), keeping only its [`Walk`]: `utilities` writes the utilities of each decision into
/// the buffer it is given, so nothing is allocated per decision.
pub fn walk_with(
    env: &mut dyn Environment,
    episode: Episode,
    max_steps: usize,
    utilities: impl FnMut(&[f64], Option<usize>, &mut Vec<f64>) -> Result<()>,
) -> Result<Walk> {
    let path = greedy_path(env, episode, max_steps, utilities, &mut ())?;
    Ok(Walk {
        rewarded: path.reward > 0.0,
        tied_decisions: path.tied_decisions,
    })
}

/// Runs `net` greedily through `env` from `episode`, for at most `max_steps` decisions. The
/// network is not changed: it runs on a forward state of its own.
pub fn greedy_rollout(
    net: &Tth,
    env: &mut dyn Environment,
    episode: Episode,
    max_steps: usize,
) -> Result<Rollout> {
    crate::qrule::check_fit(net, env)?;
    let mut state = net.forward_state();
    rollout_with(env, episode, max_steps, |observation, _| {
        let outputs = net.step_forward(&mut state, observation)?;
        check_utilities(outputs, "greedy")?;
        Ok(outputs.to_vec())
    })
}
