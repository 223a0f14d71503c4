//! The continual learner of the paper's Fig. 4: a long-term memory (LTM) that learns from
//! successful trials only, and a short-term memory (STM), a copy of LTM, that takes the
//! trial-and-error updates of the search. When a trial earns reward, the stored trial is
//! replayed into LTM until its outputs converge, and STM becomes a fresh copy of the new LTM.
//!
//! Details the paper leaves open, decided here (all in [`ContinualConfig`]; the medians are
//! true medians of the trials to adapt to the paper's Fig. 5 task over seeds 1-20, measured
//! with the path task by `tth sweep plans/continual_ablation.toml`):
//! - which network's utilities decide is drawn once per trial, LTM with `ltm_probability`
//!   0.5, so a trial follows one memory throughout (median 11.5). Drawing at every decision
//!   ([`NetworkChoice::PerDecision`], the literal reading of Fig. 4's loop) mixes the two
//!   memories within a trial: median 24;
//! - the choice is utility-proportional (negative utilities count as zero) with
//!   `min_probability` 0.02 for every action. The floor is the only way to try an action no
//!   memory favours, and every floor also spoils steps that are right already: 0.015-0.02
//!   gave medians 11.5-12, 0.01 gave 21.5, 0.025-0.03 gave 23.5-24.5;
//! - "the chosen action's utility must not be smaller than the others'" ([`Dominance`]): when
//!   the trial goes on after the action, every other action whose utility exceeds the chosen
//!   action's new target gets an error pulling it down to that target. After a failure it is
//!   not applied by default: it would push the right action down with the wrong one
//!   ([`Dominance::Always`] gave 21.5, and one seed in 20 did not adapt within 500 trials;
//!   [`Dominance::Never`] gave 11.5 as the default). On the path task only right actions
//!   survive and their targets are mostly the largest utilities already, so the rule rarely fires there; it
//!   matters where wrong actions do not end the trial;
//! - STM learns at LTM's rate (`stm_learning_rate` None); a faster STM (1.0) forgot the old
//!   path within a few failures: median 29.5;
//! - the trial ends at the first reward (the paper's "suspend learning process");
//! - replay is online Q-learning over the stored trial, sweep after sweep, until the largest
//!   error of a sweep is below `replay_tolerance` (at most `max_replay_sweeps` sweeps; not
//!   converging is reported in the [`ReplayReport`]). A replay that stops contracting (a
//!   sweep error beyond any a utility can have, a non-finite utility, or `max_steps` sweeps
//!   without a new smallest error) starts again from LTM as it was, at half the rate, at
//!   most `replay_restarts` times; after that it is abandoned: LTM stays as it was, the
//!   success is not kept, and the search goes on ([`ReplayEnd::Abandoned`]). Under the
//!   paper's trial rule a success can live through wrong turns and come back to the same
//!   sensation many times with other actions; replaying such a trial can feed on itself
//!   (see `docs/long-trials.md`), and it must not end the learner.
//!
//! - "the successful action sequence" LTM is trained on is the trial with its loops erased
//!   ([`crate::loops`], `erase_loops`, where the task reports odometry): under the paper's
//!   trial rule a success can live through wrong turns that, by the robot's own odometry,
//!   brought it back where it had decided before; replayed whole they were learned as the
//!   way (on the default mazes, a way of 12-17 decisions in 7 of 10 seeds, against 8 in 10 of
//!   10 with the loops erased: `docs/long-trials.md`).
//!
//! Beyond the paper, for long paths and changes that need several new decisions
//! ([`ContinualConfig::robust`]; all off in the paper's default):
//! - a systematic search ([`crate::search`]): STM's memory of the trial histories after which
//!   an action failed or went on, so that a failure is not repeated and the known way is
//!   followed to the first decision not yet solved, instead of waiting for the minimum
//!   probability to find each new decision;
//! - LTM keeps its last `successes_kept` successes (and the imitation lesson, if the phase
//!   gives it) and replays them together, each only from where it parts from every newer one,
//!   so that the new success decides the values of the way they share and the old one keeps
//!   its own decisions: the original task is not forgotten where one network can solve both.
//!   A new success that contradicts an old one (the same observations and actions up to a
//!   decision made otherwise) replaces it;
//! - the success it replaces is set aside (at most `successes_aside`, `aside`), and after a
//!   trial without reward the next trial follows one of them while the robot sees what it
//!   saw on it: on an aliased pair of mazes the original's way comes back in the trial after
//!   the first failure there, instead of a search as long as the first learning;
//! - `replay_margin`: in replay, the other actions are pulled down to `(1 - margin)` times the
//!   chosen action's target rather than to the target itself. With no margin a replay that
//!   converges can leave another action tied with the right one, and a greedy path that
//!   breaks the tie the wrong way fails however often the trial is replayed.
//!
//! Where the driver knows where tasks end (a lifelong sequence), a [`TaskMemory`] keeps each
//! task's solved greedy path and replays them all at the end of each task (`task_memory`);
//! the path kept is the task's own way, its detours cut by shortcuts tried in the task
//! ([`shortest_way`], `shortcut`).
//!
//! The learner in seven files, each importing only leaves and its siblings below it: its
//! settings ([`ContinualConfig`], `config`), the successes set aside (`aside`), the learner
//! and the successes it keeps (`learner`), its part of the one trial driver (`trial`), the
//! replay of the kept successes into LTM (`ltm_replay`), the paths kept per task
//! (`task_memory`) and the shortcuts that make a kept path the task's way (`shortcut`). This
//! module only re-exports.

mod aside;
mod config;
mod learner;
mod ltm_replay;
mod shortcut;
mod success;
mod task_memory;
mod trial;

pub use config::{
    ContinualConfig, Dominance, MAX_KEPT, MAX_SEARCH_CAPACITY, NetworkChoice, SearchConfig,
};
pub use learner::{ContinualLearner, KEPT_REPLAYS};
pub use ltm_replay::{ReplayEnd, ReplayReport};
pub use shortcut::{Shortcut, shortest_actions, shortest_way};
pub use task_memory::{MAX_TASKS_KEPT, TaskMemory};
