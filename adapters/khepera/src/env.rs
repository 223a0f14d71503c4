//! The decision-level environment on the simulator: actions are the four behaviours, the
//! observation at each decision point is the one-hot light configuration the trained
//! classifier recognises (never the ground truth), then the columns of any sense gained in
//! mid-life, read from the robot's odometry.

use super::behaviour::Driver;
use super::corridor_odometry::{CorridorOdometry, Raw};
use super::light::LightClassifier;
use super::odometry_sense::write_senses;
use super::run::{driver_for, run_action};
use super::world::{SimConfig, World};
use serde::{Deserialize, Serialize};
use tth_maze::rule::{TrialEnding, TrialRule};
use tth_maze::sense::SenseColumns;
use tth_maze::vocab::{Action, Sensation};
use tth_maze::{AddedSense, Heading, Maze, Pos, plan};
use tth_rl::env::{EnvError, Environment, Episode, Odometry, Outcome, Space, check_start};

/// How a trial ends: a [`TrialRule`]'s budgets and endings, as fields a caller may change
/// one at a time ([`EnvConfig::for_rule`] gives a rule's; the `Default` is the default
/// rule's). The rules themselves: `docs/trial-rules.md`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
        EnvConfig::for_rule(TrialRule::default())
    }
}

impl EnvConfig {
    /// The configuration of `rule`.
    pub fn for_rule(rule: TrialRule) -> Self {
        EnvConfig {
            max_decisions: rule.max_decisions(),
            max_steps: rule.max_steps(),
            end_on_collision: rule.ends_on_collision(),
            end_on_no_progress: rule.ends_on_no_progress(),
        }
    }

    /// Trials as a physical robot and the paper have them: [`TrialRule::Paper`].
    pub fn physical() -> Self {
        EnvConfig::for_rule(TrialRule::Paper)
    }

    /// A behaviour that makes no progress ends the trial: [`TrialRule::NoProgress`].
    pub fn no_progress_ends() -> Self {
        EnvConfig::for_rule(TrialRule::NoProgress)
    }

    /// The rule this configuration is, if it is one unchanged.
    pub fn rule(&self) -> Option<TrialRule> {
        TrialRule::ALL
            .into_iter()
            .find(|&r| EnvConfig::for_rule(r) == *self)
    }
}

/// One robot in a maze, driven one behaviour at a time.
#[derive(Debug, Clone)]
pub struct KheperaEnv {
    template: World,
    /// The start states: the cells and headings of the optimal path's decision points, in
    /// order (start 0 is the maze's `S`); the maze's start alone if no goal can be reached.
    starts: Vec<(Pos, Heading)>,
    world: Option<World>,
    light: LightClassifier,
    pub config: EnvConfig,
    driver: Driver,
    decisions: usize,
    steps: usize,
    over: bool,
    last: Sensation,
    /// How the trial ended, once it has.
    ending: Option<TrialEnding>,
    /// Decisions on the maze's optimal path (the planner's), against which a rewarded trial
    /// is a detour.
    optimal: usize,
    /// The path of the first rewarded trial that took more decisions than the optimal one, and
    /// its decisions (kept while `record` is on, for the pictures).
    detour: Option<(Vec<(f64, f64)>, usize)>,
    /// Record the robot's path (for pictures); off by default for speed.
    pub record: bool,
    /// Senses gained in mid-life, in column order after the four sensations, and the
    /// odometry's distance over the last move they read.
    senses: SenseColumns,
    last_mm: f64,
    /// Where the robot believes it is at its decision points ([`crate::corridor_odometry`]).
    reckoning: CorridorOdometry,
}

fn raw(world: &World) -> Raw {
    let r = &world.robots[0];
    (r.odo_x, r.odo_y, r.odo_theta)
}

impl KheperaEnv {
    /// An environment on `maze` that perceives with the trained `light` classifier. The
    /// walls are built once; each trial clones them.
    pub fn new(maze: Maze, sim: SimConfig, light: LightClassifier, config: EnvConfig) -> Self {
        let planned = plan(&maze);
        let optimal = planned.as_ref().map_or(0, Vec::len);
        let starts: Vec<(Pos, Heading)> = match planned {
            Some(events) => events.iter().map(|e| (e.pos, e.heading)).collect(),
            None => vec![(maze.start, maze.heading)],
        };
        let template = World::new(maze, sim);
        KheperaEnv {
            optimal,
            detour: None,
            driver: driver_for(&template),
            template,
            starts,
            world: None,
            light,
            config,
            decisions: 0,
            steps: 0,
            over: true,
            last: Sensation::NoLight,
            ending: None,
            record: false,
            senses: SenseColumns::default(),
            last_mm: 0.0,
            reckoning: CorridorOdometry::default(),
        }
    }

