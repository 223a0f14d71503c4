//! The engine's step allocates nothing: a counting allocator watches forward and learn steps,
//! the refreshed last step, and forward steps on a separate state, of the paper's network and of a large one (once
//! growth has stopped), and batched forward and learn steps of many streams.

mod counting;

use counting::allocations_during;
use tth_core::prelude::*;
use tth_core::{KernelChoice, StepSize};

#[test]
fn steps_allocate_nothing() {
    use OutputLayer::{Linear, Softmax};
    for (inputs, outputs, units, kernel, step_size, output) in [
        (4, 4, 3, KernelChoice::Auto, StepSize::Fixed, Linear),
        (4, 4, 3, KernelChoice::Auto, StepSize::Normalised, Linear),
        (4, 4, 3, KernelChoice::Auto, StepSize::Bounded, Linear),
        (4, 4, 3, KernelChoice::Auto, StepSize::Stable, Linear),
        (16, 16, 200, KernelChoice::Auto, StepSize::Stable, Linear),
        (7, 7, 40, KernelChoice::Auto, StepSize::Fixed, Softmax),
        (16, 16, 200, KernelChoice::Auto, StepSize::Fixed, Linear),
        (
            16,
            16,
            200,
            KernelChoice::Loop,
            StepSize::Normalised,
            Linear,
        ),
        (16, 16, 200, KernelChoice::Faer, StepSize::Fixed, Softmax),
    ] {
        let config = TthConfig {
            kernel,
            step_size,
            output,
            ..TthConfig::new(inputs, outputs).with_growth(GrowthConfig {
                rule: GrowthRule::Never,
                ..GrowthConfig::default()
            })
        };
        let mut net = config.build().unwrap();
        // A fixed structure of `units` units spread over the weights, stacked where possible.
        let mut made = 0;
        'outer: for to in 0.. {
            for from in 0..inputs as u32 {
                if made == units {
                    break 'outer;
                }
                net.add_unit(Link {
                    to: NodeId(to),
                    from: InputId(from),
                })
                .unwrap();
                made += 1;
            }
        }
        let input: Vec<f64> = (0..inputs).map(|i| (i % 3) as f64 * 0.5).collect();
        let target: Vec<f64> = (0..outputs).map(|i| (i % 2) as f64).collect();
        let errors = vec![0.1; outputs];
        // Warm up (the first steps fill the history).
        for _ in 0..4 {
            net.step(&input).unwrap();
            net.learn_targets(&target).unwrap();
        }
        let mut probe = net.forward_state();
        let count = allocations_during(|| {
            for _ in 0..100 {
                net.step(&input).unwrap();
                net.learn_targets(&target).unwrap();
                net.step(&input).unwrap();
                net.learn_errors(&errors, 1).unwrap();
                net.refresh();
                net.step_forward(&mut probe, &input).unwrap();
            }
        });
        assert_eq!(
            count, 0,
            "{inputs}x{outputs} with {units} units, {kernel:?}, {step_size:?}, {output:?}"
        );
    }
}

#[test]
fn batched_steps_allocate_nothing() {
    use faer::Mat;
    for (inputs, units, kernel, output) in [
        (4, 3, KernelChoice::Auto, OutputLayer::Linear),
        (7, 40, KernelChoice::Auto, OutputLayer::Softmax),
        (16, 200, KernelChoice::Faer, OutputLayer::Linear),
        (16, 200, KernelChoice::Loop, OutputLayer::Softmax),
    ] {
        let config = TthConfig {
            kernel,
            output,
            ..TthConfig::new(inputs, inputs).with_growth(GrowthConfig {
                rule: GrowthRule::Never,
                ..GrowthConfig::default()
            })
        };
        let mut net = config.build().unwrap();
        let mut made = 0;
        'outer: for to in 0.. {
            for from in 0..inputs as u32 {
                if made == units {
                    break 'outer;
                }
                net.add_unit(Link {
                    to: NodeId(to),
                    from: InputId(from),
                })
                .unwrap();
                made += 1;
            }
        }
        let streams = 64;
        let x = Mat::from_fn(inputs, streams, |i, k| ((i + k) % 3) as f64 * 0.5);
        let target = Mat::from_fn(inputs, streams, |i, k| ((i + k) % 2) as f64);
        let mut state = net.batch_state(streams);
        for _ in 0..4 {
            net.step_batch(&mut state, x.as_ref()).unwrap();
            net.learn_batch_targets(&mut state, target.as_ref())
                .unwrap();
        }
        let count = allocations_during(|| {
            for _ in 0..20 {
                net.step_batch(&mut state, x.as_ref()).unwrap();
                net.learn_batch_targets(&mut state, target.as_ref())
                    .unwrap();
            }
        });
        assert_eq!(
            count, 0,
            "{inputs} inputs, {units} units, {kernel:?}, {output:?}"
        );
    }
}
