//! The simulated Khepera robot in a maze (khepera.md): world (parry2d walls, lamps, robots),
//! kinematics and collisions, IR sensors, behaviours, the teacher and the follower
//! (imitation), perception and its training, the decision-level [`tth_rl::Environment`], SVG
//! pictures, the paper's three phases in the simulator (with a sense gained in mid-life:
//! [`sensed`]), and the loaders of its files
//! ([`input`]: trained senses, `tth paper` phase checkpoints).

pub mod behaviour;
pub mod corridor_odometry;
pub mod detector;
pub mod env;
pub mod families;
pub mod follower;
pub mod imitation;
pub mod input;
pub mod light;
pub mod odometry_sense;
pub mod paper;
pub mod preset;
pub mod run;
pub mod sensed;
pub mod senses;
pub mod sensors;
pub mod streams;
pub mod svg;
pub mod teacher;
pub mod training;
pub mod world;

pub use preset::{MotorNoise, Preset, ProximityCurve};
pub use sensors::Readings;
pub use world::{Lamp, Robot, SimConfig, World};