    /// Gives the robot a new sensation in mid-life, read from its odometry
    /// ([`crate::odometry_sense`]), and returns its first observation column (after the four
    /// sensations and any sense added before), as [`tth_maze::GridEnv::add_sense`] does.
    pub fn add_sense(&mut self, sense: AddedSense) -> usize {
        self.senses.add(sense)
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
        self.write_last(observation);
    }

    /// The last decision's observation: its lamp, then each added sense's columns.
    fn write_last(&self, observation: &mut [f64]) {
        let n = Sensation::ALL.len();
        observation[..n].copy_from_slice(&self.last.one_hot());
        let cell_mm = self.template.maze.cell_mm;
        let senses = self.senses.senses();
        write_senses(senses, self.last_mm, cell_mm, &mut observation[n..]);
    }
}

impl Environment for KheperaEnv {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: self.senses.observation_width(),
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

    /// One start state per decision point of the optimal path: the robot placed at its cell,
    /// facing the way the path arrives there.
    fn start_states(&self) -> usize {
        self.starts.len()
    }

    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, self.starts.len())?;
        let seed = episode.seed;
        let mut w = self.template.clone();
        let (cell, heading) = self.starts[episode.start];
        let (x, y) = w.maze.centre(cell);
        let th = heading.angle();
        let i = w.add_robot(x, y, th, seed);
        w.robots[i].record = self.record;
        let r = w.read(i);
        self.reckoning = CorridorOdometry::start(raw(&w), w.maze.cell_mm);
        self.world = Some(w);
        self.decisions = 0;
        self.steps = 0;
        self.over = false;
        self.ending = None;
        self.last_mm = 0.0;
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
            let goal = self.in_goal();
            self.ending = Some(if goal {
                TrialEnding::StopRewarded
            } else {
                TrialEnding::StopOutsideGoal
            });
            if goal && self.record && self.detour.is_none() && self.decisions > self.optimal {
                let trail = self.world.as_ref().map(|w| w.robots[0].trail.clone());
                self.detour = trail.map(|t| (t, self.decisions));
            }
            let reward = if goal { 1.0 } else { 0.0 };
            self.write_last(observation);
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
        self.reckoning.decided(raw(world));
        // By odometry: less than half a cell travelled is no way forward.
        let travelled = world.robots[0].odo_dist - from;
        let stuck = travelled < world.maze.cell_mm / 2.0;
        self.last_mm = travelled;
        self.observe(&out.readings, observation);
        // The task's own endings first, then the budgets.
        self.ending = if out.collided && self.config.end_on_collision {
            Some(TrialEnding::Collision)
        } else if stuck && self.config.end_on_no_progress {
            Some(TrialEnding::NoProgress)
        } else if out.timed_out {
            Some(TrialEnding::TimeBudget)
        } else if self.decisions >= self.config.max_decisions {
            Some(TrialEnding::DecisionBudget)
        } else {
            None
        };
        let (terminated, truncated) = TrialEnding::flags(self.ending);
        self.over = terminated || truncated;
        Ok(Outcome {
            reward: 0.0,
            terminated,
            truncated,
        })
    }

    fn ending(&self) -> Option<&'static str> {
        self.ending.map(TrialEnding::name)
    }

    /// The robot's wheel-encoder dead reckoning (it sees the commands, not the slip), each
    /// corridor driven laid along the maze's nearest axis and the encoders' drift that shows
    /// taken off ([`crate::corridor_odometry`]), with half a cell as the distance below which two poses
    /// are one place.
    fn odometry(&self) -> Option<Odometry> {
        let world = self.world.as_ref().filter(|_| !self.over)?;
        Some(self.reckoning.pose(world.maze.cell_mm / 2.0))
    }
}

impl KheperaEnv {
    /// The path of the first rewarded trial with a detour (more decisions than the optimal
    /// path), and its decisions, if one was recorded (`record` on).
    pub fn detour(&self) -> Option<(&[(f64, f64)], usize)> {
        self.detour.as_ref().map(|(t, n)| (t.as_slice(), *n))
    }

    /// The control steps of the running (or last) trial: the robot's time.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// How the trial ended, once it has.
    pub fn trial_ending(&self) -> Option<TrialEnding> {
        self.ending
    }
}
