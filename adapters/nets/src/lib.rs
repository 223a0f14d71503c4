//! Small fixed-size neural networks: a feed-forward network (the robot's light classifier and
//! distance estimator) and an Elman network (the robot's turn detector, and the recurrent
//! baseline of Ring's sequence benchmarks).

pub mod elman;
pub mod mlp;

/// The random streams of a network's seed ([`tth_core::rng::stream`]): one seed per network,
/// its initial weights and its training order each from their own stream of it.
pub mod streams {
    /// A [`crate::Mlp`]'s initial weights (stream 0: the draws of the seed alone).
    pub const INIT: u64 = 0;
    /// The order training presents the samples in ([`crate::TrainConfig::seed`]).
    pub const SHUFFLE: u64 = 1;
}

pub use elman::Elman;
pub use mlp::{Mlp, TrainConfig};
