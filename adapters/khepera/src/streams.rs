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
pub mod training {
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

#[cfg(test)]
mod tests {
    use super::training::*;
    use super::{ROBOT_MOTOR as ROBOT_MOTOR_ID, ROBOT_SENSOR as ROBOT_SENSOR_ID};

    #[test]
    fn the_training_streams_are_distinct() {
        let mut ids = vec![
            TRAINING_MAZES,
            VALIDATION_MAZES,
            TEST_MAZES,
            DISTANCE_RUNS,
            FOLLOW_RUNS,
            TEST_POSE_RUNS,
            VALIDATION_RUNS,
            HELD_OUT_RUNS,
            LIGHT_TRAINING_SAMPLES,
            LIGHT_TEST_SAMPLES,
            LIGHT_NET,
            DISTANCE_NET,
            DETECTOR_CANDIDATES,
        ];
        let n = ids.len();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), n);
        assert_ne!(super::ROBOT_MOTOR, super::ROBOT_SENSOR);
    }

    #[test]
    fn no_id_is_another_crates_for_the_same_seed() {
        // The ids a paper run's seed or an episode's seed also feeds elsewhere.
        use tth_maze::family::{Kind, MAX_EVENTS, MIN_EVENTS, streams as maze};
        use tth_rl::phases::streams as phases;
        let mut theirs = vec![
            phases::BOOTSTRAP,
            phases::ADAPTATION,
            phases::BOOTSTRAP_ENV,
            phases::ADAPTATION_ENV,
            tth_rl::midlife::ADDED_ACTION_ENV,
            tth_rl::rollout::TIE_STREAM,
        ];
        for kind in Kind::ALL {
            for events in MIN_EVENTS..=MAX_EVENTS {
                theirs.push(maze::family(kind, events));
                theirs.extend((0..8).map(|a| maze::sequence(kind, events, a)));
            }
        }
        let ours = [
            super::ROBOT_MOTOR,
            super::ROBOT_SENSOR,
            super::IMITATION_ROBOTS,
            TRAINING_MAZES,
            VALIDATION_MAZES,
            TEST_MAZES,
            DISTANCE_RUNS,
            FOLLOW_RUNS,
            TEST_POSE_RUNS,
            VALIDATION_RUNS,
            HELD_OUT_RUNS,
            LIGHT_TRAINING_SAMPLES,
            LIGHT_TEST_SAMPLES,
            LIGHT_NET,
            DISTANCE_NET,
            DETECTOR_CANDIDATES,
        ];
        for id in ours {
            assert!(
                !theirs.contains(&id),
                "stream {id:#x} is also another crate's"
            );
        }
    }

    #[test]
    fn nearby_training_seeds_share_no_detector_candidate() {
        // The arithmetic this replaced seeded candidate c of training seed s with s + 23 + 10c:
        // seed 1's candidate 1 was seed 11's candidate 0, the same weights and order.
        use crate::training::detector_seeds;
        assert_ne!(detector_seeds(1)[1], detector_seeds(11)[0]);
        let mut all: Vec<u64> = (1..=30).flat_map(detector_seeds).collect();
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "two candidates of seeds 1-30 share a seed");
    }

    #[test]
    fn a_robots_motor_and_sensor_noise_are_not_another_robots() {
        // The arithmetic this replaced seeded robot s's motor noise with 2s + 1, which was also
        // another part's seed (robot 5's motor noise drew what training seed 0's light samples,
        // 3s + 11, drew). Now each is a named stream of the robot's own seed.
        use rand::RngExt;
        use tth_core::rng::stream;
        let mut firsts: Vec<u64> = (0..50u64)
            .flat_map(|s| [ROBOT_MOTOR_ID, ROBOT_SENSOR_ID].map(|id| stream(s, id).random()))
            .collect();
        let n = firsts.len();
        firsts.sort_unstable();
        firsts.dedup();
        assert_eq!(firsts.len(), n);
    }
}
