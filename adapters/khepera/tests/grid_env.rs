//! The grid environment against the simulator: on generated mazes of every kind (each
//! original and its three changes), with random and greedy action sequences, both make the
//! same decisions with the same observations, rewards and endings, trial for trial, wherever
//! the simulated robot perceives right; the grid's modelled time follows the simulator's;
//! and the simulated robot's odometry tells the decision points of a trial apart as the
//! grid's exact one does.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use tth_khepera::SimConfig;
use tth_khepera::env::{EnvConfig, KheperaEnv};
use tth_khepera::light::LightClassifier;
use tth_khepera::run::grid_timing;
use tth_khepera::senses::SavedSenses;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::{Action, TrialRule};
use tth_maze::{GridEnv, Heading, Maze, plan, sensation_at};
use tth_rl::env::{Environment, Episode, Odometry};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

fn light() -> LightClassifier {
    let text = include_str!("../../../data/perception/ksim-seed1.json");
    SavedSenses::from_json(text).unwrap().senses.light
}

/// The heading nearest to the robot's true angle.
fn heading_of(theta: f64) -> Heading {
    let all = [Heading::North, Heading::East, Heading::South, Heading::West];
    let gap = |h: Heading| {
        let d = (theta - h.angle()).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d)
    };
    all.into_iter()
        .min_by(|a, b| gap(*a).total_cmp(&gap(*b)))
        .unwrap()
}

/// What one comparison of a trial found.
#[derive(Debug, Default)]
struct Tally {
    trials: usize,
    decisions: usize,
    /// Trials cut where the simulated robot misperceived (compared up to there).
    misperceived: usize,
    /// Sum of the simulator's and of the grid's control steps over compared decisions.
    sim_steps: f64,
    grid_steps: f64,
    endings: std::collections::BTreeMap<&'static str, usize>,
    /// Pairs of decisions of one trial, and those of them the simulated robot's odometry
    /// ([`Environment::odometry`]) and its raw wheel encoders (without the heading
    /// re-aligned at decision points) judge otherwise than the grid does: one place or two.
    place_pairs: usize,
    places_wrong: usize,
    places_wrong_raw: usize,
}

/// The raw encoders' pose of the simulated robot, as a place.
fn raw_pose(k: &KheperaEnv) -> Odometry {
    let w = k.world().unwrap();
    let r = &w.robots[0];
    Odometry {
        x: r.odo_x,
        y: r.odo_y,
        heading: r.odo_theta,
        resolution: w.maze.cell_mm / 2.0,
    }
}

/// Counts the pairs of a trial's decisions `poses` (the grid's, the simulator's, the raw
/// encoders') that the simulator's judge otherwise than the grid's.
fn tally_places(poses: &[(Odometry, Odometry, Odometry)], tally: &mut Tally) {
    for (i, a) in poses.iter().enumerate() {
        for b in &poses[i + 1..] {
            let grid = a.0.same_place(&b.0);
            tally.place_pairs += 1;
            tally.places_wrong += usize::from(a.1.same_place(&b.1) != grid);
            tally.places_wrong_raw += usize::from(a.2.same_place(&b.2) != grid);
        }
    }
}

