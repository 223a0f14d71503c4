//! The teacher robot: it drives the optimal path (planned on the grid) with the same
//! behaviours as the learner, and at each decision point it waits until its own two rear
//! infrared sensors (6 and 7) show the learner close behind, pauses so that the learner has
//! settled, and moves on. It never reads where the learner really is.

use super::behaviour::Driver;
use super::preset::Preset;
use super::sensors::Readings;
use super::world::Robot;
use serde::{Deserialize, Serialize};
use tth_maze::vocab::Action;

/// The rear sensors of the Khepera (back right, back left).
pub const REAR_SENSORS: [usize; 2] = [6, 7];

/// What the teacher is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TeacherState {
    /// At a decision point, waiting for the learner: since when it has been behind, if it is.
    Waiting {
        behind_since: Option<usize>,
    },
    Driving,
    /// At the goal, the tour is over.
    Stopped,
}

/// A teacher's departure from a decision point (ground truth: for evaluation and for labelling
/// the detector's training data).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Departure {
    pub action: Action,
    pub step: usize,
    /// The step the teacher starts to move off (after turning on the spot).
    pub visible: Option<usize>,
}

/// The teacher: its plan, its behaviour, where it is in the tour and what it did.
#[derive(Debug, Clone)]
pub struct Teacher {
    plan: Vec<Action>,
    next: usize,
    pub state: TeacherState,
    driver: Driver,
    /// A rear reading at or above this means the learner is close behind.
    pub behind_reading: f64,
    /// Control steps the learner must have been behind before the teacher moves on.
    pub pause_steps: usize,
    /// What it did, in order.
    pub departures: Vec<Departure>,
}

impl Teacher {
    /// A teacher that will carry out `plan` (its last action `stop`), waiting at each
    /// decision point for a learner within `wait_radius` mm (centre to centre) behind it.
    pub fn new(
        plan: Vec<Action>,
        driver: Driver,
        preset: &Preset,
        wait_radius: f64,
        pause_steps: usize,
    ) -> Teacher {
        // The learner's front is `wait_radius - radius` behind the teacher's centre, the rear
        // sensors sit `|x|` behind it: that gap's reading is the least that counts as behind.
        let rear_x = preset.sensor_pos[REAR_SENSORS[0]][0].abs();
        let gap = wait_radius - preset.radius_mm - rear_x;
        Teacher {
            plan,
            next: 0,
            state: TeacherState::Waiting { behind_since: None },
            driver,
            behind_reading: preset.proximity.response(gap),
            pause_steps,
            departures: Vec::new(),
        }
    }

    /// Whether its rear sensors see something close behind.
    pub fn sees_learner_behind(&self, r: &Readings) -> bool {
        REAR_SENSORS
            .iter()
            .any(|&k| r.proximity[k] >= self.behind_reading)
    }

    /// One control step at `step` from the teacher's own readings: its wheel commands.
    pub fn tick(
        &mut self,
        step: usize,
        robot: &Robot,
        r: &Readings,
        preset: &Preset,
        dt: f64,
    ) -> (f64, f64) {
        match self.state {
            TeacherState::Stopped => (0.0, 0.0),
            TeacherState::Waiting { behind_since } => {
                let behind_since = if self.sees_learner_behind(r) {
                    behind_since.or(Some(step))
                } else {
                    None
                };
                self.state = TeacherState::Waiting { behind_since };
                if behind_since.is_some_and(|s| step - s >= self.pause_steps) {
                    let action = self.plan.get(self.next).copied().unwrap_or(Action::Stop);
                    if action == Action::Stop {
                        self.state = TeacherState::Stopped;
                    } else {
                        self.driver.start(action, robot);
                        self.state = TeacherState::Driving;
                        self.departures.push(Departure {
                            action,
                            step,
                            visible: None,
                        });
                    }
                }
                (0.0, 0.0)
            }
            TeacherState::Driving => {
                let wheels = self.driver.tick(robot, r, preset, dt);
                if let Some(d) = self.departures.last_mut()
                    && d.visible.is_none()
                    && !self.driver.turning()
                {
                    d.visible = Some(step);
                }
                if self.driver.done() {
                    self.next += 1;
                    self.state = TeacherState::Waiting { behind_since: None };
                    return (0.0, 0.0);
                }
                wheels
            }
        }
    }
}
