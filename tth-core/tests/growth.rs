//! Growth: the statistics, their reset on creation, the two modes, and the caps.

use tth_core::prelude::*;
use tth_core::{GrowthConfig, StatisticsMode, UnitsPerStep};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

/// A weight pulled both ways: input 0 must give +1 on even steps and -1 on odd ones.
fn conflicting(net: &mut Tth, steps: usize) -> usize {
    let mut created = 0;
    for t in 0..steps {
        net.step(&[1.0, 0.0]).unwrap();
        let target = if t % 2 == 0 { 1.0 } else { -1.0 };
        created += net.learn_targets(&[target]).unwrap().created;
    }
    created
}

fn config(growth: GrowthConfig) -> TthConfig {
    TthConfig {
        inputs: 2,
        outputs: 1,
        growth,
        ..TthConfig::default()
    }
}

#[test]
fn a_weight_pulled_both_ways_grows_a_unit_and_the_statistics_reset() {
    let mut net = config(GrowthConfig::default()).build().unwrap();
    let link = Link {
        to: NodeId(0),
        from: InputId(0),
    };
    let mut steps = 0;
    while net.high_level_units() == 0 {
        assert!(steps < 50, "no unit after 50 conflicting steps");
        net.step(&[1.0, 0.0]).unwrap();
        net.learn_targets(&[if steps % 2 == 0 { 1.0 } else { -1.0 }])
            .unwrap();
        steps += 1;
    }
    let unit = net
        .modifier(link)
        .expect("the unit sits on the conflicting weight");
    assert_eq!(net.nodes()[unit.0 as usize].height, 1);
    // Ring's reset of every weight into the destination: mabs 0, mean 1.
    assert_eq!(net.growth_statistics(link), (1.0, 0.0));
    assert_eq!(
        net.growth_statistics(Link {
            to: NodeId(0),
            from: InputId(1)
        }),
        (1.0, 0.0)
    );
    let event = &net.growth_log()[0];
    assert_eq!(
        (event.link, event.height, event.learn_step),
        (link, 1, steps as u64)
    );
}

#[test]
fn ratio_test_grows_where_the_difference_test_would_not_and_vice_versa() {
    // mean 0.02, mabs 0.05: ratio 0.05 / 0.12 < 1; difference 0.05 > 0.01 + 0.02.
    let ratio = GrowthRule::Ratio {
        theta: 1.0,
        epsilon: 0.1,
    };
    let diff = GrowthRule::Difference { theta: 0.01 };
    assert!(ratio.score(0.02, 0.05).is_none());
    assert!(diff.score(0.02, 0.05).is_some());
    // mean 0.001, mabs 0.2: both grow; a tiny epsilon makes the ratio huge.
    assert!(ratio.score(0.001, 0.2).unwrap() > 1.0);
}

#[test]
fn active_only_statistics_ignore_steps_where_the_input_was_silent() {
    let growth = GrowthConfig {
        rule: GrowthRule::Never,
        statistics: StatisticsMode::ActiveOnly,
        ..GrowthConfig::default()
    };
    let mut net = config(growth).build().unwrap();
    net.step(&[1.0, 0.0]).unwrap();
    net.learn_targets(&[1.0]).unwrap();
    let silent = Link {
        to: NodeId(0),
        from: InputId(1),
    };
    let active = Link {
        to: NodeId(0),
        from: InputId(0),
    };
    assert_eq!(net.growth_statistics(silent), (0.0, 0.0));
    let (mean, mabs) = net.growth_statistics(active);
    assert!((mean - 0.3).abs() < 1e-12 && (mabs - 0.3).abs() < 1e-12);
    // A step where input 0 is silent leaves its statistics alone; every-step would decay them.
    net.step(&[0.0, 1.0]).unwrap();
    net.learn_targets(&[0.0]).unwrap();
    assert_eq!(net.growth_statistics(active), (mean, mabs));
    let mut every = config(GrowthConfig {
        rule: GrowthRule::Never,
        ..GrowthConfig::default()
    })
    .build()
    .unwrap();
    every.step(&[1.0, 0.0]).unwrap();
    every.learn_targets(&[1.0]).unwrap();
    every.step(&[0.0, 1.0]).unwrap();
    every.learn_targets(&[0.0]).unwrap();
    assert!((every.growth_statistics(active).0 - 0.7 * 0.3).abs() < 1e-12);
}

#[test]
fn caps_refuse_creations_and_say_so() {
    let growth = GrowthConfig {
        max_units: Some(1),
        ..GrowthConfig::default()
    };
    let mut net = config(growth).build().unwrap();
    conflicting(&mut net, 400);
    assert_eq!(net.high_level_units(), 1);
    assert!(net.refused_growth() > 0, "the cap was never reported");
    let err = net
        .add_unit(Link {
            to: NodeId(0),
            from: InputId(1),
        })
        .unwrap_err();
    assert!(matches!(err, TthError::CapReached(_)), "{err}");

    let growth = GrowthConfig {
        max_height: Some(2),
        ..GrowthConfig::default()
    };
    let mut net = config(growth).build().unwrap();
    conflicting(&mut net, 400);
    assert_eq!(
        net.max_height(),
        2,
        "the alternation stacks units up to the cap"
    );
    let top = net.nodes().iter().position(|n| n.height == 2).unwrap();
    let err = net
        .add_unit(Link {
            to: NodeId(top as u32),
            from: InputId(1),
        })
        .unwrap_err();
    assert!(matches!(err, TthError::CapReached(_)), "{err}");
}

