//! The decision-level environment on the simulator: actions are the four behaviours, the
//! observation at each decision point is the one-hot light configuration the trained
//! classifier recognises (never the ground truth).

use super::behaviour::Driver;
use super::light::LightClassifier;
use super::run::{driver_for, run_action};
use super::world::{SimConfig, World};
use crate::maze::Maze;
use crate::vocab::{Action, Sensation};
use tth_rl::env::{EnvError, Environment, Episode, Outcome, Space, check_start};

/// Limits of one trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvConfig {
    /// Decisions after which the trial is truncated.
    pub max_decisions: usize,
    /// Control steps one behaviour may take before the trial is truncated.
    pub max_behaviour_steps: usize,
    /// End the trial (terminated, no reward) when the robot touches a wall.
    pub end_on_collision: bool,
    /// End the trial (terminated, no reward) when a behaviour leaves the robot in the cell it
    /// started from: it turned to face a wall, or drove into a blocked way. On the real robot
    /// that is a collision; here it keeps the task what the paper makes of it, a sequential
    /// decision task where the wrong reaction at a corner fails, rather than letting the robot
    /// spin on the spot until a detour happens to reach the goal.
    pub end_on_no_progress: bool,
}

impl Default for EnvConfig {
    fn default() -> Self {
        EnvConfig {
            max_decisions: 20,
            max_behaviour_steps: 600,
            end_on_collision: false,
            end_on_no_progress: true,
        }
    }
}

/// One robot in a maze, driven one behaviour at a time.
#[derive(Debug, Clone)]
pub struct KheperaEnv {
    template: World,
    world: Option<World>,
    light: LightClassifier,
    pub config: EnvConfig,
    driver: Driver,
    decisions: usize,
    over: bool,
    last: Sensation,
    /// Record the robot's path (for pictures); off by default for speed.
    pub record: bool,
}

impl KheperaEnv {
    /// An environment on `maze` that perceives with the trained `light` classifier. The
    /// walls are built once; each trial clones them.
    pub fn new(maze: Maze, sim: SimConfig, light: LightClassifier, config: EnvConfig) -> Self {
        let template = World::new(maze, sim);
        KheperaEnv {
            driver: driver_for(&template),
            template,
            world: None,
            light,
            config,
            decisions: 0,
            over: true,
            last: Sensation::NoLight,
            record: false,
        }
    }

    /// The running trial's world (after `reset`).
    pub fn world(&self) -> Option<&World> {
        self.world.as_ref()
    }

    /// The sensation the robot perceived at its current decision point.
    pub fn sensation(&self) -> Sensation {
        self.last
    }

    /// Whether the robot stands inside the goal area.
    pub fn in_goal(&self) -> bool {
        self.world.as_ref().is_some_and(|w| {
            let r = &w.robots[0];
            w.maze.cell_at(r.x, r.y).is_some_and(|c| w.maze.is_goal(c))
        })
    }

    fn observe(&mut self, r: &super::sensors::Readings, observation: &mut [f64]) {
        self.last = self.light.classify(r);
        observation.copy_from_slice(&self.last.one_hot());
    }
}

impl Environment for KheperaEnv {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: 4,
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

    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, 1)?;
        let seed = episode.seed;
        let mut w = self.template.clone();
        let m = &w.maze;
        let (x, y) = m.centre(m.start);
        let th = m.heading.angle();
        let i = w.add_robot(x, y, th, seed);
        w.robots[i].record = self.record;
        let r = w.read(i);
        self.world = Some(w);
        self.decisions = 0;
        self.over = false;
        self.observe(&r, observation);
        Ok(())
    }

    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        let Some(a) = Action::from_index(action) else {
            return Err(EnvError::InvalidAction {
                action,
                actions: Action::ALL.len(),
            });
        };
        if self.over {
            return Err(EnvError::EpisodeOver);
        }
        let Some(world) = self.world.as_mut() else {
            return Err(EnvError::EpisodeOver);
        };
        self.decisions += 1;
        if a == Action::Stop {
            self.over = true;
            let reward = if self.in_goal() { 1.0 } else { 0.0 };
            observation.copy_from_slice(&self.last.one_hot());
            return Ok(Outcome {
                reward,
                terminated: true,
                truncated: false,
            });
        }
        let cell = |w: &World| w.maze.cell_at(w.robots[0].x, w.robots[0].y);
        let from = cell(world);
        let out = run_action(
            world,
            0,
            &mut self.driver,
            a,
            self.config.max_behaviour_steps,
        );
        let stuck = cell(world) == from;
        self.observe(&out.readings, observation);
        let terminated = (out.collided && self.config.end_on_collision)
            || (stuck && self.config.end_on_no_progress);
        let truncated =
            !terminated && (out.timed_out || self.decisions >= self.config.max_decisions);
        self.over = terminated || truncated;
        Ok(Outcome {
            reward: 0.0,
            terminated,
            truncated,
        })
    }
}
