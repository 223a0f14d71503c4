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

/// How a trial ends. Two rules:
///
/// - [`EnvConfig::physical`], as on a physical robot and as the paper's Fig. 4 has it (a
///   trial ends when the robot chooses `stop`): a wrong turn that leaves the robot facing a
///   wall is simply its next decision point; the trial ends with `stop` (rewarded inside the
///   goal area), on a collision, or when its decisions or its time run out.
/// - the default, [`EnvConfig::no_progress_ends`]: as above, but a behaviour that leaves the
///   robot where it started ends the trial without reward, as in the decision-level task.
///   The continual learner needs it today: with the physical rule its long-term network
///   diverges in the replay of long successful trials (docs/simulator.md, "Trial rules").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvConfig {
    /// Decisions after which the trial is truncated.
    pub max_decisions: usize,
    /// Control steps (100 ms each) after which the trial is truncated: the robot's time.
    pub max_steps: usize,
    /// End the trial (terminated, no reward) when the robot touches a wall (the bump flag).
    pub end_on_collision: bool,
    /// End the trial (terminated, no reward) when a behaviour leaves the robot where it
    /// started, by its own odometry (less than half a cell travelled): it turned to face a
    /// wall, or drove into a blocked way.
    pub end_on_no_progress: bool,
}

impl Default for EnvConfig {
    fn default() -> Self {
        EnvConfig::no_progress_ends()
    }
}

impl EnvConfig {
    /// Trials as a physical robot has them.
    pub fn physical() -> Self {
        EnvConfig {
            max_decisions: 100,
            max_steps: 6_000,
            end_on_collision: true,
            end_on_no_progress: false,
        }
    }

    /// A behaviour that makes no progress ends the trial (at most 20 decisions; collisions
    /// do not end it).
    pub fn no_progress_ends() -> Self {
        EnvConfig {
            max_decisions: 20,
            end_on_collision: false,
            end_on_no_progress: true,
            ..EnvConfig::physical()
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
    steps: usize,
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
            steps: 0,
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
        self.steps = 0;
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
        let from = world.robots[0].odo_dist;
        let budget = self.config.max_steps.saturating_sub(self.steps);
        let out = run_action(world, 0, &mut self.driver, a, budget);
        self.steps += out.steps;
        // By odometry: less than half a cell travelled is no way forward.
        let stuck = world.robots[0].odo_dist - from < world.maze.cell_mm / 2.0;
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
