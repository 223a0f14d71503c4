//! Imitation (the paper's section 4): a teacher drives the optimal path with the behaviours;
//! a learner follows at a set distance with its own sensors, detects the teacher's actions
//! and records, at each of its own decision points, (its light configuration, the teacher's
//! action). Ground truth is kept beside, for evaluation only.
//!
//! The learner's senses are either trained networks ([`Senses`]) or, to collect training
//! data on generated mazes, an oracle that reads the ground truth.

use super::run::driver_for;
use super::senses::{Senses, turn_features};
use super::world::{SimConfig, World};
use crate::maze::{Maze, plan};
use crate::vocab::{Action, Sensation};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Distances and timings of the imitation set-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImitationConfig {
    /// The learner keeps this centre-to-centre distance to the teacher, mm.
    pub set_distance: f64,
    /// "Far": the distance estimate when the teacher is out of the learner's sight, mm.
    pub far: f64,
    /// Gain of the learner's distance control, units per mm.
    pub gain: f64,
    /// The teacher pauses this many control steps at each decision point...
    pub pause_steps: usize,
    /// ...and waits until the learner is within this distance (it is a demonstrator).
    pub wait_radius: f64,
    /// The learner takes a teacher that stays put this long for one that stopped.
    pub stop_steps: usize,
    /// After seeing the teacher turn off, the learner holds still until it has gone.
    pub hold_steps: usize,
    pub max_steps: usize,
}

impl Default for ImitationConfig {
    fn default() -> Self {
        ImitationConfig {
            set_distance: 80.0,
            far: super::senses::FAR_MM,
            gain: 0.15,
            pause_steps: 10,
            wait_radius: 100.0,
            stop_steps: 60,
            hold_steps: 15,
            max_steps: 20_000,
        }
    }
}

/// What the learner uses to perceive: trained networks, or the ground truth (to collect
/// training data only). The oracle may still keep its distance with a trained estimator, so
/// that the turn detector's data look like what it will see when deployed.
#[derive(Debug, Clone, Copy)]
pub enum Sensing<'a> {
    Trained(&'a Senses),
    Oracle {
        distance: Option<&'a crate::nets::Mlp>,
    },
}

/// One significant event as the learner recorded it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Event {
    pub sensation: Sensation,
    pub action: Action,
}

/// A teacher's departure from a decision point (ground truth).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Departure {
    pub action: Action,
    pub step: usize,
    /// The step the teacher starts to move off (after turning on the spot).
    pub visible: Option<usize>,
}

/// Everything one imitation run produced.
#[derive(Debug, Clone, Default)]
pub struct ImitationRun {
    /// What the learner perceived, in order.
    pub events: Vec<Event>,
    /// The teacher's real events (the grid plan it drove).
    pub truth: Vec<Event>,
    pub departures: Vec<Departure>,
    /// The learner's detections of the teacher's actions (step, action), `stop` included.
    pub detections: Vec<(usize, Action)>,
    /// The teacher stopped inside the goal area and the learner recorded the stop.
    pub reached_goal: bool,
    /// |true distance - set distance| while the learner stood behind a waiting teacher.
    pub follow_errors: Vec<f64>,
    /// (estimate, truth) of the distance to the teacher when in sight.
    pub distance_pairs: Vec<(f64, f64)>,
    pub steps: usize,
    /// Training data: proximity features with the true distance (mm, capped at `far`).
    pub distance_samples: Vec<(Vec<f64>, f64)>,
    /// Training data: the learner's feature sequences with the teacher's true action class.
    pub turn_sequences: Vec<Vec<(Vec<f64>, usize)>>,
    pub teacher_trail: Vec<(f64, f64)>,
    pub learner_trail: Vec<(f64, f64)>,
}

/// The detector's classes: nothing, or the teacher moving off straight, left, right.
pub fn departure_class(a: Action) -> usize {
    match a {
        Action::MoveForward => 1,
        Action::TurnLeft => 2,
        Action::TurnRight => 3,
        Action::Stop => 0,
    }
}

