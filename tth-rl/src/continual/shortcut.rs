//! A task's own way: its solved greedy path without the detours it lived through, found by
//! trying shortcuts in the task (on a copy of it, as the sweeps relearn on copies), each try
//! an episode of the task counted as a trial.
//!
//! Why: a [`TaskMemory`](super::TaskMemory) keeps each task's greedy path, and a later
//! task's success that decides an old path's history otherwise is dropped. A greedy path
//! learned under the paper's trial rule lives through detours (a corridor driven to its dead
//! end and back, the junction passed again facing another way): on the lifelong sequences of
//! family seeds 1-10 a kept path had 16 decisions where the planner's has 5, and the later
//! tasks' successes all departed from it inside such a detour, at a decision the old task
//! never needed. Loop erasure ([`crate::loops`]) cuts only the loops that come back to the
//! same place facing the same way; a detour that comes back facing another way is not a
//! loop, and cutting it changes what the next action does.
//!
//! The shortcut: where the path is at the same place (by the robot's own odometry) at
//! decisions `i < j`, the decisions `i..=j` are replaced by one action at `i` that leaves
//! the place the way the path left it after `j` (the action whose turn, as the path's own
//! odometry showed it, makes up the difference in heading), and the rest of the path
//! follows. A shortcut is kept if the action sequence, replayed from the task's start,
//! still earns the reward; the search starts again on the shorter path until no shortcut
//! earns it. Every replay is one episode of the task: the count is returned.

use crate::env::{Environment, Episode, Odometry};
use crate::error::Result;
use crate::replay::{Experience, StoredTrial};
use crate::rollout::Rollout;
use std::f64::consts::{FRAC_PI_4, TAU};

/// A task's way, shortened, and the episodes of the task tried to find it.
#[derive(Debug, Clone, PartialEq)]
pub struct Shortcut {
    /// The way, as replay needs it (the observations met on it, its actions and rewards);
    /// `None` if the path's own replay did not earn the reward (a task that is not the same
    /// from one episode to the next): the path is then to be kept as it was.
    pub path: Option<StoredTrial>,
    /// Episodes of the task run: the replay of the path itself and every shortcut tried.
    pub trials: usize,
    /// Decisions made in those episodes (the task's steps they took).
    pub decisions: usize,
}

/// An action sequence replayed from the task's start: what was met on it, and the robot's
/// odometry at each decision (`None` where the task has none).
struct Way {
    steps: Vec<Experience>,
    poses: Vec<Option<Odometry>>,
    rewarded: bool,
}

impl Way {
    fn actions(&self) -> Vec<usize> {
        self.steps.iter().map(|e| e.action).collect()
    }
}

/// Replays `actions` from `episode` until they run out or the episode ends.
fn replay(env: &mut dyn Environment, episode: Episode, actions: &[usize]) -> Result<Way> {
    let mut observation = vec![0.0; env.observation_space().size()];
    env.reset(episode, &mut observation)?;
    let mut way = Way {
        steps: Vec::with_capacity(actions.len()),
        poses: Vec::with_capacity(actions.len()),
        rewarded: false,
    };
    for &action in actions {
        way.poses.push(env.odometry());
        let seen = observation.clone();
        let outcome = env.step(action, &mut observation)?;
        way.rewarded |= outcome.reward > 0.0;
        way.steps.push(Experience {
            observation: seen,
            action,
            reward: outcome.reward,
            terminal: outcome.terminated,
        });
        if outcome.ended() {
            break;
        }
    }
    Ok(way)
}

/// The signed difference `to - from` of two headings, in `(-pi, pi]`.
fn turn(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(TAU);
    if d > std::f64::consts::PI { d - TAU } else { d }
}

/// Two poses at one place, whichever way they face.
fn same_position(a: &Odometry, b: &Odometry) -> bool {
    (a.x - b.x).hypot(a.y - b.y) < a.resolution.min(b.resolution)
}

/// Whether a way with the robot's odometry `poses` at its decisions is at one place at two
/// of them (facing any way): only then can a shortcut be tried.
pub(crate) fn revisits(poses: &[Odometry]) -> bool {
    poses
        .iter()
        .enumerate()
        .any(|(i, a)| poses[i + 1..].iter().any(|b| same_position(a, b)))
}

