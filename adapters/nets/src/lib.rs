//! Small fixed-size neural networks: a feed-forward network (the robot's light classifier and
//! distance estimator) and an Elman network (the robot's turn detector, and the recurrent
//! baseline of Ring's sequence benchmarks).

pub mod elman;
pub mod mlp;
pub mod streams;

pub use elman::Elman;
pub use mlp::{Mlp, TrainConfig};
