//! Named parameter sets known to work (see `spec/tth.md`): the network's configuration and the
//! way the supervised trainer must apply its changes, which belong together. `Preset::Gap`, for
//! one, learns only with updates averaged over each sequence; online updates at its learning
//! rate diverge, so [`Preset::trainer`] carries that along with [`Preset::config`].

use crate::config::TthConfig;
use crate::growth::{GrowthConfig, GrowthRule, StatisticsMode};
use crate::trainer::{TrainerConfig, UpdateMode};
use serde::{Deserialize, Serialize};

/// A named parameter set: [`config`](Preset::config) builds the network, and
/// [`trainer`](Preset::trainer) says how to train it.
///
/// ```
/// use tth_core::prelude::*;
///
/// let mut net = Preset::Gap.config(6, 6).build()?;
/// let trainer = SupervisedTrainer::new(Preset::Gap.trainer());
/// assert_eq!(trainer.config.update, UpdateMode::PerSequenceMean);
/// # let _ = &mut net;
/// # Ok::<(), TthError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// The paper's imitation phase (Fig. 2): `eta = 0.5`, `sigma = 0.3`, the difference test
    /// with `Theta = 0.05`; online updates.
    PaperImitation,
    /// The paper's utility phase (Figs. 3 and 6): the difference test with `Theta = 0.01`.
    PaperUtilities,
    /// Ring's Reber-grammar parameters: `eta = 0.04`, `sigma = 0.08`, the ratio test, at most 40
    /// units; online updates.
    Reber,
    /// Ring's variable-gap parameters: `eta = 1.5`, `sigma = 0.2`, the ratio test with
    /// active-only statistics. Needs [`UpdateMode::PerSequenceMean`] (online updates at this
    /// rate diverge along a chain of units); [`Preset::trainer`] sets it.
    Gap,
}

impl Preset {
    /// Every preset, in the order of the documentation.
    pub const ALL: [Preset; 4] = [
        Preset::PaperImitation,
        Preset::PaperUtilities,
        Preset::Reber,
        Preset::Gap,
    ];

    /// The preset's name on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Preset::PaperImitation => "paper-imitation",
            Preset::PaperUtilities => "paper-utilities",
            Preset::Reber => "reber",
            Preset::Gap => "gap",
        }
    }

    /// The preset called `name`.
    pub fn from_name(name: &str) -> Option<Preset> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The preset's configuration for a network of `inputs` and `outputs` units.
    pub fn config(self, inputs: usize, outputs: usize) -> TthConfig {
        let base = TthConfig::new(inputs, outputs);
        match self {
            Preset::PaperImitation => base,
            Preset::PaperUtilities => base.with_growth(GrowthConfig {
                rule: GrowthRule::Difference { theta: 0.01 },
                ..GrowthConfig::default()
            }),
            Preset::Reber => base.with_learning_rate(0.04).with_growth(GrowthConfig {
                rule: GrowthRule::Ratio {
                    theta: 1.0,
                    epsilon: 0.1,
                },
                sigma: 0.08,
                statistics: StatisticsMode::EveryStep,
                max_units: Some(40),
                ..GrowthConfig::default()
            }),
            Preset::Gap => base.with_learning_rate(1.5).with_growth(GrowthConfig {
                rule: GrowthRule::Ratio {
                    theta: 1.0,
                    epsilon: 0.1,
                },
                sigma: 0.2,
                statistics: StatisticsMode::ActiveOnly,
                ..GrowthConfig::default()
            }),
        }
    }

    /// When the preset's weight changes must be applied: per sequence, averaged, for
    /// [`Preset::Gap`]; online for the others.
    pub fn update(self) -> UpdateMode {
        match self {
            Preset::Gap => UpdateMode::PerSequenceMean,
            _ => UpdateMode::Online,
        }
    }

    /// The supervised trainer's configuration the preset needs: the defaults with
    /// [`Preset::update`].
    pub fn trainer(self) -> TrainerConfig {
        TrainerConfig {
            update: self.update(),
            ..TrainerConfig::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_named() {
        for p in Preset::ALL {
            p.config(7, 7).validate().unwrap();
            assert_eq!(Preset::from_name(p.name()), Some(p));
        }
        assert_eq!(Preset::Reber.config(7, 7).growth.max_units, Some(40));
        assert_eq!(Preset::Gap.trainer().update, UpdateMode::PerSequenceMean);
        assert_eq!(Preset::Reber.trainer().update, UpdateMode::Online);
    }
}
