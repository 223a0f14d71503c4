//! The loops of the batched path over rows of streams, each run with the machine's vector
//! instructions through pulp's run-time dispatch (as faer itself does; its AVX-512 level is on,
//! see the workspace's `Cargo.toml`). Every one does, stream by stream, exactly the arithmetic
//! of the one-stream step: a multiplication then an addition, never a fused one, in the same
//! order, so that a batch agrees with its streams to the bit. The lane width changes how many
//! streams one instruction covers, never what a stream computes.

use crate::learn::flushed;
use crate::matrix::Matrix;
use crate::network::Modifier;
use pulp::{Simd, WithSimd};

/// Streams summed in registers at a time by [`Corrections`]: sixteen vectors (of eight values
/// with AVX-512, four with AVX2), about as many as the registers hold beside the operands.
/// The loop is bound by its loads (two per multiplication: the input and the activation),
/// not by the memory it touches, so the widest vectors are what pays.
const VECTORS: usize = 16;

/// `act[to] += x[from] * prev[row]` over the streams, for every high-level unit in order.
///
/// A block of streams at a time, and within it each run of consecutive modifiers of one unit
/// summed in registers: the unit's activations are loaded and stored once per run instead of
/// once per modifier. Each stream still sees the modifiers of a unit in their order (runs come
/// in the modifiers' order, and units of different runs are different sums), so every value
/// is the one-stream step's to the bit.
pub(crate) struct Corrections<'a> {
    pub modifiers: &'a [Modifier],
    pub x: &'a [f64],
    pub prev: &'a [f64],
    pub act: &'a mut [f64],
    pub streams: usize,
}

impl Corrections<'_> {
    /// Streams `k..k + C`.
    #[inline(always)]
    fn block<const C: usize>(&mut self, k: usize) {
        let b = self.streams;
        for run in self.modifiers.chunk_by(|p, q| p.to == q.to) {
            let at = run[0].to as usize * b + k;
            let dst: &mut [f64; C] = (&mut self.act[at..at + C]).try_into().expect("C values");
            let mut acc = *dst;
            for md in run {
                let (from, row) = (md.from as usize * b + k, md.row as usize * b + k);
                let x: &[f64; C] = self.x[from..from + C].try_into().expect("C values");
                let l: &[f64; C] = self.prev[row..row + C].try_into().expect("C values");
                for ((a, &x), &l) in acc.iter_mut().zip(x).zip(l) {
                    *a += x * l;
                }
            }
            *dst = acc;
        }
    }

    /// The last streams `k..`, fewer than a block, in place.
    #[inline(always)]
    fn tail(&mut self, k: usize) {
        let b = self.streams;
        for md in self.modifiers {
            let (to, from, row) = (md.to as usize, md.from as usize, md.row as usize);
            let x = &self.x[from * b + k..(from + 1) * b];
            let l = &self.prev[row * b + k..(row + 1) * b];
            let a = &mut self.act[to * b + k..(to + 1) * b];
            for ((a, &x), &l) in a.iter_mut().zip(x).zip(l) {
                *a += x * l;
            }
        }
    }
}

impl WithSimd for Corrections<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(mut self, _simd: S) {
        let mut k = 0;
        if S::F64_LANES >= 8 {
            while k + VECTORS * 8 <= self.streams {
                self.block::<{ VECTORS * 8 }>(k);
                k += VECTORS * 8;
            }
        }
        while k + VECTORS * 4 <= self.streams {
            self.block::<{ VECTORS * 4 }>(k);
            k += VECTORS * 4;
        }
        if k < self.streams {
            self.tail(k);
        }
    }
}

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

/// `act = W x` unit by unit, summing the inputs in order: the loop kernel of the one-stream
/// step over all streams at once (adding a zero product, which that kernel skips, changes no
/// bit).
pub(crate) struct Dense<'a> {
    pub weights: &'a Matrix,
    pub x: &'a [f64],
    pub act: &'a mut [f64],
    pub streams: usize,
}

impl WithSimd for Dense<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        let b = self.streams;
        for (i, a) in self.act.chunks_exact_mut(b).enumerate() {
            a.fill(0.0);
            for (j, x) in self.x.chunks_exact(b).enumerate() {
                let w = self.weights.get(i, j);
                for (a, &x) in a.iter_mut().zip(x) {
                    *a += x * w;
                }
            }
        }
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
