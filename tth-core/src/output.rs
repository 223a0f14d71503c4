//! What the output units give: Ring's linear sums, or a softmax over them.
//!
//! Ring's outputs are the linear sums themselves, learned towards their targets by the squared
//! error `E = 1/2 sum (T - O)^2`. When the outputs predict which one of several symbols comes
//! next, a one-hot target on the symbol that came pulls a branch's weights both ways at random,
//! and the squared error is a poor estimate of the successors' probabilities. With
//! [`OutputLayer::Softmax`] the outputs are `O_k = exp(N_k) / sum_l exp(N_l)` of the linear
//! sums `N`, learned by the cross-entropy `E = -sum T_k ln O_k` (for targets summing to 1). Its
//! gradient at the sums is `T - O` again, so the rest of the rule (the high-level units' errors,
//! the growth statistics) is unchanged: only what `O` is differs.

use serde::{Deserialize, Serialize};

/// The output layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutputLayer {
    /// The linear sums, squared error (Ring's, and the paper's).
    #[default]
    Linear,
    /// A softmax over the linear sums, cross-entropy: the error at the sums is `T - softmax`.
    Softmax,
}

impl OutputLayer {
    /// Turns the linear sums in `out` into this layer's outputs, in place (allocates nothing).
    #[inline]
    pub fn apply(self, out: &mut [f64]) {
        if self == OutputLayer::Softmax {
            softmax_in_place(out);
        }
    }

    /// A name for reports: `linear` or `softmax`.
    pub fn name(self) -> &'static str {
        match self {
            OutputLayer::Linear => "linear",
            OutputLayer::Softmax => "softmax",
        }
    }
}

/// `x_k <- exp(x_k - max) / sum_l exp(x_l - max)`: subtracting the largest sum first keeps
/// every exponential in `(0, 1]`, so no sum overflows, and the largest term makes the
/// denominator at least 1.
pub fn softmax_in_place(x: &mut [f64]) {
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !max.is_finite() {
        return;
    }
    let mut total = 0.0;
    for v in x.iter_mut() {
        *v = (*v - max).exp();
        total += *v;
    }
    for v in x.iter_mut() {
        *v /= total;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn softmax_sums_to_one_and_survives_large_sums() {
        let mut x = [1000.0, 1000.0, -1000.0];
        softmax_in_place(&mut x);
        assert_eq!(x, [0.5, 0.5, 0.0]);
        let mut y = [0.0, 2f64.ln()];
        softmax_in_place(&mut y);
        assert!((y[0] - 1.0 / 3.0).abs() < 1e-15 && (y[1] - 2.0 / 3.0).abs() < 1e-15);
        let mut z = [0.3, -0.2];
        OutputLayer::Linear.apply(&mut z);
        assert_eq!(z, [0.3, -0.2]);
    }
}
