//! The named parameter sets of the three phases ([`Preset`]): the standard one (the
//! default), the paper's own, and the robust one.

use crate::continual::ContinualConfig;
use crate::imitation::ImitationConfig;
use crate::phases::{BootstrapConfig, PhasesConfig};
use crate::replay::{ReplayConfig, ReplayOrder};
use serde::{Deserialize, Serialize};
use tth_core::{GrowthConfig, StatisticsMode, StepSize, TthConfig};

impl Default for PhasesConfig {
    /// The standard preset ([`PhasesConfig::standard`]).
    fn default() -> Self {
        PhasesConfig::standard()
    }
}

/// A named set of parameters for the three phases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// The default ([`PhasesConfig::standard`]): the paper's figures and nearly every
    /// solvable changed maze.
    Standard,
    /// The paper's parameters ([`PhasesConfig::paper`]).
    Paper,
    /// For long paths and changed mazes, with more units ([`PhasesConfig::robust`]).
    Robust,
}

impl Preset {
    /// Every preset, the default first.
    pub const ALL: [Preset; 3] = [Preset::Standard, Preset::Paper, Preset::Robust];

    /// The name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Standard => "standard",
            Preset::Paper => "paper",
            Preset::Robust => "robust",
        }
    }

    /// The preset called `name`.
    pub fn from_name(name: &str) -> Option<Preset> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Its parameters.
    pub fn config(self) -> PhasesConfig {
        match self {
            Preset::Standard => PhasesConfig::standard(),
            Preset::Paper => PhasesConfig::paper(),
            Preset::Robust => PhasesConfig::robust(),
        }
    }
}

impl PhasesConfig {
    /// The paper's parameters: the imitation network of Fig. 2 (eta 0.5, sigma 0.3, the
    /// difference test with Theta 0.05), utilities grown with Theta 0.01, greedy
    /// bootstrapping, the continual learner's paper defaults, 500 adaptation trials. Imitation
    /// gets a budget that grows with the events and restarts at half the rate
    /// ([`ImitationConfig::default`]), which leaves Fig. 2 as it is.
    ///
    /// Every network takes stable steps ([`StepSize::Stable`]): the paper's fixed step
    /// wherever an update is stable, the step to its target where it is coupled to the next
    /// decision's utilities or would overshoot. Under the paper's trial rule a success lives
    /// through wrong turns and the fixed step lets the learners' utilities run away
    /// (`docs/long-trials.md`); where no update is coupled (Fig. 1's taught path) stable
    /// steps are the paper's to the bit, so Figs. 2, 3 and 6 are the paper's.
    /// [`PhasesConfig::with_step_size`] with [`StepSize::Fixed`] gives the paper's own steps.
    ///
    /// A `phases` table of a plan or a JSON file that leaves a setting out takes it from
    /// here, as it did before [`PhasesConfig::standard`] became the default, so a file
    /// written then means what it meant.
    pub fn paper() -> Self {
        PhasesConfig {
            network: TthConfig {
                step_size: StepSize::Stable,
                ..TthConfig::default()
            },
            imitation: ImitationConfig::default(),
            utilities_growth: tth_core::Preset::PaperUtilities.config(4, 4).growth,
            bootstrap: BootstrapConfig::default(),
            continual: ContinualConfig::default(),
            adaptation_max_trials: 500,
        }
    }

    /// The robust setting, chosen on generated maze families of every kind with 4 to 16
    /// events (generator seeds 101-200):
    /// - normalised steps ([`StepSize::Normalised`]) and on-change growth statistics
    ///   ([`StatisticsMode::OnChange`]) for imitation and utilities alike: with fixed steps
    ///   the deep chains long event sequences need overshoot and diverge, and with every-step
    ///   statistics a conflict met once per sequence never reaches the growth test;
    /// - bootstrapping replays the imitation lesson once, backwards, after every trial
    ///   (Lin's teaching), so the utilities along the taught path converge in under 3 trials
    ///   per event, and ties are no trap;
    /// - the continual learner's robust setting ([`ContinualConfig::robust`]) with the
    ///   lesson kept among its successes;
    /// - at most 100 adaptation trials.
    pub fn robust() -> Self {
        let paper = PhasesConfig::paper();
        PhasesConfig {
            network: robust_network(paper.network.clone()),
            utilities_growth: robust_network(TthConfig {
                growth: paper.utilities_growth.clone(),
                ..paper.network.clone()
            })
            .growth,
            bootstrap: BootstrapConfig {
                replay: ReplayConfig {
                    lesson_passes: 1,
                    order: ReplayOrder::Backward,
                    ..ReplayConfig::default()
                },
                ..BootstrapConfig::default()
            },
            continual: ContinualConfig::robust(),
            adaptation_max_trials: 100,
            ..paper
        }
    }

