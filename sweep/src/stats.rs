//! The statistics of the report, each as its source defines it.
//!
//! - Success rates carry the Wilson score interval (Wilson 1927) at 95 %: with `p = k/n` and
//!   `z = 1.96`, centre `(p + z^2/2n) / (1 + z^2/n)`, half-width
//!   `z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2)`. Unlike the normal interval it stays inside
//!   [0, 1] and is not empty at 0 or n successes.
//! - Quantiles interpolate linearly between order statistics (Hyndman and Fan's type 7, R's
//!   default): `h = (n-1) q`, `x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])`.
//!   Runs that never got there count as infinitely many trials, so a quartile may be "never".
//! - The continual-learning measures of Lopez-Paz and Ranzato (GEM, 2017) on the accuracy
//!   matrix `R`, where `R[i][j]` is the accuracy on task `j` after learning task `i` (here 1
//!   if the greedy policy solves it, else 0; averaged over runs it is the share of runs), `T`
//!   tasks, and `b[j]` the accuracy on task `j` before any learning:
//!   `ACC = 1/T sum_j R[T-1][j]`, `BWT = 1/(T-1) sum_{j<T-1} (R[T-1][j] - R[j][j])`,
//!   `FWT = 1/(T-1) sum_{j>0} (R[j-1][j] - b[j])`. Forgetting (Chaudhry et al. 2018, who
//!   take it from the same matrix): `F = 1/(T-1) sum_{j<T-1} max_{j<=l<T-1} (R[l][j] -
//!   R[T-1][j])`, the most of task `j` that was known at some point after learning it and is
//!   lost at the end.

use serde::{Deserialize, Serialize};

/// The normal quantile of a two-sided 95 % interval.
pub const Z95: f64 = 1.959_963_984_540_054;

/// The Wilson score interval of `k` successes in `n` trials at 95 %; `(0, 1)` for `n = 0`.
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (k, n, z) = (k as f64, n as f64, Z95);
    let p = k / n;
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z / denom * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The `q` quantile (type 7) of `values` (any order; infinities allowed); `None` if empty.
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * q.clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    let (a, b) = (sorted[lo], sorted[hi]);
    if a == b || h == lo as f64 {
        return Some(a);
    }
    Some(a + (h - lo as f64) * (b - a))
}

/// Median and quartiles (infinite values counted), and the range of the finite values
/// (infinite if there are none).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quartiles {
    pub min: f64,
    pub q1: f64,
    pub median: f64,
    pub q3: f64,
    pub max: f64,
    pub n: usize,
}

impl Quartiles {
    pub fn of(values: &[f64]) -> Option<Quartiles> {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        Some(Quartiles {
            min: quantile(&finite, 0.0).unwrap_or(f64::INFINITY),
            q1: quantile(values, 0.25)?,
            median: quantile(values, 0.5)?,
            q3: quantile(values, 0.75)?,
            max: quantile(&finite, 1.0).unwrap_or(f64::INFINITY),
            n: values.len(),
        })
    }
}

/// A mean with a normal 95 % interval (mean +- 1.96 sd / sqrt(n), sd with n - 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Mean {
    pub mean: f64,
    pub low: f64,
    pub high: f64,
    pub n: usize,
}

impl Mean {
    pub fn of(values: &[f64]) -> Option<Mean> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let half = if n > 1 {
            let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            Z95 * (var / n as f64).sqrt()
        } else {
            0.0
        };
        Some(Mean {
            mean,
            low: mean - half,
            high: mean + half,
            n,
        })
    }
}

/// The measures of one accuracy matrix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transfer {
    pub acc: f64,
    pub bwt: f64,
    pub fwt: f64,
    pub forgetting: f64,
}

