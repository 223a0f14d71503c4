//! The shortcuts that make a kept path a task's own way (`tth_rl::continual::shortest_way`)
//! on a maze whose detour is not a loop: a T, the goal to the left of the junction, and a
//! path that first drives into the right arm's dead end, turns round on the spot and comes
//! back to the junction facing west (another way than it first faced it), then goes on.

use tth_maze::{Action, GridEnv, Timing, TrialRule, parse_maze};
use tth_rl::continual::{shortest_actions, shortest_way};
use tth_rl::rollout::{Rollout, rollout_with};
use tth_rl::{Environment, Episode};

const TIMING: Timing = Timing {
    steps_per_cell: 30.0,
    steps_per_turn: 10.0,
};

fn tee() -> GridEnv {
    let maze = parse_maze("heading = north\n---\n#####\n#G..#\n##.##\n##S##\n#####\n").unwrap();
    GridEnv::new(maze, TrialRule::Paper, TIMING)
}

/// The path that takes `actions` in `env` from the first start.
fn path(env: &mut dyn Environment, actions: &[Action]) -> Rollout {
    let mut next = actions.iter();
    rollout_with(env, Episode::default(), 100, |_, _| {
        let a = next
            .next()
            .expect("the path ends before its actions")
            .index();
        let mut utilities = vec![0.0; 4];
        utilities[a] = 1.0;
        Ok(utilities)
    })
    .unwrap()
}

#[test]
fn a_detour_that_comes_back_facing_another_way_is_cut_to_the_way() {
    use Action::{MoveForward as F, Stop as S, TurnLeft as L, TurnRight as R};
    let mut env = tee();
    let detour = path(&mut env, &[F, R, R, R, F, S]);
    assert!(detour.rewarded, "the detour earns the reward");
    let way = shortest_way(&mut env, Episode::default(), &detour).unwrap();
    let kept = way.path.expect("the path replays");
    let actions: Vec<usize> = kept.steps.iter().map(|e| e.action).collect();
    assert_eq!(actions, [F, L, S].map(Action::index), "the task's own way");
    assert!(kept.solved());
    assert!(kept.steps.last().unwrap().terminal);
    // The replay of the path, the shortcut at the junction (left, never seen turning on the
    // path, so the one action of unknown turn), then one scan of the way without any.
    assert_eq!(way.trials, 2);
    // The observations are the ones met on the way, as the learner replays them.
    let planned = path(&mut env, &[F, L, S]);
    let seen: Vec<&Vec<f64>> = kept.steps.iter().map(|e| &e.observation).collect();
    assert_eq!(
        seen,
        planned.rows.iter().map(|r| &r.input).collect::<Vec<_>>()
    );
}

#[test]
fn a_way_without_detours_is_kept_as_it_is_after_one_replay() {
    use Action::{MoveForward as F, Stop as S, TurnLeft as L};
    let mut env = tee();
    let direct = path(&mut env, &[F, L, S]);
    let way = shortest_way(&mut env, Episode::default(), &direct).unwrap();
    assert_eq!(way.path, Some(tth_rl::sensation::stored_path(&direct)));
    assert_eq!(way.trials, 1);
}

/// A corridor from the start, facing north, to the goal: the way is `move_forward`, `stop`.
fn corridor() -> GridEnv {
    let maze = parse_maze("heading = north\n---\n###\n#G#\n#.#\n#S#\n###\n").unwrap();
    GridEnv::new(maze, TrialRule::Paper, TIMING)
}

/// The actions of a way.
fn actions_of(way: &tth_rl::replay::StoredTrial) -> Vec<usize> {
    way.steps.iter().map(|e| e.action).collect()
}

#[test]
fn a_success_that_starts_with_a_turn_into_a_wall_and_the_turn_back_is_cut_to_the_way() {
    // The detour the continual learner's successes started with on Fig. 5: a turn that faces
    // a wall (the robot stays, facing east) and the turn back, which drives on. No decision
    // is made again at the start facing north, so it is no loop; the robot is at one place at
    // two decisions, and one action (forward, whose turn the way never showed) leaves it as
    // the turn back did.
    use Action::{MoveForward as F, Stop as S, TurnLeft as L, TurnRight as R};
    let mut env = corridor();
    let success = [R, L, S].map(Action::index);
    let way = shortest_actions(&mut env, Episode::default(), &success).unwrap();
    let kept = way.path.expect("the success replays");
    assert_eq!(actions_of(&kept), [F, S].map(Action::index));
    assert!(kept.solved());
    // The success replayed, the shortcut, and one scan of the shorter way without any.
    assert_eq!(way.trials, 2);
    assert_eq!(way.decisions, 3 + 2);
}

#[test]
fn a_turn_round_whose_shortcut_loses_the_reward_is_kept() {
    // Forward to a dead end, the goal behind the start: turning round there is two turns
    // (the first faces a wall), and no single action leaves the dead end facing south. The
    // one shortcut tried (a left turn into the other wall, then stop) ends outside the goal,
    // so the two turns stay.
    use Action::{MoveForward as F, Stop as S, TurnRight as R};
    let maze = parse_maze("heading = north\n---\n###\n#.#\n#S#\n#.#\n#G#\n###\n").unwrap();
    let mut env = GridEnv::new(maze, TrialRule::Paper, TIMING);
    let success = [F, R, R, S].map(Action::index);
    let way = shortest_actions(&mut env, Episode::default(), &success).unwrap();
    let kept = way.path.expect("the success replays");
    assert_eq!(actions_of(&kept), success);
    assert!(kept.solved());
    // The success replayed and the shortcut that did not earn the reward.
    assert_eq!(way.trials, 2);
}
