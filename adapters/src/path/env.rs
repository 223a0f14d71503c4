//! The decision-level path environment: the learner stands at the decision points of a
//! [`PathTask`] one after another. The right action goes on to the next point; any other ends
//! the trial without reward (the robot is lost); the right action at the last point, `stop` at
//! the goal, ends it with reward 1. No randomness: the seed of `reset` changes nothing.

use super::task::PathTask;
use crate::vocab::{Action, Sensation};
use tth_rl::{EnvError, Environment, Space, Transition};

/// A [`PathTask`] as an [`Environment`].
#[derive(Debug, Clone)]
pub struct PathEnv {
    task: PathTask,
    /// The decision point the learner is at, or `None` before `reset` and after the end.
    position: Option<usize>,
}

impl PathEnv {
    pub fn new(task: PathTask) -> Self {
        PathEnv {
            task,
            position: None,
        }
    }

    pub fn task(&self) -> &PathTask {
        &self.task
    }

    fn observe(&self, point: usize) -> Vec<f64> {
        self.task.events[point].sensation.one_hot().to_vec()
    }
}

impl Environment for PathEnv {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: Sensation::ALL.len(),
            low: 0.0,
            high: 1.0,
        }
    }

    fn action_space(&self) -> Space {
        Space::Discrete {
            names: Action::ALL.iter().map(|a| a.name().to_string()).collect(),
        }
    }

    fn reset(&mut self, _seed: u64) -> Vec<f64> {
        self.position = Some(0);
        self.observe(0)
    }

    fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
        let actions = Action::ALL.len();
        let Some(chosen) = Action::from_index(action) else {
            return Err(EnvError::InvalidAction { action, actions });
        };
        let point = self.position.ok_or(EnvError::EpisodeOver)?;
        let last = point + 1 == self.task.events.len();
        let right = chosen == self.task.events[point].action;
        let ended = Transition {
            observation: vec![0.0; Sensation::ALL.len()],
            reward: if right && last { 1.0 } else { 0.0 },
            terminated: true,
            truncated: false,
        };
        if right && !last {
            self.position = Some(point + 1);
            return Ok(Transition {
                observation: self.observe(point + 1),
                reward: 0.0,
                terminated: false,
                truncated: false,
            });
        }
        self.position = None;
        Ok(ended)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tth_rl::env_suite::check_environment;

    #[test]
    fn passes_the_environment_suite() {
        check_environment(|| PathEnv::new(PathTask::fig1()), &[0, 7, 123]);
        check_environment(|| PathEnv::new(PathTask::fig5()), &[1]);
    }

    #[test]
    fn right_actions_reach_the_goal_and_wrong_ones_end_the_trial() {
        let task = PathTask::fig5();
        let mut env = PathEnv::new(task.clone());
        assert_eq!(env.reset(0), Sensation::NoLight.one_hot().to_vec());
        for (i, e) in task.events.iter().enumerate() {
            let t = env.step(e.action.index()).unwrap();
            let last = i + 1 == task.events.len();
            assert_eq!(
                (t.reward, t.terminated),
                (if last { 1.0 } else { 0.0 }, last)
            );
            if !last {
                assert_eq!(
                    t.observation,
                    task.events[i + 1].sensation.one_hot().to_vec()
                );
            }
        }
        env.reset(0);
        let t = env.step(Action::Stop.index()).unwrap();
        assert_eq!((t.reward, t.terminated), (0.0, true));
        assert_eq!(env.step(0), Err(EnvError::EpisodeOver));
    }
}