/// ACC, BWT, FWT and forgetting of `r` (`T` x `T`, `r[i][j]` after learning task `i`) with
/// baseline `b`; `None` for fewer than two tasks or a matrix of the wrong shape.
pub fn transfer(r: &[Vec<f64>], b: &[f64]) -> Option<Transfer> {
    let t = r.len();
    if t < 2 || b.len() != t || r.iter().any(|row| row.len() != t) {
        return None;
    }
    let last = &r[t - 1];
    let k = (t - 1) as f64;
    let acc = last.iter().sum::<f64>() / t as f64;
    let bwt = (0..t - 1).map(|j| last[j] - r[j][j]).sum::<f64>() / k;
    let fwt = (1..t).map(|j| r[j - 1][j] - b[j]).sum::<f64>() / k;
    let forgetting = (0..t - 1)
        .map(|j| {
            (j..t - 1)
                .map(|l| r[l][j] - last[j])
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .sum::<f64>()
        / k;
    Some(Transfer {
        acc,
        bwt,
        fwt,
        forgetting,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 5e-4
    }

    #[test]
    fn wilson_intervals_by_hand() {
        // 8 of 10: p 0.8, centre 0.99208 / 1.38415 = 0.71674, half 1.41602 * 0.16001.
        let (lo, hi) = wilson(8, 10);
        assert!(close(lo, 0.4902) && close(hi, 0.9433), "{lo} {hi}");
        // 0 of 20: from 0 to z^2/n / (1 + z^2/n) = 0.19208 / 1.19208.
        let (lo, hi) = wilson(0, 20);
        assert!(lo == 0.0 && close(hi, 0.1611), "{lo} {hi}");
        // 20 of 20 mirrors it.
        let (lo, hi) = wilson(20, 20);
        assert!(close(lo, 0.8389) && hi == 1.0, "{lo} {hi}");
        assert_eq!(wilson(0, 0), (0.0, 1.0));
    }

    #[test]
    fn quartiles_by_hand() {
        let q = Quartiles::of(&[8.0, 1.0, 7.0, 2.0, 6.0, 3.0, 5.0, 4.0]).unwrap();
        // h = 7 q: 1.75 -> 2.75, 3.5 -> 4.5, 5.25 -> 6.25.
        assert_eq!((q.q1, q.median, q.q3), (2.75, 4.5, 6.25));
        assert_eq!((q.min, q.max), (1.0, 8.0));
        let q = Quartiles::of(&[3.0, 1.0, 2.0]).unwrap();
        assert_eq!((q.q1, q.median, q.q3), (1.5, 2.0, 2.5));
        // A run that never got there is larger than any number.
        let q = Quartiles::of(&[1.0, 2.0, f64::INFINITY, f64::INFINITY]).unwrap();
        assert_eq!((q.q1, q.median, q.max), (1.75, f64::INFINITY, 2.0));
        assert!(Quartiles::of(&[]).is_none());
    }

    #[test]
    fn transfer_of_a_small_matrix_by_hand() {
        let r = vec![
            vec![1.0, 0.0, 0.0],
            vec![0.5, 1.0, 0.5],
            vec![0.5, 0.5, 1.0],
        ];
        let b = [0.0, 0.0, 0.25];
        let m = transfer(&r, &b).unwrap();
        // ACC (0.5 + 0.5 + 1) / 3; BWT ((0.5 - 1) + (0.5 - 1)) / 2; FWT ((0 - 0) + (0.5 - 0.25)) / 2;
        // forgetting (max(1, 0.5) - 0.5 + 1 - 0.5) / 2.
        assert!(close(m.acc, 2.0 / 3.0));
        assert_eq!((m.bwt, m.fwt, m.forgetting), (-0.5, 0.125, 0.5));
        assert!(transfer(&r[..1], &b[..1]).is_none());
    }

    #[test]
    fn mean_interval_by_hand() {
        // mean 2, sd 1, n 3: 1.96 / sqrt(3) = 1.1316.
        let m = Mean::of(&[1.0, 2.0, 3.0]).unwrap();
        assert!(close(m.mean, 2.0) && close(m.high, 3.1316) && close(m.low, 0.8684));
    }
}
