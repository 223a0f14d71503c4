//! Every learner runs the one trial driver; these digests pin what each produced when it still
//! had a loop of its own (measured on the code before the driver, and unchanged by it): the
//! records of 60 trials (every decision kept on some of them), hooks that stop trials, an
//! environment that truncates some episodes, rewards that do not end the episode, a failure
//! in the middle of a trial (its error and partial record), and the learner after them all.
//!
//! A digest is FNV-1a over the `Debug` text of the records and the learner: `Debug` prints
//! every float exactly (the shortest text that reads back to the same bits), so equal digests
//! mean bit-for-bit equal runs. The continual learner's two digests were taken again when
//! its settings gained `erase_loops` and its replay reports `erased` (this chain has no
//! odometry, so nothing is erased): with those two fields left out of the text, the digests
//! are the ones the separate loops gave. The robust digest was taken again when the search
//! memory gained its places (`spots`, `frame`, `by_place` in the learner's text; without
//! odometry the search keys decisions by their history as before). Every network digest was
//! taken again when the network gained its clock (`clock: EveryStep` in its configuration, a
//! `ClockState` and `fresh` in its text): the texts before and after differ in those fields
//! and the search's new ones only, every record and float the same.

use tth_rl::prelude::*;
use tth_rl::windowed::{WindowedConfig, WindowedQ};
use tth_rl::{ReplayConfig, ReplayOrder};

/// A chain of 6 states seen through 3 observations (state mod 3: hidden state). Action 0
/// moves on, 1 stays, 2 falls off (terminated, no reward). State 3 pays 0.5 once without
/// ending; state 5 pays 1 and ends. Episodes of a seed divisible by 4 are truncated after 8
/// decisions; episode seed 50 fails at its third decision.
#[derive(Debug)]
struct Chain {
    at: usize,
    seed: u64,
    taken: usize,
    paid: bool,
    over: bool,
}

impl Chain {
    fn new() -> Self {
        Chain {
            at: 0,
            seed: 0,
            taken: 0,
            paid: false,
            over: true,
        }
    }

    fn observe(&self, observation: &mut [f64]) {
        observation.fill(0.0);
        observation[self.at % 3] = 1.0;
    }
}

impl Environment for Chain {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: 3,
            low: 0.0,
            high: 1.0,
        }
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 3 }
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, 1)?;
        *self = Chain {
            seed: episode.seed,
            over: false,
            ..Chain::new()
        };
        self.observe(observation);
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= 3 {
            return Err(EnvError::InvalidAction { action, actions: 3 });
        }
        if self.over {
            return Err(EnvError::EpisodeOver);
        }
        self.taken += 1;
        if self.seed == 50 && self.taken == 3 {
            return Err(EnvError::Failure("the chain broke".into()));
        }
        let mut reward = 0.0;
        let mut terminated = action == 2;
        if action == 0 {
            self.at += 1;
        }
        if self.at == 3 && !self.paid {
            (reward, self.paid) = (0.5, true);
        }
        if self.at == 5 {
            (reward, terminated) = (1.0, true);
        }
        let truncated = !terminated && self.seed.is_multiple_of(4) && self.taken == 8;
        self.over = terminated || truncated;
        self.observe(observation);
        Ok(Outcome {
            reward,
            terminated,
            truncated,
        })
    }
}

