//! The four medium-level behaviours, written by hand on the sensors, and the detection of
//! decision points: the way ahead blocked, or a side opening (a side sensor that saw a wall
//! loses it; the robot then goes on to the middle of the opening by odometry).

use super::preset::Preset;
use super::sensors::Readings;
use super::world::Robot;
use std::f64::consts::FRAC_PI_2;
use tth_maze::vocab::Action;

/// Thresholds and gains, derived from the preset and the cell size so that a robot stops
/// about the middle of a decision cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning {
    pub cruise: f64,
    pub slow: f64,
    pub turn: f64,
    /// A front reading at or above this means the way ahead is blocked (the wall is half a
    /// cell from the robot's centre).
    pub front_blocked: f64,
    /// Front reading above which the robot slows down to stop precisely.
    pub front_near: f64,
    /// A side reading below this is an opening; at or above `side_wall` a wall.
    pub side_open: f64,
    pub side_wall: f64,
    /// The side reading of a robot in the middle of a corridor.
    pub side_centred: f64,
    /// Odometry distance from losing a side wall to the middle of the opening, mm.
    pub opening_to_centre: f64,
    /// Side "walls" seen within this distance of where the forward motion began do not
    /// count: at a decision point the body beside the robot may be the other robot, which
    /// would look like an opening once passed.
    pub ignore_side_mm: f64,
    /// After a turn, the side the robot came from is open in its own cell (and a robot that
    /// followed it may stand there): "walls" on that side do not count before this distance,
    /// the cell's half.
    pub came_from_mm: f64,
    pub kp: f64,
    pub kd: f64,
}

impl Tuning {
    pub fn new(p: &Preset, cell_mm: f64) -> Tuning {
        let front_gap = cell_mm / 2.0 - p.sensor_pos[2][0];
        let side_gap = cell_mm / 2.0 - p.sensor_pos[0][1].abs();
        let side_open = super::sensors::NOISE_FLOOR;
        // The rearmost ray of a side sensor that still reads above `side_open` at a wall
        // decides when the wall is lost.
        let n = p.rays_per_sensor.max(1);
        let mut back: f64 = 0.0;
        for j in 0..n {
            let off = ((j as f64 - (n - 1) as f64 / 2.0) * p.ray_spread_deg).to_radians();
            let d = side_gap / off.cos();
            if p.proximity.response(d) >= side_open {
                back = back.max(side_gap * off.tan().abs());
            }
        }
        Tuning {
            cruise: 6.0,
            slow: 2.5,
            turn: 4.0,
            front_blocked: p.proximity.response(front_gap),
            front_near: p.proximity.response(front_gap + 12.0).max(8.0),
            side_open,
            side_wall: 15.0,
            side_centred: p.proximity.response(side_gap),
            opening_to_centre: cell_mm / 2.0 - back + p.sensor_pos[0][0],
            ignore_side_mm: p.radius_mm + 17.5,
            came_from_mm: cell_mm / 2.0,
            kp: 0.04,
            kd: 0.25,
        }
    }
}

/// Travel over which a lost side wall must stay lost to count as an opening, mm: a robot a
/// few millimetres off the corridor's middle reads the far wall near the noise floor, and
/// dips below it for a step or two. The arrival point is measured from the first loss, so
/// the wait costs nothing.
const CONFIRM_MM: f64 = 30.0;

/// What a behaviour is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    Turning { target: f64 },
    Forward,
    Stopped,
}

/// Carries out one behaviour per call of `start`, one control step per `tick`, until the
/// next decision point.
#[derive(Debug, Clone)]
pub struct Driver {
    pub tuning: Tuning,
    phase: Phase,
    seen_wall: [bool; 2],
    /// Where each side's wall was first lost, while the loss is not yet confirmed.
    lost_at: [Option<f64>; 2],
    arrive_at: Option<f64>,
    forward_from: Option<f64>,
    /// The side (0 left, 1 right) the robot came from, after a turn.
    came_from: Option<usize>,
    e_prev: f64,
    /// Control steps since the behaviour started.
    pub steps: usize,
    /// A follower's speed limit (units) from its distance control, when following.
    pub speed_cap: Option<f64>,
    /// A follower with the teacher ahead ignores the front: the body it sees is the teacher.
    pub ignore_front: bool,
}

impl Driver {
    pub fn new(tuning: Tuning) -> Driver {
        Driver {
            tuning,
            phase: Phase::Stopped,
            seen_wall: [false; 2],
            lost_at: [None; 2],
            arrive_at: None,
            forward_from: None,
            came_from: None,
            e_prev: 0.0,
            steps: 0,
            speed_cap: None,
            ignore_front: false,
        }
    }

