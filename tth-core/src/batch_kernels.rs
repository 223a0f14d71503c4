//! The loops of the batched path over rows of streams besides the forward pass (in
//! `batch_fused`), each run with the machine's vector instructions through pulp's run-time
//! dispatch (as faer itself does; its AVX-512 level is on, see the workspace's `Cargo.toml`).
//! Every one does, stream by stream, exactly the arithmetic of the one-stream step, so that a
//! batch agrees with its streams to the bit. The lane width changes how many streams one
//! instruction covers, never what a stream computes.

use crate::learn::flushed;
use pulp::{Simd, WithSimd};

/// Independent sums of the finiteness check (one vector of eight, two of four).
const LANES: usize = 8;

/// Copies a row of inputs and tells whether every value is finite, in the one pass over them:
/// `v * 0` is zero for a finite `v` and NaN otherwise, and a sum holding one NaN is NaN (eight
/// independent sums, so that the loop is vectorised).
pub(crate) struct CopyFinite<'a> {
    pub from: &'a [f64],
    pub to: &'a mut [f64],
}

impl WithSimd for CopyFinite<'_> {
    type Output = bool;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) -> bool {
        let mut acc = [0.0f64; LANES];
        let from = self.from.chunks_exact(LANES);
        let rest = from.remainder();
        let mut to = self.to.chunks_exact_mut(LANES);
        for (c, d) in from.zip(&mut to) {
            for ((acc, &v), d) in acc.iter_mut().zip(c).zip(d) {
                *d = v;
                *acc += v * 0.0;
            }
        }
        to.into_remainder().copy_from_slice(rest);
        acc.iter().chain(rest).all(|v| v.is_finite())
    }
}

/// Whether every value is finite (the check of [`CopyFinite`] alone, for inputs that faer
/// copied because their rows are not contiguous).
pub(crate) struct AllFinite<'a>(pub &'a [f64]);

impl WithSimd for AllFinite<'_> {
    type Output = bool;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) -> bool {
        let mut acc = [0.0f64; LANES];
        let chunks = self.0.chunks_exact(LANES);
        let rest = chunks.remainder();
        for c in chunks {
            for (acc, &v) in acc.iter_mut().zip(c) {
                *acc += v * 0.0;
            }
        }
        acc.iter().chain(rest).all(|v| v.is_finite())
    }
}

/// A high-level unit's errors from those of the unit it feeds: `d_row = flush(x * d_to)`.
pub(crate) struct Backward<'a> {
    pub x: &'a [f64],
    pub to: &'a [f64],
    pub row: &'a mut [f64],
}

impl WithSimd for Backward<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        for ((d, &x), &e) in self.row.iter_mut().zip(self.x).zip(self.to) {
            *d = flushed(x * e);
        }
    }
}