#[test]
fn a_diverging_learning_rate_is_reported() {
    let mut net = TthConfig {
        inputs: 1,
        outputs: 1,
        learning_rate: 50.0,
        ..TthConfig::default()
    }
    .build()
    .unwrap();
    let mut result = Ok(Default::default());
    for _ in 0..2000 {
        net.step(&[10.0]).unwrap();
        result = net.learn_targets(&[1.0]);
        if result.is_err() {
            break;
        }
    }
    assert!(
        matches!(result, Err(TthError::Diverged { .. })),
        "{result:?}"
    );
}

/// Two inputs always on together: both weights into the output see the same changes and pass
/// the test in the same step. One unit per unit and step grows one of them; every-weight
/// growth grows both at once.
#[test]
fn every_weight_growth_adds_all_passing_weights_in_one_step() {
    let dense = |units_per_step| {
        let mut net = config(GrowthConfig {
            units_per_step,
            ..GrowthConfig::default()
        })
        .build()
        .unwrap();
        let mut t = 0;
        while net.high_level_units() == 0 {
            assert!(t < 50, "no unit after 50 conflicting steps");
            net.step(&[1.0, 1.0]).unwrap();
            net.learn_targets(&[if t % 2 == 0 { 1.0 } else { -1.0 }])
                .unwrap();
            t += 1;
        }
        net
    };
    let one = dense(UnitsPerStep::OnePerUnit);
    let every = dense(UnitsPerStep::EveryWeight);
    assert_eq!(one.high_level_units(), 1);
    assert_eq!(every.high_level_units(), 2);
    let steps: Vec<u64> = every.growth_log().iter().map(|e| e.learn_step).collect();
    assert_eq!(steps[0], steps[1], "both in the same step");
    assert_eq!(steps[0], one.growth_log()[0].learn_step);
}

/// With one-hot inputs only one weight into a unit changes in a step, and with every-step
/// statistics the others' ratios only decay, so at most one weight per unit can newly pass:
/// both choices grow the same network.
#[test]
fn with_one_hot_inputs_both_choices_grow_the_same_network() {
    use rand::RngExt;
    let run = |units_per_step| {
        let mut net = TthConfig {
            inputs: 4,
            outputs: 4,
            growth: GrowthConfig {
                rule: GrowthRule::Ratio {
                    theta: 1.0,
                    epsilon: 0.1,
                },
                units_per_step,
                ..GrowthConfig::default()
            },
            learning_rate: 0.1,
            ..TthConfig::default()
        }
        .build()
        .unwrap();
        let mut rng = tth_core::rng::stream(5, DRAWS);
        let mut input = [0.0; 4];
        for _ in 0..2_000 {
            input.fill(0.0);
            input[rng.random_range(0..4)] = 1.0;
            net.step(&input).unwrap();
            let mut target = [0.0; 4];
            target[rng.random_range(0..4)] = 1.0;
            net.learn_targets(&target).unwrap();
        }
        net
    };
    let (mut one, mut every) = (
        run(UnitsPerStep::OnePerUnit),
        run(UnitsPerStep::EveryWeight),
    );
    assert!(one.high_level_units() >= 5, "{}", one.high_level_units());
    assert_eq!(one.growth_log(), every.growth_log());
    for k in 0..4 {
        let mut input = [0.0; 4];
        input[k] = 1.0;
        assert_eq!(one.step(&input).unwrap(), every.step(&input).unwrap());
    }
}

/// Input 0 is on at every step of an 8-step sequence, but output 0 gets an error only at the
/// last, +0.5 and -0.5 in turn (as a Q-learner's action chosen once per trial): a conflict the
/// statistics must see through the silent steps.
fn rare_conflict(statistics: StatisticsMode, sequences: usize) -> usize {
    let growth = GrowthConfig {
        statistics,
        ..GrowthConfig::default()
    };
    let mut net = config(growth).build().unwrap();
    for s in 0..sequences {
        net.reset();
        for t in 0..8 {
            net.step(&[1.0, 0.0]).unwrap();
            let error = match t {
                7 if s % 2 == 0 => 0.5,
                7 => -0.5,
                _ => 0.0,
            };
            net.learn_errors(&[error], 0).unwrap();
        }
        if net.high_level_units() > 0 {
            return s + 1;
        }
    }
    usize::MAX
}

#[test]
fn on_change_statistics_see_a_conflict_that_silent_steps_hide() {
    assert!(rare_conflict(StatisticsMode::OnChange, 10) <= 3);
    // Counted at every step, or whenever the input is on, the zero changes in between decay
    // the averages until the latest change dominates both and the test never fires.
    assert_eq!(rare_conflict(StatisticsMode::ActiveOnly, 200), usize::MAX);
    assert_eq!(rare_conflict(StatisticsMode::EveryStep, 200), usize::MAX);
}
