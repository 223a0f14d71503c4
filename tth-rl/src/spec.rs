//! Learners by name, and from a configuration: every learner and setting the comparison
//! (`examples/rl_comparison.rs`) reports, as a serialisable value that builds the learner for
//! an environment's sizes, deterministic from a seed, driven trial by trial through
//! [`Learner`]. A sweep over learners is a list of these.
//!
//! ```
//! use tth_rl::spec::LearnerSpec;
//!
//! let spec = LearnerSpec::named("continual-robust", 4, 4).unwrap();
//! let text = serde_json::to_string(&spec).unwrap();
//! assert_eq!(serde_json::from_str::<LearnerSpec>(&text).unwrap(), spec);
//! let learner = spec.build(7).unwrap(); // a Box<dyn Learner>, its stream seeded with 7
//! # let _ = learner;
//! ```

use crate::continual::{ContinualConfig, ContinualLearner};
use crate::error::Result;
use crate::explore::ExplorationConfig;
use crate::phases::robust_network;
use crate::qlearn::{QConfig, QLearner};
use crate::replay::{ReplayConfig, ReplayOrder};
use crate::tabular::TabularQ;
use crate::trial::Learner;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;
use tth_core::{Preset, Tth, TthConfig};

/// The stream, under the learner's seed, its choices are drawn from.
pub const LEARNER_STREAM: u64 = 11;

/// A learner and its setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "learner", rename_all = "snake_case", deny_unknown_fields)]
pub enum LearnerSpec {
    /// Q-learning on a TTH ([`QLearner`]), with replay if asked.
    Q {
        /// The network it learns in.
        network: TthConfig,
        /// The discount and the step limit.
        q: QConfig,
        /// How it explores.
        exploration: ExplorationConfig,
        /// Experience replay (lessons need a demonstration: see [`QLearner::with_replay`]).
        replay: ReplayConfig,
    },
    /// The continual LTM/STM learner ([`ContinualLearner`]).
    Continual {
        /// LTM's network to begin with.
        network: TthConfig,
        /// Its parameters.
        continual: ContinualConfig,
    },
    /// The memoryless tabular baseline ([`TabularQ`]).
    Tabular {
        /// The number of actions.
        actions: usize,
        /// Its learning rate.
        learning_rate: f64,
        /// The discount and the step limit.
        q: QConfig,
        /// How it explores.
        exploration: ExplorationConfig,
    },
}

/// The paper's exploration: utility-proportional with a floor of 0.02.
const PAPER_EXPLORATION: ExplorationConfig = ExplorationConfig::UtilityProportional {
    min_probability: 0.02,
};

impl LearnerSpec {
    /// The named settings: `q` (the paper's utility network and exploration), `q-replay`
    /// (the same with the last 8 trials replayed backwards after each), `continual-paper`
    /// (Fig. 4 as the paper runs it), `continual-robust` ([`ContinualConfig::robust`] on the
    /// robust preset's network), `tabular` (rate 0.5).
    pub const NAMES: [&'static str; 5] = [
        "q",
        "q-replay",
        "continual-paper",
        "continual-robust",
        "tabular",
    ];

    /// The setting called `name` for `inputs` observation components and `outputs` actions.
    pub fn named(name: &str, inputs: usize, outputs: usize) -> Option<LearnerSpec> {
        let paper = Preset::PaperUtilities.config(inputs, outputs);
        let q = |replay| LearnerSpec::Q {
            network: paper.clone(),
            q: QConfig::default(),
            exploration: PAPER_EXPLORATION,
            replay,
        };
        Some(match name {
            "q" => q(ReplayConfig::default()),
            "q-replay" => q(ReplayConfig {
                trials: 8,
                passes: 1,
                order: ReplayOrder::Backward,
                ..ReplayConfig::default()
            }),
            "continual-paper" => LearnerSpec::Continual {
                network: paper,
                continual: ContinualConfig::default(),
            },
            "continual-robust" => LearnerSpec::Continual {
                network: robust_network(paper),
                continual: ContinualConfig::robust(),
            },
            "tabular" => LearnerSpec::Tabular {
                actions: outputs,
                learning_rate: 0.5,
                q: QConfig::default(),
                exploration: PAPER_EXPLORATION,
            },
            _ => return None,
        })
    }

    /// The learner, on a fresh network of its configuration, its choices drawn from stream
    /// [`LEARNER_STREAM`] of `seed`.
    pub fn build(&self, seed: u64) -> Result<Box<dyn Learner>> {
        let net = match self {
            LearnerSpec::Q { network, .. } | LearnerSpec::Continual { network, .. } => {
                Some(network.build()?)
            }
            LearnerSpec::Tabular { .. } => None,
        };
        self.build_on(net, seed)
    }

    /// The learner on `net` (imitated, say) instead of a fresh network; the tabular learner
    /// has none and ignores it.
    pub fn build_on(&self, net: Option<Tth>, seed: u64) -> Result<Box<dyn Learner>> {
        let rng = stream(seed, LEARNER_STREAM);
        Ok(match self {
            LearnerSpec::Q {
                network,
                q,
                exploration,
                replay,
            } => {
                let net = net.map_or_else(|| network.build(), Ok)?;
                Box::new(QLearner::new(net, *q, *exploration, rng)?.with_replay(*replay, vec![]))
            }
            LearnerSpec::Continual { network, continual } => {
                let net = net.map_or_else(|| network.build(), Ok)?;
                Box::new(ContinualLearner::new(net, *continual, rng)?)
            }
            LearnerSpec::Tabular {
                actions,
                learning_rate,
                q,
                exploration,
            } => Box::new(TabularQ::new(
                *actions,
                *learning_rate,
                *q,
                *exploration,
                rng,
            )),
        })
    }
}
