//! The recent input vectors. Ring's rule needs the input of `tau` steps ago for a unit of height
//! `tau` (plus the delay of a delayed learn), so a ring buffer of `depth` vectors suffices: no
//! back-propagation through time, no unbounded memory.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct InputHistory {
    width: usize,
    depth: usize,
    /// `depth` slots of `width` values; slot `head` holds the newest input.
    data: Vec<f64>,
    head: usize,
}

impl InputHistory {
    pub fn new(width: usize, depth: usize) -> Self {
        InputHistory {
            width,
            depth,
            data: vec![0.0; width * depth],
            head: 0,
        }
    }

    /// Values per input vector.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Input vectors kept.
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// Whether the buffer's layout is coherent and its values finite (checked on data decoded
    /// from outside, whose sizes may be anything: the product is checked, not wrapped).
    pub fn is_coherent(&self) -> bool {
        self.depth >= 1
            && self.head < self.depth
            && self.width.checked_mul(self.depth) == Some(self.data.len())
            && self.data.iter().all(|v| v.is_finite())
    }

    /// The slot for the next input, made newest; the caller fills it.
    #[inline]
    pub fn advance(&mut self) -> &mut [f64] {
        self.head = if self.head + 1 == self.depth {
            0
        } else {
            self.head + 1
        };
        let start = self.head * self.width;
        &mut self.data[start..start + self.width]
    }

    /// The slot index of the input `age` steps ago (0 = newest). `age < depth`.
    #[inline]
    pub fn slot(&self, age: usize) -> usize {
        debug_assert!(age < self.depth);
        // `head + depth - age` lies in `head + 1 ..= head + depth`: one subtraction wraps it
        // (an integer division here cost more than the rest of a small network's learn step).
        let s = self.head + self.depth - age;
        if s >= self.depth { s - self.depth } else { s }
    }

    /// Every slot, `width` values each: slot `s` starts at `s * width`.
    #[inline]
    pub fn data(&self) -> &[f64] {
        &self.data
    }

    /// The input `age` steps ago.
    #[inline]
    pub fn get(&self, age: usize) -> &[f64] {
        let start = self.slot(age) * self.width;
        &self.data[start..start + self.width]
    }

    /// The value of input `col` in slot `slot`.
    #[inline]
    pub fn at(&self, slot: usize, col: usize) -> f64 {
        self.data[slot * self.width + col]
    }

    /// Forgets every input: as if nothing had been seen.
    pub fn clear(&mut self) {
        self.data.fill(0.0);
        self.head = 0;
    }

    /// Keeps the newest inputs while changing the depth (growing when units stack higher).
    pub fn set_depth(&mut self, depth: usize) {
        if depth == self.depth {
            return;
        }
        let keep = depth.min(self.depth);
        let mut data = vec![0.0; self.width * depth];
        // New layout: head at slot 0, older inputs at the highest slots going down.
        for age in 0..keep {
            let dst = (depth - age) % depth;
            data[dst * self.width..(dst + 1) * self.width].copy_from_slice(self.get(age));
        }
        self.data = data;
        self.depth = depth;
        self.head = 0;
    }

    /// Adds a column of zeros (a new input unit) at the end of every slot.
    #[allow(dead_code)] // for structure changes (new inputs)
    pub fn add_column(&mut self) {
        let mut data = Vec::with_capacity((self.width + 1) * self.depth);
        for s in 0..self.depth {
            data.extend_from_slice(&self.data[s * self.width..(s + 1) * self.width]);
            data.push(0.0);
        }
        self.data = data;
        self.width += 1;
    }

    /// Inserts a column of zeros at `col` in every slot.
    pub fn insert_column(&mut self, col: usize) {
        let mut data = Vec::with_capacity((self.width + 1) * self.depth);
        for s in 0..self.depth {
            let slot = &self.data[s * self.width..(s + 1) * self.width];
            data.extend_from_slice(&slot[..col]);
            data.push(0.0);
            data.extend_from_slice(&slot[col..]);
        }
        self.data = data;
        self.width += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ages_and_depth_changes() {
        let mut h = InputHistory::new(2, 3);
        for t in 1..=4 {
            h.advance().copy_from_slice(&[t as f64, -(t as f64)]);
        }
        assert_eq!(h.get(0), &[4.0, -4.0]);
        assert_eq!(h.get(2), &[2.0, -2.0]);
        h.set_depth(5);
        assert_eq!(h.get(0), &[4.0, -4.0]);
        assert_eq!(h.get(2), &[2.0, -2.0]);
        assert_eq!(h.get(3), &[0.0, 0.0]);
        h.advance().copy_from_slice(&[5.0, -5.0]);
        assert_eq!(h.get(3), &[2.0, -2.0]);
        h.insert_column(1);
        assert_eq!(h.get(0), &[5.0, 0.0, -5.0]);
        h.set_depth(2);
        assert_eq!(h.get(1), &[4.0, 0.0, -4.0]);
    }
}
