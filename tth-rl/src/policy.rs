//! A learner's greedy policy as a function of the observation history: what exact evaluations
//! (from every start state, over every history) drive. A tie for the best utility is reported
//! as `None`: a policy that needs a lucky tie-break has not learned its choice.

use crate::error::{Result, check_utilities};
use tth_core::{ForwardState, Tth};

/// A greedy policy fed one observation at a time from the start of an episode.
pub trait GreedyPolicy {
    /// Forgets the episode (the start of a new one).
    fn reset(&mut self);
    /// Takes the next observation and returns the best action, or `None` if the best utility
    /// is shared by several actions. The policy remembers the action it returned.
    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>>;
}

/// The index of the single largest utility, or `None` if it is shared.
pub fn unique_argmax(utilities: &[f64]) -> Option<usize> {
    let top = utilities.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut best = utilities.iter().enumerate().filter(|&(_, &u)| u == top);
    let first = best.next().map(|(i, _)| i);
    if best.next().is_some() { None } else { first }
}

/// A TTH's greedy policy: the network run on activations of its own (the network is not
/// touched); the action is the output with the largest utility.
#[derive(Debug, Clone)]
pub struct TthPolicy<'a> {
    net: &'a Tth,
    state: ForwardState,
}

impl<'a> TthPolicy<'a> {
    /// The greedy policy of `net`.
    pub fn new(net: &'a Tth) -> Self {
        TthPolicy {
            net,
            state: net.forward_state(),
        }
    }
}

impl GreedyPolicy for TthPolicy<'_> {
    fn reset(&mut self) {
        self.state.reset();
    }

    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        let utilities = self.net.step_forward(&mut self.state, observation)?;
        check_utilities(utilities, "greedy")?;
        Ok(unique_argmax(utilities))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_have_no_greedy_action() {
        assert_eq!(unique_argmax(&[0.1, 0.3, 0.2]), Some(1));
        assert_eq!(unique_argmax(&[0.3, 0.3, 0.2]), None);
        assert_eq!(unique_argmax(&[0.0; 4]), None);
    }

    #[test]
    fn a_zero_network_has_no_greedy_action() {
        let net = tth_core::Preset::PaperUtilities
            .config(2, 3)
            .build()
            .unwrap();
        let mut p = TthPolicy::new(&net);
        p.reset();
        assert_eq!(p.act(&[1.0, 0.0]).unwrap(), None);
    }
}
