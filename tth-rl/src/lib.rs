//! Reinforcement, imitation and continual learning on temporal transition hierarchies.
//!
//! The layers of the paper's sections 4 to 6, generic over any [`Environment`].

pub mod env;

pub use env::{EnvError, Environment, Space, Transition};
