//! Imitation (the paper's section 4): the [`Teacher`] drives the optimal path, the
//! [`Follower`] keeps behind it with its own sensors and the [`TurnDetector`](super::detector::TurnDetector) tells it what the
//! teacher did; at each of its own decision points the learner records (its light
//! configuration, the teacher's action). Ground truth is kept beside, for evaluation and for
//! labelling training data only: nothing in the robots' loop reads it.
//!
//! The learner's senses are either trained networks ([`Senses`]) or, to collect training
//! data on generated mazes, an oracle that reads the ground truth.

use super::detector::{TurnFeatures, Watch, departure_class};
use super::follower::{Event, FollowConfig, Follower, FollowerState, Percept};
use super::light::LightPose;
use super::run::driver_for;
use super::senses::{FAR_MM, Senses, distance_features, estimate_distance};
use super::streams::IMITATION_ROBOTS;
use super::teacher::{Departure, Teacher, TeacherState};
use super::world::{SimConfig, World};
use rand::RngExt;
use tth_maze::vocab::{Action, Sensation};
use tth_maze::{Maze, plan};
use tth_nets::Mlp;

/// Distances and timings of the imitation set-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImitationConfig {
    pub follow: FollowConfig,
    /// The teacher waits at each decision point until its rear sensors see the learner
    /// within this distance (centre to centre, mm)...
    pub wait_radius: f64,
    /// ...and then this many control steps more, so that the learner has settled.
    pub pause_steps: usize,
    /// The run ends after this many control steps.
    pub max_steps: usize,
}

impl Default for ImitationConfig {
    fn default() -> Self {
        ImitationConfig {
            follow: FollowConfig {
                set_distance: 80.0,
                far: FAR_MM,
                gain: 0.15,
                stop_steps: 60,
                hold_steps: 15,
            },
            wait_radius: 100.0,
            pause_steps: 10,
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
    Oracle { distance: Option<&'a Mlp> },
}

/// A sequence of (turn-detector inputs, the teacher's true departure class) steps.
pub type LabelledSequence = Vec<(Vec<f64>, usize)>;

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
    /// The learner recorded its `stop` while the teacher stood stopped in the goal area, close
    /// ahead of it: the tour was recorded to its end (ground truth; a learner that took a
    /// waiting teacher for a stopped one recorded a shortened tour).
    pub reached_goal: bool,
    /// |true distance - set distance| while the learner stood behind a waiting teacher.
    pub follow_errors: Vec<f64>,
    /// (estimate, truth) of the distance to the teacher when in sight.
    pub distance_pairs: Vec<(f64, f64)>,
    pub steps: usize,
    /// Training data: proximity features with the true distance (mm, capped at `far`).
    pub distance_samples: Vec<(Vec<f64>, f64)>,
    /// Training data: the learner's feature sequences with the teacher's true action class.
    pub turn_sequences: Vec<LabelledSequence>,
    /// Training data: where the learner perceived the light of each event it recorded, with
    /// the grid's sensation of the event in the same place of the teacher's tour.
    pub light_poses: Vec<LightPose>,
    pub teacher_trail: Vec<(f64, f64)>,
    pub learner_trail: Vec<(f64, f64)>,
}

impl ImitationRun {
    /// The learner recorded the whole tour, and every event as the teacher had it.
    pub fn perfect(&self) -> bool {
        self.reached_goal && self.events == self.truth
    }
}

/// The detector's label at `step`: the class of a departure that became visible 2 to 12
/// steps before, or 0.
fn departure_label(departures: &[Departure], step: usize) -> usize {
    departures
        .iter()
        .rev()
        .find_map(|d| {
            d.visible
                .filter(|v| step >= v + 2 && step <= v + 12)
                .map(|_| departure_class(d.action))
        })
        .unwrap_or(0)
}

/// Runs imitation on `maze`: the teacher drives the grid's optimal path. `None` if the maze
/// has no path to a goal. With `record`, the training data are collected too.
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
    let mut tour = Tour::new(maze, sim, cfg, &events, seed);
    for step in 0..cfg.max_steps {
        out.steps = step;
        if tour.step(step, sensing, record, &mut out) {
            break;
        }
    }
    Some(tour.finish(record, out))
}

/// One imitation run under way: the two robots in their world, and what the loop keeps from
/// one control step to the next.
struct Tour<'a> {
    maze: &'a Maze,
    sim: &'a SimConfig,
    cfg: &'a ImitationConfig,
    world: World,
    /// The teacher's and the learner's robots in the world.
    t: usize,
    l: usize,
    teacher: Teacher,
    learner: Follower,
    watch: Option<Watch>,
    /// The turn features of the stretch under way, with their labels (with `record`).
    segment: LabelledSequence,
    features: TurnFeatures,
    stop_behind_teacher: bool,
}

