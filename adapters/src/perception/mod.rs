//! Small neural networks for the robot's perception, trained off-line on simulated readings:
//! a feed-forward network (light classifier, distance estimator) and an Elman network (turn
//! detector).

pub mod elman;
pub mod mlp;

pub use elman::Elman;
pub use mlp::{Mlp, TrainConfig};