/// The turn each action made on `way` (the heading after it less the heading before, by the
/// odometry), `None` for an action the way never took with a pose after it.
fn turns_of(way: &Way, actions: usize) -> Vec<Option<f64>> {
    let mut turns = vec![None; actions];
    for (k, e) in way.steps.iter().enumerate() {
        if let (Some(Some(a)), Some(Some(b))) = (way.poses.get(k), way.poses.get(k + 1))
            && let Some(t) = turns.get_mut(e.action)
        {
            *t = Some(turn(a.heading, b.heading));
        }
    }
    turns
}

/// The actions to try at decision `i` in place of decisions `i..=j` (at the same place):
/// those whose turn makes up the heading at `i` to the one the path left with after `j`;
/// if no action is known to, those whose turn the path never showed, but the one that ended
/// it. The last decision (nothing after it) is replaced by itself.
fn replacements(way: &Way, turns: &[Option<f64>], i: usize, j: usize) -> Vec<usize> {
    let last = way.steps.len() - 1;
    if j == last {
        return vec![way.steps[last].action];
    }
    let (Some(Some(at)), Some(Some(left))) = (way.poses.get(i), way.poses.get(j + 1)) else {
        return Vec::new();
    };
    let needed = turn(at.heading, left.heading);
    let matching: Vec<usize> = (0..turns.len())
        .filter(|&a| turns[a].is_some_and(|t| turn(t, needed).abs() < FRAC_PI_4))
        .collect();
    if !matching.is_empty() {
        return matching;
    }
    (0..turns.len())
        .filter(|&a| turns[a].is_none() && a != way.steps[last].action)
        .collect()
}

/// The first shortcut of `way` (decision pairs at one place, the earliest `i` and the
/// farthest `j` first) that still earns the reward, and the episodes tried.
fn first_shortcut(
    env: &mut dyn Environment,
    episode: Episode,
    way: &Way,
    decisions: &mut usize,
) -> Result<(Option<Way>, usize)> {
    let actions = way.actions();
    let turns = turns_of(way, env.action_space().size());
    let mut tried = 0;
    for i in 0..actions.len() {
        for j in (i + 1..actions.len()).rev() {
            let (Some(Some(a)), Some(Some(b))) = (way.poses.get(i), way.poses.get(j)) else {
                continue;
            };
            if !same_position(a, b) {
                continue;
            }
            for action in replacements(way, &turns, i, j) {
                let mut shorter = actions[..i].to_vec();
                shorter.push(action);
                shorter.extend_from_slice(&actions[j + 1..]);
                let candidate = replay(env, episode, &shorter)?;
                tried += 1;
                *decisions += candidate.steps.len();
                if candidate.rewarded {
                    return Ok((Some(candidate), tried));
                }
            }
        }
    }
    Ok((None, tried))
}

/// The solved `path` (a greedy path from `episode`) shortened to the task's own way: its
/// action sequence with every shortcut that still earns the reward taken, as perceived on
/// the shorter way ([`Shortcut::path`]: `None` for a path whose replay does not earn it).
pub fn shortest_way(
    env: &mut dyn Environment,
    episode: Episode,
    path: &Rollout,
) -> Result<Shortcut> {
    let actions: Vec<usize> = path.rows.iter().map(|r| r.action).collect();
    shortest_actions(env, episode, &actions)
}

/// The action sequence `actions`, which earned the reward from `episode`, shortened as
/// [`shortest_way`] shortens a greedy path: every shortcut that still earns the reward
/// taken, each replay an episode of the task ([`Shortcut::trials`]).
pub fn shortest_actions(
    env: &mut dyn Environment,
    episode: Episode,
    actions: &[usize],
) -> Result<Shortcut> {
    let mut way = replay(env, episode, actions)?;
    let mut trials = 1;
    let mut decisions = way.steps.len();
    if !way.rewarded || way.steps.is_empty() {
        return Ok(Shortcut {
            path: None,
            trials,
            decisions,
        });
    }
    loop {
        let (shorter, tried) = first_shortcut(env, episode, &way, &mut decisions)?;
        trials += tried;
        match shorter {
            Some(s) => way = s,
            None => break,
        }
    }
    Ok(Shortcut {
        path: Some(StoredTrial {
            steps: way.steps,
            last_observation: None,
        }),
        trials,
        decisions,
    })
}