pub fn class_action(c: usize) -> Option<Action> {
    match c {
        1 => Some(Action::MoveForward),
        2 => Some(Action::TurnLeft),
        3 => Some(Action::TurnRight),
        _ => None,
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Teacher {
    Waiting { since: usize },
    Driving,
    Stopped,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Learner {
    AtDecision { since: usize, light: Sensation },
    Moving,
    Done,
}

/// Runs imitation on `maze`: the teacher drives the grid's optimal path. `None` if the maze
/// has no path to a goal.
pub fn run_imitation(
    maze: &Maze,
    sim: &SimConfig,
    cfg: &ImitationConfig,
    sensing: Sensing<'_>,
    seed: u64,
    record: bool,
) -> Option<ImitationRun> {
    let events = plan(maze)?;
    let mut out = ImitationRun {
        truth: events
            .iter()
            .map(|e| Event {
                sensation: e.sensation,
                action: e.action,
            })
            .collect(),
        ..ImitationRun::default()
    };
    let mut world = World::new(maze.clone(), sim.clone());
    let (cx, cy) = maze.centre(maze.start);
    let th = maze.heading.angle();
    let half = cfg.set_distance / 2.0;
    let t = world.add_robot(
        cx + half * th.cos(),
        cy + half * th.sin(),
        th,
        seed.wrapping_mul(4),
    );
    let l = world.add_robot(
        cx - half * th.cos(),
        cy - half * th.sin(),
        th,
        seed.wrapping_mul(4) + 1,
    );
    world.robots[t].record = true;
    world.robots[l].record = true;
    let mut td = driver_for(&world);
    let mut ld = driver_for(&world);
    let (mut tstate, mut idx) = (Teacher::Waiting { since: 0 }, 0usize);
    let mut lstate = Learner::AtDecision {
        since: 0,
        light: Sensation::NoLight,
    };
    let mut first = true;
    let mut near_since: Option<usize> = None;
    let mut queue: VecDeque<Action> = VecDeque::new();
    let (mut teacher_ahead, mut hold_until, mut still) = (true, 0usize, 0usize);
    let (mut last_cls, mut run_len, mut refractory) = (0usize, 0usize, 0usize);
    let mut elman_state = match sensing {
        Sensing::Trained(s) => Some(s.turns.start()),
        Sensing::Oracle { .. } => None,
    };
    let mut segment: Vec<(Vec<f64>, usize)> = Vec::new();
    let dt = sim.control_dt;
    let mut prev_readings = world.read(l);
    for step in 0..cfg.max_steps {
        out.steps = step;
        let (dx, dy) = (
            world.robots[t].x - world.robots[l].x,
            world.robots[t].y - world.robots[l].y,
        );
        let true_d = (dx * dx + dy * dy).sqrt();
        // The teacher.
        match tstate {
            Teacher::Waiting { since } => {
                world.set_wheels(t, 0.0, 0.0);
                // It waits for the learner to come up behind it, then pauses so that the
                // learner has settled when it moves off.
                if true_d < cfg.wait_radius && near_since.is_none() {
                    near_since = Some(step);
                }
                let ready =
                    near_since.is_some_and(|n| step - n >= cfg.pause_steps) || step - since > 600;
                if ready {
                    let a = events[idx].action;
                    if a == Action::Stop {
                        tstate = Teacher::Stopped;
                    } else {
                        td.start(a, &world.robots[t]);
                        out.departures.push(Departure {
                            action: a,
                            step,
                            visible: None,
                        });
                        tstate = Teacher::Driving;
                    }
                    near_since = None;
                }
            }
            Teacher::Driving => {
                let r = world.read(t);
                let (wl, wr) = td.tick(&world.robots[t], &r, &sim.preset, dt);
                if let Some(d) = out.departures.last_mut()
                    && d.visible.is_none()
                    && !td.turning()
                {
                    d.visible = Some(step);
                }
                if td.done() {
                    idx += 1;
                    near_since = None;
                    world.set_wheels(t, 0.0, 0.0);
                    tstate = Teacher::Waiting { since: step };
                } else {
                    world.set_wheels(t, wl, wr);
                }
            }
            Teacher::Stopped => world.set_wheels(t, 0.0, 0.0),
        }
        // The learner.
        let readings = world.read(l);
        let lr = &world.robots[l];
        let feats = turn_features(&readings, &prev_readings, lr.left, lr.right);
        prev_readings = readings;
        let heading_to = (dy.atan2(dx) - lr.theta + std::f64::consts::PI)
            .rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        let in_sight = true_d < cfg.far && heading_to.abs() < 25f64.to_radians();
        let truth_d = if in_sight { true_d } else { cfg.far };
        let label = out
            .departures
            .iter()
            .rev()
            .find_map(|d| {
                d.visible
                    .filter(|v| step >= v + 2 && step <= v + 12)
                    .map(|_| departure_class(d.action))
            })
            .unwrap_or(0);
        if record {
            segment.push((feats.clone(), label));
            if teacher_ahead {
                out.distance_samples.push((
                    readings.proximity.iter().map(|p| p / 1023.0).collect(),
                    truth_d,
                ));
            }
        }
        let (d_est, detected) = match (sensing, elman_state.as_mut()) {
            (Sensing::Trained(s), Some(st)) => {
                let p = s.turns.step(st, &feats);
                // A departure is detected when one class stays confident for three steps:
                // single noisy readings make short spikes, a teacher moving off does not.
                let best = crate::nets::mlp::argmax(&p);
                let cls = if best != 0 && p[best] >= 0.8 { best } else { 0 };
                run_len = if cls == last_cls { run_len + 1 } else { 1 };
                last_cls = cls;
                let det = (cls != 0 && run_len == 3 && step >= refractory)
                    .then(|| class_action(cls))
                    .flatten();
                (s.distance_mm(&readings), det)
            }
            _ => {
                let det = out
                    .departures
                    .iter()
                    .find(|d| d.visible == Some(step.wrapping_sub(6)))
                    .map(|d| d.action);
                let d = match sensing {
                    Sensing::Oracle {
                        distance: Some(net),
                    } => super::senses::estimate_distance(net, &readings),
                    _ => truth_d,
                };
                (d, det)
            }
        };
        if in_sight {
            out.distance_pairs.push((d_est, true_d));
        }
        if let Some(a) = detected {
            refractory = step + 25;
            out.detections.push((step, a));
            queue.push_back(a);
            if a != Action::MoveForward {
                teacher_ahead = false;
                hold_until = step + cfg.hold_steps;
            }
        }
        let classify = |r: &super::sensors::Readings| match sensing {
            Sensing::Trained(s) => s.light.classify(r),
            Sensing::Oracle { .. } => Sensation::NoLight,
        };
        let mut new_segment = false;
        match lstate {
            Learner::Done => world.set_wheels(l, 0.0, 0.0),
            Learner::AtDecision { since, light } => {
                let light = if first { classify(&readings) } else { light };
                first = false;
                lstate = Learner::AtDecision { since, light };
                world.set_wheels(l, 0.0, 0.0);
                if let Some(a) = queue.pop_front() {
                    out.events.push(Event {
                        sensation: light,
                        action: a,
                    });
                    ld.start(a, &world.robots[l]);
                    teacher_ahead = true;
                    still = 0;
                    lstate = Learner::Moving;
                    new_segment = true;
                } else if step - since > cfg.stop_steps {
                    if d_est < cfg.far - 10.0 {
                        out.events.push(Event {
                            sensation: light,
                            action: Action::Stop,
                        });
                        out.detections.push((step, Action::Stop));
                    }
                    lstate = Learner::Done;
                }
            }
            Learner::Moving => {
                let holding = step < hold_until;
                ld.ignore_front = (teacher_ahead || holding) && !ld.turning();
                ld.speed_cap = if holding {
                    Some(0.0)
                } else if teacher_ahead && !ld.turning() {
                    Some(cfg.gain * (d_est - cfg.set_distance))
                } else {
                    None
                };
                let (wl, wr) = ld.tick(&world.robots[l], &readings, &sim.preset, dt);
                world.set_wheels(l, wl, wr);
                if ld.done() {
                    lstate = Learner::AtDecision {
                        since: step,
                        light: classify(&readings),
                    };
                    new_segment = true;
                } else if teacher_ahead && !ld.turning() && wl.abs() + wr.abs() < 0.5 {
                    still += 1;
                    if tstate != Teacher::Driving && still > 5 {
                        out.follow_errors.push((true_d - cfg.set_distance).abs());
                    }
                    if still > cfg.stop_steps {
                        out.events.push(Event {
                            sensation: classify(&readings),
                            action: Action::Stop,
                        });
                        out.detections.push((step, Action::Stop));
                        lstate = Learner::Done;
                    }
                } else {
                    still = 0;
                }
            }
        }
        if new_segment {
            if record && !segment.is_empty() {
                out.turn_sequences.push(std::mem::take(&mut segment));
            }
            if let (Sensing::Trained(s), Some(st)) = (sensing, elman_state.as_mut()) {
                *st = s.turns.start();
            }
        }
        world.step();
        if lstate == Learner::Done && tstate == Teacher::Stopped {
            break;
        }
    }
    if record && !segment.is_empty() {
        out.turn_sequences.push(segment);
    }
    let tpos = &world.robots[t];
    let in_goal = maze
        .cell_at(tpos.x, tpos.y)
        .is_some_and(|c| maze.is_goal(c));
    out.reached_goal = tstate == Teacher::Stopped
        && in_goal
        && out.events.last().is_some_and(|e| e.action == Action::Stop);
    out.teacher_trail = std::mem::take(&mut world.robots[t].trail);
    out.learner_trail = std::mem::take(&mut world.robots[l].trail);
    Some(out)
}
