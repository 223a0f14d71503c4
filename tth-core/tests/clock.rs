//! The opt-in clock that moves only when the input changes (`Clock::InputChanges`): a run of
//! identical inputs is one step of the hierarchy, so the network with repeats behaves, learns
//! and grows exactly as Ring's network on the sequence with the repeats removed; the learn
//! step stays the exact gradient; a cue crosses any number of repeats with two units.

use tth_core::prelude::*;
use tth_core::{Clock, GrowthConfig, InitialWeights, InputId, Link, NodeId};

fn one_hot(k: usize, n: usize) -> Vec<f64> {
    (0..n).map(|i| f64::from(u8::from(i == k))).collect()
}

/// A network of 3 inputs and 2 outputs with random weights and a hand-built chain: a unit of
/// height 1 on an output's weight, one of height 2 on that unit's weight, and another of
/// height 1, all with random weights.
fn chained(clock: Clock, growth: GrowthRule) -> Tth {
    let mut net = TthConfig::new(3, 2)
        .with_learning_rate(0.1)
        .with_max_lag(1)
        .with_growth(GrowthConfig {
            rule: growth,
            ..GrowthConfig::default()
        })
        .with_initial_weights(InitialWeights::Uniform {
            range: 0.5,
            seed: 7,
        })
        .with_clock(clock)
        .build()
        .unwrap();
    let link = |to: u32, from: u32| Link {
        to: NodeId(to),
        from: InputId(from),
    };
    let a = net.add_unit(link(0, 2)).unwrap();
    let b = net.add_unit(link(a.0, 1)).unwrap();
    let c = net.add_unit(link(1, 0)).unwrap();
    let mut v = 0.37;
    for unit in [a, b, c] {
        for j in 0..3 {
            v = (v * 7.3 + 0.11) % 1.0;
            net.set_weight(link(unit.0, j), v - 0.5).unwrap();
        }
    }
    net
}

/// The inputs `a b b b c c a a b b c`, and the same with the repeats removed.
fn sequences() -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let long = [0, 1, 1, 1, 2, 2, 0, 0, 1, 1, 2];
    let mut short: Vec<usize> = long.to_vec();
    short.dedup();
    let enc = |s: &[usize]| s.iter().map(|&k| one_hot(k, 3)).collect();
    (enc(&long), enc(&short))
}

#[test]
fn the_default_clock_is_every_step() {
    assert_eq!(TthConfig::default().clock, Clock::EveryStep);
    // A repeated input moves Ring's network: a unit of height 1 sees the repeat's past.
    let mut every = chained(Clock::EveryStep, GrowthRule::Never);
    let mut held = chained(Clock::InputChanges, GrowthRule::Never);
    let x = one_hot(0, 3);
    for net in [&mut every, &mut held] {
        net.step(&one_hot(2, 3)).unwrap();
        net.step(&x).unwrap();
    }
    let (e, h) = (
        every.step(&x).unwrap().to_vec(),
        held.step(&x).unwrap().to_vec(),
    );
    assert_ne!(e, h);
}

#[test]
fn repeats_are_one_step_forward_learning_and_growth() {
    let (long, short) = sequences();
    let rule = GrowthRule::Difference { theta: 0.001 };
    let mut held = chained(Clock::InputChanges, rule);
    let mut ring = chained(Clock::EveryStep, rule);
    let targets = [1.0, -0.5];
    // Learn the last step of every run, at lag 1 after its successor (as Q-learning does):
    // the held network learns each run's last step, Ring's the compressed step. Updates are
    // deferred to the end of each pass: a held step recomputes its outputs with the weights
    // of the moment, which online learning inside a run would have changed.
    held.defer_updates();
    ring.defer_updates();
    let mut grown = 0;
    for epoch in 0..30 {
        held.reset();
        ring.reset();
        let mut k = 0;
        for (t, x) in long.iter().enumerate() {
            let out = held.step(x).unwrap().to_vec();
            let starts_run = t == 0 || long[t - 1] != *x;
            if starts_run {
                let r = ring.step(&short[k]).unwrap().to_vec();
                k += 1;
                assert_eq!(out, r, "epoch {epoch}, step {t}");
                if t > 0 {
                    let errors: Vec<f64> = targets.iter().zip(&r).map(|(t, o)| t - o).collect();
                    // Errors of the previous step, whose outputs were those just before.
                    let a = held.learn_errors(&errors, 1).unwrap();
                    let b = ring.learn_errors(&errors, 1).unwrap();
                    assert_eq!(a, b);
                    grown += a.created;
                }
            } else {
                // A held step recomputes the run's outputs from the same past.
                assert_eq!(out, ring.output_values(), "epoch {epoch}, step {t}");
            }
        }
        held.apply_deferred(1.0).unwrap();
        ring.apply_deferred(1.0).unwrap();
        assert_eq!(held.weights(), ring.weights(), "epoch {epoch}");
    }
    assert_eq!(held.high_level_units(), ring.high_level_units());
    assert!(grown > 0, "the test must exercise growth");
}

