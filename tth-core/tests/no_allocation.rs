//! The engine's step allocates nothing: a counting allocator watches forward and learn steps
//! of the paper's network and of a large one (once growth has stopped).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use tth_core::prelude::*;
use tth_core::{GrowthConfig, KernelChoice, StepSize};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// The workspace denies unsafe code; this test opts out for the one thing that needs it, an
// allocator that only counts and forwards to the system allocator.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    f();
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

#[test]
fn steps_allocate_nothing() {
    for (inputs, outputs, units, kernel, step_size) in [
        (4, 4, 3, KernelChoice::Auto, StepSize::Fixed),
        (4, 4, 3, KernelChoice::Auto, StepSize::Normalised),
        (16, 16, 200, KernelChoice::Auto, StepSize::Fixed),
        (16, 16, 200, KernelChoice::Loop, StepSize::Normalised),
    ] {
        let config = TthConfig {
            inputs,
            outputs,
            growth: GrowthConfig {
                rule: GrowthRule::Never,
                ..GrowthConfig::default()
            },
            kernel,
            step_size,
            ..TthConfig::default()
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
        let count = allocations_during(|| {
            for _ in 0..100 {
                net.step(&input).unwrap();
                net.learn_targets(&target).unwrap();
                net.step(&input).unwrap();
                net.learn_errors(&errors, 1).unwrap();
            }
        });
        assert_eq!(
            count, 0,
            "{inputs}x{outputs} with {units} units, {kernel:?}, {step_size:?}"
        );
    }
}
