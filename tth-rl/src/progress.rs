//! The three phases one at a time, with everything done so far kept in one serialisable value,
//! so that a run can be saved after any phase and continued later exactly as if it had never
//! stopped: each phase draws from its own seeded streams ([`crate::phases::streams`]) and
//! environments are reset with seeds from those streams, so nothing else carries over.

use crate::env::Environment;
use crate::error::Result;
use crate::imitation::Demonstration;
use crate::phases::{
    AdaptationOutcome, BootstrapOutcome, ImitationOutcome, PhasesConfig, PhasesOutcome,
    adaptation_phase, bootstrap_phase, imitation_phase,
};
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// A phase of the paper's experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Imitating the teacher's demonstration (Fig. 2).
    Imitation,
    /// Bootstrapping utilities by Q-learning (Fig. 3).
    Bootstrap,
    /// Adapting to the changed task with the continual learner (Fig. 6).
    Adaptation,
}

impl Phase {
    /// The three phases in order.
    pub const ALL: [Phase; 3] = [Phase::Imitation, Phase::Bootstrap, Phase::Adaptation];

    /// The phase's name in files and messages.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Imitation => "imitation",
            Phase::Bootstrap => "bootstrap",
            Phase::Adaptation => "adaptation",
        }
    }

    /// 1, 2 or 3.
    pub fn number(self) -> usize {
        self as usize + 1
    }
}

/// A run of the three phases, as far as it has gone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhasedRun {
    /// The run's seed.
    pub seed: u64,
    /// The run's parameters.
    pub config: PhasesConfig,
    /// The teacher's demonstration.
    pub demo: Demonstration,
    /// The network after imitation, and what imitation did.
    pub imitation: Option<(Tth, ImitationOutcome)>,
    /// The network after bootstrapping, and what bootstrapping did.
    pub bootstrap: Option<(Tth, BootstrapOutcome)>,
    /// What adaptation did (the learner holds the networks).
    pub adaptation: Option<AdaptationOutcome>,
}

impl PhasedRun {
    /// A run that has done nothing yet.
    pub fn new(demo: Demonstration, config: PhasesConfig, seed: u64) -> Self {
        PhasedRun {
            seed,
            config,
            demo,
            imitation: None,
            bootstrap: None,
            adaptation: None,
        }
    }

    /// The phase that runs next, or `None` when all three are done.
    pub fn next_phase(&self) -> Option<Phase> {
        if self.imitation.is_none() {
            Some(Phase::Imitation)
        } else if self.bootstrap.is_none() {
            Some(Phase::Bootstrap)
        } else if self.adaptation.is_none() {
            Some(Phase::Adaptation)
        } else {
            None
        }
    }

    /// The last phase done.
    pub fn last_done(&self) -> Option<Phase> {
        match self.next_phase() {
            Some(Phase::Imitation) => None,
            Some(Phase::Bootstrap) => Some(Phase::Imitation),
            Some(Phase::Adaptation) => Some(Phase::Bootstrap),
            None => Some(Phase::Adaptation),
        }
    }

    /// Runs the next phase: imitation and bootstrapping in `original`, adaptation in
    /// `changed` (then the check that `original` is still solved). Returns the phase run, or
    /// `None` if all were done.
    pub fn advance(
        &mut self,
        original: &mut dyn Environment,
        changed: &mut dyn Environment,
    ) -> Result<Option<Phase>> {
        let Some(phase) = self.next_phase() else {
            return Ok(None);
        };
        match phase {
            Phase::Imitation => {
                let (net, outcome) = imitation_phase(original, &self.demo, &self.config)?;
                outcome.require_converged()?;
                self.imitation = Some((net, outcome));
            }
            Phase::Bootstrap => {
                let (net, _) = self.imitation.as_ref().expect("imitation is done");
                let mut net = net.clone();
                net.set_growth(self.config.utilities_growth.clone())?;
                let done =
                    bootstrap_phase(net, original, &self.demo, &self.config.bootstrap, self.seed)?;
                self.bootstrap = Some(done);
            }
            Phase::Adaptation => {
                let (net, boot) = self.bootstrap.as_ref().expect("bootstrapping is done");
                let outcome = adaptation_phase(
                    net.clone(),
                    changed,
                    &mut [original],
                    boot.lesson(&self.demo),
                    &self.config,
                    self.seed,
                )?;
                self.adaptation = Some(outcome);
            }
        }
        Ok(Some(phase))
    }