/// Runs `actions` (as far as the trial goes) in both; panics at the first disagreement that
/// is not the simulated robot's misperception.
fn compare(maze: &Maze, rule: TrialRule, actions: &[Action], seed: u64, tally: &mut Tally) {
    let sim = SimConfig::with_noise(true);
    // No time budget in either: its boundary is the one place they cannot agree exactly (the
    // simulator's steps vary with noise and slowing down), checked apart, as time.
    let config = EnvConfig {
        max_steps: usize::MAX / 2,
        ..EnvConfig::for_rule(rule)
    };
    let mut k = KheperaEnv::new(maze.clone(), sim.clone(), light(), config);
    let mut g = GridEnv::new(maze.clone(), rule, grid_timing(&sim, maze.cell_mm));
    g.max_steps = usize::MAX / 2;
    // The same start states: each decision point of the optimal path.
    assert_eq!(k.start_states(), g.start_states(), "{}", maze.name);
    let (mut ok, mut og) = ([0.0; 4], [0.0; 4]);
    k.reset(Episode::seeded(seed), &mut ok).unwrap();
    g.reset(Episode::seeded(seed), &mut og).unwrap();
    tally.trials += 1;
    let name = &maze.name;
    let truth = |k: &KheperaEnv| {
        let r = &k.world().unwrap().robots[0];
        let cell = maze.cell_at(r.x, r.y).unwrap();
        (cell, heading_of(r.theta))
    };
    if ok != og {
        tally.misperceived += 1;
        return;
    }
    let pose = |k: &KheperaEnv, g: &GridEnv| (g.odometry(), k.odometry(), raw_pose(k));
    let mut poses = Vec::new();
    for (i, a) in actions.iter().enumerate() {
        if let (Some(g), Some(s), raw) = pose(&k, &g) {
            poses.push((g, s, raw));
        }
        let where_ = format!(
            "{name} {rule} seed {seed} decision {} ({})",
            i + 1,
            a.name()
        );
        let tk = k.step(a.index(), &mut ok).unwrap();
        let tg = g.step(a.index(), &mut og).unwrap();
        tally.decisions += 1;
        if let Some(at) = g.position() {
            assert_eq!(truth(&k), at, "{where_}: the robot is elsewhere");
        }
        if ok != og {
            // Only a misperception may differ: the grid saw the lamp beside the robot.
            let (cell, heading) = truth(&k);
            assert_eq!(
                og,
                sensation_at(maze, cell, heading).one_hot(),
                "{where_}: the grid's observation is not the lamp beside the robot"
            );
            tally.misperceived += 1;
            break;
        }
        assert_eq!(tk, tg, "{where_}: outcomes differ");
        assert_eq!(k.ending(), g.ending(), "{where_}: endings differ");
        if tk.ended() {
            *tally.endings.entry(g.ending().unwrap()).or_default() += 1;
            break;
        }
    }
    tally_places(&poses, tally);
    tally.sim_steps += k.steps() as f64;
    tally.grid_steps += g.steps();
}

/// The mazes: every kind, two event counts, two seeds, each original and its changes.
fn mazes() -> Vec<Maze> {
    let mut out = Vec::new();
    for kind in Kind::ALL {
        for (events, seed) in [(5, 1), (9, 2)] {
            let f = generate_family(kind, events, seed).unwrap();
            out.push(f.original.clone());
            for c in Change::ALL {
                out.push(f.get(Some(c)).clone());
            }
        }
    }
    out
}

/// A random action sequence: `stop` one time in `stop_in`, else any move.
fn random_actions(rng: &mut ChaCha8Rng, n: usize, stop_in: u32) -> Vec<Action> {
    (0..n)
        .map(|_| {
            if rng.random_range(0..stop_in) == 0 {
                Action::Stop
            } else {
                [Action::MoveForward, Action::TurnLeft, Action::TurnRight][rng.random_range(0..3)]
            }
        })
        .collect()
}

#[test]
fn grid_and_simulator_make_the_same_decisions() {
    let mut tally = Tally::default();
    let mut rng = tth_core::rng::stream(18, DRAWS);
    for (m, maze) in mazes().iter().enumerate() {
        let greedy: Vec<Action> = plan(maze).unwrap().iter().map(|e| e.action).collect();
        for rule in TrialRule::ALL {
            compare(maze, rule, &greedy, m as u64, &mut tally);
            for r in 0..2 {
                let actions = random_actions(&mut rng, rule.max_decisions() + 5, 12);
                compare(maze, rule, &actions, 100 + 2 * m as u64 + r, &mut tally);
            }
            if rule == TrialRule::Paper {
                // A long walk that never stops: where the encoders' drift shows.
                let actions = random_actions(&mut rng, rule.max_decisions(), u32::MAX);
                compare(maze, rule, &actions, 1000 + m as u64, &mut tally);
            }
        }
    }
    eprintln!("{tally:?}");
    assert!(tally.misperceived * 20 <= tally.trials, "{tally:?}");
    // Every way these trials end was met (budgets are the grid's unit tests').
    for end in ["stop_rewarded", "stop_outside_goal", "no_progress"] {
        assert!(
            tally.endings.get(end).is_some_and(|&n| n > 0),
            "{end}: {tally:?}"
        );
    }
    // The simulated robot's odometry judges one place or two as the grid does in all but
    // one pair of decisions in a thousand, where its raw encoders do not.
    assert!(
        tally.places_wrong * 1000 <= tally.place_pairs
            && tally.places_wrong < tally.places_wrong_raw,
        "places: {tally:?}"
    );
    // The grid's nominal time is the simulator's to within a tenth over the compared trials.
    let ratio = tally.grid_steps / tally.sim_steps;
    assert!(
        (0.9..=1.1).contains(&ratio),
        "time ratio {ratio}: {tally:?}"
    );
}
