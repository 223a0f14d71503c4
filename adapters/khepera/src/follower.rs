//! The learner behind the teacher: it keeps its distance with its distance estimate, queues the
//! departures its detector reports, and at each of its own decision points records (its light
//! configuration, the teacher's action) and imitates that action. A teacher that stays put
//! ahead of it for long is taken to have stopped: the tour is over.

use super::behaviour::Driver;
use super::preset::Preset;
use super::sensors::Readings;
use super::world::Robot;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_maze::vocab::{Action, Sensation};

/// One significant event as the learner recorded it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Event {
    pub sensation: Sensation,
    pub action: Action,
}

/// How the learner follows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowConfig {
    /// The learner keeps this centre-to-centre distance to the teacher, mm.
    pub set_distance: f64,
    /// "Far": the distance estimate when the teacher is out of the learner's sight, mm.
    pub far: f64,
    /// Gain of the distance control, units per mm.
    pub gain: f64,
    /// The learner takes a teacher that stays put this long for one that stopped.
    pub stop_steps: usize,
    /// After seeing the teacher turn off, the learner holds still until it has gone.
    pub hold_steps: usize,
}

/// What the learner is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FollowerState {
    /// At one of its decision points since `since`, with the light it perceived there.
    AtDecision {
        since: usize,
        light: Sensation,
    },
    Moving,
    /// It recorded the teacher's stop.
    Done,
}

/// What the learner perceives in one control step.
#[derive(Debug, Clone, Copy)]
pub struct Percept<'a> {
    pub readings: &'a Readings,
    /// The estimated distance to the teacher, mm (`far` when out of sight).
    pub distance: f64,
    /// A departure of the teacher the detector reported this step.
    pub departure: Option<Action>,
    /// The light configuration of these readings.
    pub light: Sensation,
}

/// What one step of the learner did, beside its wheel commands.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FollowStep {
    /// The learner left or reached a decision point: the detector starts a new stretch.
    pub new_stretch: bool,
    /// It stands behind the teacher ahead, held by its distance control.
    pub standing_behind: bool,
}

/// The learner.
#[derive(Debug, Clone)]
pub struct Follower {
    pub config: FollowConfig,
    pub state: FollowerState,
    driver: Driver,
    queue: VecDeque<Action>,
    teacher_ahead: bool,
    hold_until: usize,
    still: usize,
    first: bool,
    /// What it recorded, in order.
    pub events: Vec<Event>,
    /// Its beliefs about the teacher's actions (step, action), its inferred `stop` included.
    pub detections: Vec<(usize, Action)>,
}

impl Follower {
    /// A learner at the start, behind the teacher.
    pub fn new(config: FollowConfig, driver: Driver) -> Follower {
        Follower {
            config,
            state: FollowerState::AtDecision {
                since: 0,
                light: Sensation::NoLight,
            },
            driver,
            queue: VecDeque::new(),
            teacher_ahead: true,
            hold_until: 0,
            still: 0,
            first: true,
            events: Vec::new(),
            detections: Vec::new(),
        }
    }

    /// Whether it takes the teacher to be ahead of it in the corridor (not turned off).
    pub fn teacher_ahead(&self) -> bool {
        self.teacher_ahead
    }

    fn record_stop(&mut self, step: usize, light: Sensation) {
        self.events.push(Event {
            sensation: light,
            action: Action::Stop,
        });
        self.detections.push((step, Action::Stop));
        self.state = FollowerState::Done;
    }

    /// One control step at `step`: the wheel commands from what the learner perceives.
    pub fn tick(
        &mut self,
        step: usize,
        robot: &Robot,
        seen: Percept<'_>,
        preset: &Preset,
        dt: f64,
    ) -> ((f64, f64), FollowStep) {
        let cfg = self.config;
        let mut out = FollowStep::default();
        if let Some(a) = seen.departure {
            self.detections.push((step, a));
            self.queue.push_back(a);
            if a != Action::MoveForward {
                self.teacher_ahead = false;
                self.hold_until = step + cfg.hold_steps;
            }
        }
        let wheels = match self.state {
            FollowerState::Done => (0.0, 0.0),
            FollowerState::AtDecision { since, light } => {
                let light = if self.first { seen.light } else { light };
                self.first = false;
                self.state = FollowerState::AtDecision { since, light };
                if let Some(a) = self.queue.pop_front() {
                    self.events.push(Event {
                        sensation: light,
                        action: a,
                    });
                    self.driver.start(a, robot);
                    self.teacher_ahead = true;
                    self.still = 0;
                    self.state = FollowerState::Moving;
                    out.new_stretch = true;
                } else if step - since > cfg.stop_steps {
                    if seen.distance < cfg.far - 10.0 {
                        self.record_stop(step, light);
                    } else {
                        self.state = FollowerState::Done;
                    }
                }
                (0.0, 0.0)
            }
            FollowerState::Moving => {
                let holding = step < self.hold_until;
                let ahead = self.teacher_ahead;
                self.driver.ignore_front = (ahead || holding) && !self.driver.turning();
                self.driver.speed_cap = if holding {
                    Some(0.0)
                } else if ahead && !self.driver.turning() {
                    Some(cfg.gain * (seen.distance - cfg.set_distance))
                } else {
                    None
                };
                let (wl, wr) = self.driver.tick(robot, seen.readings, preset, dt);
                if self.driver.done() {
                    self.state = FollowerState::AtDecision {
                        since: step,
                        light: seen.light,
                    };
                    out.new_stretch = true;
                } else if ahead && !self.driver.turning() && wl.abs() + wr.abs() < 0.5 {
                    self.still += 1;
                    out.standing_behind = self.still > 5;
                    if self.still > cfg.stop_steps {
                        self.record_stop(step, seen.light);
                    }
                } else {
                    self.still = 0;
                }
                (wl, wr)
            }
        };
        (wheels, out)
    }
}
