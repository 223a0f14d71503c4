//! A dense `f64` matrix in faer storage that can be saved: faer 0.24 has no serde support, so
//! this newtype serialises the shape and the column-major values.

use faer::Mat;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A column-major matrix backed by `faer::Mat<f64>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrix(pub Mat<f64>);

impl Matrix {
    /// An `nrows` x `ncols` matrix of zeros.
    pub fn zeros(nrows: usize, ncols: usize) -> Self {
        Matrix(Mat::zeros(nrows, ncols))
    }

    /// An `nrows` x `ncols` matrix filled with `value`.
    pub fn filled(nrows: usize, ncols: usize, value: f64) -> Self {
        Matrix(Mat::from_fn(nrows, ncols, |_, _| value))
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.0.nrows()
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.0.ncols()
    }

    /// The value at row `i`, column `j`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.0[(i, j)]
    }

    /// A mutable reference to the value at row `i`, column `j`.
    #[inline]
    pub fn get_mut(&mut self, i: usize, j: usize) -> &mut f64 {
        &mut self.0[(i, j)]
    }

    /// Column `j` as a contiguous slice.
    #[inline]
    pub fn col(&self, j: usize) -> &[f64] {
        self.0.col_as_slice(j)
    }

    /// Column `j` as a contiguous mutable slice.
    #[inline]
    pub fn col_mut(&mut self, j: usize) -> &mut [f64] {
        self.0.col_as_slice_mut(j)
    }

    /// Grows or shrinks to `nrows` x `ncols`, keeping the overlap and filling new cells with
    /// `value`.
    pub fn resize(&mut self, nrows: usize, ncols: usize, value: f64) {
        self.0.resize_with(nrows, ncols, |_, _| value);
    }

    /// Removes row `row`, moving the rows below it up.
    pub fn remove_row(&mut self, row: usize) {
        let (m, n) = (self.nrows(), self.ncols());
        let old = std::mem::replace(&mut self.0, Mat::zeros(m - 1, n));
        for j in 0..n {
            for i in 0..m - 1 {
                let src = if i < row { i } else { i + 1 };
                self.0[(i, j)] = old[(src, j)];
            }
        }
    }

    /// Removes column `col`, moving the columns to its right left.
    pub fn remove_col(&mut self, col: usize) {
        let (m, n) = (self.nrows(), self.ncols());
        let old = std::mem::replace(&mut self.0, Mat::zeros(m, n - 1));
        for j in 0..n - 1 {
            let src = if j < col { j } else { j + 1 };
            self.0
                .col_as_slice_mut(j)
                .copy_from_slice(old.col_as_slice(src));
        }
    }

    /// Sets every value to `value`.
    pub fn fill(&mut self, value: f64) {
        for j in 0..self.ncols() {
            self.col_mut(j).fill(value);
        }
    }

    /// Whether every value is finite.
    pub fn all_finite(&self) -> bool {
        (0..self.ncols()).all(|j| self.col(j).iter().all(|v| v.is_finite()))
    }
}

#[derive(Serialize, Deserialize)]
struct MatrixData {
    nrows: usize,
    ncols: usize,
    values: Vec<f64>,
}

impl Serialize for Matrix {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut values = Vec::with_capacity(self.nrows() * self.ncols());
        for j in 0..self.ncols() {
            values.extend_from_slice(self.col(j));
        }
        MatrixData {
            nrows: self.nrows(),
            ncols: self.ncols(),
            values,
        }
        .serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for Matrix {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let data = MatrixData::deserialize(deserializer)?;
        // The shape comes from outside: check it against the values actually present, with
        // checked arithmetic, before allocating anything from it. No dimension may exceed the
        // number of values (or 1), so a declared 0 x 2^62 is refused instead of walked.
        let cells = data.nrows.checked_mul(data.ncols);
        if cells != Some(data.values.len()) || data.nrows.max(data.ncols) > data.values.len().max(1)
        {
            return Err(serde::de::Error::custom(format!(
                "matrix of {}x{} holds {} values",
                data.nrows,
                data.ncols,
                data.values.len()
            )));
        }
        let mut m = Matrix::zeros(data.nrows, data.ncols);
        if data.nrows > 0 {
            for (j, column) in data.values.chunks_exact(data.nrows).enumerate() {
                m.col_mut(j).copy_from_slice(column);
            }
        }
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remove_row_and_col_keep_the_rest() {
        let mut m = Matrix(Mat::from_fn(3, 3, |i, j| (10 * i + j) as f64));
        m.remove_row(1);
        assert_eq!((m.nrows(), m.ncols()), (2, 3));
        assert_eq!(m.get(1, 2), 22.0);
        m.remove_col(0);
        assert_eq!(m.get(0, 0), 1.0);
        assert_eq!(m.get(1, 1), 22.0);
    }

    #[test]
    fn decoding_checks_the_shape_before_allocating() {
        for (nrows, ncols, values) in [
            (1usize << 32, 1usize << 32, 0usize),
            (0, 1 << 62, 0),
            (usize::MAX, 2, 2),
            (2, 2, 3),
        ] {
            let text = format!(
                "{{\"nrows\":{nrows},\"ncols\":{ncols},\"values\":{:?}}}",
                vec![0.5; values]
            );
            let e = serde_json::from_str::<Matrix>(&text).unwrap_err();
            assert!(e.to_string().contains("holds"), "{e}");
        }
        let m: Matrix = serde_json::from_str(r#"{"nrows":1,"ncols":0,"values":[]}"#).unwrap();
        assert_eq!((m.nrows(), m.ncols()), (1, 0));
    }

    #[test]
    fn serde_round_trip() {
        let m = Matrix(Mat::from_fn(2, 3, |i, j| i as f64 - 0.5 * j as f64));
        let text = serde_json::to_string(&m).unwrap();
        let back: Matrix = serde_json::from_str(&text).unwrap();
        assert_eq!(m, back);
    }
}
