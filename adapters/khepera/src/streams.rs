//! The named random streams of the simulator and of perception training, each of the seed it
//! belongs to ([`tth_core::rng::stream`]; the whole tree is described there). No seed here is
//! made from another by arithmetic: a part that needs its own seed draws it from a named stream
//! ([`tth_core::rng::seeds`]), so two parts never meet by accident.
//!
//! One seed may feed several crates' streams: `tth paper --seed N` trains perception with N,
//! runs the imitation with N and its phases with N (`tth_rl::phases::streams`, 1-5), and an
//! episode's seed feeds both the robot and `tth_rl::rollout::TIE_STREAM`. So these ids lie in
//! a block of their own, [`BLOCK`] up, apart from every other crate's.

/// The first id of this crate's block (above the maze families' ids, below their sequences').
pub const BLOCK: u64 = 0x4b_0000;

/// Of a robot's seed (an episode's seed in the environment): the motor noise.
pub const ROBOT_MOTOR: u64 = BLOCK + 1;
/// Of a robot's seed: the sensor noise.
pub const ROBOT_SENSOR: u64 = BLOCK + 2;

/// Of an imitation run's seed: the seeds of its two robots, the teacher's first.
pub const IMITATION_ROBOTS: u64 = BLOCK + 3;

/// Of a light-sample seed: which pose, how far off it, and the robot's seed.
pub const LIGHT_DRAWS: u64 = 0;

/// The streams of a perception training seed, one per part of the training.
pub mod perception {
    /// The family seeds of the generated training mazes.
    pub const TRAINING_MAZES: u64 = super::BLOCK + 16;
    /// The family seeds of the generated validation mazes.
    pub const VALIDATION_MAZES: u64 = super::BLOCK + 17;
    /// The family seeds of the generated test mazes.
    pub const TEST_MAZES: u64 = super::BLOCK + 18;
    /// The oracle follower's run seeds, one per maze, while it collects distance data.
    pub const DISTANCE_RUNS: u64 = super::BLOCK + 19;
    /// The run seeds, one per maze, while the follower collects turn and light data.
    pub const FOLLOW_RUNS: u64 = super::BLOCK + 20;
    /// The run seeds on the test mazes that collect the light test poses.
    pub const TEST_POSE_RUNS: u64 = super::BLOCK + 21;
    /// The run seeds on the validation mazes that rank the turn detector's candidates.
    pub const VALIDATION_RUNS: u64 = super::BLOCK + 22;
    /// The run seeds of the held-out measurement of the trained senses.
    pub const HELD_OUT_RUNS: u64 = super::BLOCK + 23;
    /// The seed of the light classifier's training samples.
    pub const LIGHT_TRAINING_SAMPLES: u64 = super::BLOCK + 24;
    /// The seed of the light classifier's test samples.
    pub const LIGHT_TEST_SAMPLES: u64 = super::BLOCK + 25;
    /// The light classifier's network seed.
    pub const LIGHT_NET: u64 = super::BLOCK + 26;
    /// The distance estimator's network seed.
    pub const DISTANCE_NET: u64 = super::BLOCK + 27;
    /// The network seeds of the turn detector's candidates, one per candidate.
    pub const DETECTOR_CANDIDATES: u64 = super::BLOCK + 28;
}
