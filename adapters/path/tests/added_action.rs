//! A new action in mid-life (`turn_back`), on the grid: the paper's run (imitation and
//! bootstrapping on Fig. 1, adaptation to Fig. 5), then `turn_back` added to both memories.
//! Every greedy path learned before keeps its decisions and its utilities to the bit, and
//! the maze `mazes/fig1-back.maze`, which under the `no-progress` rule only the new action
//! can solve (its way begins behind the robot), is learned after, its greedy path taking
//! the new action (at the start, or after driving into the dead end).

use tth_maze::{AddedAction, GridEnv, Maze, Timing, TrialRule, parse_maze};
use tth_path::paper::run_paper_on_grid;
use tth_rl::env::{Environment, Episode};
use tth_rl::midlife::{add_action_phase, add_output_unit, unchanged};
use tth_rl::{Learner, PhasesConfig, Preset, greedy_rollout};

const TIMING: Timing = Timing {
    steps_per_cell: 30.0,
    steps_per_turn: 10.0,
};
const RULE: TrialRule = TrialRule::NoProgress;

fn maze(text: &str) -> Maze {
    parse_maze(text).unwrap()
}

fn mazes() -> [Maze; 3] {
    [
        maze(include_str!("../../../mazes/fig1.maze")),
        maze(include_str!("../../../mazes/fig5.maze")),
        maze(include_str!("../../../mazes/fig1-back.maze")),
    ]
}

#[test]
fn with_the_papers_four_actions_no_first_decision_of_the_new_maze_goes_on() {
    let [_, _, back] = mazes();
    let mut env = GridEnv::new(back.clone(), RULE, TIMING);
    let mut obs = [0.0; 4];
    // Forward drives into the dead end; every other first action, and every action there,
    // ends the trial unrewarded.
    for first in 0..4 {
        for second in 0..4 {
            env.reset(Episode::default(), &mut obs).unwrap();
            let o = env.step(first, &mut obs).unwrap();
            if first != 0 {
                assert!(o.terminated && o.reward == 0.0, "action {first}");
                continue;
            }
            assert!(!o.ended());
            let o = env.step(second, &mut obs).unwrap();
            assert!(o.terminated && o.reward == 0.0, "actions 0, {second}");
        }
    }
    let mut env = env.with_actions(&[AddedAction::TurnBack]);
    env.reset(Episode::default(), &mut obs).unwrap();
    assert!(!env.step(4, &mut obs).unwrap().ended());
}

/// The check is not vacuous: a new action that starts above the learned utilities changes
/// the greedy path, and `unchanged` says where.
#[test]
fn a_new_action_that_starts_too_high_is_caught() {
    let [fig1, fig5, _] = mazes();
    let config = PhasesConfig::paper();
    let (outcome, _) = run_paper_on_grid(&fig1, &fig5, RULE, TIMING, &config, 1)
        .unwrap()
        .unwrap();
    let ltm = outcome.adaptation.learner.ltm().clone();
    let max_steps = config.continual.q.max_steps;
    let mut env = GridEnv::new(fig5, RULE, TIMING);
    let before = greedy_rollout(&ltm, &mut env, Episode::default(), max_steps).unwrap();
    assert!(before.solved());
    let mut env = env.with_actions(&[AddedAction::TurnBack]);
    let mut high = ltm.clone();
    add_output_unit(&mut high, 2.0).unwrap();
    let after = greedy_rollout(&high, &mut env, Episode::default(), max_steps).unwrap();
    let why = unchanged(&before, &after).unwrap_err();
    assert!(why.starts_with("t=1: action"), "{why}");
    let mut low = ltm;
    add_output_unit(&mut low, tth_rl::midlife::ADDED_START_UTILITY).unwrap();
    let after = greedy_rollout(&low, &mut env, Episode::default(), max_steps).unwrap();
    unchanged(&before, &after).unwrap();
}

#[test]
fn turn_back_added_in_mid_life_keeps_every_learned_path_and_learns_a_maze_that_needs_it() {
    let [fig1, fig5, back] = mazes();
    let mut report = Vec::new();
    for preset in Preset::ALL {
        let config = preset.config();
        let max_steps = config.continual.q.max_steps;
        for seed in 1..=5u64 {
            let name = format!("{} preset, seed {seed}", preset.name());
            let (outcome, _) = run_paper_on_grid(&fig1, &fig5, RULE, TIMING, &config, seed)
                .unwrap()
                .unwrap();
            let learner = outcome.adaptation.learner;
            let mut e1 = GridEnv::new(fig1.clone(), RULE, TIMING);
            let mut e5 = GridEnv::new(fig5.clone(), RULE, TIMING);
            let before = [
                learner
                    .greedy(&mut e1, Episode::default(), max_steps)
                    .unwrap(),
                learner
                    .greedy(&mut e5, Episode::default(), max_steps)
                    .unwrap(),
            ];
            let decisions: usize = before.iter().map(|r| r.rows.len()).sum();
            let mut e1 = e1.with_actions(&[AddedAction::TurnBack]);
            let mut e5 = e5.with_actions(&[AddedAction::TurnBack]);
            let mut next =
                GridEnv::new(back.clone(), RULE, TIMING).with_actions(&[AddedAction::TurnBack]);
            assert_eq!(next.action_space().size(), 5);
            let out = add_action_phase(
                learner,
                &before,
                &mut [&mut e1, &mut e5],
                &mut next,
                config.adaptation_max_trials,
                max_steps,
                seed,
            )
            .unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(out.action, 4);
            assert_eq!((out.paths_checked, out.decisions_checked), (2, decisions));
            assert_eq!(out.learner.ltm().outputs(), 5);
            assert_eq!(out.learner.stm().outputs(), 5);
            let solved_at = out
                .solved_at
                .unwrap_or_else(|| panic!("{name}: not learned"));
            assert!(out.rollout.solved());
            assert!(out.uses_added >= 1, "{name}: the way takes turn_back");
            // The three tasks are solvable by one network (`tth maze check`): the robust
            // preset, which keeps its successes, keeps both earlier tasks too.
            if preset == Preset::Robust {
                assert_eq!(
                    out.solves_earlier,
                    [true, true],
                    "{name}: earlier tasks kept"
                );
            }
            report.push(format!(
                "{name}: kept {} of 2 paths bit for bit ({decisions} decisions); fig1-back \
                 learned in {solved_at} trials, turn_back taken {} times; afterwards fig1 {} \
                 fig5 {}",
                out.paths_checked, out.uses_added, out.solves_earlier[0], out.solves_earlier[1]
            ));
        }
    }
    println!("{}", report.join("\n"));
}