    /// The whole outcome, once all three phases are done.
    pub fn outcome(&self) -> Option<PhasesOutcome> {
        Some(PhasesOutcome {
            seed: self.seed,
            imitation: self.imitation.as_ref()?.1.clone(),
            bootstrap: self.bootstrap.as_ref()?.1.clone(),
            adaptation: self.adaptation.clone()?,
        })
    }

    /// The network after the last phase done.
    pub fn network(&self) -> Option<&Tth> {
        match (&self.adaptation, &self.bootstrap, &self.imitation) {
            (Some(a), _, _) => Some(a.learner.ltm()),
            (None, Some((net, _)), _) => Some(net),
            (None, None, Some((net, _))) => Some(net),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::{EnvError, Episode, Outcome, Space};
    use crate::imitation::DemoStep;

    /// The Fig. 1 task reduced to its decision points, enough to run the phases.
    #[derive(Debug, Clone)]
    struct Path {
        events: Vec<(usize, usize)>,
        at: Option<usize>,
    }

    fn one_hot(i: usize) -> Vec<f64> {
        let mut v = vec![0.0; 4];
        v[i] = 1.0;
        v
    }

    fn write_one_hot(i: usize, observation: &mut [f64]) {
        observation.fill(0.0);
        observation[i] = 1.0;
    }

    impl Environment for Path {
        fn observation_space(&self) -> Space {
            Space::Box {
                dim: 4,
                low: 0.0,
                high: 1.0,
            }
        }
        fn action_space(&self) -> Space {
            Space::Discrete { n: 4 }
        }
        fn reset(&mut self, _: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
            self.at = Some(0);
            write_one_hot(self.events[0].0, observation);
            Ok(())
        }
        fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
            let k = self.at.take().ok_or(EnvError::EpisodeOver)?;
            let right = action == self.events[k].1;
            let last = k + 1 == self.events.len();
            if right && !last {
                self.at = Some(k + 1);
            }
            write_one_hot(
                self.events[(k + 1).min(self.events.len() - 1)].0,
                observation,
            );
            Ok(Outcome {
                reward: if right && last { 1.0 } else { 0.0 },
                terminated: !right || last,
                truncated: false,
            })
        }
    }

    fn fig(events: &[(usize, usize)]) -> Path {
        Path {
            events: events.to_vec(),
            at: None,
        }
    }

    #[test]
    fn stopping_after_each_phase_and_continuing_from_a_copy_gives_the_same_run() {
        let fig1 = [(0, 0), (2, 2), (0, 2), (2, 2), (1, 1), (0, 1), (3, 3)];
        let fig5 = [
            (0, 0),
            (2, 2),
            (0, 2),
            (2, 2),
            (1, 1),
            (0, 1),
            (0, 1),
            (3, 3),
        ];
        let demo = Demonstration {
            steps: fig1
                .iter()
                .map(|&(s, a)| DemoStep {
                    observation: one_hot(s),
                    action: a,
                })
                .collect(),
        };
        let config = PhasesConfig::default();
        let mut straight = PhasedRun::new(demo.clone(), config.clone(), 3);
        while straight
            .advance(&mut fig(&fig1), &mut fig(&fig5))
            .unwrap()
            .is_some()
        {}
        let mut resumed = PhasedRun::new(demo, config, 3);
        for phase in Phase::ALL {
            // Through serde, as a checkpoint would carry it.
            let text = serde_json::to_string(&resumed).unwrap();
            resumed = serde_json::from_str(&text).unwrap();
            assert_eq!(resumed.next_phase(), Some(phase));
            resumed.advance(&mut fig(&fig1), &mut fig(&fig5)).unwrap();
            assert_eq!(resumed.last_done(), Some(phase));
        }
        assert_eq!(resumed.next_phase(), None);
        assert_eq!(straight.outcome(), resumed.outcome());
        let outcome = straight.outcome().unwrap();
        assert_eq!(outcome.bootstrap.rollout.chosen_utilities().len(), 7);
        assert_eq!(outcome.adaptation.solves_earlier, vec![true]);
    }
}