/// The ground truth of one step, for the record only: where the teacher is, how far from
/// the learner, and whether the learner could see it.
struct Truth {
    tx: f64,
    ty: f64,
    true_d: f64,
    in_sight: bool,
    /// The true distance while in sight, `far` otherwise.
    truth_d: f64,
}

impl<'a> Tour<'a> {
    /// The teacher half the set distance ahead of the start cell's centre and the learner
    /// half behind, both facing the maze's heading, each seeded from the run's seed.
    fn new(
        maze: &'a Maze,
        sim: &'a SimConfig,
        cfg: &'a ImitationConfig,
        events: &[tth_maze::GridEvent],
        seed: u64,
    ) -> Self {
        let mut world = World::new(maze.clone(), sim.clone());
        let (cx, cy) = maze.centre(maze.start);
        let th = maze.heading.angle();
        let half = cfg.follow.set_distance / 2.0;
        let (c, s) = (th.cos(), th.sin());
        let mut robot_seeds = tth_core::rng::stream(seed, IMITATION_ROBOTS);
        let teacher_seed: u64 = robot_seeds.random();
        let learner_seed: u64 = robot_seeds.random();
        let t = world.add_robot(cx + half * c, cy + half * s, th, teacher_seed);
        let l = world.add_robot(cx - half * c, cy - half * s, th, learner_seed);
        world.robots[t].record = true;
        world.robots[l].record = true;
        let teacher = Teacher::new(
            events.iter().map(|e| e.action).collect(),
            driver_for(&world),
            &sim.preset,
            cfg.wait_radius,
            cfg.pause_steps,
        );
        let learner = Follower::new(cfg.follow, driver_for(&world));
        Tour {
            maze,
            sim,
            cfg,
            world,
            t,
            l,
            teacher,
            learner,
            watch: None,
            segment: Vec::new(),
            features: TurnFeatures::default(),
            stop_behind_teacher: false,
        }
    }

    /// One control step of both robots (the training data recorded with `record`); true
    /// once the learner is done behind a stopped teacher.
    fn step(
        &mut self,
        step: usize,
        sensing: Sensing<'_>,
        record: bool,
        out: &mut ImitationRun,
    ) -> bool {
        let (sim, cfg, t, l) = (self.sim, self.cfg, self.t, self.l);
        let dt = sim.control_dt;
        let tr = self.world.read(t);
        let (wl, wr) = self
            .teacher
            .tick(step, &self.world.robots[t], &tr, &sim.preset, dt);
        self.world.set_wheels(t, wl, wr);
        let truth = self.truth();
        // What the learner perceives.
        let readings = self.world.read(l);
        let feats = self.features.next(&readings);
        if record {
            self.segment.push((
                feats.clone(),
                departure_label(&self.teacher.departures, step),
            ));
            if self.learner.teacher_ahead() {
                out.distance_samples
                    .push((distance_features(&readings), truth.truth_d));
            }
        }
        let (distance, departure, light) =
            self.perceive(sensing, step, &readings, &feats, truth.truth_d);
        if truth.in_sight {
            out.distance_pairs.push((distance, truth.true_d));
        }
        let seen = Percept {
            readings: &readings,
            distance,
            departure,
            light,
        };
        let was_done = self.learner.state == FollowerState::Done;
        let recorded = self.learner.events.len();
        let ((wl, wr), fs) = self
            .learner
            .tick(step, &self.world.robots[l], seen, &sim.preset, dt);
        self.world.set_wheels(l, wl, wr);
        if record {
            self.record_light_pose(recorded, out);
        }
        if fs.standing_behind && self.teacher.state != TeacherState::Driving {
            out.follow_errors
                .push((truth.true_d - cfg.follow.set_distance).abs());
        }
        if !was_done && self.learner.state == FollowerState::Done {
            self.stop_behind_teacher = self.stopped_behind_teacher(&truth);
        }
        if fs.new_stretch {
            if record && !self.segment.is_empty() {
                out.turn_sequences.push(std::mem::take(&mut self.segment));
            }
            if let (Sensing::Trained(s), Some(w)) = (sensing, self.watch.as_mut()) {
                s.turns.restart(w);
            }
        }
        self.world.step();
        self.learner.state == FollowerState::Done && self.teacher.state == TeacherState::Stopped
    }

