//! Readings of Ring's (1993) Reber experiment. His text gives the parameters (eta 0.04, sigma
//! 0.08, Theta 1.0, epsilon 0.1, no bias, a cap of 40 units) and the criterion in words, but
//! leaves open what the outputs learn towards, how strictly "the most active outputs are the
//! legal successors" is read, how many units a step may add, the exact form of the growth test
//! and the initial weights. A [`ReberReading`] fixes one answer to each; [`ReberReading::all`]
//! is every combination, so that each can be measured over the same seeds.

use super::labelled::Criterion;
use super::learner::Targets;
use super::stream::StreamProtocol;
use serde::{Deserialize, Serialize};
use tth_core::{GrowthRule, InitialWeights, UnitsPerStep};

/// Ring's epsilon, which every reading keeps.
pub const RING_EPSILON: f64 = 0.1;

/// The growth test's form and Theta. `mabs / (|mean| + eps) > Theta` (the ratio form) and
/// `mabs > Theta |mean| + eps` (the product form) agree at Theta 1 and differ below it: the
/// ratio form at Theta 0.9 has an effective epsilon of 0.09.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GrowthTest {
    Ratio { theta: f64 },
    Product { theta: f64 },
}

impl GrowthTest {
    /// The engine's rule: the product form is the ratio form with epsilon divided by Theta.
    pub fn rule(self) -> GrowthRule {
        match self {
            GrowthTest::Ratio { theta } => GrowthRule::Ratio {
                theta,
                epsilon: RING_EPSILON,
            },
            GrowthTest::Product { theta } => GrowthRule::Ratio {
                theta,
                epsilon: RING_EPSILON / theta,
            },
        }
    }

    fn name(self) -> String {
        match self {
            GrowthTest::Ratio { theta: 1.0 } => "theta-1".into(),
            GrowthTest::Ratio { theta } => format!("ratio-{theta}"),
            GrowthTest::Product { theta } => format!("product-{theta}"),
        }
    }
}

/// The initial weights: all zero (every early prediction a tie, judged wrong), or small and
/// random (drawn from the run's seed), which breaks the ties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Initial {
    Zero,
    Uniform { range: f64 },
}

/// One answer to each open point of Ring's description.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReberReading {
    pub targets: Targets,
    pub criterion: Criterion,
    pub units_per_step: UnitsPerStep,
    pub test: GrowthTest,
    pub initial: Initial,
}

/// The threshold of the strict criterion.
pub const STRICT_THRESHOLD: f64 = 0.3;
/// The range of the random initial weights.
pub const INITIAL_RANGE: f64 = 0.01;

impl ReberReading {
    /// Ring's parameters with the most literal answers: learn towards the symbol that came,
    /// the top-k criterion with ties wrong, one unit per destination unit and step, the ratio
    /// test at Theta 1.0, zero initial weights.
    pub fn ring_stated() -> ReberReading {
        ReberReading {
            targets: Targets::Observed,
            criterion: Criterion::TopK,
            units_per_step: UnitsPerStep::OnePerUnit,
            test: GrowthTest::Ratio { theta: 1.0 },
            initial: Initial::Zero,
        }
    }

    /// Ring's stated reading with the targets on the legal successors. A different, easier
    /// task than Ring's: which successors are legal depends on the grammar's hidden state, which
    /// the stream never shows, so these targets hand the learner what the benchmark withholds.
    /// Kept to compare with the earlier figures (it was chosen on seeds 101-110 as the lowest
    /// mean of every reading); report it only as its own task.
    pub fn legal_set() -> ReberReading {
        ReberReading {
            targets: Targets::LegalSet,
            ..ReberReading::ring_stated()
        }
    }