#[test]
fn the_learn_step_is_the_gradient_across_repeats() {
    let (long, _) = sequences();
    let targets = [0.3, -0.7];
    let loss = |net: &Tth| {
        let mut state = net.forward_state();
        let mut out = Vec::new();
        for x in &long {
            out = net.step_forward(&mut state, x).unwrap().to_vec();
        }
        out.iter()
            .zip(&targets)
            .map(|(o, t)| 0.5 * (t - o) * (t - o))
            .sum::<f64>()
    };
    let base = chained(Clock::InputChanges, GrowthRule::Never);
    let mut learned = base.clone();
    for x in &long {
        learned.step(x).unwrap();
    }
    learned.learn_targets(&targets).unwrap();
    let eta = base.config().learning_rate;
    let (rows, cols) = (base.node_count(), base.input_width());
    let mut checked = 0;
    for i in 0..rows {
        for j in 0..cols {
            let link = Link {
                to: NodeId(i as u32),
                from: InputId(j as u32),
            };
            let h = 1e-6;
            let mut up = base.clone();
            up.set_weight(link, base.weight(link) + h).unwrap();
            let mut down = base.clone();
            down.set_weight(link, base.weight(link) - h).unwrap();
            let numeric = -(loss(&up) - loss(&down)) / (2.0 * h);
            let rule = (learned.weight(link) - base.weight(link)) / eta;
            assert!(
                (numeric - rule).abs() < 1e-6,
                "weight {i}<-{j}: rule {rule}, finite differences {numeric}"
            );
            checked += usize::from(numeric.abs() > 1e-3);
        }
    }
    // The outputs' weights from the last input, the height-1 unit's from the run before and
    // the height-2 unit's from the run before that (three steps back on Ring's clock).
    assert_eq!(checked, 4, "weights with a gradient");
}

/// Inputs: cue up, cue down, corridor, junction; one output. A chain of two units (on the
/// output's junction weight, keyed by the corridor, keyed by the cue) set by hand.
fn cue_network(clock: Clock) -> Tth {
    let mut net = TthConfig::new(4, 1)
        .with_growth(GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        })
        .with_clock(clock)
        .build()
        .unwrap();
    let link = |to: u32, from: u32| Link {
        to: NodeId(to),
        from: InputId(from),
    };
    let a = net.add_unit(link(0, 3)).unwrap();
    let b = net.add_unit(link(a.0, 2)).unwrap();
    net.set_weight(link(b.0, 0), 1.0).unwrap();
    net.set_weight(link(b.0, 1), -1.0).unwrap();
    net
}

/// The output at the junction after the cue and `length` corridor steps.
fn at_junction(net: &mut Tth, cue: usize, length: usize) -> f64 {
    net.reset();
    net.step(&one_hot(cue, 4)).unwrap();
    for _ in 0..length {
        net.step(&one_hot(2, 4)).unwrap();
    }
    net.step(&one_hot(3, 4)).unwrap()[0]
}

#[test]
fn a_cue_crosses_any_number_of_repeats_with_two_units() {
    // Output 0 must be +1 after "up" and -1 after "down" at the junction.
    let mut net = cue_network(Clock::InputChanges);
    assert_eq!(net.max_height(), 2);
    let mut saved = Tth::from_bytes(&net.to_bytes().unwrap()).unwrap();
    assert_eq!(
        saved.config().clock,
        Clock::InputChanges,
        "the clock is saved"
    );
    for length in [1, 5, 40, 1000] {
        for (cue, want) in [(0, 1.0), (1, -1.0)] {
            assert_eq!(at_junction(&mut net, cue, length), want, "length {length}");
            assert_eq!(
                at_junction(&mut saved, cue, length),
                want,
                "length {length}"
            );
        }
    }
    // Ring's clock carries the cue across one corridor step only.
    let mut ring = cue_network(Clock::EveryStep);
    assert_eq!(at_junction(&mut ring, 0, 1), 1.0);
    assert_eq!(at_junction(&mut ring, 0, 2), 0.0);
}

#[test]
fn bad_settings_are_refused() {
    let config = TthConfig::new(2, 2)
        .with_clock(Clock::InputChanges)
        .with_max_lag(64);
    let e = config.build().unwrap_err();
    assert!(e.to_string().contains("max_lag"), "{e}");
    let c = TthConfig::from_toml_str("clock = \"input_changes\"\n").unwrap();
    assert_eq!(c.clock, Clock::InputChanges);
    let net = c.build().unwrap();
    let mut state = net.batch_state(2);
    let inputs = faer::Mat::<f64>::zeros(4, 2);
    let e = net.step_batch(&mut state, inputs.as_ref()).unwrap_err();
    assert!(e.to_string().contains("clock"), "{e}");
}
