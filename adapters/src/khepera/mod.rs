//! The simulated Khepera robot in a maze (khepera.md): world, sensors, behaviours, teacher
//! and follower, the decision-level environment and pictures.

pub mod behaviour;
pub mod detector;
pub mod env;
pub mod families;
pub mod follower;
pub mod imitation;
pub mod light;
pub mod paper;
pub mod preset;
pub mod run;
pub mod senses;
pub mod sensors;
pub mod svg;
pub mod teacher;
pub mod training;
pub mod world;

pub use preset::{MotorNoise, Preset, ProximityCurve};
pub use sensors::Readings;
pub use world::{Lamp, Robot, SimConfig, World};