    /// Every combination of the answers, Ring's stated reading first.
    pub fn all() -> Vec<ReberReading> {
        let mut all = vec![ReberReading::ring_stated()];
        for targets in [Targets::Observed, Targets::LegalSet, Targets::LegalShare] {
            for criterion in [
                Criterion::TopK,
                Criterion::MostActiveLegal,
                Criterion::Threshold(STRICT_THRESHOLD),
            ] {
                for units_per_step in [UnitsPerStep::OnePerUnit, UnitsPerStep::EveryWeight] {
                    for test in [
                        GrowthTest::Ratio { theta: 1.0 },
                        GrowthTest::Ratio { theta: 0.9 },
                        GrowthTest::Product { theta: 0.9 },
                    ] {
                        for initial in [
                            Initial::Zero,
                            Initial::Uniform {
                                range: INITIAL_RANGE,
                            },
                        ] {
                            let r = ReberReading {
                                targets,
                                criterion,
                                units_per_step,
                                test,
                                initial,
                            };
                            if !all.contains(&r) {
                                all.push(r);
                            }
                        }
                    }
                }
            }
        }
        all
    }

    /// A name for the command line and tables: `ring-stated`, `legal-set`, or the answers
    /// joined by `/` (`set/top-k/one/theta-1/zero`).
    pub fn name(&self) -> String {
        if *self == ReberReading::ring_stated() {
            return "ring-stated".into();
        }
        if *self == ReberReading::legal_set() {
            return "legal-set".into();
        }
        let targets = match self.targets {
            Targets::Observed => "observed",
            Targets::LegalSet => "set",
            Targets::LegalShare => "share",
        };
        let criterion = match self.criterion {
            Criterion::TopK => "top-k".to_string(),
            Criterion::MostActiveLegal => "most-active".to_string(),
            Criterion::Threshold(t) => format!("threshold-{t}"),
        };
        let units = match self.units_per_step {
            UnitsPerStep::OnePerUnit => "one",
            UnitsPerStep::EveryWeight => "every",
        };
        let initial = match self.initial {
            Initial::Zero => "zero".to_string(),
            Initial::Uniform { range } => format!("uniform-{range}"),
        };
        format!(
            "{targets}/{criterion}/{units}/{}/{initial}",
            self.test.name()
        )
    }

    /// The reading called `name` (see [`name`](ReberReading::name)).
    pub fn from_name(name: &str) -> Option<ReberReading> {
        ReberReading::all().into_iter().find(|r| r.name() == name)
    }

    /// The initial weights of a run with `seed`.
    pub fn initial_weights(&self, seed: u64) -> InitialWeights {
        match self.initial {
            Initial::Zero => InitialWeights::Zero,
            Initial::Uniform { range } => InitialWeights::Uniform { range, seed },
        }
    }

    /// Ring's stream protocol judged by this reading's criterion.
    pub fn protocol(&self, max_strings: u64) -> StreamProtocol {
        StreamProtocol {
            criterion: self.criterion,
            ..StreamProtocol::ring1993(max_strings)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_reading_has_a_name_of_its_own() {
        let all = ReberReading::all();
        assert_eq!(all.len(), 3 * 3 * 2 * 3 * 2);
        assert_eq!(all[0], ReberReading::ring_stated());
        let mut names: Vec<String> = all.iter().map(ReberReading::name).collect();
        for (r, n) in all.iter().zip(&names) {
            assert_eq!(ReberReading::from_name(n), Some(*r), "{n}");
        }
        names.sort();
        names.dedup();
        assert_eq!(names.len(), all.len());
    }

    #[test]
    fn product_and_ratio_forms_agree_at_theta_one_only() {
        use tth_core::GrowthPolicy;
        let ratio = GrowthTest::Ratio { theta: 0.9 }.rule();
        let product = GrowthTest::Product { theta: 0.9 }.rule();
        // mabs 0.095 with mean 0: passes 0.9 * 0.1 = 0.09, not 0.1.
        assert!(ratio.score(0.0, 0.095).is_some());
        assert!(product.score(0.0, 0.095).is_none());
        assert!(product.score(0.0, 0.105).is_some());
        assert_eq!(
            GrowthTest::Ratio { theta: 1.0 }.rule(),
            GrowthTest::Product { theta: 1.0 }.rule()
        );
    }
}
