//! The simulator's named random streams (`tth_khepera::streams`) are distinct from each other
//! and from the ids other crates draw of the same seed. (An integration test: in the crate, the
//! streams module must stay a leaf that imports none of the modules that use it.)
use tth_khepera::streams::perception::*;
use tth_khepera::streams::{
    self as ids, ROBOT_MOTOR as ROBOT_MOTOR_ID, ROBOT_SENSOR as ROBOT_SENSOR_ID,
};

/// Every stream of a perception training seed.
const PERCEPTION: [u64; 13] = [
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

#[test]
fn the_training_streams_are_distinct() {
    let mut ids = PERCEPTION.to_vec();
    let n = ids.len();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), n);
    assert_ne!(ids::ROBOT_MOTOR, ids::ROBOT_SENSOR);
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
    let mut ours = vec![ids::ROBOT_MOTOR, ids::ROBOT_SENSOR, ids::IMITATION_ROBOTS];
    ours.extend(PERCEPTION);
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
    use tth_khepera::training::detector_seeds;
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
