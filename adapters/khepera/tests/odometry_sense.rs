//! corridor_length read from the simulated robot's odometry: on the shipped mazes (the
//! paper's Fig. 1 and Fig. 5 and Fig. 1's variants), along each optimal path and along random
//! action sequences, with motor noise, the robot's reading (the wheel encoders' distance over
//! the move, in cells rounded to the nearest, long from 3) is the grid's exact one at every
//! decision where it perceives the lamps right, short and long both met.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tth_khepera::SimConfig;
use tth_khepera::env::{EnvConfig, KheperaEnv};
use tth_khepera::light::LightClassifier;
use tth_khepera::run::grid_timing;
use tth_khepera::senses::SavedSenses;
use tth_maze::sensed_phases::GainsSense;
use tth_maze::{Action, AddedSense, GridEnv, Maze, TrialRule, parse_maze, plan};
use tth_rl::env::{Environment, Episode};

fn light() -> LightClassifier {
    let text = include_str!("../../../data/perception/ksim-seed1.json");
    SavedSenses::from_json(text).unwrap().senses.light
}

fn shipped(name: &str) -> Maze {
    let path = format!("{}/../../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Short and long readings that agreed, and decisions not compared (a lamp misperceived).
#[derive(Debug, Default)]
struct Tally {
    short: usize,
    long: usize,
    misperceived: usize,
}

/// Runs `actions` in both environments with the sense, comparing the sense's column after
/// every move while the lamps are perceived alike.
fn compare(maze: &Maze, actions: &[Action], seed: u64, tally: &mut Tally) {
    let sim = SimConfig::with_noise(true);
    let rule = TrialRule::Paper;
    let config = EnvConfig {
        max_steps: usize::MAX / 2,
        ..EnvConfig::for_rule(rule)
    };
    let sense = [AddedSense::CorridorLength];
    let mut k = KheperaEnv::new(maze.clone(), sim.clone(), light(), config).with_senses(&sense);
    let mut g =
        GridEnv::new(maze.clone(), rule, grid_timing(&sim, maze.cell_mm)).with_senses(&sense);
    g.max_steps = usize::MAX / 2;
    assert_eq!(k.observation_space(), g.observation_space());
    let (mut ok, mut og) = ([0.0; 5], [0.0; 5]);
    k.reset(Episode::seeded(seed), &mut ok).unwrap();
    g.reset(Episode::seeded(seed), &mut og).unwrap();
    assert_eq!(ok[4], 0.0, "no corridor before the first decision");
    for (i, a) in actions.iter().enumerate() {
        let tk = k.step(a.index(), &mut ok).unwrap();
        let tg = g.step(a.index(), &mut og).unwrap();
        if ok[..4] != og[..4] {
            tally.misperceived += 1;
            return;
        }
        let at = format!(
            "{} seed {seed} decision {} ({})",
            maze.name,
            i + 1,
            a.name()
        );
        assert_eq!(ok[4], og[4], "{at}: the robot read the corridor otherwise");
        if *a != Action::Stop {
            if og[4] == 1.0 {
                tally.long += 1;
            } else {
                tally.short += 1;
            }
        }
        if tk.ended() || tg.ended() {
            return;
        }
    }
}

#[test]
fn the_robot_reads_short_and_long_corridors_as_the_grid_counts_them() {
    let mut tally = Tally::default();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for name in [
        "fig1",
        "fig5",
        "fig1-walls",
        "fig1-start",
        "fig1-goal",
        "fig1-back",
    ] {
        let maze = shipped(name);
        let optimal: Vec<Action> = plan(&maze).unwrap().iter().map(|e| e.action).collect();
        for seed in 1..=3 {
            compare(&maze, &optimal, seed, &mut tally);
            let moves = [Action::MoveForward, Action::TurnLeft, Action::TurnRight];
            let random: Vec<Action> = (0..12).map(|_| moves[rng.random_range(0..3)]).collect();
            compare(&maze, &random, seed, &mut tally);
        }
    }
    println!("{tally:?}");
    assert!(tally.short >= 20 && tally.long >= 20, "{tally:?}");
    assert!(tally.misperceived <= 4, "{tally:?}");
}
