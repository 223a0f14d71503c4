//! The random streams of a network's seed ([`tth_core::rng::stream`]): one seed per network,
//! its initial weights and its training order each from their own stream of it.

/// A [`crate::Mlp`]'s initial weights (stream 0: the draws of the seed alone).
pub const INIT: u64 = 0;
/// The order training presents the samples in ([`crate::TrainConfig::seed`]).
pub const SHUFFLE: u64 = 1;
