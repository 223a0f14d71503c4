//! The decision-level path environment: the learner stands at the decision points of a
//! [`PathTask`] one after another. The right action goes on to the next point; any other ends
//! the trial without reward (the robot is lost); the right action at the last point, `stop` at
//! the goal, ends it with reward 1. No randomness: the seed of `reset` changes nothing. Each
//! decision point is a start state (start 0 is the task's first; start `k` begins the trial
//! at the `k`-th, as a robot placed there would).

use super::task::PathTask;
use tth_maze::rule::TrialEnding;
use tth_maze::vocab::{Action, Sensation};
use tth_rl::env::check_start;
use tth_rl::{EnvError, Environment, Episode, Outcome, Space};

/// A [`PathTask`] as an [`Environment`].
#[derive(Debug, Clone)]
pub struct PathEnv {
    task: PathTask,
    /// The decision point the learner is at, or `None` before `reset` and after the end.
    position: Option<usize>,
    /// How the episode ended, once it has: `stop_rewarded`, `stop_outside_goal` (a `stop`
    /// before the goal), or `off_path` (any other wrong action; this task's own ending, which
    /// neither trial rule of a maze has).
    ending: Option<&'static str>,
}

/// The ending of a wrong action other than `stop` on the path task.
pub const OFF_PATH: &str = "off_path";

impl PathEnv {
    pub fn new(task: PathTask) -> Self {
        PathEnv {
            task,
            position: None,
            ending: None,
        }
    }

    pub fn task(&self) -> &PathTask {
        &self.task
    }

    fn observe(&self, point: usize, observation: &mut [f64]) {
        observation.copy_from_slice(&self.task.events[point].sensation.one_hot());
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
            n: Action::ALL.len(),
        }
    }

    fn action_names(&self) -> Vec<String> {
        Action::ALL.iter().map(|a| a.name().to_string()).collect()
    }

    fn start_states(&self) -> usize {
        self.task.events.len()
    }

    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, self.task.events.len())?;
        self.position = Some(episode.start);
        self.ending = None;
        self.observe(episode.start, observation);
        Ok(())
    }

    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        let actions = Action::ALL.len();
        let Some(chosen) = Action::from_index(action) else {
            return Err(EnvError::InvalidAction { action, actions });
        };
        let point = self.position.ok_or(EnvError::EpisodeOver)?;
        let last = point + 1 == self.task.events.len();
        let right = chosen == self.task.events[point].action;
        if right && !last {
            self.position = Some(point + 1);
            self.observe(point + 1, observation);
            return Ok(Outcome {
                reward: 0.0,
                terminated: false,
                truncated: false,
            });
        }
        self.position = None;
        self.ending = Some(if right && last {
            TrialEnding::StopRewarded.name()
        } else if chosen == Action::Stop {
            TrialEnding::StopOutsideGoal.name()
        } else {
            OFF_PATH
        });
        observation.fill(0.0);
        Ok(Outcome {
            reward: if right && last { 1.0 } else { 0.0 },
            terminated: true,
            truncated: false,
        })
    }

    fn ending(&self) -> Option<&'static str> {
        self.ending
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
        let mut obs = [0.0; 4];
        env.reset(Episode::default(), &mut obs).unwrap();
        assert_eq!(obs, Sensation::NoLight.one_hot());
        for (i, e) in task.events.iter().enumerate() {
            let t = env.step(e.action.index(), &mut obs).unwrap();
            let last = i + 1 == task.events.len();
            assert_eq!(
                (t.reward, t.terminated),
                (if last { 1.0 } else { 0.0 }, last)
            );
            if !last {
                assert_eq!(obs, task.events[i + 1].sensation.one_hot());
            }
        }
        assert_eq!(env.ending(), Some("stop_rewarded"));
        env.reset(Episode::default(), &mut obs).unwrap();
        assert_eq!(env.ending(), None);
        let t = env.step(Action::Stop.index(), &mut obs).unwrap();
        assert_eq!((t.reward, t.terminated), (0.0, true));
        assert_eq!(env.ending(), Some("stop_outside_goal"));
        env.reset(Episode::default(), &mut obs).unwrap();
        env.step(Action::TurnRight.index(), &mut obs).unwrap();
        assert_eq!(env.ending(), Some(OFF_PATH));
        assert_eq!(env.step(0, &mut obs), Err(EnvError::EpisodeOver));
    }

    #[test]
    fn every_decision_point_is_a_start_state() {
        let task = PathTask::fig1();
        let mut env = PathEnv::new(task.clone());
        assert_eq!(env.start_states(), 7);
        let mut obs = [0.0; 4];
        for (k, e) in task.events.iter().enumerate() {
            env.reset(Episode::default().from_start(k), &mut obs)
                .unwrap();
            assert_eq!(obs, e.sensation.one_hot());
            // From start k, the teacher's remaining actions earn the reward.
            let mut last = None;
            for rest in &task.events[k..] {
                last = Some(env.step(rest.action.index(), &mut obs).unwrap());
            }
            assert_eq!(last.map(|o| (o.reward, o.terminated)), Some((1.0, true)));
        }
        let beyond = Episode::default().from_start(7);
        assert!(matches!(
            env.reset(beyond, &mut obs),
            Err(EnvError::InvalidStart { .. })
        ));
    }
}
