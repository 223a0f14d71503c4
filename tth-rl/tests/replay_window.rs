//! A backward replay pass runs the network up to each decision from the window its memory
//! needs (`Tth::memory_steps`), not from the trial's start: on random grown hierarchies,
//! random trials, step rules and growth during the pass, it leaves the network exactly as the
//! pass from the start does (every weight, growth statistic, unit, activation and input of
//! the history, to the bit; only the count of forward steps is smaller) and returns the same
//! error, or the same failure.
//!
//! The pass from the start is the same function on each decision alone: decision `k` is the
//! only one learned of the trial cut after it (its next observation kept), and the decision a
//! pass learns last is always run from the trial's start.

use proptest::prelude::*;
use tth_core::StepSize;
use tth_core::prelude::*;
use tth_rl::replay::{DIVERGED_ERROR, Experience, PassRule, replay_pass};
use tth_rl::{ReplayOrder, RlError, StoredTrial};

fn link(to: u32, from: u32) -> Link {
    Link {
        to: NodeId(to),
        from: InputId(from),
    }
}

/// The trial up to decision `k` only, with the observation its target reads after it.
fn cut_after(trial: &StoredTrial, k: usize) -> StoredTrial {
    let last_observation = if trial.steps[k].terminal {
        None
    } else {
        match trial.steps.get(k + 1) {
            Some(next) => Some(next.observation.clone()),
            None => trial.last_observation.clone(),
        }
    };
    StoredTrial {
        steps: trial.steps[..=k].to_vec(),
        last_observation,
    }
}

/// The backward pass as it was: every decision, last first, after a run from the trial's
/// start; the error beyond [`DIVERGED_ERROR`] said at the end of the pass, as the pass does.
fn from_the_start(net: &mut Tth, trial: &StoredTrial, rule: &PassRule, from: usize) -> String {
    let mut largest: f64 = 0.0;
    for k in (from..trial.steps.len()).rev() {
        let one = cut_after(trial, k);
        match replay_pass(net, &one, ReplayOrder::Backward, rule, k, "test") {
            Ok(e) => largest = largest.max(e),
            Err(RlError::NonFinite { value, .. }) if value.is_finite() => {
                assert!(value > DIVERGED_ERROR);
                largest = largest.max(value);
            }
            Err(e) => return format!("{e:?}"),
        }
    }
    if largest > DIVERGED_ERROR {
        return format!(
            "{:?}",
            RlError::NonFinite {
                network: "test",
                output: 0,
                value: largest
            }
        );
    }
    format!("{:?}", largest.to_bits())
}

fn windowed(net: &mut Tth, trial: &StoredTrial, rule: &PassRule, from: usize) -> String {
    match replay_pass(net, trial, ReplayOrder::Backward, rule, from, "test") {
        Ok(e) => format!("{:?}", e.to_bits()),
        Err(e) => format!("{e:?}"),
    }
}

/// The network's whole image but its count of forward steps; after a failed pass also but
/// its run state (activations, history and the history's slots a learn read), which a failed
/// pass leaves where it failed and no one reads: a learner drops or restores the network.
fn image(net: &Tth, failed: bool) -> String {
    let mut value = serde_json::to_value(net).unwrap();
    let fields = value.as_object_mut().unwrap();
    fields.remove("steps").unwrap();
    if failed {
        for run_state in ["act", "prev", "out", "history", "source_slot"] {
            fields.remove(run_state).unwrap();
        }
    }
    value.to_string()
}

#[derive(Debug, Clone)]
struct Case {
    states: usize,
    actions: usize,
    step_size: StepSize,
    theta: f64,
    scale: f64,
    units: Vec<(usize, usize)>,
    weights: Vec<f64>,
    trial: StoredTrial,
    from: usize,
    margin: Option<f64>,
    passes: usize,
}

