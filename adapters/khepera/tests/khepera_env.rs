//! The decision-level environment on the simulator: the optimal plan earns the reward, the
//! observations are the trained classifier's, errors are reported.

use tth_khepera::SimConfig;
use tth_khepera::env::{EnvConfig, KheperaEnv};
use tth_khepera::light::LightClassifier;
use tth_khepera::senses::SavedSenses;
use tth_maze::{parse_maze, plan};
use tth_rl::env::{EnvError, Environment, Episode};

/// The shipped senses' light classifier (trained on generated mazes only).
fn light() -> LightClassifier {
    let text = include_str!("../../../data/perception/ksim-seed1.json");
    SavedSenses::from_json(text).unwrap().senses.light
}

fn maze(name: &str) -> tth_maze::Maze {
    let path = format!("{}/../../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn the_optimal_plan_is_rewarded_and_observed_as_on_the_grid() {
    let sim = SimConfig::with_noise(true);
    let light = light();
    for name in ["fig1", "fig5"] {
        let m = maze(name);
        let events = plan(&m).unwrap();
        let mut env = KheperaEnv::new(m, sim.clone(), light.clone(), EnvConfig::default());
        assert_eq!(env.action_space().size(), 4);
        assert_eq!(env.observation_space().size(), 4);
        for seed in 0..3 {
            let mut obs = [0.0; 4];
            env.reset(Episode::seeded(seed), &mut obs).unwrap();
            for (k, e) in events.iter().enumerate() {
                assert_eq!(obs, e.sensation.one_hot(), "{name} seed {seed} event {k}");
                let t = env.step(e.action.index(), &mut obs).unwrap();
                let last = k + 1 == events.len();
                assert_eq!(t.terminated, last);
                assert!(!t.truncated);
                assert_eq!(t.reward, if last { 1.0 } else { 0.0 });
            }
            assert_eq!(env.step(0, &mut obs), Err(EnvError::EpisodeOver));
        }
    }
}

#[test]
fn stopping_outside_the_goal_earns_nothing_and_limits_truncate() {
    let sim = SimConfig::with_noise(false);
    let light = light();
    let mut env = KheperaEnv::new(
        maze("fig1"),
        sim,
        light,
        EnvConfig {
            max_decisions: 3,
            end_on_no_progress: false,
            ..EnvConfig::default()
        },
    );
    let mut obs = [0.0; 4];
    let reset =
        |env: &mut KheperaEnv, seed| env.reset(Episode::seeded(seed), &mut [0.0; 4]).unwrap();
    reset(&mut env, 1);
    assert_eq!(
        env.step(9, &mut obs),
        Err(EnvError::InvalidAction {
            action: 9,
            actions: 4
        })
    );
    let t = env.step(3, &mut obs).unwrap();
    assert!(t.terminated && t.reward == 0.0);
    reset(&mut env, 1);
    // Turning on the spot at the start again and again: the third decision truncates.
    let a = env.step(1, &mut obs).unwrap();
    let b = env.step(1, &mut obs).unwrap();
    let c = env.step(1, &mut obs).unwrap();
    assert!(!a.truncated && !b.truncated && c.truncated && !c.terminated);
    // By default a behaviour that leaves the robot where it was (turning to face the wall
    // beside the start) ends the trial at once, without reward.
    env.config.end_on_no_progress = true;
    reset(&mut env, 1);
    let t = env.step(1, &mut obs).unwrap();
    assert!(t.terminated && !t.truncated && t.reward == 0.0);
    reset(&mut env, 1);
    let t = env.step(0, &mut obs).unwrap();
    assert!(
        !t.terminated && !t.truncated,
        "moving forward from the start makes progress"
    );
    // The same seed and actions give the same observations.
    reset(&mut env, 7);
    let x = (env.step(0, &mut obs).unwrap(), obs);
    reset(&mut env, 7);
    assert_eq!((env.step(0, &mut obs).unwrap(), obs), x);
}

#[test]
fn a_physical_trial_goes_on_after_a_wrong_turn_and_ends_on_a_collision() {
    let sim = SimConfig::with_noise(true);
    let light = light();
    let m = maze("fig1");
    let events = plan(&m).unwrap();
    let mut env = KheperaEnv::new(m, sim.clone(), light.clone(), EnvConfig::physical());
    let mut obs = [0.0; 4];
    for seed in 0..3 {
        env.reset(Episode::seeded(seed), &mut obs).unwrap();
        // Turning left at the start faces a wall: a new decision, not the end of the trial.
        let t = env.step(1, &mut obs).unwrap();
        assert!(!t.terminated && !t.truncated, "seed {seed}: {t:?}");
        // Turning right goes back to the way out and on to the plan's second decision point,
        // and the rest of the plan reaches the goal.
        let t = env.step(2, &mut obs).unwrap();
        assert!(!t.terminated && !t.truncated);
        assert_eq!(obs, events[1].sensation.one_hot(), "seed {seed}");
        for (k, e) in events.iter().enumerate().skip(1) {
            let t = env.step(e.action.index(), &mut obs).unwrap();
            let last = k + 1 == events.len();
            assert_eq!(
                (t.terminated, t.reward),
                (last, if last { 1.0 } else { 0.0 })
            );
        }
    }
    // A corridor narrower than the robot (no maze file may have one): it touches a wall at
    // once, and the trial ends.
    let mut narrow = parse_maze("heading = east\n---\n#####\n#S.G#\n#####\n").unwrap();
    narrow.cell_mm = 50.0;
    let mut env = KheperaEnv::new(narrow, sim, light, EnvConfig::physical());
    env.reset(Episode::seeded(1), &mut obs).unwrap();
    let t = env.step(0, &mut obs).unwrap();
    assert!(t.terminated && !t.truncated && t.reward == 0.0, "{t:?}");
}

#[test]
fn every_decision_point_of_the_plan_is_a_start_state() {
    let light = light();
    for name in ["fig1", "fig5"] {
        let m = maze(name);
        let events = plan(&m).unwrap();
        let sim = SimConfig::with_noise(true);
        let mut env = KheperaEnv::new(m, sim, light.clone(), EnvConfig::default());
        assert_eq!(env.start_states(), events.len(), "{name}");
        let mut obs = [0.0; 4];
        for k in 0..events.len() {
            // Placed at decision point k, the robot sees what the path sees there, and the
            // rest of the teacher's actions earn the reward.
            env.reset(Episode::seeded(k as u64).from_start(k), &mut obs)
                .unwrap();
            let mut reward = 0.0;
            for (j, e) in events.iter().enumerate().skip(k) {
                assert_eq!(obs, e.sensation.one_hot(), "{name} start {k} event {j}");
                reward = env.step(e.action.index(), &mut obs).unwrap().reward;
            }
            assert_eq!(reward, 1.0, "{name} start {k}");
        }
        let beyond = Episode::default().from_start(events.len());
        assert!(matches!(
            env.reset(beyond, &mut obs),
            Err(EnvError::InvalidStart { .. })
        ));
    }
}
