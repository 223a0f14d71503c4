//! What this machine's core can do, for the floor of the batched forward pass
//! (docs/benchmarks.md): 64-byte loads a nanosecond from buffers that fit the first-level cache,
//! the second and neither, stores, and fused multiply-adds of eight values a nanosecond, each
//! with the machine's widest vectors (pulp's dispatch, as the batch uses). Each figure is the
//! fastest of 400 short runs, so that a shared machine's other work mostly falls between them.
//!
//! `cargo bench --workspace --bench machine`

use pulp::{Arch, Simd, WithSimd};
use std::hint::black_box;
use std::time::Instant;

/// Sums every vector of the buffer `reps` times into eight independent sums.
struct Loads<'a>(&'a [f64], usize);

impl WithSimd for Loads<'_> {
    type Output = f64;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> f64 {
        let (v, _) = S::as_simd_f64s(self.0);
        let mut acc = [simd.splat_f64s(0.0); 8];
        for _ in 0..self.1 {
            for c in v.chunks_exact(8) {
                for (a, &x) in acc.iter_mut().zip(c) {
                    *a = simd.add_f64s(*a, x);
                }
            }
        }
        let s = acc
            .iter()
            .fold(simd.splat_f64s(0.0), |s, &a| simd.add_f64s(s, a));
        simd.reduce_sum_f64s(s)
    }
}

/// Writes every vector of the buffer `reps` times.
struct Stores<'a>(&'a mut [f64], usize);

impl WithSimd for Stores<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let (v, _) = S::as_mut_simd_f64s(self.0);
        let mut z = simd.splat_f64s(1.0);
        for _ in 0..self.1 {
            z = simd.add_f64s(z, z);
            for c in v.iter_mut() {
                *c = z;
            }
        }
    }
}

/// `reps` rounds of sixteen independent fused multiply-adds.
struct Fma(usize);

impl WithSimd for Fma {
    type Output = f64;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> f64 {
        let mut acc = [simd.splat_f64s(black_box(0.5)); 16];
        let m = simd.splat_f64s(black_box(0.999_999));
        let c = simd.splat_f64s(black_box(0.000_001));
        for _ in 0..self.0 {
            for a in acc.iter_mut() {
                *a = simd.mul_add_f64s(*a, m, c);
            }
        }
        let s = acc
            .iter()
            .fold(simd.splat_f64s(0.0), |s, &a| simd.add_f64s(s, a));
        simd.reduce_sum_f64s(s)
    }
}

/// The fastest of 400 runs, in seconds.
fn fastest(mut f: impl FnMut()) -> f64 {
    (0..400)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::MAX, f64::min)
}

fn main() {
    let arch = Arch::new();
    let lanes = arch.dispatch(Lanes);
    println!("vectors of {lanes} f64 ({} bytes)", lanes * 8);
    for kib in [16usize, 512, 4096] {
        let n = kib * 1024 / 8;
        // About 2 MiB of traffic a run: long enough to time, short enough to run between
        // the other work of a shared machine.
        let reps = (2 * 1024 * 1024 / 8 / n).max(1);
        let vectors = (n / lanes * reps) as f64;
        let buf = vec![1.0f64; n];
        let load = fastest(|| {
            black_box(arch.dispatch(Loads(&buf, reps)));
        });
        let mut out = vec![0.0f64; n];
        let store = fastest(|| {
            arch.dispatch(Stores(&mut out, reps));
            black_box(&out);
        });
        println!(
            "{kib:>5} KiB buffer: loads {:>5.2} vectors/ns ({:>4.0} GB/s), stores {:>5.2} vectors/ns ({:>4.0} GB/s)",
            vectors / load / 1e9,
            vectors * lanes as f64 * 8.0 / load / 1e9,
            vectors / store / 1e9,
            vectors * lanes as f64 * 8.0 / store / 1e9,
        );
    }
    let reps = 20_000;
    let fma = fastest(|| {
        black_box(arch.dispatch(Fma(reps)));
    });
    println!(
        "fused multiply-adds: {:.2} vectors/ns",
        (reps * 16) as f64 / fma / 1e9
    );
}

/// The dispatched vector width in f64 lanes.
struct Lanes;

impl WithSimd for Lanes {
    type Output = usize;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) -> usize {
        S::F64_LANES
    }
}