    /// Where the teacher is and how far from the learner (ground truth).
    fn truth(&self) -> Truth {
        let far = self.cfg.follow.far;
        let (teacher, learner) = (&self.world.robots[self.t], &self.world.robots[self.l]);
        let (tx, ty) = (teacher.x, teacher.y);
        let (dx, dy) = (tx - learner.x, ty - learner.y);
        let true_d = (dx * dx + dy * dy).sqrt();
        let bearing = super::world::wrap(dy.atan2(dx) - learner.theta);
        let in_sight = true_d < far && bearing.abs() < 25f64.to_radians();
        let truth_d = if in_sight { true_d } else { far };
        Truth {
            tx,
            ty,
            true_d,
            in_sight,
            truth_d,
        }
    }

    /// What the learner's senses make of this step's readings: the distance to the teacher,
    /// a departure the teacher made, and the light configuration.
    fn perceive(
        &mut self,
        sensing: Sensing<'_>,
        step: usize,
        readings: &super::sensors::Readings,
        feats: &[f64],
        truth_d: f64,
    ) -> (f64, Option<Action>, Sensation) {
        match sensing {
            Sensing::Trained(s) => {
                let w = self.watch.get_or_insert_with(|| s.turns.watch());
                (
                    s.distance_mm(readings),
                    s.turns.observe(w, step, feats),
                    s.light.classify(readings),
                )
            }
            Sensing::Oracle { distance } => {
                // The departure as the teacher made it, seen six steps after it moved off.
                let d = self
                    .teacher
                    .departures
                    .iter()
                    .find(|d| d.visible == Some(step.wrapping_sub(6)))
                    .map(|d| d.action);
                let est = distance.map_or(truth_d, |net| estimate_distance(net, readings));
                (est, d, Sensation::NoLight)
            }
        }
    }

    /// Where the learner stood when it recorded an event this step, with the grid's
    /// sensation of that event (training data for the light classifier).
    fn record_light_pose(&self, recorded: usize, out: &mut ImitationRun) {
        if self.learner.events.len() > recorded
            && let Some(e) = out.truth.get(recorded)
        {
            let r = &self.world.robots[self.l];
            out.light_poses.push(LightPose {
                x: r.x,
                y: r.y,
                theta: r.theta,
                sensation: e.sensation,
            });
        }
    }

    /// The learner's `stop` was recorded while the teacher stood stopped in the goal area,
    /// close ahead of it.
    fn stopped_behind_teacher(&self, truth: &Truth) -> bool {
        let maze = self.maze;
        let in_goal = maze
            .cell_at(truth.tx, truth.ty)
            .is_some_and(|c| maze.is_goal(c));
        self.teacher.state == TeacherState::Stopped
            && in_goal
            && truth.true_d < 2.0 * self.cfg.follow.set_distance
            && self
                .learner
                .events
                .last()
                .is_some_and(|e| e.action == Action::Stop)
    }

    /// The run's record completed with what the robots kept.
    fn finish(mut self, record: bool, mut out: ImitationRun) -> ImitationRun {
        if record && !self.segment.is_empty() {
            out.turn_sequences.push(self.segment);
        }
        out.reached_goal = self.stop_behind_teacher;
        out.events = self.learner.events;
        out.detections = self.learner.detections;
        out.departures = self.teacher.departures;
        out.teacher_trail = std::mem::take(&mut self.world.robots[self.t].trail);
        out.learner_trail = std::mem::take(&mut self.world.robots[self.l].trail);
        out
    }
}
