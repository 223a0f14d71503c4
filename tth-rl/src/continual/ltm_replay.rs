//! The replay of the kept successes into LTM (the paper's step 6) and its report: sweeps
//! until the outputs converge, an attempt that stops contracting started again at half the
//! rate, and after the last restart LTM left as it was.

use super::config::ContinualConfig;
use crate::error::Result;
use crate::replay::{PassRule, StoredTrial, is_divergence, replay_pass};
use serde::{Deserialize, Serialize};
use tth_core::{GrowthConfig, Tth};

/// One replay of a successful trial into LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayReport {
    /// The trial replayed.
    pub trial: usize,
    /// Successes replayed together (the trial's and those kept from before).
    pub successes: usize,
    /// Sweeps over the stored successes (of the attempt that ended the replay).
    pub sweeps: usize,
    /// Attempts given up because they diverged; each restart halved the rate.
    pub restarts: usize,
    /// The learning rate of the attempt that ended the replay.
    pub learning_rate: f64,
    /// The last sweep's largest error was below the tolerance.
    pub converged: bool,
    /// The largest error of the last sweep.
    pub largest_error: f64,
    /// LTM's high-level units after the replay.
    pub high_level_units: usize,
    /// How the replay ended.
    pub end: ReplayEnd,
    /// Decisions in the successes replayed (the trial's length, when it is replayed alone).
    pub decisions: usize,
    /// The most decisions one success makes on the same observation: a trial that lives
    /// through wrong turns comes back to the same sensation again and again, and each time
    /// replay pulls the same weights towards another target.
    pub most_repeats: usize,
    /// The largest sweep error of any attempt (the first sweep's, when replay contracts).
    pub peak_error: f64,
    /// High-level units the replay's attempts grew, all together (kept or not).
    pub units_grown: usize,
    /// Decisions of the trial erased as loops before the replay ([`crate::loops`]).
    pub erased: usize,
    /// Decisions of the trial cut as detours after that ([`super::shortest_actions`]).
    pub cut: usize,
    /// Episodes of the task run to find those shortcuts (each a trial of the task, as the
    /// lifelong learner counts its shortcut trials), and the decisions they made.
    pub shortcut_trials: usize,
    /// The decisions those episodes made.
    pub shortcut_decisions: usize,
}

/// What was taken out of a success before its replay, and what that cost.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Shortened {
    /// Decisions erased as loops.
    pub erased: usize,
    /// Decisions cut as detours.
    pub cut: usize,
    /// Episodes of the task run to find the cuts.
    pub trials: usize,
    /// Decisions those episodes made.
    pub decisions: usize,
}

/// How a replay of successes into LTM ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplayEnd {
    /// A sweep's largest error went below the tolerance.
    Converged,
    /// The sweeps ran out while the error was still going down.
    SweepLimit,
    /// The attempt stopped contracting, but LTM takes every kept success's action ahead of
    /// the others at each of its decisions (`keep_followed`): kept, with its units.
    Followed,
    /// Every attempt stopped contracting or diverged: LTM was left as it was before the
    /// replay and the new success was not kept. The learner goes on searching.
    Abandoned,
}

/// Why an attempt at a replay stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Attempt {
    Converged,
    SweepLimit,
    /// The sweep error grew beyond any a utility can have, or went `patience` sweeps
    /// without a new smallest value.
    NotContracting,
}