    /// Begins `action` from the robot's present state.
    pub fn start(&mut self, action: Action, robot: &Robot) {
        self.steps = 0;
        self.seen_wall = [false; 2];
        self.lost_at = [None; 2];
        self.arrive_at = None;
        self.forward_from = None;
        self.e_prev = 0.0;
        // Turned left, the way it came is on its left; turned right, on its right.
        self.came_from = match action {
            Action::TurnLeft => Some(0),
            Action::TurnRight => Some(1),
            _ => None,
        };
        self.phase = match action {
            Action::MoveForward => Phase::Forward,
            Action::TurnLeft => Phase::Turning {
                target: robot.odo_theta + FRAC_PI_2,
            },
            Action::TurnRight => Phase::Turning {
                target: robot.odo_theta - FRAC_PI_2,
            },
            Action::Stop => Phase::Stopped,
        };
    }

    /// Whether the robot is turning in place (the first part of a turn behaviour).
    pub fn turning(&self) -> bool {
        matches!(self.phase, Phase::Turning { .. })
    }

    /// Whether the behaviour has finished (the robot is at a decision point or stopped).
    pub fn done(&self) -> bool {
        self.phase == Phase::Stopped
    }

    /// One control step: the wheel commands (left, right) from this step's readings.
    pub fn tick(&mut self, robot: &Robot, s: &Readings, preset: &Preset, dt: f64) -> (f64, f64) {
        self.steps += 1;
        let t = self.tuning;
        match self.phase {
            Phase::Stopped => (0.0, 0.0),
            Phase::Turning { target } => {
                let rest = target - robot.odo_theta;
                if rest.abs() < 1e-6 {
                    self.phase = Phase::Forward;
                    return self.tick(robot, s, preset, dt);
                }
                // The speed that covers exactly what is left in one step, capped.
                let units =
                    (rest.abs() * preset.wheel_base_mm / (2.0 * preset.unit_mm_s * dt)).min(t.turn);
                let u = units * rest.signum();
                (-u, u)
            }
            Phase::Forward => self.forward(robot, s),
        }
    }

    fn forward(&mut self, robot: &Robot, s: &Readings) -> (f64, f64) {
        let t = self.tuning;
        let p = &s.proximity;
        let front = p[2].max(p[3]);
        let sides = [p[0], p[5]];
        let from = *self.forward_from.get_or_insert(robot.odo_dist);
        let travelled = robot.odo_dist - from;
        for (k, ((seen, lost), &side)) in self
            .seen_wall
            .iter_mut()
            .zip(&mut self.lost_at)
            .zip(&sides)
            .enumerate()
        {
            let ignore = if self.came_from == Some(k) {
                t.came_from_mm
            } else {
                t.ignore_side_mm
            };
            let settled = travelled >= ignore;
            if side >= t.side_open {
                *lost = None;
            }
            if side >= t.side_wall && settled {
                *seen = true;
            } else if side < t.side_open && *seen {
                // A wall is lost only when it stays lost over `CONFIRM_MM` of travel: a
                // corner's edge or a noisy reading can drop below the threshold for a step.
                let first = *lost.get_or_insert(robot.odo_dist);
                if robot.odo_dist - first >= CONFIRM_MM {
                    *seen = false;
                    *lost = None;
                    let at = first + t.opening_to_centre;
                    self.arrive_at = Some(self.arrive_at.map_or(at, |a: f64| a.min(at)));
                }
            }
        }
        let arrived = (front >= t.front_blocked && !self.ignore_front)
            || self.arrive_at.is_some_and(|a| robot.odo_dist >= a - 1e-9);
        if arrived {
            self.phase = Phase::Stopped;
            return (0.0, 0.0);
        }
        // Centring: both walls against each other, or the one wall against its centred value;
        // not on the side it came from before that side counts (the body there may be the
        // robot that followed it).
        let counts = |k: usize| self.came_from != Some(k) || travelled >= t.came_from_mm;
        let (l, r) = (
            sides[0] >= t.side_wall && counts(0),
            sides[1] >= t.side_wall && counts(1),
        );
        let mut e = match (l, r) {
            (true, true) => sides[0] - sides[1],
            (true, false) => sides[0] - t.side_centred,
            (false, true) => t.side_centred - sides[1],
            (false, false) => 0.0,
        };
        e += p[1] - p[4];
        let u = (t.kp * e + t.kd * (e - self.e_prev)).clamp(-2.0, 2.0);
        self.e_prev = e;
        let mut v = if front >= t.front_near {
            t.slow
        } else {
            t.cruise
        };
        if let Some(a) = self.arrive_at {
            // Slow down to land on the middle of the opening (a unit moves 0.8 mm a step).
            let rest = a - robot.odo_dist;
            v = v.min((rest / 0.8).max(0.5));
        }
        if let Some(cap) = self.speed_cap {
            v = v.min(cap.max(0.0));
        }
        // Steering in proportion to speed: a robot held back by its distance control must not
        // spin on the spot.
        let u = u * (v / t.slow).clamp(0.0, 1.0);
        (v + u, v - u)
    }
}