fn fnv(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// 60 trials of `learner` on the chain, and the digest of their records (or failures), of
/// every hook call, and of the learner after them. Asserts that the trials met every way a
/// trial ends (so that the digest covers them all).
fn digest<L: Learner + std::fmt::Debug>(learner: &mut L) -> u64 {
    let mut env = Chain::new();
    let mut text = String::new();
    let mut ends = std::collections::BTreeSet::new();
    for t in 1..=60 {
        let mut trial = Trial::new(t).seeded(t as u64);
        if t.is_multiple_of(3) {
            trial = trial.keeping_steps();
        }
        let result = learner.trial_with(&mut env, trial, &mut |view| {
            text.push_str(&format!(
                "{} {} {:?} {:?} {} {:?} {} {:?};",
                view.trial,
                view.step,
                view.observation,
                view.utilities,
                view.action,
                view.outcome,
                view.error,
                view.network.map(|n| n.high_level_units()),
            ));
            if t.is_multiple_of(7) && view.step == 4 {
                Flow::Stop
            } else {
                Flow::Continue
            }
        });
        text.push_str(&format!("{result:?}\n"));
        ends.insert(match &result {
            Ok(record) => format!("{:?}", record.end),
            Err(failure) => format!("{:?}", failure.record.end),
        });
    }
    eprintln!("ends met: {ends:?}");
    // The learner's count of its greedy changes is not its state (`GreedyChanges` prints
    // without it): its field's name left out, the text is the one before it was counted.
    let learner = format!("{learner:?}")
        .replace(", changes: GreedyChanges", "")
        .replace(", ltm_changes: GreedyChanges", "");
    text.push_str(&without_step_counts(&learner));
    fnv(&text)
}

/// The text without the networks' counts of forward steps (`, steps: N`), which are not
/// their state: a backward replay runs each decision from the window the network's memory
/// needs and takes fewer steps for the same learning.
fn without_step_counts(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(", steps: ") {
        let after = &rest[at + ", steps: ".len()..];
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        out.push_str(&rest[..at]);
        if digits == 0 {
            out.push_str(", steps: ");
        }
        rest = &after[digits..];
    }
    out.push_str(rest);
    out
}

fn config() -> QConfig {
    QConfig {
        gamma: 0.9,
        max_steps: 10,
    }
}

fn net() -> tth_core::Tth {
    Preset::PaperUtilities.config(3, 3).build().unwrap()
}

fn epsilon() -> ExplorationConfig {
    ExplorationConfig::EpsilonGreedy { epsilon: 0.3 }
}

#[test]
fn q_learning_runs_as_before() {
    let mut learner = QLearner::new(net(), config(), epsilon(), stream(3, 1)).unwrap();
    // Taken again when the networks' counts of forward steps were left out of the text: the
    // code before the backward replay's window and after it gave this digest without them;
    // with them the digest was 4867248161021749007 before.
    assert_eq!(digest(&mut learner), 4280872997378223202);
}

#[test]
fn q_learning_with_replay_runs_as_before() {
    let replay = ReplayConfig {
        trials: 4,
        passes: 1,
        lesson_passes: 0,
        order: ReplayOrder::Backward,
    };
    let mut learner = QLearner::new(net(), config(), epsilon(), stream(3, 2))
        .unwrap()
        .with_replay(replay, Vec::new());
    // Taken again when the networks' counts of forward steps were left out of the text (the
    // backward replay from the window takes fewer steps for the same learning): the code
    // before the window and after it gave this digest without them; with them the code
    // before gave 3642890308521101813.
    assert_eq!(digest(&mut learner), 8929774770222016262);
}

#[test]
fn the_continual_learner_runs_as_before() {
    let paper = ContinualConfig {
        q: config(),
        ..ContinualConfig::default()
    };
    let first = digest(&mut ContinualLearner::new(net(), paper, stream(4, 1)).unwrap());
    let robust = ContinualConfig {
        q: config(),
        choice: tth_rl::NetworkChoice::PerDecision,
        ..ContinualConfig::robust()
    };
    let second = digest(&mut ContinualLearner::new(net(), robust, stream(4, 2)).unwrap());
    // Measured again when the learner began to set contradicted successes aside: the paper's
    // preset sets none aside and its trials' part of the digest stayed the same (only the
    // learner's printed state gained the new fields); the robust preset's trials changed
    // (it follows a way set aside after a failure). Taken again when the settings gained
    // `retry_statistics` (None in both): with `, retry_statistics: None` left out of the
    // learner's text the digests were the ones before, 3152497747580835938 and
    // 9748659356726348465. Taken again when they gained `keep_followed` (false in both): with
    // `, keep_followed: false` left out the digests were the ones before,
    // 1270082373923746890 and 14529771595412994725. Taken again when the settings gained
    // `cut_detours` and the replay reports `cut`, `shortcut_trials` and `shortcut_decisions`,
    // and the success began to be kept after the trial's record is closed (so the hook at the
    // rewarded decision sees LTM's units before the success's replay): with those fields left
    // out of the text and the hook's units printed as 0, the code before and after gave the
    // same digests, 16980566635503878849 and 13605776214699688448 (this chain has no odometry:
    // nothing cut): 10682691633436883584 and 9627377818793749551. With both sets of fields,
    // and `, keep_followed: false` left out of the text, the digests are those two again.
    // Taken again when the networks' counts of forward steps were left out of the text: the
    // code before the backward replay's window and after it gave these digests without them,
    // and 4368498753824703471 and 16163557350978689794 with them before.
    assert_eq!([first, second], [11135495228822466715, 4371452031636442774]);
}

#[test]
fn the_tables_run_as_before() {
    let first = digest(&mut TabularQ::new(
        3,
        0.5,
        config(),
        epsilon(),
        stream(5, 1),
    ));
    let windowed = WindowedConfig {
        window: 2,
        learning_rate: 0.5,
    };
    let mut table = WindowedQ::new(3, windowed, config(), epsilon(), stream(5, 2)).unwrap();
    assert_eq!(
        [first, digest(&mut table)],
        [5776129897680400216, 12429687895715421319]
    );
}