/// The most decisions one of `successes` makes on the same observation.
fn most_repeats(successes: &[StoredTrial]) -> usize {
    successes
        .iter()
        .map(|s| {
            s.steps
                .iter()
                .map(|e| {
                    s.steps
                        .iter()
                        .filter(|o| o.observation == e.observation)
                        .count()
                })
                .max()
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}

/// The largest error a contracting replay can meet: utilities and their targets both lie
/// within the largest return the successes' rewards allow, `r_max / (1 - gamma)` (`r_max`
/// at least 1), so no error between them is more than twice that. An error beyond it is
/// learning that feeds on itself (bootstrapped targets chasing the utilities they are made
/// of), however long before it reaches [`crate::replay::DIVERGED_ERROR`].
fn expansion_limit(successes: &[StoredTrial], gamma: f64) -> f64 {
    let largest = successes
        .iter()
        .flat_map(|s| &s.steps)
        .map(|e| e.reward.abs())
        .fold(1.0, f64::max);
    let horizon = if gamma < 1.0 {
        1.0 / (1.0 - gamma)
    } else {
        successes.iter().map(|s| s.steps.len()).max().unwrap_or(1) as f64
    };
    2.0 * largest * horizon
}

/// Replays the kept successes into LTM until its outputs converge (the paper's step 6).
/// An attempt that stops contracting or diverges starts again from LTM as it was at half
/// the rate, at most `replay_restarts` times; after that the replay is abandoned and LTM
/// stays as it was (reported, never an error: a success LTM cannot take in is not worth
/// a learner).
pub(super) fn replay_successes(
    ltm: &mut Tth,
    successes: &[StoredTrial],
    cfg: ContinualConfig,
    trial: usize,
    shortened: Shortened,
) -> Result<ReplayReport> {
    let before = ltm.clone();
    let rate = before.config().learning_rate;
    let growth = before.config().growth.clone();
    let mut report = opening_report(trial, successes, shortened, rate);
    loop {
        let attempt = sweep_until_converged(ltm, successes, cfg, &mut report);
        report.units_grown += ltm
            .high_level_units()
            .saturating_sub(before.high_level_units());
        let failed = match attempt {
            Ok(Attempt::Converged) => {
                report.end = ReplayEnd::Converged;
                false
            }
            Ok(Attempt::SweepLimit) => {
                report.end = ReplayEnd::SweepLimit;
                false
            }
            Ok(Attempt::NotContracting) => {
                let kept = cfg.keep_followed && follows_every_success(ltm, successes)?;
                if kept {
                    report.end = ReplayEnd::Followed;
                }
                !kept
            }
            Err(e) if is_divergence(&e) => {
                // The sweep that diverged counts, with the error it met.
                report.sweeps += 1;
                report.largest_error = crate::replay::DIVERGED_ERROR;
                report.peak_error = report.peak_error.max(report.largest_error);
                true
            }
            Err(e) => return Err(e),
        };
        if !failed {
            break;
        }
        *ltm = before.clone();
        if report.restarts == cfg.replay_restarts {
            report.end = ReplayEnd::Abandoned;
            report.converged = false;
            break;
        }
        report.restarts += 1;
        report.learning_rate *= 0.5;
        ltm.set_learning_rate(report.learning_rate)?;
        if let Some(statistics) = cfg.retry_statistics {
            ltm.set_growth(GrowthConfig {
                statistics,
                ..growth.clone()
            })?;
        }
    }
    ltm.set_learning_rate(rate)?;
    // The restarts' statistics end with the replay: the next trials learn as configured.
    if ltm.config().growth != growth {
        ltm.set_growth(growth)?;
    }
    report.high_level_units = ltm.high_level_units();
    Ok(report)
}

/// The report of a replay before its first sweep: what is replayed, and how the successes
/// were shortened before it.
fn opening_report(
    trial: usize,
    successes: &[StoredTrial],
    shortened: Shortened,
    rate: f64,
) -> ReplayReport {
    ReplayReport {
        trial,
        successes: successes.len(),
        sweeps: 0,
        restarts: 0,
        learning_rate: rate,
        converged: false,
        largest_error: f64::INFINITY,
        high_level_units: 0,
        end: ReplayEnd::Abandoned,
        decisions: successes.iter().map(|s| s.steps.len()).sum(),
        most_repeats: most_repeats(successes),
        peak_error: 0.0,
        units_grown: 0,
        erased: shortened.erased,
        cut: shortened.cut,
        shortcut_trials: shortened.trials,
        shortcut_decisions: shortened.decisions,
    }
}

/// Whether `net`'s greedy choice at every decision of every one of `successes` is the
/// success's action, strictly ahead of every other action (a tie is not a choice): the
/// greedy path that follows the observations of each success takes its way.
pub(crate) fn follows_every_success(net: &mut Tth, successes: &[StoredTrial]) -> Result<bool> {
    for success in successes {
        net.reset();
        for e in &success.steps {
            let outputs = net.step(&e.observation)?;
            let chosen = outputs[e.action];
            let ahead = outputs
                .iter()
                .enumerate()
                .all(|(b, &u)| b == e.action || u < chosen);
            if !(chosen.is_finite() && ahead) {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// Sweeps over the kept successes, each from where it parts from every newer one, until
/// a sweep's largest error is below the tolerance, the sweeps run out, or the sweeps stop
/// contracting. Replay of a deterministic success is value iteration along it: once the
/// reward has travelled back (one decision per forward sweep, so at most `max_steps`
/// sweeps), each sweep shrinks the error by about `gamma`. A sweep error beyond
/// [`expansion_limit`], or `max_steps` sweeps without a new smallest error, is learning
/// that does not contract, and more sweeps only grow units and weights.
fn sweep_until_converged(
    ltm: &mut Tth,
    successes: &[StoredTrial],
    cfg: ContinualConfig,
    report: &mut ReplayReport,
) -> Result<Attempt> {
    let rule = PassRule {
        gamma: cfg.q.gamma,
        dominance_margin: Some(cfg.replay_margin),
    };
    let starts: Vec<usize> = (0..successes.len())
        .map(|i| {
            successes[i + 1..]
                .iter()
                .map(|newer| successes[i].shared_decisions(newer))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let limit = expansion_limit(successes, cfg.q.gamma);
    let patience = cfg.q.max_steps;
    let (mut best, mut since_best) = (f64::INFINITY, 0);
    report.sweeps = 0;
    report.converged = false;
    while report.sweeps < cfg.max_replay_sweeps {
        let mut sweep_error: f64 = 0.0;
        for (success, &from) in successes.iter().zip(&starts) {
            let error = replay_pass(ltm, success, cfg.replay_order, &rule, from, "LTM")?;
            sweep_error = sweep_error.max(error);
        }
        report.sweeps += 1;
        report.largest_error = sweep_error;
        report.peak_error = report.peak_error.max(sweep_error);
        if sweep_error < cfg.replay_tolerance {
            report.converged = true;
            return Ok(Attempt::Converged);
        }
        if sweep_error > limit {
            return Ok(Attempt::NotContracting);
        }
        if sweep_error < best {
            (best, since_best) = (sweep_error, 0);
        } else {
            since_best += 1;
            if since_best >= patience {
                return Ok(Attempt::NotContracting);
            }
        }
    }
    Ok(Attempt::SweepLimit)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::imitation::{DemoStep, Demonstration};
    use tth_core::{GrowthRule, StatisticsMode, StepSize, TthConfig};

    /// A success of one-hot sensations, rewarded 1 at its end.
    fn success_of(decisions: &[(usize, usize)]) -> [StoredTrial; 1] {
        let one_hot = |i: usize| (0..4).map(|j| f64::from(u8::from(i == j))).collect();
        let demo = Demonstration {
            steps: decisions
                .iter()
                .map(|&(s, a)| DemoStep {
                    observation: one_hot(s),
                    action: a,
                })
                .collect(),
        };
        [StoredTrial::from_demonstration(&demo, 1.0)]
    }

    /// LTM with normalised steps (the robust preset's) and every-step statistics for the
    /// utilities (Theta 0.01), and the robust learner replaying at 0.001 with
    /// `keep_followed` as given: the setting of every test here.
    fn every_step_ltm(keep_followed: bool) -> (Tth, ContinualConfig) {
        let net = TthConfig {
            step_size: StepSize::Normalised,
            growth: GrowthConfig {
                rule: GrowthRule::Difference { theta: 0.01 },
                ..GrowthConfig::default()
            },
            ..TthConfig::default()
        }
        .build()
        .unwrap();
        let cfg = ContinualConfig {
            replay_tolerance: 0.001,
            keep_followed,
            ..ContinualConfig::robust()
        };
        (net, cfg)
    }

    #[test]
    fn a_replay_that_does_not_contract_restarts_with_on_change_statistics() {
        // One sensation met four times in one success, with three different actions after
        // it: a conflict of the history. LTM with the robust preset's steps and the paper's
        // every-step statistics for the utilities.
        let success = success_of(&[(0, 2), (0, 3), (0, 1), (1, 3), (0, 3)]);
        let (fresh, cfg) = every_step_ltm(false);
        // Every-step statistics: the units the attempts grow do not resolve the conflict, no
        // attempt contracts, and LTM is left as it was (no unit).
        let mut plain = fresh.clone();
        let report = replay_successes(&mut plain, &success, cfg, 1, Shortened::default()).unwrap();
        assert_eq!(report.end, ReplayEnd::Abandoned);
        assert_eq!((report.restarts, report.high_level_units), (3, 0));
        assert!(plain == fresh);
        // The restart after the first attempt failed grows the units and converges.
        let retry = ContinualConfig {
            retry_statistics: Some(StatisticsMode::OnChange),
            ..cfg
        };
        let mut ltm = fresh.clone();
        let report = replay_successes(&mut ltm, &success, retry, 1, Shortened::default()).unwrap();
        assert_eq!(report.end, ReplayEnd::Converged);
        assert_eq!(report.restarts, 1);
        assert!(report.largest_error < cfg.replay_tolerance);
        assert!(ltm.high_level_units() > 0);
        // The restarts' statistics end with the replay.
        assert_eq!(ltm.config().growth, fresh.config().growth);
    }

    #[test]
    fn a_stalled_replay_that_ltm_follows_is_kept_with_its_units() {
        // One sensation met three times, the first two with one action and the third with
        // another: every attempt stalls above the tolerance.
        let success = success_of(&[(0, 1), (0, 1), (0, 2), (1, 3)]);
        let (fresh, cfg) = every_step_ltm(false);
        let mut plain = fresh.clone();
        let report = replay_successes(&mut plain, &success, cfg, 1, Shortened::default()).unwrap();
        assert_eq!((report.end, report.restarts), (ReplayEnd::Abandoned, 3));
        assert!(report.units_grown > 0);
        assert!(plain == fresh);
        // A fresh network's utilities all tie: it follows no success.
        assert!(!follows_every_success(&mut plain, &success).unwrap());
        // Kept: the first attempt stalled, but LTM takes every decision of the success.
        let (_, keep) = every_step_ltm(true);
        let mut ltm = fresh.clone();
        let report = replay_successes(&mut ltm, &success, keep, 1, Shortened::default()).unwrap();
        assert_eq!((report.end, report.restarts), (ReplayEnd::Followed, 0));
        assert!(!report.converged && report.largest_error >= keep.replay_tolerance);
        assert!(ltm.high_level_units() > 0);
        assert_eq!(report.high_level_units, ltm.high_level_units());
        assert!(follows_every_success(&mut ltm, &success).unwrap());
        // Each decision's action strictly ahead, as a greedy path takes it.
        ltm.reset();
        for e in &success[0].steps {
            let out = ltm.step(&e.observation).unwrap().to_vec();
            assert_eq!(crate::explore::argmax(&out), e.action, "{out:?}");
        }
    }

    #[test]
    fn a_replay_that_converges_is_the_same_with_keep_followed() {
        let success = success_of(&[(0, 1), (1, 2), (0, 2), (1, 3), (2, 0)]);
        let (fresh, cfg) = every_step_ltm(false);
        let (_, keep) = every_step_ltm(true);
        let (mut a, mut b) = (fresh.clone(), fresh);
        let ra = replay_successes(&mut a, &success, cfg, 1, Shortened::default()).unwrap();
        let rb = replay_successes(&mut b, &success, keep, 1, Shortened::default()).unwrap();
        assert_eq!(ra.end, ReplayEnd::Converged);
        assert_eq!(ra, rb);
        assert!(a == b);
    }
}
