//! The successful action sequence of a trial that lived through wrong turns: the trial with
//! its loops erased.
//!
//! Under the paper's trial rule a wrong action does not end the trial. A `move_forward` into
//! a blocked way leaves the robot where it was; a turn that faces a wall, and the turn back,
//! leave it where it was, facing the same way; a corridor driven to its dead end and back
//! brings it to a decision point it has decided at before. Each such stretch is a loop: the
//! robot is at the same place, facing the same way, seeing the same thing, as some decisions
//! earlier, and everything it did in between got it nowhere. The paper's Fig. 4 trains LTM on
//! "the successful action sequence"; replaying the loops as part of it teaches LTM the wrong
//! turns as the way (they lie on a rewarded path, so their targets are discounted rewards),
//! and the learned way keeps the detour (`docs/long-trials.md` has the figures).
//!
//! [`erase_loops`] cuts every loop out, as loop-erased random walks do: walking the trial in
//! order, a decision made where an earlier kept decision was made (by the robot's own
//! odometry, [`Odometry::same_place`], and on the same observation) drops that earlier
//! decision and everything after it; the later decision, the one after which the robot went
//! on, is kept. What is left is a sequence the robot could have made in the same maze (the
//! same places in the same order, each seeing what it saw there), ending with the same reward.

use crate::env::Odometry;
use crate::replay::Experience;

/// Erases the loops of a successful trial in place: `steps` its decisions, `poses[k]` the
/// robot's odometry when it made decision `k` (as long as `steps`). Only decisions without
/// reward that did not end the trial are erased (the rewarded last one never is). Returns
/// how many decisions went.
pub fn erase_loops(steps: &mut Vec<Experience>, poses: &[Odometry]) -> usize {
    erase_loops_with_poses(steps, &mut poses.to_vec())
}

/// [`erase_loops`], erasing the decisions' poses with them (so that `poses[k]` stays the
/// odometry of the decision `steps[k]` is).
pub fn erase_loops_with_poses(steps: &mut Vec<Experience>, poses: &mut Vec<Odometry>) -> usize {
    assert_eq!(steps.len(), poses.len(), "one pose per decision");
    let mut kept: Vec<usize> = Vec::with_capacity(steps.len());
    for k in 0..steps.len() {
        let earlier = kept.iter().position(|&i| {
            poses[i].same_place(&poses[k]) && steps[i].observation == steps[k].observation
        });
        if let Some(at) = earlier
            && kept[at..]
                .iter()
                .all(|&i| steps[i].reward == 0.0 && !steps[i].terminal)
        {
            kept.truncate(at);
        }
        kept.push(k);
    }
    let erased = steps.len() - kept.len();
    if erased > 0 {
        let mut keep = vec![false; steps.len()];
        for &i in &kept {
            keep[i] = true;
        }
        let mut k = 0;
        steps.retain(|_| {
            k += 1;
            keep[k - 1]
        });
        let mut k = 0;
        poses.retain(|_| {
            k += 1;
            keep[k - 1]
        });
    }
    erased
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(observation: f64, action: usize, reward: f64) -> Experience {
        Experience {
            observation: vec![observation],
            action,
            reward,
            terminal: reward > 0.0,
        }
    }

    fn pose(x: f64, y: f64, quarter_turns: i32) -> Odometry {
        Odometry {
            x,
            y,
            heading: f64::from(quarter_turns) * std::f64::consts::FRAC_PI_2,
            resolution: 0.5,
        }
    }

    #[test]
    fn stalls_wrong_turns_and_dead_ends_go_and_the_way_stays() {
        // 0: start, forward to (3, 0); 1: a move into the wall there (stays); 2: turn left
        // into a wall (faces north, stays); 3: turn right (faces east again: a loop of 1-2);
        // 4: turn left, drive to (3, 2); 5: stop, rewarded.
        let mut steps = vec![
            step(0.0, 0, 0.0),
            step(1.0, 0, 0.0),
            step(1.0, 1, 0.0),
            step(2.0, 2, 0.0),
            step(1.0, 1, 0.0),
            step(3.0, 3, 1.0),
        ];
        let poses = [
            pose(0.0, 0.0, 0),
            pose(3.0, 0.0, 0),
            pose(3.02, 0.01, 0),
            pose(3.0, 0.0, 1),
            pose(3.0, 0.0, 4),
            pose(3.0, 2.0, 1),
        ];
        let erased = erase_loops(&mut steps, &poses);
        assert_eq!(erased, 3);
        let actions: Vec<usize> = steps.iter().map(|s| s.action).collect();
        assert_eq!(actions, [0, 1, 3]);
        assert_eq!(steps[1].observation, [1.0]);
        assert!(steps[2].terminal && steps[2].reward == 1.0);
    }

    #[test]
    fn the_poses_of_the_erased_decisions_go_with_them() {
        // A turn into a wall (stays, faces north) and the turn back (east again: a loop).
        let mut steps = vec![step(0.0, 1, 0.0), step(0.0, 2, 0.0), step(0.0, 0, 0.0)];
        steps.push(step(3.0, 3, 1.0));
        let mut poses = vec![
            pose(0.0, 0.0, 0),
            pose(0.0, 0.0, 1),
            pose(0.0, 0.0, 0),
            pose(2.0, 0.0, 0),
        ];
        assert_eq!(erase_loops_with_poses(&mut steps, &mut poses), 2);
        assert_eq!(poses, [pose(0.0, 0.0, 0), pose(2.0, 0.0, 0)]);
        assert_eq!(steps.iter().map(|s| s.action).collect::<Vec<_>>(), [0, 3]);
    }

    #[test]
    fn the_same_place_facing_another_way_or_seeing_another_thing_is_no_loop() {
        let mut steps = vec![step(0.0, 1, 0.0), step(0.0, 1, 0.0), step(5.0, 3, 1.0)];
        // Back at the start, but a quarter turn on: not the same pose.
        let poses = [pose(0.0, 0.0, 0), pose(0.0, 0.0, 1), pose(0.0, 0.0, 2)];
        assert_eq!(erase_loops(&mut steps, &poses), 0);
        // The same pose, another observation: not the same place to the robot.
        let mut steps = vec![step(0.0, 1, 0.0), step(1.0, 1, 0.0), step(5.0, 3, 1.0)];
        let poses = [pose(0.0, 0.0, 0), pose(0.1, 0.0, 0), pose(2.0, 0.0, 0)];
        assert_eq!(erase_loops(&mut steps, &poses), 0);
        assert_eq!(steps.len(), 3);
    }

    #[test]
    fn a_corridor_driven_to_its_end_and_back_is_erased() {
        // At (2, 0) facing east: turn left, drive to (2, 3); turn round (two turns, the
        // first into a wall), drive back to (2, 0) facing south; turn left (east again: the
        // pose of decision 0); then the right way.
        let mut steps = vec![
            step(0.0, 1, 0.0),
            step(1.0, 1, 0.0),
            step(1.0, 1, 0.0),
            step(2.0, 1, 0.0),
            step(0.0, 2, 0.0),
            step(3.0, 3, 1.0),
        ];
        let poses = [
            pose(2.0, 0.0, 0),
            pose(2.0, 3.0, 1),
            pose(2.0, 3.0, 2),
            pose(2.1, 0.1, 3),
            pose(2.0, 0.0, 4),
            pose(2.0, -2.0, -1),
        ];
        assert_eq!(erase_loops(&mut steps, &poses), 4);
        let actions: Vec<usize> = steps.iter().map(|s| s.action).collect();
        assert_eq!(actions, [2, 3]);
    }
}