    /// The default: one setting that prints the paper's Figs. 2, 3 and 6 with the paper's
    /// units (3 after imitation, 2 more in bootstrapping, none in adaptation) and learns
    /// nearly every solvable changed maze. It is the robust setting
    /// ([`PhasesConfig::robust`]) with three things changed, each for a measured reason
    /// (`docs/one-default.md`):
    /// - every-step growth statistics in both networks, as the paper's: on-change statistics
    ///   were what grew the robust setting's extra units on Fig. 1 (9 after bootstrapping,
    ///   13 after adaptation, where the paper has 5 and 5);
    /// - the successes replayed into LTM until converged at 0.001, as the paper's: at 0.01
    ///   Fig. 6's utilities miss the paper's table by more than 0.01;
    /// - on-change statistics only where the learner has its own evidence that its units do
    ///   not fit what it must learn: the restarts of an imitation or of an LTM replay that
    ///   did not converge and a second budget after bootstrapping that did not
    ///   (`retry_statistics`), and a replay that stops contracting kept when
    ///   LTM, as it left it, takes every kept success's action ahead of the others
    ///   (`keep_followed`): the conflicts every-step statistics dilute are met there.
    ///
    /// Chosen on generated maze pairs of the grid (the six kinds, 4 to 16 events, goal, wall
    /// and start moved; family seeds 1-10), then judged once on fresh family seeds 11-15
    /// that no choice had seen: 215 of 218 solvable pairs learned without forgetting (99 %;
    /// the paper's preset 69 %). On the paper's mazes in the simulator (run seeds 1-10):
    /// Fig. 2 in 15 epochs with 3 units, Fig. 3 in 12 trials with 5 units within 0.0069 of
    /// `0.91^(T-t)`, Fig. 6 with no unit added within 0.0051 of the paper's table, Fig. 1
    /// still solved.
    pub fn standard() -> Self {
        let robust = PhasesConfig::robust();
        let every_step = |growth: GrowthConfig| GrowthConfig {
            statistics: StatisticsMode::EveryStep,
            ..growth
        };
        PhasesConfig {
            network: TthConfig {
                growth: every_step(robust.network.growth.clone()),
                ..robust.network.clone()
            },
            imitation: ImitationConfig {
                retry_statistics: Some(StatisticsMode::OnChange),
                ..robust.imitation.clone()
            },
            utilities_growth: every_step(robust.utilities_growth.clone()),
            bootstrap: BootstrapConfig {
                retry_statistics: Some(StatisticsMode::OnChange),
                ..robust.bootstrap
            },
            continual: ContinualConfig {
                replay_tolerance: 0.001,
                retry_statistics: Some(StatisticsMode::OnChange),
                keep_followed: true,
                ..robust.continual
            },
            ..robust
        }
    }

    /// These parameters with every network of the phases (imitation, utilities, LTM and
    /// STM, plain Q-learning) taking `step` steps. [`StepSize::Stable`] is the paper
    /// preset's default; [`StepSize::Fixed`] is the paper's own rule (a variant here: under
    /// the paper's trial rule its utilities run away); [`StepSize::Normalised`] keeps an
    /// update's effective step at `eta` however many units are active (docs/long-trials.md
    /// measures what each does to the paper's figures).
    pub fn with_step_size(mut self, step: StepSize) -> Self {
        self.network.step_size = step;
        self
    }
}

/// `config` with the robust preset's learning rule: normalised steps and on-change growth
/// statistics ([`PhasesConfig::robust`] says why).
pub fn robust_network(config: TthConfig) -> TthConfig {
    TthConfig {
        step_size: StepSize::Normalised,
        growth: GrowthConfig {
            statistics: StatisticsMode::OnChange,
            ..config.growth.clone()
        },
        ..config
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_by_its_name_and_the_default_the_standard_one() {
        for p in Preset::ALL {
            assert_eq!(Preset::from_name(p.name()), Some(p));
            assert_eq!(p.config().validate(), Ok(()), "{}", p.name());
        }
        assert_eq!(PhasesConfig::default(), PhasesConfig::standard());
        assert_ne!(PhasesConfig::standard(), PhasesConfig::paper());
        assert_ne!(PhasesConfig::standard(), PhasesConfig::robust());
    }

    #[test]
    fn a_phases_table_that_leaves_settings_out_takes_the_papers() {
        let config: PhasesConfig = serde_json::from_str("{}").unwrap();
        assert_eq!(config, PhasesConfig::paper());
        let config: PhasesConfig = serde_json::from_str(r#"{"adaptation_max_trials": 7}"#).unwrap();
        assert_eq!(config.continual, PhasesConfig::paper().continual);
        assert_eq!(config.adaptation_max_trials, 7);
    }
}
