//! A buffer of `f64` whose first value sits on a 64-byte boundary (a cache line, and the width
//! of the widest vector registers), so that rows of a multiple of eight values are aligned too.
//!
//! A `Vec<f64>` of the batch's size comes from the system allocator 16 bytes past a page
//! boundary: half of the 32-byte loads of the batched corrections then straddle two cache
//! lines, which costs about a fifth of their time. The alignment is found from the address (no
//! unsafe code): the buffer holds eight values more than it shows and starts where the first
//! aligned value is.

use std::ops::{Deref, DerefMut};

/// Values per 64 bytes.
const LINE: usize = 8;

/// `len` values, the first one 64-byte aligned. Reads and writes as a slice.
pub(crate) struct AlignedBuf {
    buf: Vec<f64>,
    start: usize,
    len: usize,
}

impl AlignedBuf {
    /// `len` zeros.
    pub(crate) fn zeros(len: usize) -> Self {
        let buf = vec![0.0; len + LINE];
        // An allocation of `f64` is 8-byte aligned, so the gap to the next line is whole values.
        let misalign = (buf.as_ptr() as usize / size_of::<f64>()) % LINE;
        let start = (LINE - misalign) % LINE;
        Self { buf, start, len }
    }

    /// Grows or shrinks to `len` values, keeping the first ones; new values are zero. Moves
    /// to a new allocation (only growth of the network calls it).
    pub(crate) fn resize(&mut self, len: usize) {
        if len == self.len {
            return;
        }
        let mut next = Self::zeros(len);
        let keep = len.min(self.len);
        next[..keep].copy_from_slice(&self[..keep]);
        *self = next;
    }
}

impl Deref for AlignedBuf {
    type Target = [f64];

    fn deref(&self) -> &[f64] {
        &self.buf[self.start..self.start + self.len]
    }
}

impl DerefMut for AlignedBuf {
    fn deref_mut(&mut self) -> &mut [f64] {
        &mut self.buf[self.start..self.start + self.len]
    }
}

impl Clone for AlignedBuf {
    /// A copy in an allocation of its own, aligned anew.
    fn clone(&self) -> Self {
        let mut copy = Self::zeros(self.len);
        copy.copy_from_slice(self);
        copy
    }
}

impl PartialEq for AlignedBuf {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl std::fmt::Debug for AlignedBuf {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_a_line_and_keeps_values_when_resized() {
        for len in [0, 1, 7, 8, 4096] {
            let mut b = AlignedBuf::zeros(len);
            assert_eq!(b.as_ptr() as usize % 64, 0);
            assert_eq!(b.len(), len);
            for (i, v) in b.iter_mut().enumerate() {
                *v = i as f64;
            }
            b.resize(len + 3);
            assert_eq!(b.as_ptr() as usize % 64, 0);
            assert!(
                b.iter()
                    .enumerate()
                    .all(|(i, &v)| v == if i < len { i as f64 } else { 0.0 })
            );
            let c = b.clone();
            assert_eq!(c, b);
            assert_eq!(c.as_ptr() as usize % 64, 0);
        }
    }
}