fn case() -> impl Strategy<Value = Case> {
    let steps = proptest::sample::select(vec![
        StepSize::Fixed,
        StepSize::Normalised,
        StepSize::Stable,
    ]);
    // Mostly small weights; now and then weights so large that the window is refused.
    let scale = proptest::sample::select(vec![1.0, 1.0, 1.0, 1e120]);
    (2usize..5, 2usize..4, steps, 0.001f64..0.2, scale)
        .prop_flat_map(|(states, actions, step_size, theta, scale)| {
            let experience = (
                0..states,
                0..actions,
                proptest::sample::select(vec![0.0, 0.0, 1.0]),
            );
            (
                Just((states, actions, step_size, theta, scale)),
                proptest::collection::vec((0usize..20, 0usize..6), 0..10),
                proptest::collection::vec(-1.0f64..1.0, 1..30),
                proptest::collection::vec(experience, 1..40),
                (any::<bool>(), 0..states, 0usize..40),
                (proptest::option::of(0.0f64..0.3), 1usize..4),
            )
        })
        .prop_map(|(shape, units, weights, decisions, end, rule)| {
            let (states, actions, step_size, theta, scale) = shape;
            let one_hot = |s: usize| {
                let mut o = vec![0.0; states];
                o[s] = 1.0;
                o
            };
            let n = decisions.len();
            let (terminal, last, from) = end;
            let steps = decisions
                .iter()
                .enumerate()
                .map(|(i, &(s, a, r))| Experience {
                    observation: one_hot(s),
                    action: a,
                    reward: r,
                    terminal: terminal && i + 1 == n,
                })
                .collect();
            Case {
                states,
                actions,
                step_size,
                theta,
                scale,
                units,
                weights,
                trial: StoredTrial {
                    steps,
                    last_observation: (!terminal).then(|| one_hot(last)),
                },
                from: from % (n + 1),
                margin: rule.0,
                passes: rule.1,
            }
        })
}

fn network(c: &Case) -> Tth {
    let config = TthConfig {
        step_size: c.step_size,
        ..TthConfig::new(c.states, c.actions)
            .with_learning_rate(0.5)
            .with_max_lag(1)
            .with_growth(GrowthConfig {
                rule: GrowthRule::Difference { theta: c.theta },
                max_units: Some(24),
                ..GrowthConfig::default()
            })
    };
    let mut net = config.build().unwrap();
    for &(to, from) in &c.units {
        let l = link(
            (to % net.node_count()) as u32,
            (from % net.input_width()) as u32,
        );
        if net.modifier(l).is_none() && net.add_unit(l).is_err() {
            break;
        }
    }
    let mut w = c.weights.iter().cycle();
    for to in 0..net.node_count() {
        for from in 0..net.input_width() {
            let value = *w.next().unwrap() * c.scale;
            net.set_weight(link(to as u32, from as u32), value).unwrap();
        }
    }
    net
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(192))]

    #[test]
    fn a_backward_pass_from_the_window_learns_as_the_pass_from_the_start_to_the_bit(c in case()) {
        let rule = PassRule { gamma: 0.9, dominance_margin: c.margin };
        let mut old = network(&c);
        let mut new = old.clone();
        for pass in 0..c.passes {
            let expected = from_the_start(&mut old, &c.trial, &rule, c.from);
            let got = windowed(&mut new, &c.trial, &rule, c.from);
            prop_assert_eq!(&got, &expected, "pass {}", pass);
            let failed = got.parse::<u64>().is_err();
            prop_assert_eq!(image(&new, failed), image(&old, failed), "pass {}", pass);
            prop_assert!(new.steps() <= old.steps());
            if failed {
                break;
            }
        }
    }
}

#[test]
fn a_long_trial_takes_a_number_of_forward_steps_linear_in_its_length() {
    // A chain of height 2 on a 3-state network, a trial of 200 decisions: from the start the
    // pass takes 200 * 201 / 2 + 200 steps of the trial and after it; from the window about
    // 200 * (2 + 2).
    let mut net = TthConfig::new(3, 2)
        .with_growth(GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        })
        .build()
        .unwrap();
    let first = net.add_unit(link(0, 1)).unwrap();
    net.add_unit(link(first.0, 2)).unwrap();
    let steps = (0..200)
        .map(|i| Experience {
            observation: (0..3).map(|s| f64::from(u8::from(s == i % 3))).collect(),
            action: i % 2,
            reward: if i == 199 { 1.0 } else { 0.0 },
            terminal: i == 199,
        })
        .collect();
    let trial = StoredTrial {
        steps,
        last_observation: None,
    };
    let rule = PassRule {
        gamma: 0.9,
        dominance_margin: None,
    };
    let before = net.steps();
    replay_pass(&mut net, &trial, ReplayOrder::Backward, &rule, 0, "test").unwrap();
    let taken = net.steps() - before;
    // Decision 0 runs 1 step and its next; decision k > 0 steps k - 2 ..= k and its next
    // (k <= 1: from 0), the last decision without a next.
    let expected: u64 = (0..200u64).map(|k| k.min(2) + 1 + u64::from(k < 199)).sum();
    assert_eq!(taken, expected);
}
