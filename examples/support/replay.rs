//! What the examples that measure updates one by one (`q_divergence`, `fresh_bootstrap`)
//! share: the sensation of a one-hot observation, a network's outputs replayed from the
//! trial's start, and the best of them.

use tth_core::Tth;

/// The index of the largest input (the sensation, with one-hot observations).
pub fn sensation(o: &[f64]) -> usize {
    (0..o.len())
        .max_by(|&a, &b| o[a].total_cmp(&o[b]))
        .unwrap_or(0)
}

/// Every output at step `t` of `observations`, replayed from the trial's start on `net`
/// (as the weights stand now, not as they stood when the trial ran).
pub fn replayed_all(net: &Tth, observations: &[Vec<f64>], t: usize) -> Vec<f64> {
    let mut state = net.forward_state();
    let mut out = Vec::new();
    for o in &observations[..=t] {
        out = net
            .step_forward(&mut state, o)
            .expect("a valid input")
            .to_vec();
    }
    out
}

/// The largest of `outputs` (negative infinity for none).
pub fn best(outputs: &[f64]) -> f64 {
    outputs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}
